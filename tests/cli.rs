//! The command line: exit codes, standard input, `fmt --check/--write`, JSON.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

mod common;

fn asmc(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("NO_COLOR", "1")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("asmc starts");
    let mut pipe = child.stdin.take().expect("stdin is piped");
    pipe.write_all(stdin.unwrap_or("").as_bytes())
        .expect("stdin is written");
    drop(pipe);
    child.wait_with_output().expect("asmc finishes")
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

#[test]
fn check_passes_on_every_example() {
    for (name, parts, joints) in [
        ("sample4", 4, 4),
        ("random8", 8, 4),
        ("best7", 7, 4),
        ("worst7", 7, 4),
        ("pendulum", 9, 4),
        ("sample4-parametric", 4, 4),
        ("random8-parametric", 8, 4),
        ("best7-parametric", 7, 4),
        ("worst7-parametric", 7, 4),
        ("pendulum-parametric", 9, 4),
    ] {
        let path = format!("examples/{name}.asm");
        let out = asmc(&["check", &path], None);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{path}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(
            String::from_utf8_lossy(&out.stderr),
            format!("{path}: ok ({parts} parts, {parts} tasks, robot Arm with {joints} joints)\n")
        );
    }
}

#[test]
fn check_reads_standard_input() {
    let out = asmc(&["check", "-"], Some("part P1 = box(1 mm, 2 mm, 3 mm)\n"));
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "<stdin>: ok (no program)\n"
    );
    let out = asmc(&["check", "-"], Some("part P1 = box(1 mm, 2 mm)\n"));
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("asmc::E0003"), "{stderr}");
    assert!(stderr.contains("<stdin>:1:11"), "{stderr}");
}

#[test]
fn check_reports_unreadable_inputs() {
    let out = asmc(&["check", "examples/no-such-file.asm"], None);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("asmc::E0008"), "{stderr}");
    assert!(stderr.contains("no such file"), "{stderr}");
    // A directory without a program: a usage error.
    let out = asmc(&["check", "src/cli"], None);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("has no `.asm` file"));
}

/// Many files and directories at once: each checked, the included cells
/// through the programs that include them, a count at the end; JSON: one
/// envelope with a line per file; `--deny warnings` fails on a warning.
#[test]
fn check_takes_many_files_and_directories() {
    let out = asmc(
        &["check", "examples", "tests/ui/geom/clean_bridge.asm"],
        None,
    );
    assert_eq!(out.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&out.stderr);
    // 16 files below examples/, the two cells included by the others.
    assert!(
        stderr.ends_with("15 files checked: 15 passed, 0 failed (0 errors, 0 warnings)\n"),
        "{stderr}"
    );
    assert!(!stderr.contains("cells/thesis.asm"), "{stderr}");
    let out = asmc(
        &[
            "check",
            "--format",
            "json",
            "examples/sample4.asm",
            "tests/ui/sema/include_error_inside.asm",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(json["version"], 1);
    assert_eq!(json["command"], "check");
    assert_eq!(json["ok"], false);
    assert_eq!(
        json["files"][0],
        serde_json::json!({"file": "examples/sample4.asm", "ok": true, "errors": 0, "warnings": 0})
    );
    assert_eq!(json["files"][1]["errors"], 1);
    assert_eq!(json["diagnostics"][0]["code"], "asmc::E0101");
    let warned = "units mm\nsolid Spare = box(1, 1, 1)\npart P1 = box(1, 1, 1)\n";
    assert_eq!(asmc(&["check", "-"], Some(warned)).status.code(), Some(0));
    let denied = asmc(&["check", "--deny", "warnings", "-"], Some(warned));
    assert_eq!(denied.status.code(), Some(1));
    assert!(!String::from_utf8_lossy(&denied.stderr).contains("ok"));
    let json = asmc(
        &["check", "--deny", "warnings", "--format", "json", "-"],
        Some(warned),
    );
    let json: serde_json::Value = serde_json::from_slice(&json.stdout).expect("JSON");
    assert_eq!(json["ok"], false);
    assert_eq!(json["diagnostics"][0]["code"], "asmc::W0170");
}

#[test]
fn check_json_gives_code_span_line_column_and_help() {
    let source = "units mm deg\npart P1 = box(40, 40)\n";
    let out = asmc(&["check", "--format", "json", "-"], Some(source));
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(
        (json["version"].as_u64(), json["ok"].as_bool()),
        (Some(1), Some(false))
    );
    let list = json["diagnostics"].as_array().expect("an array");
    assert_eq!(list.len(), 1);
    let d = &list[0];
    assert_eq!(d["code"], "asmc::E0003");
    assert_eq!(d["severity"], "error");
    assert_eq!(d["file"], "<stdin>");
    assert_eq!(d["line"], 2);
    assert_eq!(d["column"], 11);
    assert_eq!(d["span"], serde_json::json!([23, 34]));
    assert!(d["help"].as_str().expect("help").contains("box(x, y, z)"));
    let clean = asmc(&["check", "--format", "json", "examples/sample4.asm"], None);
    assert_eq!(clean.status.code(), Some(0));
    let clean: serde_json::Value = serde_json::from_slice(&clean.stdout).expect("valid JSON");
    assert_eq!(
        clean,
        serde_json::json!({"version": 1, "command": "check", "ok": true, "diagnostics": [],
            "files": [{"file": "examples/sample4.asm", "ok": true, "errors": 0, "warnings": 0}]})
    );
}

#[test]
fn check_json_marks_warnings_and_exits_zero_on_warnings_alone() {
    let source = "units mm\nsolid Spare = box(1, 1, 1)\npart P1 = box(1, 1, 1)\n";
    let out = asmc(&["check", "--format", "json", "-"], Some(source));
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(json["ok"], true);
    let w = &json["diagnostics"][0];
    assert_eq!(w["code"], "asmc::W0170");
    assert_eq!(w["severity"], "warning");
    assert_eq!(w["line"], 2);
    assert_eq!(w["column"], 7);
}

#[test]
fn fmt_prints_checks_and_writes() {
    let dir = scratch("fmt");
    let file = dir.join("cell.asm");
    std::fs::write(&file, "part  A=box(1,2,3)\n").expect("write");
    let path = file.to_str().expect("utf-8 path");

    let out = asmc(&["fmt", path], None);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        "part A = box(1, 2, 3)\n"
    );

    let out = asmc(&["fmt", "--check", path], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not in canonical form"));

    let out = asmc(&["fmt", "--write", path], None);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        std::fs::read_to_string(&file).expect("read"),
        "part A = box(1, 2, 3)\n"
    );
    let leftovers = std::fs::read_dir(&dir).expect("list").count();
    assert_eq!(leftovers, 1, "no temporary file is left behind");

    let out = asmc(&["fmt", "--check", path], None);
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn fmt_leaves_a_file_with_errors_untouched() {
    let dir = scratch("fmt-error");
    let file = dir.join("bad.asm");
    let text = "part  A=box(1,2)\n";
    std::fs::write(&file, text).expect("write");
    let out = asmc(&["fmt", "--write", file.to_str().expect("utf-8")], None);
    assert_eq!(out.status.code(), Some(1));
    assert_eq!(std::fs::read_to_string(&file).expect("read"), text);
}

#[test]
fn examples_are_in_canonical_form() {
    for name in ["sample4", "random8", "best7", "worst7", "pendulum"] {
        let out = asmc(&["fmt", "--check", &format!("examples/{name}.asm")], None);
        assert_eq!(out.status.code(), Some(0), "{name}");
    }
}

#[test]
fn version_and_help() {
    let out = asmc(&["--version"], None);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).trim(),
        format!("asmc {}", env!("CARGO_PKG_VERSION"))
    );
    let out = asmc(&["--help"], None);
    let help = String::from_utf8_lossy(&out.stdout);
    assert!(help.contains("check") && help.contains("fmt"), "{help}");
}

#[test]
fn plan_json_has_the_documented_shape() {
    let out = asmc(&["plan", "--format", "json", "examples/sample4.asm"], None);
    assert_eq!(out.status.code(), Some(0));
    let envelope: serde_json::Value = serde_json::from_slice(&out.stdout).expect("valid JSON");
    assert_eq!(envelope["command"], "plan");
    assert_eq!(envelope["ok"], true);
    let json = &envelope["plan"];
    assert_eq!(json["parts"], serde_json::json!(["P1", "P2", "P3", "P4"]));
    assert_eq!(json["table"], "Table");
    assert_eq!(json["geometric_checks"], 6);
    assert_eq!(json["feasible_sequences"], "5");
    assert_eq!(json["im"][1], serde_json::json!([-9, -9, 0, 1, 0]));
    assert_eq!(json["cm"][0], serde_json::json!([-9, 3, 3, 2, 2]));
    assert_eq!(
        json["constraints"],
        serde_json::json!([
            ["Table", "P1"],
            ["Table", "P2"],
            ["P1", "P3"],
            ["P2", "P3"],
            ["P2", "P4"]
        ])
    );
}

#[test]
fn plan_sequences_window() {
    let out = asmc(
        &[
            "plan",
            "--sequences",
            "--skip",
            "838",
            "examples/pendulum.asm",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        "SeqNo : 839 Table => Splate1 => Shaft => Lever => Spacer4 => Spacer3 => Spacer1 => Spacer2 => Spiece => Splate2\n\
         SeqNo : 840 Table => Splate1 => Shaft => Lever => Spacer4 => Spacer3 => Spacer2 => Spacer1 => Spiece => Splate2\n"
    );
    let out = asmc(
        &[
            "plan",
            "--sequences",
            "--limit",
            "2",
            "examples/sample4.asm",
        ],
        None,
    );
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        "SeqNo : 1 Table => P1 => P2 => P3 => P4\nSeqNo : 2 Table => P1 => P2 => P4 => P3\n"
    );
    let all = asmc(&["plan", "--sequences", "examples/worst7.asm"], None);
    assert_eq!(String::from_utf8_lossy(&all.stdout).lines().count(), 5040);
}

#[test]
fn plan_dot_graphs() {
    let out = asmc(&["plan", "--dot", "graph", "examples/sample4.asm"], None);
    let dot = String::from_utf8_lossy(&out.stdout);
    assert!(dot.starts_with("digraph CG {"), "{dot}");
    assert_eq!(dot.matches(" -> ").count(), 5);
    let out = asmc(&["plan", "--dot", "tree", "examples/sample4.asm"], None);
    let dot = String::from_utf8_lossy(&out.stdout);
    // The tree of Fig. 5.4: below the table 2 + 3 + 5 + 5 = 15 nodes
    // (prefixes of length 1 to 4), one edge into each.
    assert_eq!(dot.matches(" -> ").count(), 15);
}

#[test]
fn compile_writes_atomically_and_nothing_on_error() {
    let dir = scratch("compile");
    let out = dir.join("sample4.json");
    let o = out.to_str().expect("utf-8");
    let run = asmc(
        &["compile", "examples/sample4.asm", "-o", o, "--rate", "20"],
        None,
    );
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&out).expect("written")).expect("JSON");
    assert_eq!(
        json["joint_trajectory"]["joint_names"],
        serde_json::json!(["theta1", "a2", "d3", "roll"])
    );
    assert_eq!(json["format"], "asmc/ros/1");
    assert_eq!(json["gripper_commands"][0]["part"], "P1");
    assert_eq!(
        json["joint_trajectory"]["points"][0]["time_from_start"],
        serde_json::json!({"sec": 0, "nanosec": 0})
    );
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("AT1") && stderr.contains("cycle"),
        "{stderr}"
    );

    let bad = dir.join("bad.csv");
    let source = std::fs::read_to_string("examples/sample4.asm")
        .expect("readable")
        .replace(
            "place P1 on Table at (200, -20, 0)",
            "place P1 on Table at (900, -20, 0)",
        );
    let run = asmc(
        &["compile", "-", "-o", bad.to_str().expect("utf-8")],
        Some(&source),
    );
    assert_eq!(run.status.code(), Some(1));
    assert!(!bad.exists(), "no file after an error");
    assert_eq!(
        std::fs::read_dir(&dir).expect("list").count(),
        1,
        "no temporary left"
    );
}

#[test]
fn resequence_counts_writes_and_refuses_too_many() {
    let out = asmc(&["resequence", "--count", "examples/pendulum.asm"], None);
    assert_eq!(String::from_utf8_lossy(&out.stdout), "840\n");

    let dir = scratch("reseq");
    let target = dir.join("out");
    let t = target.to_str().expect("utf-8");
    // An earlier run's output (its manifest says so) is replaced as a whole.
    let earlier = asmc(
        &["resequence", "examples/sample4.asm", "--skip", "3", "-o", t],
        None,
    );
    assert_eq!(earlier.status.code(), Some(0));
    let run = asmc(&["resequence", "examples/sample4.asm", "-o", t], None);
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut names: Vec<String> = std::fs::read_dir(&target)
        .expect("written")
        .map(|e| e.expect("entry").file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            ".asmc-manifest",
            "index.txt",
            "seq-0001.asm",
            "seq-0002.asm",
            "seq-0003.asm",
            "seq-0004.asm",
            "seq-0005.asm"
        ]
    );
    let index = std::fs::read_to_string(target.join("index.txt")).expect("index");
    assert!(
        index.starts_with("SeqNo : 1 Table => P1 => P2 => P3 => P4   "),
        "{index}"
    );
    assert_eq!(index.lines().count(), 5);
    assert_eq!(
        std::fs::read_dir(&dir).expect("list").count(),
        1,
        "no temporary left"
    );

    // A directory holding anything else is left alone.
    let notes = dir.join("notes");
    std::fs::create_dir_all(&notes).expect("a directory");
    std::fs::write(notes.join("notes.txt"), "mine").expect("write");
    let refused = asmc(
        &[
            "resequence",
            "examples/sample4.asm",
            "-o",
            notes.to_str().expect("utf-8"),
        ],
        None,
    );
    assert_eq!(refused.status.code(), Some(1));
    assert_eq!(
        std::fs::read_to_string(notes.join("notes.txt")).expect("kept"),
        "mine"
    );
    std::fs::remove_dir_all(&notes).expect("clean up");

    // Eight free-standing parts: 8! = 40 320 programs, refused without --limit.
    let mut source = String::from("units mm deg\n");
    for i in 0..8 {
        source.push_str(&format!("part P{i} = box(20, 20, 20)\n"));
    }
    source.push_str("workcell C {\n  table T = box(1200, 1200, 20) @ translate(-600, -600, -20)\n  robot A cylindrical {\n    d1 600\n    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2\n    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2\n    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2\n    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2\n  }\n  gripper G opening 0..80\n");
    for i in 0..8 {
        source.push_str(&format!("  stock P{i} at ({}, 300, 0)\n", -400 + 50 * i));
    }
    source.push_str("}\nprogram Free on C {\n");
    for i in 0..8 {
        source.push_str(&format!(
            "  T{i} {{\n    pick P{i}\n    place P{i} on T at ({}, -10, 0)\n  }}\n",
            200 + 40 * i
        ));
    }
    source.push_str("}\n");
    let refused = asmc(
        &[
            "resequence",
            "-",
            "-o",
            dir.join("many").to_str().expect("utf-8"),
        ],
        Some(&source),
    );
    assert_eq!(refused.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("40320 feasible programs") && stderr.contains("--limit"),
        "{stderr}"
    );
    assert!(!dir.join("many").exists());
    let window = asmc(
        &[
            "resequence",
            "-",
            "--limit",
            "3",
            "--skip",
            "40317",
            "-o",
            dir.join("window").to_str().expect("utf-8"),
        ],
        Some(&source),
    );
    assert_eq!(
        window.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&window.stderr)
    );
    let index = std::fs::read_to_string(dir.join("window/index.txt")).expect("index");
    assert!(index.starts_with("SeqNo : 40318 "), "{index}");
    assert_eq!(index.lines().count(), 3);
}

#[test]
fn deep_nesting_long_chains_and_floods_of_errors_are_bounded() {
    // 20 000 nested parentheses: no stack overflow.
    let deep = format!(
        "units mm\npart X = {}box(1, 2, 3){}\n",
        "(".repeat(20_000),
        ")".repeat(20_000)
    );
    let out = asmc(&["check", "-"], Some(&deep));
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // One part cut by 5 000 holes, on one 150 000-character line.
    let holes: Vec<String> = (0..5_000)
        .map(|i| format!("cylinder(r: 0.2, h: 1) @ translate({}, 1, 0)", i + 1))
        .collect();
    let board = format!(
        "units mm\npart Board = box(5002, 2, 1) - {}\n",
        holes.join(" - ")
    );
    let out = asmc(&["check", "-"], Some(&board));
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // 10 003 errors on that line (2 a hole, 3 for the box: every size zero; bare
    // numbers without units would be one error): the first 100 drawn, the rest counted.
    let flood = board
        .replace("cylinder(r: 0.2, h: 1)", "cylinder(r: 0, h: 0)")
        .replace("box(5002, 2, 1)", "box(0, 0, 0)");
    let out = asmc(&["check", "-"], Some(&flood));
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("… and 9903 more"),
        "{}",
        &stderr[stderr.len().saturating_sub(300)..]
    );
    assert!(stderr.ends_with("10003 errors in <stdin>\n"));
}

#[test]
fn writing_to_a_device_writes_through_it() {
    use std::os::unix::fs::FileTypeExt;
    let run = asmc(
        &[
            "compile",
            "examples/sample4.asm",
            "--rate",
            "5",
            "-o",
            "/dev/null",
        ],
        None,
    );
    assert_eq!(
        run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let kind = std::fs::metadata("/dev/null")
        .expect("/dev/null")
        .file_type();
    assert!(
        kind.is_char_device(),
        "/dev/null must stay a device, not become a file"
    );
}

#[test]
fn resequence_lists_sequences_the_robot_cannot_do_and_writes_the_others() {
    // Feasible by the precedences, but one order lifts a part above the
    // robot's reach (d3 < 0): it is reported and listed, the others written.
    let dir = scratch("reseq-tall");
    let out = dir.join("out");
    let run = asmc(
        &[
            "resequence",
            "tests/data/tall_stack.asm",
            "-o",
            out.to_str().expect("utf-8"),
        ],
        None,
    );
    // A partial result: status 3, the failures named.
    assert!(
        String::from_utf8_lossy(&run.stderr).contains("1 of the chosen sequences cannot be done")
    );
    assert_eq!(
        run.status.code(),
        Some(3),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let index = std::fs::read_to_string(out.join("index.txt")).expect("index");
    let lines: Vec<&str> = index.lines().collect();
    assert_eq!(lines.len(), 3);
    assert!(
        lines[2].starts_with("SeqNo : 3 ")
            && lines[2].contains("not compiled: `pick D: lift` needs joint `d3`"),
        "{index}"
    );
    assert_eq!(
        std::fs::read_dir(&out).expect("list").count(),
        4,
        "two programs, the index and the manifest"
    );
}

#[test]
fn a_ten_megabyte_line_and_a_hundred_thousand_parts_are_bounded() {
    let long = format!(
        "units mm\n// {}\npart P = box(1, 1, 1)\n",
        "x".repeat(10_000_000)
    );
    let out = asmc(&["check", "-"], Some(&long));
    assert_eq!(out.status.code(), Some(0));
    let mut many = String::from("units mm\n");
    for i in 0..100_000 {
        many.push_str(&format!("part P{i} = box(1, 1, 1)\n"));
    }
    let out = asmc(&["check", "-"], Some(&many));
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        String::from_utf8_lossy(&out.stderr),
        "<stdin>: ok (no program)\n"
    );
}

/// Run `asmc` with its standard output read for one line and then closed, as
/// `asmc … | head -1` does; returns the exit code and standard error.
fn closed_after_one_line(args: &[&str]) -> (Option<i32>, String) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env("NO_COLOR", "1")
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("asmc starts");
    let mut reader = std::io::BufReader::new(child.stdout.take().expect("stdout is piped"));
    let mut line = String::new();
    reader.read_line(&mut line).expect("a first line");
    drop(reader);
    let out = child.wait_with_output().expect("asmc finishes");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn a_reader_that_stops_early_ends_the_command_quietly_with_status_141() {
    // Large outputs, so that the pipe is closed while asmc still writes.
    let dir = scratch("closed_pipe");
    let big = dir.join("big.asm");
    let mut text = std::fs::read_to_string("examples/pendulum.asm").expect("the pendulum");
    for i in 0..20_000 {
        text.push_str(&format!("part Filler{i} = box(1 mm, 1 mm, 1 mm)\n"));
    }
    std::fs::write(&big, &text).expect("written");
    let big = big.to_str().expect("a UTF-8 path");
    for args in [
        vec!["fmt", big],
        vec!["compile", "examples/pendulum.asm", "--rate", "1000"],
        vec!["plan", "examples/worst7.asm", "--sequences", "--all"],
        vec!["check", "--format", "json", big],
    ] {
        let (code, stderr) = closed_after_one_line(&args);
        assert_eq!(code, Some(141), "{args:?}: {stderr}");
        assert!(!stderr.contains("E9999"), "{args:?}: {stderr}");
        assert!(!stderr.contains("Broken pipe"), "{args:?}: {stderr}");
    }
}

#[test]
fn a_full_disk_is_reported_and_a_full_standard_error_is_no_crash() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // not on this system
    };
    let out = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["resequence", "examples/pendulum.asm", "--count"])
        .stdout(full.try_clone().expect("a second handle"))
        .output()
        .expect("asmc runs");
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("asmc::E0009") && stderr.contains("standard output"),
        "{stderr}"
    );
    assert!(!stderr.contains("E9999"), "{stderr}");
    // Standard error on a full disk: the diagnostics are lost, the exit code is not.
    for (args, code) in [
        (vec!["check", "examples/sample4.asm"], 0),
        (vec!["check", "tests/ui/sema/vmax_too_small.asm"], 1),
        (
            vec!["compile", "examples/sample4.asm", "-o", "/dev/null"],
            0,
        ),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_asmc"))
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(&args)
            .stderr(full.try_clone().expect("a second handle"))
            .output()
            .expect("asmc runs");
        assert_eq!(out.status.code(), Some(code), "{args:?}");
    }
}

#[test]
fn tree_nodes_beyond_a_hundred_thousand_are_refused_before_any_work() {
    let out = asmc(
        &[
            "plan",
            "examples/worst7.asm",
            "--dot",
            "tree",
            "--tree-nodes",
            "100000000",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("100000"));
}

#[test]
fn above_forty_parts_the_plan_gives_the_matrices_size_unless_asked() {
    let dir = scratch("forty_one");
    let path = dir.join("free41.asm");
    std::fs::write(&path, common::free_parts(41)).expect("written");
    let path = path.to_str().expect("a UTF-8 path");
    let out = asmc(&["plan", path], None);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.starts_with(
        "IM and CM: 42 × 42 cells each, not shown for more than 40 parts (`--matrices` shows them)\n"
    ));
    assert!(
        text.contains("Geometric checks: 820\n"),
        "41 · 40 / 2 checks"
    );
    let shown = asmc(&["plan", path, "--matrices"], None);
    assert_eq!(
        String::from_utf8_lossy(&shown.stdout)
            .lines()
            .filter(|l| l.starts_with("P"))
            .count(),
        82
    );
    let json = asmc(&["plan", path, "--format", "json"], None);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).expect("JSON");
    let v = &v["plan"];
    assert!(v["im"].is_null() && v["cm"].is_null());
    assert_eq!(v["geometric_checks"], 820);
    // 41! sequences; the first three listed at once, no counting of the rest.
    let seq = asmc(
        &[
            "plan",
            path,
            "--sequences",
            "--limit",
            "3",
            "--skip",
            "1000000000000",
        ],
        None,
    );
    assert_eq!(String::from_utf8_lossy(&seq.stdout).lines().count(), 3);
}

#[test]
fn sop_solves_tsplib_instances_exactly() {
    // ESC07: the published optimum 2125, and the five cheapest orders.
    let out = asmc(&["sop", "tests/data/sop/ESC07.sop"], None);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&out.stdout),
        "2125  1 2 5 3 8 7 6 4 9\n"
    );
    let out = asmc(&["sop", "tests/data/sop/ESC07.sop", "--best", "5"], None);
    let costs: Vec<u64> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            l.split_whitespace()
                .next()
                .expect("a cost")
                .parse()
                .expect("a number")
        })
        .collect();
    assert_eq!(costs.len(), 5);
    assert_eq!(costs[0], 2125);
    assert!(costs.windows(2).all(|w| w[0] <= w[1]));
    // A file that is not an instance is refused, with what is wrong.
    let out = asmc(&["sop", "examples/sample4.asm"], None);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("is not a TSPLIB sequential ordering problem: no DIMENSION"),
        "{err}"
    );
}

#[test]
fn resequenced_programs_keep_the_include_and_equal_the_numeric_ones() {
    // Each parametric example includes a cell: its re-ordered programs
    // include it from where they are written, check clean there, and are the
    // numeric example's programs, to the index.
    for (name, cell) in [
        ("sample4", "thesis"),
        ("random8", "thesis"),
        ("best7", "thesis"),
        ("worst7", "thesis"),
        ("pendulum", "cranfield"),
    ] {
        let (numeric, parametric) = (
            scratch(&format!("reseq-{name}")),
            scratch(&format!("reseq-{name}-parametric")),
        );
        for (file, dir) in [
            (name.to_string(), &numeric),
            (format!("{name}-parametric"), &parametric),
        ] {
            let out = dir.join("out");
            let run = asmc(
                &[
                    "resequence",
                    &format!("examples/{file}.asm"),
                    "--limit",
                    "3",
                    "-o",
                    out.to_str().expect("utf-8"),
                ],
                None,
            );
            assert_eq!(
                run.status.code(),
                Some(0),
                "{}",
                String::from_utf8_lossy(&run.stderr)
            );
        }
        let index =
            |dir: &Path| std::fs::read_to_string(dir.join("out/index.txt")).expect("an index");
        assert_eq!(index(&numeric), index(&parametric), "{name}");
        for k in 1..=3 {
            let program = parametric.join(format!("out/seq-000{k}.asm"));
            let Ok(text) = std::fs::read_to_string(&program) else {
                // best7 has one feasible program.
                assert!(k > 1, "{name}: no first program");
                continue;
            };
            // Rebased: the path climbs from the output directory to the cell.
            assert!(
                text.contains(&format!("examples/cells/{cell}.asm\"\n")),
                "{text}"
            );
            assert!(
                !text.contains(&format!("include \"cells/{cell}.asm\"")),
                "{text}"
            );
            let check = asmc(&["check", program.to_str().expect("utf-8")], None);
            assert_eq!(
                check.status.code(),
                Some(0),
                "{}",
                String::from_utf8_lossy(&check.stderr)
            );
        }
    }
}

#[test]
fn check_json_points_into_the_included_file() {
    // The misspelt constant is in the included file: the diagnostic names
    // that file, with offsets, line and column in it.
    let out = asmc(
        &[
            "check",
            "--format",
            "json",
            "tests/ui/sema/include_error_inside.asm",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let d = &json["diagnostics"][0];
    assert_eq!(d["code"], "asmc::E0101");
    assert_eq!(d["file"], "tests/ui/sema/included/parts.asm");
    assert_eq!(
        (d["line"].as_u64(), d["column"].as_u64()),
        (Some(3), Some(14))
    );
    let text = std::fs::read_to_string("tests/ui/sema/included/parts.asm").expect("readable");
    let [start, end] = [0, 1].map(|i| d["span"][i].as_u64().expect("offset") as usize);
    assert_eq!(&text[start..end], "pich");
}

/// `compile --format json`: the cycle report on standard output (the
/// trajectory into `-o`), its tasks and activities adding up to the cycle;
/// a compiler error as the JSON diagnostics; without `-o`, a usage error.
#[test]
fn compile_reports_the_cycle_as_json() {
    let dir = tempfile::tempdir().expect("a scratch directory");
    let out = dir.path().join("sample4.csv");
    let o = out.to_str().expect("UTF-8");
    let run = asmc(
        &[
            "compile",
            "examples/sample4.asm",
            "-o",
            o,
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(run.status.code(), Some(0));
    let envelope: serde_json::Value = serde_json::from_slice(&run.stdout).expect("JSON");
    assert_eq!(
        (envelope["command"].as_str(), envelope["ok"].as_bool()),
        (Some("compile"), Some(true))
    );
    let report = &envelope["report"];
    assert_eq!(report["program"], "Sample");
    assert_eq!(report["samples"], 3040);
    let tasks = report["tasks"].as_array().expect("tasks");
    let labels: Vec<&str> = tasks
        .iter()
        .map(|t| t["task"].as_str().unwrap_or(""))
        .collect();
    assert_eq!(labels, ["AT1", "AT2", "AT3", "AT4", "home"]);
    let cycle = report["cycle"].as_f64().expect("a cycle");
    let sum: f64 = tasks
        .iter()
        .map(|t| t["seconds"].as_f64().unwrap_or(0.0))
        .sum();
    assert!((sum - cycle).abs() < 1e-9);
    let activities: f64 = report["activities"]
        .as_object()
        .expect("activities")
        .values()
        .map(|v| v.as_f64().unwrap_or(0.0))
        .sum();
    assert!((activities - cycle).abs() < 1e-9);
    // Four grasps and four releases of 0.2 s.
    assert!((report["activities"]["gripper"].as_f64().unwrap_or(0.0) - 1.6).abs() < 1e-9);
    assert!(out.exists());

    let bad = asmc(
        &[
            "compile",
            "tests/ui/kin/beyond_reach.asm",
            "-o",
            o,
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(bad.status.code(), Some(1));
    let envelope: serde_json::Value = serde_json::from_slice(&bad.stdout).expect("JSON");
    assert_eq!(envelope["ok"], false);
    assert_eq!(envelope["diagnostics"][0]["code"], "asmc::E0302");

    let usage = asmc(
        &["compile", "examples/sample4.asm", "--format", "json"],
        None,
    );
    assert_eq!(usage.status.code(), Some(2));
}

/// `render` and `resequence` in the JSON envelope: what they wrote.
#[test]
fn render_and_resequence_report_in_the_envelope() {
    let dir = tempfile::tempdir().expect("a scratch directory");
    let pictures = dir.path().join("pictures");
    let p = pictures.to_str().expect("UTF-8");
    let out = asmc(
        &[
            "render",
            "examples/sample4.asm",
            "-o",
            p,
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(
        (json["command"].as_str(), json["ok"].as_bool()),
        (Some("render"), Some(true))
    );
    let files = json["render"]["files"].as_array().expect("files");
    assert!(files.contains(&serde_json::json!("scene.glb")), "{files:?}");
    assert!(json["render"]["collision"].is_null());
    let programs = dir.path().join("programs");
    let p = programs.to_str().expect("UTF-8");
    let out = asmc(
        &[
            "resequence",
            "examples/sample4.asm",
            "-o",
            p,
            "--limit",
            "2",
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(0));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(json["command"], "resequence");
    assert_eq!(json["resequence"]["written"], 2);
    assert_eq!(json["resequence"]["feasible"], "5");
    // An error is the envelope too.
    let out = asmc(
        &[
            "render",
            "tests/ui/sema/include_error_inside.asm",
            "-o",
            p,
            "--format",
            "json",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(
        (
            json["ok"].as_bool(),
            json["diagnostics"][0]["code"].as_str()
        ),
        (Some(false), Some("asmc::E0101"))
    );
}

/// Shell completions and the manual page, generated from the command line's definition.
#[test]
fn completions_and_the_manual_page() {
    let bash = asmc(&["completions", "bash"], None);
    assert_eq!(bash.status.code(), Some(0));
    let text = String::from_utf8_lossy(&bash.stdout);
    assert!(
        text.contains("_asmc()") && text.contains("resequence"),
        "{text}"
    );
    let man = asmc(&["man"], None);
    let text = String::from_utf8_lossy(&man.stdout);
    assert!(
        text.contains(".TH asmc 1") && text.contains("lsp"),
        "{text}"
    );
}
