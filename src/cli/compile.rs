//! `asmc compile`: the trajectory sampled into CSV or ROS JSON, and the cycle times.

use super::args::Format;
use super::console::{load, report, to_stdout, unwritten};
use crate::diagnostics::{self, SourceFile};
use crate::traj::Trajectory;
use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

pub(super) fn compile(path: &str, output: Option<&Path>, rate: f64, derivatives: bool) -> ExitCode {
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
    let (file, (model, compiled)) = match load(path, Format::Human, |f| {
        crate::compiled(f).map(|(m, c, w)| ((m, c), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let trajectory = &compiled.trajectory;
    // The samples are bounded before any is computed, then streamed.
    let count = match trajectory.samples_within_limit(rate, model.program.head) {
        Ok(count) => count,
        Err(e) => return report(&file, &diagnostics::boxed(vec![*e]), Format::Human),
    };
    if let Err(code) = write_samples(&file, trajectory, output, rate, json, derivatives) {
        return code;
    }
    for line in report_lines(&model, &compiled) {
        say!("{line}");
    }
    say!(
        "{:>12}  {:8.3} s  ({count} samples at {rate} Hz)",
        "cycle",
        trajectory.duration(),
    );
    ExitCode::SUCCESS
}

/// The compile report: each task's time and the nearest the robot came to
/// anything in it (and between what), then each path planned around an
/// obstacle.
fn report_lines(
    model: &crate::sema::Model,
    compiled: &crate::traj::lower::Compiled,
) -> Vec<String> {
    let trajectory = &compiled.trajectory;
    let label = |task: Option<usize>| {
        task.and_then(|t| model.program.tasks.get(t))
            .map_or("home".to_string(), |t| t.label.clone())
    };
    let mut lines: Vec<String> = trajectory
        .task_times()
        .into_iter()
        .map(|(task, seconds)| {
            let nearest = compiled.nearest.iter().find(|n| label(n.task) == task);
            match nearest {
                Some(n) => format!(
                    "{task:>12}  {seconds:8.3} s  clear by {} mm ({} to {})",
                    crate::base::mm(n.distance, 1),
                    n.what,
                    n.other
                ),
                None => format!("{task:>12}  {seconds:8.3} s"),
            }
        })
        .collect();
    for d in &compiled.detours {
        lines.push(format!(
            "{:>12}  `{}` went around `{}` that `{}` met: {} waypoints, {:.3} s instead of {:.3} s",
            "planned",
            trajectory.steps[d.step].label,
            d.hit.other,
            d.hit.what,
            d.waypoints.len(),
            d.duration,
            d.default_duration
        ));
    }
    lines
}

/// Write the samples at `rate` Hz into `output` (standard output when
/// `None`), as ROS JSON or CSV; a sample the validator refuses (E0320–E0325)
/// is reported, and nothing is written.
pub(crate) fn write_samples(
    file: &SourceFile,
    trajectory: &Trajectory,
    output: Option<&Path>,
    rate: f64,
    json: bool,
    derivatives: bool,
) -> Result<(), ExitCode> {
    // Every sample is validated as it is written (E0320–E0325). A file is
    // written atomically, so a refused sample leaves no file; standard output,
    // a device or a FIFO cannot take back what they were given, so for them
    // the samples are first validated alone, in constant memory, and written
    // only if all pass.
    let refuse = |e: &crate::traj::KinError| {
        report(file, &diagnostics::boxed(vec![e.clone()]), Format::Human)
    };
    if output.is_none_or(streamed)
        && let Err(e) = trajectory.validate(rate)
    {
        return Err(refuse(&e));
    }
    let mut samples = trajectory.samples(rate);
    let write = |w: &mut dyn Write| {
        if json {
            crate::emit::trajectory::write_ros(w, &mut samples)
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
            written.map_err(unwritten)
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
    let (file, (model, steps)) = match load(path, Format::Human, |f| {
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
            let code = write_samples(&file, &trajectory, Some(&out), 100.0, json, true)
                .expect_err("refused");
            assert_eq!(status(code), status(ExitCode::from(1)));
            let left: Vec<_> = std::fs::read_dir(dir.path()).expect("listed").collect();
            assert_eq!(left.len(), 0, "{name}: no file, no temporary");
        }
        let out = dir.path().join("old.csv");
        std::fs::write(&out, "the earlier output\n").expect("written");
        let code = write_samples(&file, &trajectory, Some(&out), 100.0, false, false)
            .expect_err("refused");
        assert_eq!(status(code), status(ExitCode::from(1)));
        assert_eq!(
            std::fs::read_to_string(&out).expect("kept"),
            "the earlier output\n"
        );
        assert_eq!(std::fs::read_dir(dir.path()).expect("listed").count(), 1);
        // Standard output: refused before the first byte.
        let code =
            write_samples(&file, &trajectory, None, 100.0, false, false).expect_err("refused");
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
        write_samples(&file, &trajectory, Some(&out), 10.0, false, false).expect("written");
        let csv = std::fs::read_to_string(&out).expect("written");
        assert_eq!(
            csv.lines().count() as u64,
            1 + trajectory.sample_count(10.0)
        );
    }
}
