//! The motion steps of a program (`asmc compile --emit steps`), as text for a
//! reader and as JSON for tools: what the robot will do, before any joint.

use crate::base::{self, number};
use crate::diagnostics::SourceFile;
use crate::kin::ToolPose;
use crate::sema::model::Model;
use crate::traj::steps::{GripperEvent, PathKind, Step};
use serde::Serialize;
use std::fmt::Write;

/// A length in metres as millimetres, to the micrometre.
fn mm(metres: f64) -> String {
    base::mm(metres, 3)
}

fn path_text(step: &Step) -> String {
    if step.blend > 0.0 {
        return format!("joint, blend {} mm", mm(step.blend));
    }
    match step.path {
        PathKind::Joint => "joint".into(),
        PathKind::Linear { scale: 1.0 } => "line".into(),
        PathKind::Linear { scale } => format!("line ×{}", number(scale)),
        PathKind::Dwell { seconds } => format!("dwell {} s", number(seconds)),
        PathKind::Home => "joint, home".into(),
    }
}

/// Where a step takes the tool: its grasp point and yaw.
fn target_text(step: &Step) -> String {
    let at = if matches!(step.path, PathKind::Dwell { .. }) {
        "at"
    } else {
        "to"
    };
    match ToolPose::of_frame(&step.target) {
        Some(t) => format!(
            "{at} ({}) mm, yaw {}",
            t.position.map(mm).join(", "),
            base::deg(t.yaw, 3)
        ),
        None => format!("{at} a tilted pose"),
    }
}

/// `text` padded with spaces to `width` characters.
fn pad(text: &str, width: usize) -> String {
    format!(
        "{text}{}",
        " ".repeat(width.saturating_sub(text.chars().count()))
    )
}

/// The steps as a table: one line a step, grouped by task, each with the
/// source line of its operation, its path, the tool's target (grasp point
/// and yaw), and the part carried or the gripper's event.
pub fn text(model: &Model, steps: &[Step], source: &SourceFile) -> String {
    let mut out = String::new();
    writeln!(
        out,
        "{} on {}: {} motion steps",
        model.program.name,
        model.program.cell,
        steps.len()
    )
    .ok();
    let targets: Vec<String> = steps.iter().map(target_text).collect();
    let label_width = steps.iter().map(|s| s.label.len()).max().unwrap_or(0);
    let path_width = steps
        .iter()
        .map(|s| path_text(s).chars().count())
        .max()
        .unwrap_or(0);
    let target_width = targets.iter().map(|t| t.chars().count()).max().unwrap_or(0);
    let index_width = steps.len().to_string().len();
    let mut task = None;
    for (i, (step, target)) in steps.iter().zip(&targets).enumerate() {
        if i == 0 || step.task != task {
            task = step.task;
            let heading = match step.task {
                Some(t) => {
                    let placed = &model.part(model.program.tasks[t].part).name;
                    format!("{} (places {placed})", step.task_label)
                }
                None => step.task_label.clone(),
            };
            writeln!(out, "\n{heading}").ok();
        }
        let (line, _) = source.line_column(step.span.start as usize);
        let what = match (step.gripper, step.carried) {
            (Some(GripperEvent::Close(p)), _) => format!("closes on {}", model.part(p).name),
            (Some(GripperEvent::Open(p)), _) => format!("lets go of {}", model.part(p).name),
            (None, Some(p)) => format!("carrying {}", model.part(p).name),
            (None, None) => String::new(),
        };
        let path = path_text(step);
        let row = format!(
            "{:>index_width$}  line {line:<4} {:<label_width$}  {}  {}  {what}",
            i + 1,
            step.label,
            pad(&path, path_width),
            pad(target, target_width),
        );
        writeln!(out, "  {}", row.trim_end()).ok();
    }
    out
}

#[derive(Serialize)]
struct JsonSteps<'a> {
    program: &'a str,
    cell: &'a str,
    steps: Vec<JsonStep<'a>>,
}

#[derive(Serialize)]
struct JsonStep<'a> {
    /// The task's label (`home` for the return home) and its index.
    task: &'a str,
    task_index: Option<usize>,
    /// The operation's index in its task.
    operation: Option<usize>,
    /// The operation's source line and column (1-based).
    line: usize,
    column: usize,
    kind: &'static str,
    label: &'a str,
    path: JsonPath,
    target: JsonPose,
    carried: Option<&'a str>,
    gripper: Option<JsonGripper<'a>>,
    /// The radius the tool rounds the step's end within, m (a via point's
    /// `blend`; absent where it stops there).
    #[serde(skip_serializing_if = "Option::is_none")]
    blend: Option<f64>,
}

#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
enum JsonPath {
    Joint,
    Linear { scale: f64 },
    Dwell { seconds: f64 },
    Home,
}

/// The tool frame: position in metres, orientation as a unit quaternion
/// `[x, y, z, w]`, and the yaw about the vertical in radians where upright.
#[derive(Serialize)]
struct JsonPose {
    position: [f64; 3],
    quaternion: [f64; 4],
    yaw: Option<f64>,
}

#[derive(Serialize)]
struct JsonGripper<'a> {
    event: &'static str,
    part: &'a str,
}

/// The steps as JSON (see the text form, [`text`]), with a newline.
pub fn json(model: &Model, steps: &[Step], source: &SourceFile) -> String {
    let steps = steps
        .iter()
        .map(|s| {
            let (line, column) = source.line_column(s.span.start as usize);
            let q = nalgebra::UnitQuaternion::from_rotation_matrix(&s.target.rotation);
            let t = s.target.translation.vector;
            JsonStep {
                task: &s.task_label,
                task_index: s.task,
                operation: s.op,
                line,
                column,
                kind: s.kind.name(),
                label: &s.label,
                path: match s.path {
                    PathKind::Joint => JsonPath::Joint,
                    PathKind::Linear { scale } => JsonPath::Linear { scale },
                    PathKind::Dwell { seconds } => JsonPath::Dwell { seconds },
                    PathKind::Home => JsonPath::Home,
                },
                target: JsonPose {
                    position: [t[0], t[1], t[2]],
                    quaternion: [q.i, q.j, q.k, q.w],
                    yaw: ToolPose::of_frame(&s.target).map(|p| p.yaw),
                },
                carried: s.carried.map(|p| model.part(p).name.as_str()),
                gripper: s.gripper.map(|g| match g {
                    GripperEvent::Close(p) => JsonGripper {
                        event: "close",
                        part: &model.part(p).name,
                    },
                    GripperEvent::Open(p) => JsonGripper {
                        event: "open",
                        part: &model.part(p).name,
                    },
                }),
                blend: (s.blend > 0.0).then_some(s.blend),
            }
        })
        .collect();
    let document = JsonSteps {
        program: &model.program.name,
        cell: &model.program.cell,
        steps,
    };
    let mut text = serde_json::to_string_pretty(&document).unwrap_or_default();
    text.push('\n');
    text
}
