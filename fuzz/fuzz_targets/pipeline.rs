//! Parse, check, plan and compile programs small enough to finish.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if text.len() > 4096 || text.matches("part").count() > 8 {
        return;
    }
    let file = asmc::diagnostics::SourceFile::new("fuzz.asm", text);
    if let Ok((_, plan, _)) = asmc::plan(&file) {
        // Fewer than 1 000 sequences: the compiler runs too.
        if plan.counts.sequences.to_string().len() <= 3 {
            let _ = asmc::compile(&file);
        }
    }
});
