//! Kinematic diagnostics (`asmc::E03xx`, warnings `asmc::W03xx`).

use crate::syntax::Span;
use miette::Diagnostic;
use thiserror::Error;

#[derive(Clone, Debug, Diagnostic, Error, PartialEq)]
pub enum KinError {
    #[error("the robot cannot reach the pose of `{step}`: {why}")]
    #[diagnostic(
        code(asmc::E0301),
        help(
            "move the pose into the robot's workspace, or the robot base with `robot … at (x, y, z)`"
        )
    )]
    Unreachable {
        step: String,
        why: String,
        #[label("unreachable")]
        span: Span,
    },

    #[error("`{step}` needs joint `{joint}` at {value}, outside its range {range}")]
    #[diagnostic(code(asmc::E0302))]
    OutOfRange {
        step: String,
        joint: String,
        value: String,
        range: String,
        #[label("`{joint}` = {value}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{step}` passes near a singularity: joint `{joint}` is at {value}")]
    #[diagnostic(
        code(asmc::W0303),
        severity(Warning),
        help(
            "near the robot's axis (a2 → 0) a small move of the tool needs a large turn of the base; keep poses farther from the axis"
        )
    )]
    NearSingularity {
        step: String,
        joint: String,
        value: String,
        #[label("close to the axis")]
        span: Span,
    },

    #[error("the collision mesh of link `{link}` is not checked: {why}")]
    #[diagnostic(
        code(asmc::W0313),
        severity(Warning),
        help(
            "the link is checked as a bar from its joint to the next; convert the mesh to a readable STL (e.g. with meshlab or blender) to check its real shape"
        )
    )]
    MeshNotChecked {
        link: String,
        why: String,
        #[label("the robot whose link it is")]
        span: Span,
    },

    #[error("`{what}` hits `{other}` during `{step}`")]
    #[diagnostic(code(asmc::E0304))]
    Collision {
        what: String,
        other: String,
        step: String,
        #[label("`{what}` meets `{other}` {at}")]
        span: Span,
        at: String,
        #[help]
        help: String,
        /// The collision as data, for tools (`asmc resequence` drops the move it names).
        hit: super::collide::Collision,
    },

    #[error(
        "`{step}` needs the gripper at yaw {needed}, but without a wrist roll it arrives at yaw {reached}"
    )]
    #[diagnostic(
        code(asmc::E0305),
        help(
            "without a wrist roll the gripper turns with the arm; add a fourth joint `joint roll revolute z …`, or give the poses the yaw the arm gives them"
        )
    )]
    NoWristRoll {
        step: String,
        needed: String,
        reached: String,
        #[label("the arm turns the part on the way")]
        span: Span,
    },

    #[error(
        "the gripper cannot grasp `{part}`: it is {width} mm wide, the gripper opens {opening} mm"
    )]
    #[diagnostic(
        code(asmc::E0306),
        help(
            "use a gripper with a wider `opening`, or turn the part in its stock pose so that its narrow side faces the jaws"
        )
    )]
    TooWide {
        part: String,
        width: String,
        opening: String,
        #[label("picked here")]
        span: Span,
    },

    #[error(
        "`rotate {part} … about {axis}` tilts the part, and the compiler carries parts upright"
    )]
    #[diagnostic(
        code(asmc::E0308),
        help(
            "only turns about z are compiled; turn the part in its stock pose, or model it in the orientation it is assembled in"
        )
    )]
    Tilt {
        part: String,
        axis: String,
        #[label("about {axis}")]
        span: Span,
    },

    #[error("a top-down gripper cannot insert `{part}` upwards (along +z)")]
    #[diagnostic(
        code(asmc::E0307),
        help("insert along -z (the default), or along ±x or ±y")
    )]
    FromBelow {
        part: String,
        #[label("along +z")]
        span: Span,
    },

    #[error("the cycle passes {limit} at `{step}`")]
    #[diagnostic(
        code(asmc::E0309),
        help(
            "the joints' `vmax` and `amax` (or the gripper's `actuation`) make the motion this slow; a compiled cycle is limited to 24 h"
        )
    )]
    CycleTooLong {
        step: String,
        limit: &'static str,
        #[label("the cycle is {elapsed} long after this operation")]
        span: Span,
        elapsed: String,
    },

    #[error("sampling the {cycle} cycle at {rate} Hz gives {samples} samples, more than {limit}")]
    #[diagnostic(
        code(asmc::E0310),
        help(
            "lower the sampling rate with `--rate HZ`: a trajectory file holds at most {limit} samples"
        )
    )]
    TooManySamples {
        cycle: String,
        rate: String,
        samples: u64,
        limit: u64,
        #[label("this program's cycle")]
        span: Span,
    },

    #[error("the straight line of `{step}` passes through the {which} singularity {at}")]
    #[diagnostic(code(asmc::E0311))]
    Singular {
        step: String,
        which: String,
        at: String,
        #[label("a straight line through a singular configuration")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the straight line of `{step}` cannot keep the arm's configuration {at}")]
    #[diagnostic(code(asmc::E0312))]
    BranchJump {
        step: String,
        at: String,
        joint: String,
        #[label("joint `{joint}` would jump")]
        span: Span,
        #[help]
        help: String,
    },

    #[error(
        "the trajectory gives joint `{joint}` a {quantity} of {value} at t = {time} (`{step}`)"
    )]
    #[diagnostic(
        code(asmc::E0320),
        help(
            "a sample that is not a number cannot be sent to a robot, and no trajectory is written; this is a fault of the compiler: please report it with this program"
        )
    )]
    SampleNotFinite {
        joint: String,
        quantity: &'static str,
        value: String,
        time: String,
        step: String,
        #[label("sampled at t = {time}")]
        span: Span,
    },

    #[error("joint `{joint}` is at {value} at t = {time} (`{step}`), outside its range {range}")]
    #[diagnostic(
        code(asmc::E0321),
        help(
            "each step's end is inside the range (E0302), but the motion between them leaves it, and no trajectory is written; add a `via` point that keeps the joint inside"
        )
    )]
    SampleOutOfRange {
        joint: String,
        value: String,
        range: String,
        time: String,
        step: String,
        #[label("sampled at t = {time}")]
        span: Span,
    },

    #[error(
        "joint `{joint}` moves {value} in one sample ({interval}) at t = {time} (`{step}`), more than its vmax {vmax} allows ({limit})"
    )]
    #[diagnostic(
        code(asmc::E0322),
        help(
            "a jump between two samples is a switch between inverse-kinematics solutions (an elbow or a wrist flipping), and no trajectory is written; move the poses away from where the arm changes configuration, or add `via` points"
        )
    )]
    SampleJump {
        joint: String,
        value: String,
        interval: String,
        limit: String,
        vmax: String,
        time: String,
        step: String,
        #[label("sampled at t = {time}")]
        span: Span,
    },

    #[error("joint `{joint}` moves at {value} at t = {time} (`{step}`), above its vmax {limit}")]
    #[diagnostic(
        code(asmc::E0323),
        help(
            "the motion of this step is timed too fast for the joint, and no trajectory is written; this is a fault of the compiler: please report it with this program"
        )
    )]
    SampleVelocity {
        joint: String,
        value: String,
        limit: String,
        time: String,
        step: String,
        #[label("sampled at t = {time}")]
        span: Span,
    },

    #[error(
        "joint `{joint}` accelerates at {value} ({how}) at t = {time} (`{step}`), above its amax {limit}"
    )]
    #[diagnostic(
        code(asmc::E0324),
        help(
            "the motion of this step is timed too fast for the joint, and no trajectory is written; on a `linear` leg the arm's geometry bends the path in joint space: drop `linear`, or move the line away from the robot's axis"
        )
    )]
    SampleAcceleration {
        joint: String,
        value: String,
        how: &'static str,
        limit: String,
        time: String,
        step: String,
        #[label("sampled at t = {time}")]
        span: Span,
    },

    #[error(
        "joint `{joint}` changes its acceleration at {value} (mean over the three sample intervals before it) at t = {time} (`{step}`), above its jmax {limit}"
    )]
    #[diagnostic(
        code(asmc::E0325),
        help(
            "the motion of this step is timed too fast for the joint's jerk, and no trajectory is written; on a `linear` leg the jerk bound is first order only (docs/compiling.md, section 9): drop `linear`, or lower the joints' limits"
        )
    )]
    SampleJerk {
        joint: String,
        value: String,
        limit: String,
        time: String,
        step: String,
        #[label("sampled at t = {time}")]
        span: Span,
    },
}
