//! The same input gives byte-identical output, for every command on every
//! example: no hash-map order or thread order leaks into what is written.

use std::path::Path;
use std::process::Command;

fn run(args: &[&str]) -> (Vec<u8>, Vec<u8>, Option<i32>) {
    let out = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("NO_COLOR", "1")
        .args(args)
        .output()
        .expect("asmc runs");
    (out.stdout, out.stderr, out.status.code())
}

/// Every file below `dir`, by name, with its bytes.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .expect("a directory")
        .map(|e| {
            let e = e.expect("an entry");
            (
                e.file_name().to_string_lossy().to_string(),
                std::fs::read(e.path()).expect("readable"),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn every_command_twice_gives_the_same_bytes() {
    let scratch = Path::new(env!("CARGO_TARGET_TMPDIR")).join("determinism");
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch).expect("scratch");
    for name in ["sample4", "random8", "best7", "worst7", "pendulum"] {
        let file = format!("examples/{name}.asm");
        for args in [
            vec!["check", file.as_str()],
            vec!["check", "--format", "json", file.as_str()],
            vec!["fmt", file.as_str()],
            vec!["plan", file.as_str()],
            vec!["plan", "--format", "json", file.as_str()],
            vec!["plan", "--sequences", "--limit", "50", file.as_str()],
            vec!["plan", "--tree", file.as_str()],
            vec!["plan", "--dot", "tree", file.as_str()],
            vec!["compile", "--rate", "20", "--derivatives", file.as_str()],
        ] {
            assert_eq!(run(&args), run(&args), "{args:?}");
        }
        for (command, extra) in [
            ("compile", vec!["--rate", "20"]),
            ("render", vec![]),
            ("resequence", vec!["--limit", "12"]),
        ] {
            let out = |k: usize| {
                let target = if command == "compile" {
                    scratch.join(format!("{name}-{k}.json"))
                } else {
                    scratch.join(format!("{name}-{command}-{k}"))
                };
                let t = target.to_str().expect("utf-8").to_string();
                let mut args = vec![command, file.as_str(), "-o", t.as_str()];
                args.extend(extra.iter().copied());
                let (_, _, code) = run(&args);
                assert_eq!(code, Some(0), "{command} {name}");
                if command == "compile" {
                    vec![(String::new(), std::fs::read(&target).expect("written"))]
                } else {
                    tree(&target)
                }
            };
            assert_eq!(out(1), out(2), "{command} {name}");
        }
    }
}
