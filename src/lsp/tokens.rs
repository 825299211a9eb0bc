//! Semantic tokens: the parse tree's keywords, comments, strings, numbers and
//! units, and every declared name by what it names (a part or solid a type,
//! a task a function, a joint a property, a constant or frame a variable,
//! the workcell and program namespaces), for editors that colour by meaning
//! rather than by the TextMate grammar's patterns.

use super::index::{Kind, Occurrence};
use crate::syntax::grammar::{AsmParser, Rule};
use lsp_types::{SemanticToken, SemanticTokenType, SemanticTokensLegend};
use pest::Parser;

/// The token types, in the order of their indices.
pub const TYPES: [SemanticTokenType; 10] = [
    SemanticTokenType::KEYWORD,
    SemanticTokenType::COMMENT,
    SemanticTokenType::STRING,
    SemanticTokenType::NUMBER,
    SemanticTokenType::TYPE,
    SemanticTokenType::FUNCTION,
    SemanticTokenType::PROPERTY,
    SemanticTokenType::VARIABLE,
    SemanticTokenType::NAMESPACE,
    SemanticTokenType::OPERATOR,
];

const KEYWORD: u32 = 0;
const COMMENT: u32 = 1;
const STRING: u32 = 2;
const NUMBER: u32 = 3;
/// A unit is shown as an operator, apart from the number it follows.
const UNIT: u32 = 9;

pub fn legend() -> SemanticTokensLegend {
    SemanticTokensLegend {
        token_types: TYPES.to_vec(),
        token_modifiers: Vec::new(),
    }
}

fn of_kind(kind: Kind) -> u32 {
    match kind {
        Kind::Solid | Kind::Part | Kind::Table | Kind::Robot | Kind::Gripper => 4,
        Kind::Task => 5,
        Kind::Joint => 6,
        Kind::Constant | Kind::Frame => 7,
        Kind::Workcell | Kind::Program => 8,
    }
}

/// The tokens of a text that parses (`None` otherwise), encoded as the
/// protocol wants them: each relative to the one before, lengths in UTF-16
/// code units, none across a line (a block comment is cut at its lines).
pub fn tokens(text: &str, names: &[Occurrence]) -> Option<Vec<SemanticToken>> {
    let pairs = AsmParser::parse(Rule::file, text).ok()?;
    let mut spans: Vec<(usize, usize, u32)> = Vec::new();
    for pair in pairs.flatten() {
        let kind = match pair.as_rule() {
            Rule::COMMENT => COMMENT,
            Rule::string => STRING,
            Rule::number => NUMBER,
            Rule::unit => UNIT,
            r if format!("{r:?}").starts_with("kw_") => KEYWORD,
            _ => continue,
        };
        spans.push((pair.as_span().start(), pair.as_span().end(), kind));
    }
    // A declared name, wherever it is written, coloured by its declaration.
    for o in names {
        let declared = names
            .iter()
            .find(|d| d.name == o.name && d.declares.is_some())
            .and_then(|d| d.declares);
        if let Some((kind, _)) = declared {
            spans.push((o.span.0, o.span.1, of_kind(kind)));
        }
    }
    spans.sort_unstable();
    let mut out = Vec::with_capacity(spans.len());
    let (mut line, mut column) = (0u32, 0u32);
    let mut at = (0usize, 0u32, 0u32); // byte offset, line, UTF-16 column
    let advance = |to: usize, at: &mut (usize, u32, u32)| {
        for c in text[at.0..to].chars() {
            if c == '\n' {
                at.1 += 1;
                at.2 = 0;
            } else {
                at.2 += c.len_utf16() as u32;
            }
        }
        at.0 = to;
    };
    let mut last_end = 0;
    for (start, end, kind) in spans {
        if start < last_end {
            continue; // nested in a token already given (a keyword's text)
        }
        last_end = end;
        advance(start, &mut at);
        for (i, piece) in text[start..end].split('\n').enumerate() {
            if i > 0 {
                at.1 += 1;
                at.2 = 0;
            }
            let length = piece.trim_end_matches('\r').encode_utf16().count() as u32;
            if length > 0 {
                let delta_line = at.1 - line;
                let delta_start = if delta_line == 0 { at.2 - column } else { at.2 };
                out.push(SemanticToken {
                    delta_line,
                    delta_start,
                    length,
                    token_type: kind,
                    token_modifiers_bitset: 0,
                });
                (line, column) = (at.1, at.2);
            }
            at.2 += piece.encode_utf16().count() as u32;
        }
        at.0 = end;
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_part_line_and_a_comment() {
        let text = "// a\nunits mm\npart P1 = box(1 mm, 2, 3)\n";
        let names = super::super::index::index(text).expect("parses");
        let t = tokens(text, &names).expect("parses");
        let decoded: Vec<(u32, u32, u32, u32)> = t
            .iter()
            .map(|t| (t.delta_line, t.delta_start, t.length, t.token_type))
            .collect();
        assert_eq!(
            decoded,
            [
                (0, 0, 4, COMMENT),
                (1, 0, 5, KEYWORD),
                (0, 6, 2, UNIT),
                (1, 0, 4, KEYWORD),
                (0, 5, 2, 4),
                (0, 5, 3, KEYWORD),
                (0, 4, 1, NUMBER),
                (0, 2, 2, UNIT),
                (0, 4, 1, NUMBER),
                (0, 3, 1, NUMBER),
            ]
        );
    }
}
