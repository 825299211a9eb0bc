//! File safety of what asmc writes (issue 20): each hostile layout planted in
//! a temporary directory, the built binary run on it, and what is left checked.
//!
//! `ASMC_BIN=/path/to/asmc` runs the same tests against another binary (an
//! older asmc, to see them fail).

#![cfg(unix)]

use std::os::unix::fs::{MetadataExt, PermissionsExt};
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> String {
    std::env::var("ASMC_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_asmc").to_string())
}

fn example(name: &str) -> String {
    format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"))
}

/// Run asmc in `dir` with `args`; no standard input.
fn asmc(dir: &Path, args: &[&str]) -> Output {
    Command::new(bin())
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("asmc runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn scratch() -> tempfile::TempDir {
    tempfile::tempdir_in(env!("CARGO_TARGET_TMPDIR")).expect("a scratch directory")
}

/// The names in `dir`, sorted, dot-files included.
fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("a directory")
        .map(|e| {
            e.expect("an entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    names.sort();
    names
}

/// Assert a refusal: exit 1, the code on standard error, and `what` in the message.
fn refused(out: &Output, code: &str, what: &str) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.starts_with(&format!("asmc::{code}\n")), "{err}");
    assert!(err.contains(what), "{err}");
}

const MESSY: &str = "part  A=box(1,2,3)\n";
const CANONICAL: &str = "part A = box(1, 2, 3)\n";

// ---- resequence and render delete only their own output ----

#[test]
fn a_directory_named_like_an_output_holding_user_files_is_refused() {
    let tmp = scratch();
    let dir = tmp.path();
    for (command, file, entry) in [
        ("resequence", "sample4", "index.txt"),
        ("resequence", "sample4", "seq-backup.asm"),
        ("render", "sample4", "scene.glb"),
    ] {
        let o = format!("out-{entry}");
        let out = dir.join(&o);
        std::fs::create_dir_all(out.join(entry)).expect("mkdir");
        std::fs::write(out.join(entry).join("mine.txt"), "mine").expect("write");
        let run = asmc(dir, &[command, &example(file), "-o", &o]);
        // No manifest: an older asmc's output or a user's directory.
        refused(&run, "E0011", &format!("holds `{entry}` but no record"));
        assert_eq!(
            std::fs::read_to_string(out.join(entry).join("mine.txt")).expect("kept"),
            "mine"
        );
    }
    // Into an earlier output (with its manifest), a user's directory is named.
    let out = dir.join("pictures");
    let o = "pictures";
    assert_eq!(
        asmc(dir, &["render", &example("sample4"), "-o", o])
            .status
            .code(),
        Some(0)
    );
    std::fs::remove_file(out.join("scene.glb")).expect("rm");
    std::fs::create_dir(out.join("scene.glb")).expect("mkdir");
    std::fs::write(out.join("scene.glb/mine.txt"), "mine").expect("write");
    let run = asmc(dir, &["render", &example("sample4"), "-o", o]);
    refused(&run, "E0010", "`pictures` holds `scene.glb/`, a directory");
    assert_eq!(
        std::fs::read_to_string(out.join("scene.glb/mine.txt")).expect("kept"),
        "mine"
    );
}

#[test]
fn a_user_file_or_an_edit_in_an_earlier_output_is_refused() {
    let tmp = scratch();
    let dir = tmp.path();
    let out = dir.join("out");
    let o = "out";
    let write = || asmc(dir, &["resequence", &example("sample4"), "-o", o]);
    assert_eq!(write().status.code(), Some(0));
    // Six outputs and the manifest; written again, replaced.
    assert_eq!(names(&out).len(), 7);
    assert_eq!(
        write().status.code(),
        Some(0),
        "an earlier output is replaced"
    );

    // A user's file named like an output, beside the earlier output.
    std::fs::write(out.join("seq-notes.asm"), "my notes").expect("write");
    refused(
        &write(),
        "E0010",
        "`out` holds `seq-notes.asm`, which `asmc resequence` did not write",
    );
    assert_eq!(
        std::fs::read_to_string(out.join("seq-notes.asm")).expect("kept"),
        "my notes"
    );
    std::fs::remove_file(out.join("seq-notes.asm")).expect("rm");

    // An output edited since: the edit is the user's.
    std::fs::write(out.join("seq-0002.asm"), "edited").expect("write");
    refused(
        &write(),
        "E0010",
        "holds `seq-0002.asm`, changed since asmc wrote it",
    );
    assert_eq!(
        std::fs::read_to_string(out.join("seq-0002.asm")).expect("kept"),
        "edited"
    );

    // A link, even to an output's copy.
    std::fs::remove_file(out.join("seq-0002.asm")).expect("rm");
    std::os::unix::fs::symlink("seq-0001.asm", out.join("seq-0002.asm")).expect("ln");
    refused(&write(), "E0010", "`seq-0002.asm`, a symbolic link");

    // A directory another command wrote.
    let pictures = dir.join("pictures");
    let p = "pictures";
    assert_eq!(
        asmc(dir, &["render", &example("sample4"), "-o", p])
            .status
            .code(),
        Some(0)
    );
    refused(
        &asmc(dir, &["resequence", &example("sample4"), "-o", p]),
        "E0012",
        "`pictures` is the output of `asmc render`, not of `asmc resequence`",
    );
    assert_eq!(
        names(&pictures).len(),
        8,
        "seven pictures and the manifest, kept"
    );
}

#[test]
fn the_ci_count_of_the_output_is_unchanged_by_the_manifest() {
    // `.ci/run` counts `ls DIR | wc -l`: a dot-file manifest is not listed.
    let tmp = scratch();
    let out = tmp.path().join("out");
    let run = asmc(
        tmp.path(),
        &[
            "resequence",
            &example("random8"),
            "-o",
            out.to_str().expect("utf-8"),
        ],
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    let listed = Command::new("ls").arg(&out).output().expect("ls");
    assert_eq!(
        String::from_utf8_lossy(&listed.stdout).lines().count(),
        49,
        "48 programs and index.txt"
    );
    let manifest = std::fs::read_to_string(out.join(".asmc-manifest")).expect("manifest");
    assert!(
        manifest.starts_with("asmc manifest 1 resequence\n"),
        "{manifest}"
    );
    assert_eq!(manifest.lines().count(), 50, "a header and 49 files");
}

// ---- temporary names are never followed ----

/// Plant a symbolic link to `victim` at each name an older asmc would use
/// for a temporary file beside `target` in the next few thousand processes.
fn plant_links(dir: &Path, target: &str, victim: &Path) {
    let next = Command::new("true").spawn().expect("true").id();
    for pid in next..next + 3000 {
        let _ = std::os::unix::fs::symlink(victim, dir.join(format!(".{target}.asmc-{pid}.tmp")));
    }
}

#[test]
fn a_link_planted_at_a_temporary_name_is_not_followed() {
    let tmp = scratch();
    let dir = tmp.path();
    let elsewhere = dir.join("elsewhere");
    std::fs::create_dir(&elsewhere).expect("mkdir");
    let victim = elsewhere.join("victim");

    plant_links(dir, "out.csv", &victim);
    let run = asmc(
        dir,
        &[
            "compile",
            &example("sample4"),
            "--rate",
            "5",
            "-o",
            "out.csv",
        ],
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(!victim.exists(), "nothing written through a planted link");
    let meta = std::fs::symlink_metadata(dir.join("out.csv")).expect("written");
    assert!(meta.is_file(), "out.csv is a regular file, not a link");

    std::fs::write(dir.join("cell.asm"), MESSY).expect("write");
    plant_links(dir, "cell.asm", &victim);
    let run = asmc(dir, &["fmt", "--write", "cell.asm"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(!victim.exists(), "nothing written through a planted link");
    assert!(
        std::fs::symlink_metadata(dir.join("cell.asm"))
            .expect("there")
            .is_file()
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("cell.asm")).expect("read"),
        CANONICAL
    );
}

// ---- fmt --write keeps what it replaces ----

#[test]
fn fmt_write_keeps_the_mode_and_refuses_a_read_only_file() {
    let tmp = scratch();
    let dir = tmp.path();
    let file = dir.join("private.asm");
    std::fs::write(&file, MESSY).expect("write");
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o600)).expect("chmod");
    let run = asmc(dir, &["fmt", "--write", "private.asm"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(std::fs::read_to_string(&file).expect("read"), CANONICAL);
    assert_eq!(
        std::fs::metadata(&file).expect("meta").mode() & 0o7777,
        0o600
    );

    let file = dir.join("frozen.asm");
    std::fs::write(&file, MESSY).expect("write");
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o444)).expect("chmod");
    refused(
        &asmc(dir, &["fmt", "--write", "frozen.asm"]),
        "E0013",
        "`frozen.asm` is read-only",
    );
    assert_eq!(
        std::fs::read_to_string(&file).expect("read"),
        MESSY,
        "not rewritten"
    );
    assert_eq!(
        names(dir),
        ["frozen.asm", "private.asm"],
        "no temporary left"
    );
}

#[test]
fn fmt_write_writes_through_a_link_and_refuses_hard_links() {
    let tmp = scratch();
    let dir = tmp.path();
    std::fs::create_dir(dir.join("real")).expect("mkdir");
    std::fs::write(dir.join("real/cell.asm"), MESSY).expect("write");
    std::os::unix::fs::symlink("real/cell.asm", dir.join("link.asm")).expect("ln");
    let run = asmc(dir, &["fmt", "--write", "link.asm"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(
        std::fs::symlink_metadata(dir.join("link.asm"))
            .expect("there")
            .file_type()
            .is_symlink()
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("real/cell.asm")).expect("read"),
        CANONICAL
    );
    assert_eq!(names(&dir.join("real")), ["cell.asm"], "no temporary left");

    std::fs::write(dir.join("a.asm"), MESSY).expect("write");
    std::fs::hard_link(dir.join("a.asm"), dir.join("b.asm")).expect("ln");
    refused(
        &asmc(dir, &["fmt", "--write", "a.asm"]),
        "E0015",
        "`a.asm` has 2 hard links",
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("a.asm")).expect("read"),
        MESSY
    );
    assert_eq!(
        std::fs::metadata(dir.join("b.asm")).expect("meta").nlink(),
        2,
        "still linked"
    );
}

#[test]
fn rewriting_a_source_that_changed_since_it_was_read_is_refused() {
    let tmp = scratch();
    let file = tmp.path().join("cell.asm");
    std::fs::write(&file, MESSY).expect("write");
    let read = asmc::io::read_source(file.to_str().expect("utf-8")).expect("readable");
    // An editor saves the file while fmt formats it.
    std::fs::write(&file, "part  B=box(1,2,3)\n").expect("write");
    let err = asmc::io::rewrite_source(&file, &read.text, CANONICAL).expect_err("refused");
    assert!(
        matches!(err, asmc::io::WriteError::Changed { .. }),
        "{err:?}"
    );
    assert_eq!(
        std::fs::read_to_string(&file).expect("read"),
        "part  B=box(1,2,3)\n",
        "the edit is kept"
    );
    // Unchanged, it is rewritten.
    std::fs::write(&file, MESSY).expect("write");
    asmc::io::rewrite_source(&file, &read.text, CANONICAL).expect("rewritten");
    assert_eq!(std::fs::read_to_string(&file).expect("read"), CANONICAL);
    assert_eq!(names(tmp.path()), ["cell.asm"], "no temporary left");
}

// ---- interrupted runs leave no debris ----

/// Start a run writing 400 programs of worst7 into `dir/out` (about 1.5 s of
/// writing, each file synced), and wait until its temporary directory is there.
fn start_writing(dir: &Path) -> Option<std::process::Child> {
    let child = Command::new(bin())
        .current_dir(dir)
        .args([
            "resequence",
            &example("worst7"),
            "--limit",
            "400",
            "-o",
            "out",
        ])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("asmc starts");
    let mut child = child;
    let start = Instant::now();
    while start.elapsed() < Duration::from_secs(120) {
        if names(dir)
            .iter()
            .any(|n| n.starts_with(".out.asmc-") && n.ends_with(".tmp"))
        {
            return Some(child);
        }
        if child.try_wait().expect("waits").is_some() {
            return None;
        }
        std::thread::sleep(Duration::from_millis(1));
    }
    let _ = child.kill();
    panic!("no temporary directory appeared in 120 s");
}

fn signal(child: &std::process::Child, signal: rustix::process::Signal) {
    let pid = rustix::process::Pid::from_child(child);
    rustix::process::kill_process(pid, signal).expect("signalled");
}

#[test]
fn sigint_and_sigterm_remove_the_temporary_directory() {
    use rustix::process::Signal;
    for (sig, code) in [(Signal::INT, 130), (Signal::TERM, 143)] {
        let tmp = scratch();
        let dir = tmp.path();
        std::fs::write(dir.join("keep.txt"), "mine").expect("write");
        // Caught between two polls is rare; the run is tried up to three times.
        let mut attempts = 0;
        let status = loop {
            attempts += 1;
            let _ = std::fs::remove_dir_all(dir.join("out"));
            let Some(mut child) = start_writing(dir) else {
                assert!(attempts < 3, "the run ended before it could be interrupted");
                continue;
            };
            signal(&child, sig);
            let status = child.wait().expect("ends");
            if status.code() == Some(0) && attempts < 3 {
                continue;
            }
            break status;
        };
        assert_eq!(status.code(), Some(code), "{sig:?}");
        assert_eq!(
            names(dir),
            ["keep.txt"],
            "{sig:?}: nothing left but what was there"
        );
    }
}

#[test]
fn a_killed_run_s_debris_is_removed_by_the_next_run() {
    let tmp = scratch();
    let dir = tmp.path();
    let child = start_writing(dir);
    if let Some(mut child) = child {
        signal(&child, rustix::process::Signal::KILL);
        child.wait().expect("ends");
    }
    // What an older asmc, killed, left: its temporary file and directories.
    let dead = 99_999_999; // above any pid_max: never a live process
    std::fs::create_dir(dir.join(format!(".out.asmc-{dead}.tmp"))).expect("mkdir");
    std::fs::write(dir.join(format!(".out.asmc-{dead}.tmp/seq-0001.asm")), "x").expect("write");
    std::fs::write(dir.join(format!(".out.csv.asmc-{dead}.tmp")), "x").expect("write");
    let run = asmc(dir, &["resequence", &example("sample4"), "-o", "out"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    let run = asmc(
        dir,
        &[
            "compile",
            &example("sample4"),
            "--rate",
            "5",
            "-o",
            "out.csv",
        ],
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(names(dir), ["out", "out.csv"], "the debris is gone");
    assert_eq!(
        names(&dir.join("out")).len(),
        7,
        "sample4's five programs, index, manifest"
    );
}

#[test]
fn an_old_copy_hidden_by_a_kill_between_two_renames_is_put_back() {
    // An older asmc killed after renaming `out` away and before renaming the
    // new one in: `out` is missing and its only copy is hidden.
    let tmp = scratch();
    let dir = tmp.path();
    let run = asmc(dir, &["resequence", &example("sample4"), "-o", "out"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    std::fs::rename(dir.join("out"), dir.join(".out.asmc-99999999.old")).expect("hide");
    // The next run puts it back, sees that it is an earlier output, and replaces it.
    let run = asmc(
        dir,
        &[
            "resequence",
            &example("sample4"),
            "--limit",
            "2",
            "-o",
            "out",
        ],
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(names(dir), ["out"], "no `.old` left");
    assert_eq!(
        names(&dir.join("out")),
        [
            ".asmc-manifest",
            "index.txt",
            "seq-0001.asm",
            "seq-0002.asm"
        ]
    );
}

#[test]
fn a_second_run_into_a_locked_directory_fails_cleanly() {
    let tmp = scratch();
    let dir = tmp.path();
    // Another run holds the lock of `pictures`.
    let lock = std::fs::File::create(dir.join(".pictures.asmc.lock")).expect("lock file");
    rustix::fs::flock(&lock, rustix::fs::FlockOperation::LockExclusive).expect("locked");
    let run = asmc(dir, &["render", &example("sample4"), "-o", "pictures"]);
    refused(&run, "E0016", "another asmc is writing `pictures`");
    assert_eq!(names(dir), [".pictures.asmc.lock"], "nothing written");
    drop(lock);
    std::fs::remove_file(dir.join(".pictures.asmc.lock")).expect("rm");

    // Runs at once: each writes or fails cleanly, never leaves a temporary.
    for _ in 0..6 {
        let runs: Vec<_> = (0..3)
            .map(|_| {
                Command::new(bin())
                    .current_dir(dir)
                    .env("NO_COLOR", "1")
                    .args(["render", &example("sample4"), "-o", "pictures"])
                    .stderr(Stdio::piped())
                    .spawn()
                    .expect("asmc starts")
            })
            .collect();
        for run in runs {
            let out = run.wait_with_output().expect("ends");
            if out.status.code() != Some(0) {
                refused(&out, "E0016", "another asmc is writing");
            }
        }
        assert_eq!(
            names(dir),
            ["pictures"],
            "no temporary, no lock, no `.old` left"
        );
    }
}

// ---- smaller ----

#[test]
fn a_linked_output_is_written_through() {
    let tmp = scratch();
    let dir = tmp.path();
    std::os::unix::fs::symlink("real.csv", dir.join("out.csv")).expect("ln");
    let run = asmc(
        dir,
        &[
            "compile",
            &example("sample4"),
            "--rate",
            "5",
            "-o",
            "out.csv",
        ],
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(
        std::fs::symlink_metadata(dir.join("out.csv"))
            .expect("there")
            .file_type()
            .is_symlink()
    );
    let csv = std::fs::read_to_string(dir.join("real.csv")).expect("written through");
    assert!(
        csv.starts_with("time [s],"),
        "{}",
        &csv[..40.min(csv.len())]
    );
}

#[test]
fn dot_dot_after_a_missing_directory_makes_no_directory() {
    let tmp = scratch();
    let dir = tmp.path();
    let run = asmc(dir, &["resequence", &example("sample4"), "-o", "x/../y"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(names(dir), ["y"], "no `x`");
    // Missing directories are still made on the way.
    let run = asmc(dir, &["render", &example("sample4"), "-o", "a/b/pictures"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(names(&dir.join("a/b/pictures")).len(), 8);
    assert_eq!(names(dir), ["a", "y"]);
}

#[test]
fn a_fifo_nobody_reads_is_an_error_not_a_wait() {
    let tmp = scratch();
    let dir = tmp.path();
    let fifo = dir.join("pipe");
    rustix::fs::mkfifoat(
        rustix::fs::CWD,
        &fifo,
        rustix::fs::Mode::from_raw_mode(0o600),
    )
    .expect("mkfifo");
    let mut child = Command::new(bin())
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .args(["compile", &example("sample4"), "--rate", "5", "-o", "pipe"])
        .stderr(Stdio::piped())
        .spawn()
        .expect("asmc starts");
    let start = Instant::now();
    while child.try_wait().expect("waits").is_none() {
        if start.elapsed() > Duration::from_secs(20) {
            let _ = child.kill();
            panic!("asmc waited 20 s for a reader of the FIFO");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    refused(
        &child.wait_with_output().expect("ends"),
        "E0017",
        "no process reads the FIFO `pipe`",
    );

    // With a reader, it is written through.
    let reader = std::thread::spawn(move || std::fs::read_to_string(fifo).expect("read"));
    std::thread::sleep(Duration::from_millis(200));
    let run = asmc(
        dir,
        &["compile", &example("sample4"), "--rate", "5", "-o", "pipe"],
    );
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(reader.join().expect("reads").starts_with("time [s],"));
}

#[test]
fn a_read_only_output_is_refused() {
    let tmp = scratch();
    let dir = tmp.path();
    let run = asmc(dir, &["render", &example("sample4"), "-o", "pictures"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    std::fs::set_permissions(dir.join("pictures"), std::fs::Permissions::from_mode(0o555))
        .expect("chmod");
    let before = std::fs::metadata(dir.join("pictures/cg.svg"))
        .expect("there")
        .ino();
    refused(
        &asmc(dir, &["render", &example("sample4"), "-o", "pictures"]),
        "E0013",
        "`pictures` is read-only",
    );
    assert_eq!(
        std::fs::metadata(dir.join("pictures/cg.svg"))
            .expect("kept")
            .ino(),
        before
    );
    std::fs::set_permissions(dir.join("pictures"), std::fs::Permissions::from_mode(0o755))
        .expect("chmod");

    std::fs::write(dir.join("out.csv"), "mine").expect("write");
    std::fs::set_permissions(dir.join("out.csv"), std::fs::Permissions::from_mode(0o444))
        .expect("chmod");
    refused(
        &asmc(dir, &["compile", &example("sample4"), "-o", "out.csv"]),
        "E0013",
        "`out.csv` is read-only",
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("out.csv")).expect("kept"),
        "mine"
    );
    assert_eq!(names(dir), ["out.csv", "pictures"], "no temporary left");
}

#[test]
fn a_write_failure_is_a_coded_diagnostic() {
    let tmp = scratch();
    let run = asmc(
        tmp.path(),
        &[
            "compile",
            &example("sample4"),
            "--rate",
            "5",
            "-o",
            "/dev/full",
        ],
    );
    assert_eq!(
        stderr(&run),
        "asmc::E0009\n\n  × cannot write `/dev/full`: no space left on the device\n  help: check the path, that its directory exists, and the permissions\n"
    );
    assert_eq!(run.status.code(), Some(1));
}

// ---- the byte-order mark ----

#[test]
fn a_source_with_a_byte_order_mark_checks_clean_and_points_at_the_right_bytes() {
    let tmp = scratch();
    let dir = tmp.path();
    let mut clean = b"\xEF\xBB\xBF".to_vec();
    clean.extend_from_slice(&std::fs::read(example("sample4")).expect("read"));
    std::fs::write(dir.join("bom.asm"), &clean).expect("write");
    let run = asmc(dir, &["check", "bom.asm"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert!(
        stderr(&run).starts_with("bom.asm: ok (4 parts, 4 tasks"),
        "{}",
        stderr(&run)
    );

    // `cylinder(r: 5)` lacks its height: the span is that of the text after the mark.
    std::fs::write(
        dir.join("error.asm"),
        "\u{feff}units mm\npart A = cylinder(r: 5)\n",
    )
    .expect("write");
    let run = asmc(dir, &["check", "--format", "json", "error.asm"]);
    let json: serde_json::Value = serde_json::from_slice(&run.stdout).expect("JSON");
    let json = &json["diagnostics"];
    assert_eq!(json[0]["code"], "asmc::E0003");
    assert_eq!(json[0]["line"], 2);
    assert_eq!(json[0]["column"], 10);
    assert_eq!(
        json[0]["span"][0], 18,
        "`cylinder` at byte 18 of the text after the mark"
    );

    // `fmt --write` keeps the mark.
    std::fs::write(dir.join("messy.asm"), format!("\u{feff}{MESSY}")).expect("write");
    let run = asmc(dir, &["fmt", "--write", "messy.asm"]);
    assert_eq!(run.status.code(), Some(0), "{}", stderr(&run));
    assert_eq!(
        std::fs::read_to_string(dir.join("messy.asm")).expect("read"),
        format!("\u{feff}{CANONICAL}")
    );
}
