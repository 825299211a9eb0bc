//! Parse and check: every input ends in a model or in diagnostics, never a panic.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let file = asmc::diagnostics::SourceFile::new("fuzz.asm", text);
    let checked = asmc::check(&file);
    let _ = asmc::diagnostics::render(
        &file,
        &checked.diagnostics,
        asmc::diagnostics::Style::default(),
    );
});
