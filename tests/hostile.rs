//! Hostile inputs (issue 20): generated programs built to exhaust the compiler — deep nesting,
//! exponential expansion, quadratic paths, huge lines. Each is written to a temporary file and
//! run through the built `asmc` under a wall-clock bound ([`TIME_LIMIT`], then killed) and an
//! address-space bound ([`MEMORY_LIMIT`], `setrlimit(RLIMIT_AS)` in the child); the case then
//! asserts on the exit status and the diagnostic code. A panic (exit 101), an abort (SIGABRT,
//! e.g. a stack overflow or a failed allocation) or a kill is always a failure.
//!
//! The bounds are generous ceilings, not speed claims: speed is measured side by side (see
//! `docs/testing.md`). A case must finish in about two seconds once the fix is in.
//! Add a case: generate the source, `let run = hostile("name", &source, &["check"]);`, then
//! `run.assert_error("asmc::E0020")` (or `assert_clean`).

use std::io::Read;
use std::os::unix::process::CommandExt;
use std::path::PathBuf;
use std::process::{Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

mod common;

/// The child is killed after this long: a ceiling that tells a hang from a slow run on a
/// loaded 2-core machine (each case takes a few seconds alone), not a speed claim.
const TIME_LIMIT: Duration = Duration::from_secs(60);

/// The child's address space: 2 GB, room for the 512 MB stack of the thread `main` runs the
/// phases on, the binary and the allocations a sane input needs.
const MEMORY_LIMIT: u64 = 2 << 30;

/// What one bounded run of `asmc` gave.
struct Run {
    name: String,
    status: ExitStatus,
    /// Killed on reaching [`TIME_LIMIT`].
    timed_out: bool,
    elapsed: Duration,
    stdout: String,
    stderr: String,
}

/// Write `source` to a temporary `.asm` file and run `asmc <args…> FILE` on it under the bounds.
fn hostile(name: &str, source: &str, args: &[&str]) -> Run {
    hostile_within(name, source, args, TIME_LIMIT, MEMORY_LIMIT)
}

/// [`hostile`] under other bounds: killed after `time`, `memory` bytes of address space.
fn hostile_within(name: &str, source: &str, args: &[&str], time: Duration, memory: u64) -> Run {
    let path = scratch(name);
    std::fs::write(&path, source).expect("the input is written");
    let mut command = Command::new(env!("CARGO_BIN_EXE_asmc"));
    command
        .env("NO_COLOR", "1")
        .args(args)
        .arg(&path)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    // SAFETY: setrlimit is async-signal-safe; nothing else runs between fork and exec.
    unsafe {
        command.pre_exec(move || {
            let limit = libc::rlimit {
                rlim_cur: memory as libc::rlim_t,
                rlim_max: memory as libc::rlim_t,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let start = Instant::now();
    let mut child = command.spawn().expect("asmc starts");
    // Read both pipes while waiting, so a long diagnostic cannot block the child.
    let reader = |pipe: Option<Box<dyn Read + Send>>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            if let Some(mut pipe) = pipe {
                let _ = pipe.read_to_end(&mut bytes);
            }
            String::from_utf8_lossy(&bytes).into_owned()
        })
    };
    let stdout = reader(
        child
            .stdout
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let stderr = reader(
        child
            .stderr
            .take()
            .map(|p| Box::new(p) as Box<dyn Read + Send>),
    );
    let mut timed_out = false;
    let status = loop {
        if let Some(status) = child.try_wait().expect("asmc can be waited for") {
            break status;
        }
        if start.elapsed() > time {
            timed_out = true;
            let _ = child.kill();
            break child.wait().expect("the killed asmc is reaped");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let elapsed = start.elapsed();
    let _ = std::fs::remove_file(&path);
    Run {
        name: name.to_string(),
        status,
        timed_out,
        elapsed,
        stdout: stdout.join().expect("stdout is read"),
        stderr: stderr.join().expect("stderr is read"),
    }
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("hostile");
    std::fs::create_dir_all(&dir).expect("the scratch directory is created");
    dir.join(format!("{name}.asm"))
}

impl Run {
    /// The start of stderr, enough to see what happened without flooding the test output.
    fn excerpt(&self) -> String {
        self.stderr.chars().take(3000).collect()
    }

    /// It ended by itself, neither killed, nor aborted, nor panicking.
    fn assert_bounded(&self) {
        use std::os::unix::process::ExitStatusExt;
        assert!(
            !self.timed_out,
            "{}: killed after {:?}; stderr: {}",
            self.name,
            TIME_LIMIT,
            self.excerpt()
        );
        assert_eq!(
            self.status.signal(),
            None,
            "{}: ended by a signal (6 is an abort: a stack overflow or an allocation failing \
             under the {MEMORY_LIMIT}-byte bound) after {:?}; stderr: {}",
            self.name,
            self.elapsed,
            self.excerpt()
        );
        assert_ne!(
            self.status.code(),
            Some(101),
            "{}: panicked; stderr: {}",
            self.name,
            self.excerpt()
        );
    }

    /// It failed with exit status 1 and reported `code`.
    fn assert_error(&self, code: &str) {
        self.assert_bounded();
        assert_eq!(
            self.status.code(),
            Some(1),
            "{}: exit status; stderr: {}",
            self.name,
            self.excerpt()
        );
        assert!(
            self.stderr.contains(code),
            "{}: `{code}` is not reported; stderr: {}",
            self.name,
            self.excerpt()
        );
    }

    /// It succeeded, with exit status 0.
    fn assert_clean(&self) {
        self.assert_bounded();
        assert_eq!(
            self.status.code(),
            Some(0),
            "{}: exit status; stderr: {}",
            self.name,
            self.excerpt()
        );
    }
}

/// `units mm deg` and the lines given.
fn program(lines: impl IntoIterator<Item = String>) -> String {
    let mut source = String::from("units mm deg\n");
    for line in lines {
        source.push_str(&line);
        source.push('\n');
    }
    source
}

#[test]
fn the_harness_runs_a_clean_file_and_sees_an_error() {
    let clean = hostile(
        "harness_clean",
        &program(["part P = box(1, 2, 3)".to_string()]),
        &["check"],
    );
    clean.assert_clean();
    assert_eq!(clean.stdout, "");
    let misspelt = hostile(
        "harness_misspelt",
        &program([
            "solid Pin = box(1, 1, 1)".to_string(),
            "part P = Pinn".to_string(),
        ]),
        &["check"],
    );
    misspelt.assert_error("asmc::E0101");
    assert!(misspelt.stderr.contains("did you mean `Pin`?"));
}

// ───────────────────────────── depth ─────────────────────────────
// Before the bounds, each of these overflowed the 512 MB stack (SIGABRT).

#[test]
fn three_hundred_thousand_nested_parentheses_are_e0020() {
    let n = 300_000;
    let source = program([format!(
        "part P = {}box(1, 1, 1){}",
        "(".repeat(n),
        ")".repeat(n)
    )]);
    let run = hostile("nested_parentheses", &source, &["check"]);
    run.assert_error("asmc::E0020");
    assert!(run.stderr.contains("nested more than 32768 deep"));
    // The printer reads the same file first: the same bound, the same code.
    hostile("nested_parentheses_fmt", &source, &["fmt"]).assert_error("asmc::E0020");
}

#[test]
fn two_hundred_thousand_nested_differences_are_e0020() {
    let n = 200_000;
    let source = program([format!(
        "part P = {}box(1, 1, 1){}",
        "box(1, 1, 1) - (".repeat(n),
        ")".repeat(n)
    )]);
    hostile("nested_differences", &source, &["check"]).assert_error("asmc::E0020");
}

#[test]
fn a_chain_of_a_hundred_thousand_intersections_is_e0021() {
    // 10⁶ terms fail the same way, after 17 s of pest reading 13 MB; 10⁵ keep the case short.
    let source = program([format!(
        "part P = box(1, 1, 1){}",
        " & box(1, 1, 1)".repeat(100_000)
    )]);
    let run = hostile("intersection_chain", &source, &["check"]);
    run.assert_error("asmc::E0021");
    assert!(run.stderr.contains("more than 32768 operations deep"));
}

#[test]
fn a_chain_of_a_hundred_thousand_placements_is_e0021() {
    let source = program([format!(
        "part P = box(1, 1, 1){}",
        " @ translate(0, 0, 0)".repeat(100_000)
    )]);
    hostile("placement_chain", &source, &["fmt"]).assert_error("asmc::E0021");
}

// ───────────────────────────── expansion ─────────────────────────────

/// `solid S{i} = S{i-1} & S{i-1}`, `lines` times, and a part made of the last.
fn doubling(lines: usize) -> String {
    let mut source = vec!["solid S0 = box(1, 1, 1)".to_string()];
    source.extend((1..=lines).map(|i| format!("solid S{i} = S{} & S{}", i - 1, i - 1)));
    source.push(format!("part P = S{lines}"));
    program(source)
}

#[test]
fn solids_doubled_24_and_60_times_are_e0167() {
    // Before: 24 lines (527 bytes) took 4.4 s and 2.3 GB; 60 ran out of memory.
    for lines in [24, 60] {
        let run = hostile(&format!("doubling_{lines}"), &doubling(lines), &["check"]);
        run.assert_error("asmc::E0167");
        // S16 is the first beyond the limit: 2¹⁷ − 1 nodes.
        assert!(
            run.stderr
                .contains("expands to 131071 nodes, more than the 100000 allowed")
        );
    }
}

#[test]
fn solids_doubled_15_times_check_clean() {
    // 2¹⁶ − 1 = 65 535 nodes, within the limit.
    hostile("doubling_15", &doubling(15), &["check"]).assert_clean();
}

/// A whole program: the `parts` (name, CSG), each placed on the table at the given position,
/// in order. Each waits in stock at its own spot of a grid `pitch` mm apart over the −x half of
/// a table 3 m wide (over 10 000 spots 12 mm apart); the robot reaches the first few only, so
/// these programs are for `check` and `plan`, not `compile`. The final positions must have
/// x > 0 (the assembly stays off the stocks).
fn placed(parts: &[(String, String, [f64; 3])], pitch: f64) -> String {
    let per_column = (2960.0 / pitch).floor() as usize;
    let stocks: Vec<[f64; 2]> = (0..parts.len())
        .map(|i| {
            let (c, r) = ((i / per_column) as f64, (i % per_column) as f64);
            [-1480.0 + pitch * c, -1480.0 + pitch * r]
        })
        .collect();
    let last = stocks.last().map_or(0.0, |s| s[0]);
    assert!(
        last + pitch <= 0.0,
        "{} stocks do not fit at {pitch} mm",
        parts.len()
    );
    placed_with_stocks(parts, &stocks)
}

/// [`placed`], with the parts in stock at the given positions (x, y) on the table.
fn placed_with_stocks(parts: &[(String, String, [f64; 3])], stocks: &[[f64; 2]]) -> String {
    let mut lines = vec!["units mm deg".to_string()];
    lines.extend(
        parts
            .iter()
            .map(|(name, csg, _)| format!("part {name} = {csg}")),
    );
    lines.extend(
        [
            "workcell Cell {",
            "  table Table = box(3000, 3000, 20) @ translate(-1500, -1500, -20)",
            "  robot Arm cylindrical {",
            "    d1 600",
            "    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2",
            "    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2",
            "    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2",
            "  }",
            "  gripper Grip opening 0..130 actuation 0.2 s",
        ]
        .map(String::from),
    );
    lines.extend(
        parts
            .iter()
            .zip(stocks)
            .map(|((name, _, _), [x, y])| format!("  stock {name} at ({x}, {y}, 0)")),
    );
    lines.push("}".into());
    lines.push("program Build on Cell {".into());
    for (i, (name, _, [x, y, z])) in parts.iter().enumerate() {
        // On the table, or on the last part placed at the same x and y (else the one before).
        let on = if *z == 0.0 {
            "Table".to_string()
        } else {
            parts[..i]
                .iter()
                .rev()
                .find(|(_, _, [px, py, _])| px == x && py == y)
                .unwrap_or(&parts[i - 1])
                .0
                .clone()
        };
        lines.push(format!(
            "  AT{} {{ pick {name} place {name} on {on} at ({x}, {y}, {z}) }}",
            i + 1
        ));
    }
    lines.push("}".into());
    program_lines(lines)
}

fn program_lines(lines: Vec<String>) -> String {
    lines.join("\n") + "\n"
}

// ───────────────────────────── quadratic paths ─────────────────────────────

/// The corners of a regular polygon of `n` corners and radius 100 mm about (150, 150).
fn circle(n: usize) -> String {
    let corners: Vec<String> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            format!(
                "({:.6}, {:.6})",
                150.0 + 100.0 * a.cos(),
                150.0 + 100.0 * a.sin()
            )
        })
        .collect();
    format!("[{}]", corners.join(", "))
}

#[test]
fn a_prism_of_a_hundred_thousand_corners_is_checked_and_placed() {
    // Before: 32 s in the polygon checks, every pair of corners and of edges compared.
    let part = (
        "P".to_string(),
        format!("prism({}, h: 10)", circle(100_000)),
        [200.0, 0.0, 0.0],
    );
    hostile("prism_100000", &placed(&[part], 300.0), &["check"]).assert_clean();
}

#[test]
fn a_comb_of_a_hundred_and_fifty_thousand_corners_is_checked() {
    // Before: 81 s. Teeth 1 mm wide and 10 mm high on a 1 mm spine.
    let teeth = 150_000 / 4;
    let mut corners = vec!["(0, -1)".to_string()];
    for i in 0..teeth {
        let x = 2 * i;
        corners.extend([format!("({x}, 10)"), format!("({}, 10)", x + 1)]);
        if i + 1 < teeth {
            corners.extend([format!("({}, 0)", x + 1), format!("({}, 0)", x + 2)]);
        }
    }
    corners.push(format!("({}, -1)", 2 * teeth - 1));
    let source = program([format!("part P = prism([{}], h: 10)", corners.join(", "))]);
    hostile("comb_150000", &source, &["check"]).assert_clean();
}

#[test]
fn a_self_crossing_prism_of_a_hundred_thousand_corners_is_e0122() {
    // The circle with corners 10 and 20 swapped: their edges cross the ones between.
    let mut corners: Vec<String> = circle(100_000)
        .trim_matches(['[', ']'])
        .split("), ")
        .map(|c| c.trim_end_matches(')').to_string() + ")")
        .collect();
    corners.swap(10, 20);
    let source = program([format!("part P = prism([{}], h: 10)", corners.join(", "))]);
    let run = hostile("crossing_prism_100000", &source, &["check"]);
    run.assert_error("asmc::E0122");
    assert!(run.stderr.contains("crosses itself"));
}

#[test]
fn thirty_thousand_misspelt_names_among_thirty_thousand_solids_are_all_reported() {
    // Before: over 120 s, every misspelt name compared with every solid.
    let n = 30_000;
    let mut lines: Vec<String> = (0..n)
        .map(|i| format!("solid Solid{i} = box(1, 1, 1)"))
        .collect();
    lines.extend((0..n).map(|i| format!("part P{i} = Solidx{i}")));
    let run = hostile("misspelt_names", &program(lines), &["check"]);
    // Only the first hundred diagnostics are drawn: the unused solids' warnings (W0170).
    run.assert_error("asmc::W0170");
    assert!(
        run.stderr.contains("30000 errors, 30000 warnings"),
        "{}",
        run.excerpt()
    );
}

#[test]
fn a_misspelt_name_of_300_000_characters_is_e0101() {
    // Before: about 9·10¹⁰ edit-distance cells (30 000 characters took 3.4 s).
    let name = "Q".repeat(300_000);
    let source = program([
        format!("solid {name} = box(1, 1, 1)"),
        format!("part P = {}R", &name[1..]),
    ]);
    hostile("long_misspelt_name", &source, &["check"]).assert_error("asmc::E0101");
}

#[test]
fn a_chain_of_33_000_named_solids_is_e0168() {
    // `solid S{i} = S{i-1}`: no node is added, but resolving S33000 recurses through every name.
    let mut lines = vec!["solid S0 = box(1, 1, 1)".to_string()];
    lines.extend((1..=33_000).map(|i| format!("solid S{i} = S{}", i - 1)));
    lines.push("part P = S33000".into());
    // The solids below the cut are never used (W0170, drawn first): read the JSON, which has all.
    let run = hostile(
        "named_chain",
        &program(lines),
        &["check", "--format", "json"],
    );
    run.assert_bounded();
    assert_eq!(run.status.code(), Some(1), "{}", run.excerpt());
    assert_eq!(run.stdout.matches("\"asmc::E0168\"").count(), 1);
    assert!(
        run.stdout
            .contains("the solid `S33000` is defined through more than 32768 other solids")
    );
}

// ───────────────────────────── long lines ─────────────────────────────

#[test]
fn a_megabyte_line_elsewhere_leaves_a_short_lines_snippet() {
    // Before: one line over 2 000 characters anywhere turned every snippet off.
    let source = program([
        // 1 MB keeps the case short; 10 MB behaves the same.
        format!("// {}", "x".repeat(1_000_000)),
        String::new(),
        "part P = box(1, 1, 1) + Pinn".to_string(),
        String::new(),
        format!("part Q = box(1, 1, 1) {}+ Qinn", " ".repeat(3_000)),
    ]);
    let run = hostile("long_line_elsewhere", &source, &["check"]);
    run.assert_error("asmc::E0101");
    // The short line's error is drawn with its snippet; the long line's as `at FILE:LINE:COLUMN`.
    assert!(
        run.stderr.contains(" 4 │ part P = box(1, 1, 1) + Pinn"),
        "{}",
        run.excerpt()
    );
    assert!(
        run.stderr
            .contains("long_line_elsewhere.asm:6:3025: not defined"),
        "{}",
        run.excerpt()
    );
}

// ───────────────────────────── geometry ─────────────────────────────

#[test]
fn a_plate_less_5_000_holes_one_after_the_other_is_e0207() {
    // Before: 2 000 such holes took 7 s, growing as the square (5 000: minutes).
    let n = 5_000;
    let holes: String = (0..n)
        .map(|i| {
            format!(
                " - box(1, 1, 10) @ translate({}, {}, 0)",
                2 * (i % 71) + 1,
                2 * (i / 71) + 1
            )
        })
        .collect();
    let part = (
        "P".to_string(),
        format!("box(143, 143, 10){holes}"),
        [200.0, 0.0, 0.0],
    );
    let run = hostile("holes_5000", &placed(&[part], 150.0), &["check"]);
    run.assert_error("asmc::E0207");
    assert!(run.stderr.contains("5001 primitives"), "{}", run.excerpt());
}

#[test]
fn a_column_of_5_000_boxes_checks_clean() {
    // Each box is near all those under it in plan. Before: every pair's faces and volumes were
    // compared (4 000 boxes: 7.1 s; 10 000 about 35 s); now only neighbours in height.
    let parts: Vec<(String, String, [f64; 3])> = (0..5_000)
        .map(|i| {
            (
                format!("P{i}"),
                "box(10, 10, 1)".to_string(),
                [200.0, 0.0, i as f64],
            )
        })
        .collect();
    hostile("column_5000", &placed(&parts, 12.0), &["check"]).assert_clean();
}

#[test]
fn five_thousand_parts_stocked_at_one_pose_are_twenty_e0208_and_a_count() {
    // Each stock overlaps every other: the broad phase puts them in one cell, and each is
    // tested against the first after it only, so 4 999 exact tests find the 4 999 stocks
    // reported (each but the first, in source order), of which 20 are shown.
    let parts: Vec<(String, String, [f64; 3])> = (0..5_000)
        .map(|i| {
            (
                format!("P{i}"),
                "box(10, 10, 10)".to_string(),
                [
                    150.0 + 12.0 * (i % 80) as f64,
                    -500.0 + 12.0 * (i / 80) as f64,
                    0.0,
                ],
            )
        })
        .collect();
    let source = placed_with_stocks(&parts, &vec![[-300.0, 300.0]; parts.len()]);
    let run = hostile("one_stock_pose_5000", &source, &["check"]);
    run.assert_error("asmc::E0208");
    assert_eq!(run.stderr.matches("asmc::E0208").count(), 20);
    assert!(
        run.stderr
            .contains("the stock of `P1` overlaps the stock of `P0` by 1000 mm³"),
        "{}",
        run.excerpt()
    );
    // The note is in the last help text, wrapped at the rendering's width.
    let words = run.stderr.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        words.contains("(4979 more stocks that overlap are not shown: only the first 20 are)"),
        "{}",
        &words[words.len().saturating_sub(800)..]
    );
    assert!(run.stderr.contains("20 errors"), "{}", run.excerpt());
    assert!(run.elapsed < Duration::from_secs(10), "{:?}", run.elapsed);
}

#[test]
fn the_generators_largest_programs_check_clean() {
    // Every brick its own stock spot (past 219 bricks they were reused: E0208), and the
    // free parts' rings widened (at 200 parts the places and stocks overlapped: E0204, E0208).
    hostile("wall_1211", &common::brick_wall(1211), &["check"]).assert_clean();
    hostile("free_200", &common::free_parts(200), &["check"]).assert_clean();
}

// ───────────────────────────── planning many parts ─────────────────────────────

/// The address space of a large plan: 1 GB, the 512 MB stack reservation included.
const PLAN_MEMORY: u64 = 1 << 30;

#[test]
fn seventeen_thousand_free_parts_plan_in_bounded_memory() {
    // 17 000 boxes of 2 mm at a 3 mm pitch, none over another. Before: E0404 (at most 16 384
    // parts: IM and CM were dense, 2 × 17 001² bytes). Now the matrices are the direct
    // constraints and their closure, and no pair is tested (no footprint boxes overlap), yet
    // every pair counts as the thesis' check: 17 000 · 16 999 / 2.
    let side = 131;
    let parts: Vec<(String, String, [f64; 3])> = (0..17_000)
        .map(|i| {
            let (x, y) = ((i % side) as f64, (i / side) as f64);
            (
                format!("P{i}"),
                "box(2, 2, 2)".to_string(),
                [150.0 + 3.0 * x, -150.0 + 3.0 * y, 0.0],
            )
        })
        .collect();
    let run = hostile_within(
        "free_17000",
        &placed(&parts, 3.0),
        &["plan"],
        TIME_LIMIT,
        PLAN_MEMORY,
    );
    run.assert_clean();
    assert!(
        run.stdout.contains("Geometric checks: 144491500\n"),
        "{}",
        run.stdout
            .lines()
            .rev()
            .take(3)
            .collect::<Vec<_>>()
            .join("\n")
    );
}

#[test]
fn two_towers_taught_in_turn_are_e0405() {
    // Two towers of 5 000 boxes 1 mm high, taught a part of each in turn: each part precedes
    // every other part above it in its tower, a run of one each: 12 497 500 runs in one tower's
    // rows, 24 995 000 in both, past the 16 777 216 entries the planner keeps: refused, in bounded memory.
    let parts: Vec<(String, String, [f64; 3])> = (0..10_000)
        .map(|i| {
            (
                format!("P{i}"),
                "box(10, 10, 1)".to_string(),
                [200.0 + 100.0 * (i % 2) as f64, 0.0, (i / 2) as f64],
            )
        })
        .collect();
    let run = hostile_within(
        "towers_in_turn",
        &placed(&parts, 12.0),
        &["plan"],
        TIME_LIMIT,
        PLAN_MEMORY,
    );
    run.assert_error("asmc::E0405");
}

// ───────────────────── motion, sequences and outputs ─────────────────────

#[test]
fn limits_that_would_make_a_cycle_of_centuries_are_refused_at_check_time() {
    // `vmax 1e-300 mm/s` overflowed the sample count (E9999, capacity overflow).
    let source = common::free_parts(2).replace("vmax 400 mm/s", "vmax 1e-300 mm/s");
    hostile("vmax_1e-300", &source, &["compile", "-o", "/dev/null"]).assert_error("asmc::E0120");
    // `actuation 1e9 s` asked for a 6.4 TB allocation and aborted.
    let source = common::free_parts(2).replace("actuation 0.2 s", "actuation 1e9 s");
    hostile("actuation_1e9", &source, &["compile", "-o", "/dev/null"]).assert_error("asmc::E0120");
}

#[test]
fn a_long_trajectory_is_written_within_the_bounds() {
    // 30.6 s at 10 kHz: 306 145 samples, streamed (measured side by side: 5.8 MB
    // of memory, where collecting them took 257 MB; see docs/compiling.md).
    let source = std::fs::read_to_string("examples/sample4.asm").expect("the sample");
    let out = scratch("streamed").with_extension("json");
    let args = [
        "compile",
        "--rate",
        "10000",
        "-o",
        out.to_str().expect("UTF-8"),
    ];
    let run = hostile("streamed", &source, &args);
    run.assert_clean();
    assert!(
        run.stderr.contains("(303868 samples at 10000 Hz)"),
        "{}",
        run.excerpt()
    );
    let written = std::fs::metadata(&out)
        .expect("the trajectory is written")
        .len();
    assert_eq!(written, 76_627_926);
    let _ = std::fs::remove_file(&out);
}

#[test]
fn a_window_of_sequences_of_24_free_parts_starts_at_once() {
    // 24! = 620 448 401 733 239 439 360 000 sequences; `--limit 1` counted the
    // completions of every downset below the first (20 s and 1.2 GB), `--skip`
    // past the end never ended.
    let source = common::free_parts(24);
    let run = hostile("free24", &source, &["plan", "--sequences", "--limit", "2"]);
    run.assert_clean();
    assert_eq!(run.stdout.lines().count(), 2);
    let run = hostile(
        "free24_skip",
        &source,
        &[
            "plan",
            "--sequences",
            "--limit",
            "1",
            "--skip",
            "620448401733239439359999",
        ],
    );
    run.assert_clean();
    assert!(
        run.stdout
            .starts_with("SeqNo : 620448401733239439360000 Table => P23 => P22")
    );
    let out = scratch("free24_out").with_extension("");
    let dir = out.to_str().expect("UTF-8");
    let run = hostile(
        "free24_reseq",
        &source,
        &["resequence", "-o", dir, "--limit", "1"],
    );
    run.assert_clean();
    assert!(
        run.stderr
            .contains("1 of 620448401733239439360000 feasible programs written")
    );
    let run = hostile(
        "free24_past",
        &source,
        &[
            "resequence",
            "-o",
            dir,
            "--skip",
            "10000000000000000000000000",
            "--limit",
            "5",
        ],
    );
    run.assert_clean();
    assert!(
        run.stderr
            .contains("0 of 620448401733239439360000 feasible programs written")
    );
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn resequence_all_streams_its_programs() {
    // 12 free parts, 479 001 600 programs: the orders were all collected before
    // the first compile (out of memory in seconds). Streamed, the run is still
    // writing programs, in bounded memory, when it is stopped.
    let source = common::free_parts(12);
    let out = scratch("free12_all").with_extension("");
    let dir = out.to_str().expect("UTF-8");
    let run = hostile_within(
        "free12_all",
        &source,
        &["resequence", "-o", dir, "--all"],
        Duration::from_secs(4),
        MEMORY_LIMIT,
    );
    assert!(run.timed_out, "still running after 4 s: {}", run.excerpt());
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn brick_walls_of_50_200_and_1000_list_and_resequence_what_they_produce() {
    // `--limit`, `--skip` and resequencing cost what they produce: a wall of
    // 44 bricks ran out of 1.2 GB and 30 s counting completions below every
    // choice; from 300 bricks the program files were named with 700 digits.
    for n in [50, 200, 1000] {
        let source = common::brick_wall(n);
        let run = hostile(
            &format!("wall{n}_list"),
            &source,
            &["plan", "--sequences", "--limit", "10"],
        );
        run.assert_clean();
        assert_eq!(run.stdout.lines().count(), 10, "{n} bricks");
        let skip = "1000000000000000000000000000000";
        let run = hostile(
            &format!("wall{n}_skip"),
            &source,
            &["plan", "--sequences", "--skip", skip, "--limit", "3"],
        );
        run.assert_clean();
        let lines: Vec<&str> = run.stdout.lines().collect();
        assert_eq!(lines.len(), 3, "{n} bricks");
        assert!(lines[0].starts_with(&format!("SeqNo : {skip}1 ").replace("01 ", "1 ")));
    }
    for (n, first) in [
        (50, "seq-000000000000000000000000000000000000001.asm"),
        (200, "prog-0001.asm"),
    ] {
        let out = scratch(&format!("wall{n}_out")).with_extension("");
        let dir = out.to_str().expect("UTF-8");
        let run = hostile(
            &format!("wall{n}_reseq"),
            &common::brick_wall(n),
            &["resequence", "-o", dir, "--limit", "10"],
        );
        run.assert_clean();
        assert!(run.stderr.contains("10 of "), "{}", run.excerpt());
        assert!(out.join(first).exists(), "{n} bricks: {first}");
        // An exact --best over 232 576 sets of bricks placed is refused at once.
        if n == 50 {
            let run = hostile(
                "wall50_best",
                &common::brick_wall(n),
                &["resequence", "-o", dir, "--best", "1"],
            );
            assert_eq!(run.status.code(), Some(1));
            assert!(
                run.stderr
                    .contains("this program has 232576, more than 10000"),
                "{}",
                run.excerpt()
            );
        }
        let _ = std::fs::remove_dir_all(&out);
    }
}

#[test]
fn chains_of_forty_thousand_constants_or_frames_are_e0109() {
    // Each link is a level of recursion: past 32 768 the chain is refused,
    // at its 32 769th name, in linear time.
    let n = 40_000;
    let mut consts = vec!["units mm deg".to_string()];
    consts.extend((0..n).map(|i| format!("const c{i} = c{} + 1 mm", i + 1)));
    consts.push(format!("const c{n} = 0 mm"));
    consts.push("part P = box(c0, 10, 10)".into());
    hostile("const_chain", &consts.join("\n"), &["check"]).assert_error("asmc::E0109");
    let mut frames = vec!["units mm deg".to_string()];
    frames.extend((0..n).map(|i| format!("frame F{i} at (1, 0, 0) in F{}", i + 1)));
    frames.push(format!("frame F{n} at (0, 0, 0)"));
    hostile("frame_chain", &frames.join("\n"), &["check"]).assert_error("asmc::E0109");
}

#[test]
fn a_pattern_of_a_thousand_copies_of_patterns_is_bounded() {
    // 1000 × 1000 copies would be a million primitives: refused as too large
    // a solid (E0167), not built.
    let source = "units mm deg\nsolid Pin = cylinder(r: 1, h: 5)\n\
        part P = box(10, 10, 1) + linear(linear(Pin, n: 1000, step: (3, 0, 0)), n: 1000, step: (0, 3, 0))\n";
    hostile("pattern_of_patterns", source, &["check"]).assert_error("asmc::E0167");
}
