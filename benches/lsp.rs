//! What `asmc lsp` does on every change, on each shipped example: the
//! checker (syntax, semantics, geometry: the diagnostics published at once)
//! and the name index (definition, references, rename), the best of 20.
//! The planner's and the compiler's diagnostics come after, from a
//! background thread, and are timed here too, for scale.
//!
//! Run with `cargo bench --bench lsp`.

use asmc::diagnostics::SourceFile;
use std::time::Instant;

fn best<T>(runs: usize, mut f: impl FnMut() -> T) -> f64 {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(f());
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let mut names: Vec<_> = std::fs::read_dir("examples")
        .expect("examples/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "asm"))
        .collect();
    names.sort();
    for path in names {
        let text = std::fs::read_to_string(&path).expect("readable");
        let file = SourceFile::new(path.display().to_string(), text.clone());
        let check = best(20, || asmc::check(&file));
        let index = best(20, || asmc::lsp::index::index(&text));
        let background = best(3, || asmc::plan_and_compile(&file).is_ok());
        println!(
            "{:<36} check {:>6.2} ms  index {:>5.2} ms  (background plan + compile {:>7.1} ms)",
            path.display(),
            check * 1e3,
            index * 1e3,
            background * 1e3
        );
    }
}
