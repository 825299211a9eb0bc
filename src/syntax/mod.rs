//! Phase 1: text → typed syntax tree, and the canonical printer back to text.
//!
//! The grammar is `grammar/asm.pest`. [`parse`] builds a [`ast::File`] with a
//! span on every node or returns every syntax diagnostic (`asmc::E00xx`);
//! [`print()`] gives the canonical text, and `parse(print(f))` is `f` but for
//! its spans ([`eq_ignoring_spans`]).

mod args;
pub mod ast;
mod blocks;
mod children;
mod comments;
pub(crate) mod error;
pub(crate) mod grammar;
mod limits;
mod parser;
pub(crate) mod printer;
mod span;

pub use error::SyntaxError;
pub use parser::{parse, parse_at};
pub use printer::print;
pub use span::{Span, eq_ignoring_spans};
