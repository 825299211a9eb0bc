//! `asmc compile`: the trajectory sampled into CSV or ROS JSON, and the cycle times.

use super::args::Format;
use super::console::{Envelope, load, report, to_stdout, unwritten, unwritten_in};
use crate::diagnostics::{self, SourceFile};
use crate::traj::Trajectory;
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

pub(super) fn compile(
    path: &str,
    output: Option<&Path>,
    rate: f64,
    derivatives: bool,
    format: Format,
) -> ExitCode {
    if !(rate.is_finite() && rate > 0.0 && rate <= 100_000.0) {
        say!(
            "error: `--rate {rate}` must be a positive number of samples per second, at most 100000"
        );
        return ExitCode::from(2);
    }
    let json = match output.and_then(|o| o.extension()).and_then(|e| e.to_str()) {
        Some("json") => true,
        Some("csv") | None => false,
        Some(other) => {
            say!("error: the output must end in `.csv` or `.json`, not `.{other}`");
            return ExitCode::from(2);
        }
    };
    if format == Format::Json && output.is_none() {
        say!(
            "error: `--format json` prints the cycle report on standard output: give the trajectory a file with `-o`"
        );
        return ExitCode::from(2);
    }
    let (file, (model, compiled), warnings) = match load(path, format, |f| {
        crate::compiled(f).map(|(m, c, w)| ((m, c), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let trajectory = &compiled.trajectory;
    // The samples are bounded before any is computed, then streamed.
    let count = match trajectory.samples_within_limit(rate, model.program.head) {
        Ok(count) => count,
        Err(e) => return report(&file, &diagnostics::boxed(vec![*e]), format),
    };
    let parts: Vec<String> = model.parts.iter().map(|p| p.name.clone()).collect();
    let written = Output {
        rate,
        json,
        derivatives,
        parts: &parts,
        report: format,
    };
    if let Err(code) = write_samples(&file, trajectory, output, &written) {
        return code;
    }
    let cycle = CycleReport::new(&model, &compiled, count, rate);
    match format {
        Format::Json => {
            let diagnostics = crate::diagnostics::to_json(&file, &warnings);
            if let Err(code) = Envelope::new(true, diagnostics)
                .with("report", &cycle)
                .print()
            {
                return code;
            }
        }
        Format::Human => {
            for line in cycle.lines() {
                say!("{line}");
            }
        }
    }
    ExitCode::SUCCESS
}

/// The cycle-time report of a compiled program: each task's time and what
/// it is spent on, the nearest the robot came to anything in it, each path
/// planned around an obstacle, the cycle.
#[derive(Debug, serde::Serialize)]
pub(crate) struct CycleReport {
    pub program: String,
    /// Seconds.
    pub cycle: f64,
    pub samples: u64,
    pub rate: f64,
    /// The cycle's seconds of each activity.
    pub activities: std::collections::BTreeMap<&'static str, f64>,
    pub tasks: Vec<TaskReport>,
    pub detours: Vec<DetourReport>,
}

#[derive(Debug, serde::Serialize)]
pub(crate) struct TaskReport {
    pub task: String,
    pub seconds: f64,
    pub activities: std::collections::BTreeMap<&'static str, f64>,
    /// The nearest approach: metres, and between what.
    pub clearance: Option<Clearance>,
}

#[derive(Debug, serde::Serialize)]
pub(crate) struct Clearance {
    pub distance: f64,
    pub what: String,
    pub other: String,
}

#[derive(Debug, serde::Serialize)]
pub(crate) struct DetourReport {
    pub step: String,
    pub around: String,
    pub mover: String,
    pub waypoints: usize,
    pub seconds: f64,
    pub default_seconds: f64,
}

fn activities(seconds: &[f64; 5]) -> std::collections::BTreeMap<&'static str, f64> {
    crate::traj::steps::Activity::ALL
        .iter()
        .zip(seconds)
        .map(|(a, s)| (a.name(), *s))
        .collect()
}

impl CycleReport {
    fn new(
        model: &crate::sema::Model,
        compiled: &crate::traj::lower::Compiled,
        samples: u64,
        rate: f64,
    ) -> CycleReport {
        let trajectory = &compiled.trajectory;
        let breakdown = trajectory.breakdown();
        let mut total = [0.0; 5];
        for t in &breakdown {
            for (k, s) in t.activities.iter().enumerate() {
                total[k] += s;
            }
        }
        let tasks =
            breakdown
                .iter()
                .map(|t| TaskReport {
                    task: t.label.clone(),
                    seconds: t.total,
                    activities: activities(&t.activities),
                    clearance: compiled.nearest.iter().find(|n| n.task == t.task).map(|n| {
                        Clearance {
                            distance: n.distance,
                            what: n.what.clone(),
                            other: n.other.clone(),
                        }
                    }),
                })
                .collect();
        let detours = compiled
            .detours
            .iter()
            .map(|d| DetourReport {
                step: trajectory.steps[d.step].label.clone(),
                around: d.hit.other.clone(),
                mover: d.hit.what.clone(),
                waypoints: d.waypoints.len(),
                seconds: d.duration,
                default_seconds: d.default_duration,
            })
            .collect();
        CycleReport {
            program: model.program.name.clone(),
            cycle: trajectory.duration(),
            samples,
            rate,
            activities: activities(&total),
            tasks,
            detours,
        }
    }

    /// The report for people: a line a task (its time, the time of each
    /// activity, its nearest approach), the paths planned, the cycle.
    fn lines(&self) -> Vec<String> {
        let names = crate::traj::steps::Activity::ALL.map(|a| a.name());
        let row = |label: &str, seconds: f64, each: &std::collections::BTreeMap<&str, f64>| {
            let mut line = format!("{label:>12}  {seconds:8.3} s");
            for n in names {
                line.push_str(&format!("  {:>8.3}", each.get(n).copied().unwrap_or(0.0)));
            }
            line
        };
        let mut head = format!("{:>12}  {:>10}", "", "");
        for n in names {
            head.push_str(&format!("  {n:>8}"));
        }
        let mut lines = vec![head.trim_end().to_string()];
        for t in &self.tasks {
            let mut line = row(&t.task, t.seconds, &t.activities);
            if let Some(c) = &t.clearance {
                line.push_str(&format!(
                    "  clear by {} mm ({} to {})",
                    crate::base::mm(c.distance, 1),
                    c.what,
                    c.other
                ));
            }
            lines.push(line);
        }
        for d in &self.detours {
            lines.push(format!(
                "{:>12}  `{}` went around `{}` that `{}` met: {} waypoints, {:.3} s instead of {:.3} s",
                "planned", d.step, d.around, d.mover, d.waypoints, d.seconds, d.default_seconds
            ));
        }
        let mut cycle = row("cycle", self.cycle, &self.activities);
        cycle.push_str(&format!("  ({} samples at {} Hz)", self.samples, self.rate));
        lines.push(cycle);
        lines
    }
}

/// How the samples are written: at `rate` Hz, as ROS JSON (naming the
/// `parts` the gripper's goals grasp) or CSV (with the velocities and
/// accelerations if `derivatives`).
#[derive(Clone, Copy)]
pub(crate) struct Output<'a> {
    pub rate: f64,
    pub json: bool,
    pub derivatives: bool,
    pub parts: &'a [String],
    /// How a refusal or a write failure is reported.
    pub report: Format,
}

/// Write the samples at `rate` Hz into `output` (standard output when
/// `None`), as ROS JSON or CSV; a sample the validator refuses (E0320–E0325)
/// is reported, and nothing is written.
pub(crate) fn write_samples(
    file: &SourceFile,
    trajectory: &Trajectory,
    output: Option<&Path>,
    format: &Output<'_>,
) -> Result<(), ExitCode> {
    let Output {
        rate,
        json,
        derivatives,
        parts,
        report: shown,
    } = *format;
    // Every sample is validated as it is written (E0320–E0325). A file is
    // written atomically, so a refused sample leaves no file; standard output,
    // a device or a FIFO cannot take back what they were given, so for them
    // the samples are first validated alone, in constant memory, and written
    // only if all pass.
    let refuse =
        |e: &crate::traj::KinError| report(file, &diagnostics::boxed(vec![e.clone()]), shown);
    if output.is_none_or(streamed)
        && let Err(e) = trajectory.validate(rate)
    {
        return Err(refuse(&e));
    }
    let mut samples = trajectory.samples(rate);
    let write = |w: &mut dyn Write| {
        if json {
            crate::emit::trajectory::write_ros(w, &mut samples, parts)
        } else {
            crate::emit::trajectory::write_csv(w, &mut samples, derivatives)
        }
    };
    match output {
        Some(out) => {
            let written = crate::io::write_atomic_with(out, write);
            // The writer's error is the refusal: it is what is reported.
            if let Some(e) = samples.refusal() {
                return Err(refuse(e));
            }
            written.map_err(|e| unwritten_in(shown, e))
        }
        // Validated above: the samples cannot be refused here.
        None => to_stdout(write),
    }
}

/// Whether writing `path` streams into it rather than replacing it: a
/// device or a FIFO (`-o /dev/stdout`), written through (see
/// [`crate::io::write_atomic_with`]), which cannot take bytes back.
fn streamed(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// `asmc compile --emit steps`: the motion steps, on standard output or into a file.
pub(super) fn steps(path: &str, output: Option<&Path>, format: Format) -> ExitCode {
    let (file, (model, steps), _) = match load(path, format, |f| {
        crate::motion_steps(f).map(|(m, s, w)| ((m, s), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let text = match format {
        Format::Human => crate::emit::steps::text(&model, &steps, &file),
        Format::Json => crate::emit::steps::json(&model, &steps, &file),
    };
    let write = |w: &mut dyn Write| w.write_all(text.as_bytes());
    let written = match output {
        Some(out) => crate::io::write_atomic_with(out, write).map_err(unwritten),
        None => to_stdout(write),
    };
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(code) => code,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// CSV at 100 Hz, positions only.
    const CSV: Output<'static> = Output {
        rate: 100.0,
        json: false,
        derivatives: false,
        parts: &[],
        report: Format::Human,
    };
    use crate::traj::validate::tests::{jumping, sample4};

    fn status(code: ExitCode) -> String {
        format!("{code:?}")
    }

    /// A refused trajectory (θ1 jumps 1 rad at 0.5 s) leaves no file and no
    /// temporary, and an existing file as it was; exit status 1.
    #[test]
    fn a_refused_trajectory_writes_no_file() {
        let (file, _) = sample4();
        let trajectory = jumping();
        let dir = tempfile::tempdir().expect("a scratch directory");
        for (name, json) in [("out.csv", false), ("out.json", true)] {
            let out = dir.path().join(name);
            let code = write_samples(
                &file,
                &trajectory,
                Some(&out),
                &Output {
                    json,
                    derivatives: true,
                    ..CSV
                },
            )
            .expect_err("refused");
            assert_eq!(status(code), status(ExitCode::from(1)));
            let left: Vec<_> = std::fs::read_dir(dir.path()).expect("listed").collect();
            assert_eq!(left.len(), 0, "{name}: no file, no temporary");
        }
        let out = dir.path().join("old.csv");
        std::fs::write(&out, "the earlier output\n").expect("written");
        let code = write_samples(&file, &trajectory, Some(&out), &CSV).expect_err("refused");
        assert_eq!(status(code), status(ExitCode::from(1)));
        assert_eq!(
            std::fs::read_to_string(&out).expect("kept"),
            "the earlier output\n"
        );
        assert_eq!(std::fs::read_dir(dir.path()).expect("listed").count(), 1);
        // Standard output: refused before the first byte.
        let code = write_samples(&file, &trajectory, None, &CSV).expect_err("refused");
        assert_eq!(status(code), status(ExitCode::from(1)));
    }

    /// A device is written through, so it is validated before: a regular
    /// file, or a name not yet taken, is replaced atomically.
    #[test]
    fn a_device_is_validated_before_it_is_written_to() {
        let dir = tempfile::tempdir().expect("a scratch directory");
        let file = dir.path().join("out.csv");
        assert!(!streamed(&file));
        std::fs::write(&file, "").expect("written");
        assert!(!streamed(&file));
        assert!(!streamed(dir.path()));
        assert!(streamed(Path::new("/dev/null")));
    }

    /// The same trajectory without the jump is written.
    #[test]
    fn a_valid_trajectory_is_written() {
        let (file, trajectory) = sample4();
        let dir = tempfile::tempdir().expect("a scratch directory");
        let out = dir.path().join("out.csv");
        write_samples(
            &file,
            &trajectory,
            Some(&out),
            &Output { rate: 10.0, ..CSV },
        )
        .expect("written");
        let csv = std::fs::read_to_string(&out).expect("written");
        assert_eq!(
            csv.lines().count() as u64,
            1 + trajectory.sample_count(10.0)
        );
    }
}
