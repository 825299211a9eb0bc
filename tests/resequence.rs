//! Re-programming: every feasible program of the pendulum (840) and of the
//! eight random parts (48) is emitted, checked and compiled; the index agrees
//! with the thesis' Appendix A.2; `--best 1` and the thesis' larger-first rule
//! give stated programs.

use asmc::diagnostics::SourceFile;
use asmc::geom::Scene;
use asmc::plan::Plan;
use asmc::plan::enumerate::{Extensions, rank};
use asmc::reseq::{self, Selection};
use asmc::sema::Model;
use asmc::syntax::ast::File;
use num_bigint::BigUint;

fn load(name: &str) -> (File, Plan, Vec<f64>) {
    let (ast, model, _, plan) = taught(name);
    (ast, plan, reseq::volumes(&model))
}

/// A shipped example's syntax, model, scene and plan.
fn taught(name: &str) -> (File, Model, Scene, Plan) {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("readable");
    let (model, scene, plan, _) = asmc::planned(&SourceFile::new(path, text.clone()))
        .unwrap_or_else(|d| panic!("{} diagnostics", d.len()));
    (
        asmc::syntax::parse(&text).expect("parses"),
        model,
        scene,
        plan,
    )
}

/// Every feasible order of the plan, by the planner's own walk (the oracle).
fn orders(plan: &Plan) -> Vec<Vec<usize>> {
    let mut walk = Extensions::<u128>::new(&plan.poset);
    let mut out = Vec::new();
    while let Some(o) = walk.next_sequence() {
        out.push(o.to_vec());
    }
    out
}

/// Every program, chosen and compiled on all cores as `asmc resequence --all`
/// does, in SeqNo order.
fn all_programs(name: &str) -> Vec<reseq::Program> {
    let (ast, model, scene, plan) = taught(name);
    let all = Selection {
        all: true,
        ..Selection::default()
    };
    let reprogrammer = reseq::Reprogrammer::new(&ast, &plan, &model, &scene);
    let choice = reseq::choose(&reprogrammer, &all).expect("no guard with --all");
    let mut programs = Vec::new();
    let run = reseq::compile_all(
        &reprogrammer,
        choice,
        reseq::workers(),
        &|_| {},
        |outcome| {
            let number = outcome.number;
            let program = outcome.result.unwrap_or_else(|f| {
                panic!("sequence {number}: {} diagnostics", f.diagnostics.len())
            });
            programs.push(program);
            Ok::<(), ()>(())
        },
    );
    assert!(run.is_ok(), "a worker panicked");
    programs
}

/// The pendulum's 840 programs, compiled once for the tests that read them.
fn pendulum_programs() -> &'static [reseq::Program] {
    static PROGRAMS: std::sync::OnceLock<Vec<reseq::Program>> = std::sync::OnceLock::new();
    PROGRAMS.get_or_init(|| all_programs("pendulum"))
}

#[test]
fn every_pendulum_program_checks_and_compiles_and_the_index_matches_appendix_a2() {
    let programs = pendulum_programs();
    assert_eq!(programs.len(), 840);
    let path = format!(
        "{}/tests/data/pendulum_appendix_a2.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    let appendix = std::fs::read_to_string(path).expect("readable");
    let appendix: Vec<&str> = appendix.lines().collect();
    let index: Vec<&str> = programs.iter().map(|p| p.sequence_line()).collect();
    assert_eq!(&index[..20], &appendix[..20]);
    assert_eq!(&index[819..], &appendix[20..]);
    for p in programs {
        // Canonical: `asmc fmt` leaves it unchanged.
        assert_eq!(
            asmc::syntax::print(&asmc::syntax::parse(&p.text).expect("parses")),
            p.text
        );
        assert!(p.cycle > 70.0 && p.cycle < 80.0, "{}", p.cycle);
        assert!(p.dropped.is_empty());
    }
}

#[test]
fn every_random8_program_checks_and_compiles() {
    let programs = all_programs("random8");
    assert_eq!(programs.len(), 48);
    for p in &programs {
        let checked = asmc::check(&SourceFile::new("emitted.asm", p.text.clone()));
        assert!(checked.diagnostics.is_empty());
    }
}

#[test]
fn resequencing_an_emitted_program_gives_the_same_sequences() {
    let (ast, plan, _) = load("sample4");
    let names = |plan: &Plan| -> std::collections::BTreeSet<Vec<String>> {
        orders(plan)
            .into_iter()
            .map(|o| o.into_iter().map(|i| plan.parts[i].clone()).collect())
            .collect()
    };
    let original = names(&plan);
    for order in orders(&plan) {
        let Ok(p) = reseq::program(&ast, &plan, &order, "1") else {
            panic!("sequence {order:?} does not compile")
        };
        let (_, again, _) = asmc::plan(&SourceFile::new("again.asm", p.text))
            .unwrap_or_else(|d| panic!("{}", d.len()));
        assert_eq!(names(&again), original);
    }
}

#[test]
fn the_larger_first_rule_gives_the_thesis_pendulum_order() {
    // §6.2.4: Table ⇒ Splate1 ⇒ Shaft ⇒ Lever ⇒ Spacer1 ⇒ Spacer2 ⇒ Spiece ⇒ Spacer3 ⇒ Spacer4 ⇒ Splate2.
    let (_, plan, volumes) = load("pendulum");
    let order = reseq::larger_first(&plan, &volumes);
    assert_eq!(
        plan.sequence_text(&order),
        "Table => Splate1 => Shaft => Lever => Spacer1 => Spacer2 => Spiece => Spacer3 => Spacer4 => Splate2"
    );
    // It is sequence 805 of the 840.
    assert_eq!(rank(&plan.poset, &order), Ok(Some(BigUint::from(804u32))));
}

#[test]
fn the_fastest_pendulum_program_is_sequence_801() {
    let (best, program) = pendulum_programs()
        .iter()
        .enumerate()
        .min_by_key(|(k, p)| (reseq::rank(p.picos), *k))
        .expect("programs");
    assert_eq!(best + 1, 801);
    assert_eq!(format!("{:.3}", program.cycle), "74.337");
    assert!(program.text.starts_with(
        "// SeqNo : 801 Table => Splate1 => Shaft => Lever => Spacer1 => Spacer2 => Spacer3 => Spacer4 => Spiece => Splate2\n"
    ));
}

#[test]
fn programs_from_the_remembered_task_motions_equal_the_programs_checked_and_compiled_anew() {
    // The reprogrammer lowers the taught tasks from each cell once; each
    // program re-printed, re-checked and compiled alone must be the same,
    // byte for byte: every 7th pendulum program (120), all 48 of random8,
    // the 5 of sample4 and worst7's first 50.
    for (name, every, most) in [
        ("pendulum", 7, 840),
        ("random8", 1, 48),
        ("sample4", 1, 5),
        ("worst7", 1, 50),
    ] {
        let (ast, model, scene, plan) = taught(name);
        let reprogrammer = reseq::Reprogrammer::new(&ast, &plan, &model, &scene);
        let mut compared = 0;
        for (k, order) in orders(&plan).iter().enumerate().take(most) {
            if k % every != 0 {
                continue;
            }
            let number = (k + 1).to_string();
            let fast = reprogrammer.program(order, &number);
            let anew = reseq::program(&ast, &plan, order, &number);
            match (fast, anew) {
                (Ok(a), Ok(b)) => {
                    assert_eq!(a.text, b.text, "{name} {number}");
                    assert_eq!(format!("{:.6}", a.cycle), format!("{:.6}", b.cycle));
                    assert_eq!(a.picos, b.picos, "{name} {number}");
                }
                (Err(a), Err(b)) => assert_eq!(a.source.text, b.source.text, "{name} {number}"),
                _ => panic!("{name} {number}: one compiles, the other does not"),
            }
            compared += 1;
        }
        assert_eq!(compared, most.div_ceil(every), "{name}");
    }
}

#[test]
fn the_exact_best_equals_the_best_of_every_program_timed_one_by_one() {
    // `--best K` by dynamic programming over the assembly states against
    // every feasible program compiled and ranked (cycle time to the
    // microsecond, ties by SeqNo): the pendulum's 840, the UR5e pendulum's
    // 840, random8's 48.
    for (name, total) in [("pendulum", 840), ("ur5e-pendulum", 840), ("random8", 48)] {
        let (ast, model, scene, plan) = taught(name);
        let reprogrammer = reseq::Reprogrammer::new(&ast, &plan, &model, &scene);
        let mut timed: Vec<(u64, usize, Vec<usize>)> = orders(&plan)
            .into_iter()
            .enumerate()
            .map(|(k, order)| {
                let Ok(p) = reprogrammer.program(&order, "1") else {
                    panic!("{name}: {order:?} compiles")
                };
                (reseq::rank(p.picos), k, order)
            })
            .collect();
        assert_eq!(timed.len(), total);
        timed.sort();
        for k in [1, 5] {
            let fastest = reseq::fastest(&reprogrammer, k).expect("fits");
            let expected: Vec<&Vec<usize>> = timed.iter().take(k).map(|(_, _, o)| o).collect();
            let found: Vec<&Vec<usize>> = fastest.iter().map(|(_, o)| o).collect();
            assert_eq!(found, expected, "{name}, the {k} fastest");
        }
    }
    // The fastest pendulum program is sequence 801 (74.337 s).
    let (ast, model, scene, plan) = taught("pendulum");
    let reprogrammer = reseq::Reprogrammer::new(&ast, &plan, &model, &scene);
    let fastest = reseq::fastest(&reprogrammer, 1).expect("fits");
    assert_eq!(
        asmc::plan::enumerate::rank(&plan.poset, &fastest[0].1),
        Ok(Some(BigUint::from(800u32)))
    );
    assert_eq!(reseq::rank(fastest[0].0), 74_336_544);
}
