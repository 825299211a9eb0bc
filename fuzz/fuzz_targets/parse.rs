//! The parser and the printer: no input panics, and what parses prints to
//! text that parses to the same tree.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(ast) = asmc::syntax::parse(text) {
        let printed = asmc::syntax::print(&ast);
        let again = asmc::syntax::parse(&printed).expect("the printer's output parses");
        assert!(
            asmc::syntax::eq_ignoring_spans(&again, &ast),
            "parse(print(ast)) is ast but for its spans:\n{again:#?}\n{ast:#?}"
        );
    }
});
