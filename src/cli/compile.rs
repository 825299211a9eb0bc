//! `asmc compile`: the trajectory sampled into CSV or ROS JSON, and the cycle times.

use super::args::Format;
use super::console::{load, report, to_stdout, unwritten};
use crate::diagnostics;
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
    let (file, (model, trajectory)) = match load(path, Format::Human, |f| {
        crate::compile(f).map(|(m, t, w)| ((m, t), w))
    }) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    // The samples are bounded before any is computed, then streamed.
    let count = match trajectory.samples_within_limit(rate, model.program.head) {
        Ok(count) => count,
        Err(e) => return report(&file, &diagnostics::boxed(vec![*e]), Format::Human),
    };
    let write = |w: &mut dyn Write| {
        let samples = trajectory.samples(rate);
        if json {
            crate::emit::trajectory::write_ros(w, &trajectory, samples)
        } else {
            crate::emit::trajectory::write_csv(w, &trajectory, samples, derivatives)
        }
    };
    match output {
        Some(out) => {
            if let Err(e) = crate::io::write_atomic_with(out, write) {
                return unwritten(e);
            }
        }
        None => {
            if let Err(code) = to_stdout(write) {
                return code;
            }
        }
    }
    for (task, seconds) in trajectory.task_times() {
        say!("{task:>12}  {seconds:8.3} s");
    }
    say!(
        "{:>12}  {:8.3} s  ({count} samples at {rate} Hz)",
        "cycle",
        trajectory.duration(),
    );
    ExitCode::SUCCESS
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
