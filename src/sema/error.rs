//! Semantic diagnostics: names, units, values, the workcell and the task rules
//! (`asmc::E01xx`; warnings `asmc::W01xx`).

use super::units::Dimension;
use crate::syntax::Span;
use miette::Diagnostic;
use thiserror::Error;

#[derive(Clone, Debug, Diagnostic, Error, PartialEq)]
pub enum SemaError {
    // ───────────────────────────── names ─────────────────────────────
    #[error("no {kind} named `{name}`")]
    #[diagnostic(code(asmc::E0101))]
    Undefined {
        kind: &'static str,
        name: String,
        #[label("not defined")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the {kind} `{name}` is defined twice")]
    #[diagnostic(code(asmc::E0102), help("rename one of the two"))]
    Duplicate {
        kind: &'static str,
        name: String,
        #[label("defined again here")]
        span: Span,
        #[label("first defined here")]
        first: Span,
    },

    #[error("`{name}` is a {found}, not a {expected}")]
    #[diagnostic(code(asmc::E0103))]
    WrongKind {
        name: String,
        found: &'static str,
        expected: &'static str,
        #[label("a {found}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the solid expands to {nodes} nodes, more than the {limit} allowed")]
    #[diagnostic(
        code(asmc::E0167),
        help(
            "each use of a named solid counts its whole tree: `S2 = S1 & S1` is twice the size of `S1`; a part of thousands of primitives is too large to check — simplify the shape"
        )
    )]
    SolidTooLarge {
        nodes: u64,
        limit: u64,
        #[label("{nodes} primitives, Booleans and placements with the named solids expanded")]
        span: Span,
    },

    #[error("the solid `{name}` is defined through more than {limit} other solids")]
    #[diagnostic(
        code(asmc::E0168),
        help(
            "each named solid here is defined by the next one; write the shape with fewer names in between"
        )
    )]
    SolidChainTooLong {
        name: String,
        limit: usize,
        #[label("the chain of definitions from here is too long")]
        span: Span,
    },

    #[error("the solid `{name}` is defined in terms of itself")]
    #[diagnostic(
        code(asmc::E0104),
        help("a solid cannot contain itself; the cycle is {cycle}")
    )]
    RecursiveSolid {
        name: String,
        cycle: String,
        #[label("used inside its own definition")]
        span: Span,
    },

    #[error("`{name}` is {what}, and cannot name a constant")]
    #[diagnostic(
        code(asmc::E0105),
        help("the units, the functions and `pi` are the language's own; choose another name")
    )]
    ReservedName {
        name: String,
        what: &'static str,
        #[label("{what}")]
        span: Span,
    },

    #[error("the {kind} `{name}` is defined in terms of itself")]
    #[diagnostic(code(asmc::E0106))]
    Cycle {
        kind: &'static str,
        name: String,
        #[label("used inside its own definition")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the {kind} `{name}` is defined through more than {limit} others")]
    #[diagnostic(
        code(asmc::E0109),
        help("each is defined by the next one; define them with fewer names in between")
    )]
    ChainTooLong {
        kind: &'static str,
        name: String,
        limit: usize,
        #[label("the chain of definitions from here is too long")]
        span: Span,
    },

    #[error("`{part}` is never placed, so it has no frame to write a pose in")]
    #[diagnostic(
        code(asmc::E0107),
        help(
            "a part's frame is its final pose, the `at` of its `place`; place it in the program, or write the pose in a `frame`"
        )
    )]
    NoFinalPose {
        part: String,
        #[label("not placed by the program")]
        span: Span,
    },

    #[error("the insertion direction {direction} is not along an axis")]
    #[diagnostic(
        code(asmc::E0108),
        help(
            "the planner derives the precedences along ±x, ±y and ±z: insert along one of them, in the world or in a frame turned by a quarter turn"
        )
    )]
    NotAnAxis {
        direction: String,
        #[label("not ±x, ±y or ±z in the world")]
        span: Span,
    },

    // ──────────────────────────── arithmetic ─────────────────────────
    #[error("cannot {what} {left} and {right}")]
    #[diagnostic(
        code(asmc::E0114),
        help(
            "both sides must measure the same (a length and a length, an angle and an angle); a bare number takes the other side's unit"
        )
    )]
    MixedDimensions {
        what: String,
        left: String,
        right: String,
        #[label("{left}")]
        left_span: Span,
        #[label("{right}")]
        right_span: Span,
    },

    #[error("this expression measures {found}, which is no value of the language")]
    #[diagnostic(code(asmc::E0115))]
    NotAQuantity {
        found: String,
        #[label("{found}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("{problem}")]
    #[diagnostic(code(asmc::E0116))]
    BadCall {
        problem: String,
        #[label("here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("this expression has no value: {what}")]
    #[diagnostic(code(asmc::E0117), help("change the values it is computed from"))]
    Undefinable {
        what: String,
        #[label("{what}")]
        span: Span,
    },

    // ───────────────────────────── units ─────────────────────────────
    #[error("expected {expected}, found {found}")]
    #[diagnostic(code(asmc::E0110))]
    WrongDimension {
        expected: String,
        found: String,
        #[label("this is {found}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("this number has no unit, and the file declares none for {what}")]
    #[diagnostic(code(asmc::E0111))]
    MissingUnit {
        what: String,
        /// What the number measures: one report per dimension is kept.
        dimension: Dimension,
        /// The number with a unit, for the help: "`40 mm`".
        example: String,
        #[label("which unit?")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`units` declares two units of {what}")]
    #[diagnostic(
        code(asmc::E0112),
        help(
            "declare one unit of length, one of angle and at most one of time, e.g. `units mm deg`"
        )
    )]
    ConflictingUnits {
        what: &'static str,
        #[label("second unit of {what}")]
        span: Span,
        #[label("first")]
        first: Span,
    },

    #[error("`{unit}` cannot be a default unit")]
    #[diagnostic(
        code(asmc::E0113),
        help(
            "`units` takes base units (`mm`, `cm`, `m`, `deg`, `rad`, `s`, `ms`); rates follow from them"
        )
    )]
    RateAsDefault {
        unit: String,
        #[label("a rate")]
        span: Span,
    },

    // ───────────────────────────── values ────────────────────────────
    #[error("{what} must be {bound}, but is {value}")]
    #[diagnostic(code(asmc::E0120))]
    OutOfRange {
        what: String,
        bound: &'static str,
        value: String,
        #[label("{bound}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the range {lo}..{hi} is empty: its low end is not below its high end")]
    #[diagnostic(
        code(asmc::E0121),
        help("write the low end first: `lo..hi` with lo < hi")
    )]
    EmptyRange {
        lo: String,
        hi: String,
        #[label("lo ≥ hi")]
        span: Span,
    },

    #[error("the polygon of a prism {problem}")]
    #[diagnostic(code(asmc::E0122))]
    BadPolygon {
        problem: String,
        #[label("{problem}")]
        span: Span,
        #[help]
        help: String,
    },

    // ──────────────────────────── workcell ───────────────────────────
    #[error("the workcell `{cell}` has no {what}")]
    #[diagnostic(code(asmc::E0130))]
    MissingMember {
        cell: String,
        what: &'static str,
        #[label("needs a {what}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the workcell has a second {what}")]
    #[diagnostic(
        code(asmc::E0131),
        help(
            "a workcell has one table, one robot, one gripper, and at most one `home` and one `clearance`"
        )
    )]
    SecondMember {
        what: &'static str,
        #[label("second {what}")]
        span: Span,
        #[label("first")]
        first: Span,
    },

    #[error("the file has no {what}")]
    #[diagnostic(code(asmc::E0132))]
    MissingItem {
        what: &'static str,
        #[label("expected a `{what}` in this file")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the file has a second {what}")]
    #[diagnostic(
        code(asmc::E0133),
        help(
            "a file holds one workcell and one program; put each other {what} in a file of its own"
        )
    )]
    SecondItem {
        what: &'static str,
        #[label("second {what}")]
        span: Span,
        #[label("first")]
        first: Span,
    },

    // ───────────────────────────── robot ─────────────────────────────
    #[error("{owner} has no {what}")]
    #[diagnostic(code(asmc::E0140))]
    MissingProperty {
        owner: String,
        what: &'static str,
        #[label("needs {wanted}")]
        span: Span,
        wanted: String,
        #[help]
        help: String,
    },

    #[error("{owner} gives `{keyword}` twice")]
    #[diagnostic(code(asmc::E0141), help("give each property once"))]
    RepeatedProperty {
        owner: String,
        keyword: &'static str,
        #[label("again here")]
        span: Span,
        #[label("first here")]
        first: Span,
    },

    #[error("a cylindrical robot {problem}")]
    #[diagnostic(code(asmc::E0142))]
    BadCylindrical {
        problem: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error("{problem}")]
    #[diagnostic(code(asmc::E0170))]
    BadRobot {
        problem: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error("there is no robot `{name}` in the library")]
    #[diagnostic(code(asmc::E0171))]
    UnknownRobot {
        name: String,
        #[label("not a robot kind or a library robot")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("{problem}")]
    #[diagnostic(code(asmc::E0172))]
    BadConfig {
        problem: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error("the URDF {file}: {problem}")]
    #[diagnostic(code(asmc::E0173))]
    BadUrdf {
        file: String,
        problem: String,
        #[label("{label}")]
        span: Span,
        label: String,
        #[help]
        help: String,
    },

    #[error("the mesh {file}: {problem}")]
    #[diagnostic(code(asmc::E0174))]
    BadMesh {
        file: String,
        problem: String,
        #[label("this STL file")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("a {kind} robot has no dimension `{name}`")]
    #[diagnostic(code(asmc::E0143))]
    UnknownRobotParam {
        kind: &'static str,
        name: String,
        #[label("unknown dimension")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`home` gives no value for the joint `{joint}`")]
    #[diagnostic(code(asmc::E0144))]
    HomeIncomplete {
        joint: String,
        #[label("missing `{joint}`")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the {what} of joint `{joint}`, {value}, is outside its range {range}")]
    #[diagnostic(code(asmc::E0145), help("choose a value within the joint's range"))]
    OutsideJointRange {
        what: &'static str,
        joint: String,
        value: String,
        range: String,
        #[label("outside {range}")]
        span: Span,
    },

    #[error("the robot `{robot}` has no joint that can rotate about {axis}")]
    #[diagnostic(code(asmc::E0146))]
    CannotRotate {
        robot: String,
        axis: String,
        #[label("needs a revolute joint about {axis}")]
        span: Span,
        #[help]
        help: String,
    },

    // ───────────────────────────── tasks ─────────────────────────────
    #[error("`{part}` is picked again")]
    #[diagnostic(code(asmc::E0150))]
    PickedTwice {
        part: String,
        #[label("picked again here")]
        span: Span,
        #[label("{earlier}")]
        first: Span,
        earlier: &'static str,
        #[help]
        help: String,
    },

    #[error("`{part}` is picked while the gripper holds `{held}`")]
    #[diagnostic(
        code(asmc::E0151),
        help("place `{held}` first: the gripper holds one part at a time")
    )]
    PickWhileHolding {
        part: String,
        held: String,
        #[label("the gripper is not empty")]
        span: Span,
        #[label("`{held}` picked here")]
        held_at: Span,
    },

    #[error("`{part}` is {verb} but the gripper does not hold it")]
    #[diagnostic(code(asmc::E0152))]
    NotHeld {
        part: String,
        verb: &'static str,
        #[label("not held")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{part}` is placed again")]
    #[diagnostic(code(asmc::E0153), help("each part is placed once, by one task"))]
    PlacedTwice {
        part: String,
        #[label("placed again here")]
        span: Span,
        #[label("first placed here")]
        first: Span,
    },

    #[error("`{part}` is placed on `{support}`, which is not placed yet")]
    #[diagnostic(code(asmc::E0154))]
    SupportNotPlaced {
        part: String,
        support: String,
        #[label("`{support}` is not in the assembly yet")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{part}` is placed on itself")]
    #[diagnostic(code(asmc::E0155), help("name the parts or the table it rests on"))]
    PlacedOnItself {
        part: String,
        #[label("a part cannot rest on itself")]
        span: Span,
    },

    #[error("`{part}` is never placed")]
    #[diagnostic(code(asmc::E0156))]
    NeverPlaced {
        part: String,
        #[label("declared here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the task `{task}` ends with `{part}` still in the gripper")]
    #[diagnostic(
        code(asmc::E0157),
        help("a task picks one part and places it: end the task with `place {part} on …`")
    )]
    TaskEndsHolding {
        task: String,
        part: String,
        #[label("ends here holding `{part}`")]
        span: Span,
        #[label("picked here")]
        picked: Span,
    },

    #[error("`{part}` has no stock pose")]
    #[diagnostic(code(asmc::E0158))]
    NoStock {
        part: String,
        #[label("picked here")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("the task `{task}` has no operations")]
    #[diagnostic(
        code(asmc::E0159),
        help(
            "a task picks a part and places it, e.g. `pick P1` then `place P1 on Table at (x, y, z)`"
        )
    )]
    EmptyTask {
        task: String,
        #[label("empty task")]
        span: Span,
    },

    #[error("the task `{task}` places more than one part")]
    #[diagnostic(
        code(asmc::E0160),
        help(
            "one task places one part (the thesis' linear plan); move this `place` into a task of its own"
        )
    )]
    TaskPlacesTwo {
        task: String,
        #[label("second part placed in the task")]
        span: Span,
        #[label("first")]
        first: Span,
    },

    #[error("`{part}` is {verb} at yaw {placed} but is held at yaw {held}")]
    #[diagnostic(code(asmc::E0162))]
    YawMismatch {
        part: String,
        verb: &'static str,
        placed: String,
        held: String,
        #[label("yaw {placed}")]
        span: Span,
        #[help]
        help: String,
    },

    #[error("`{part}` is placed tilted by {angle}")]
    #[diagnostic(
        code(asmc::E0163),
        help("parts are inserted upright: undo the turns about x and y before placing it")
    )]
    PlacedTilted {
        part: String,
        angle: String,
        #[label("not upright")]
        span: Span,
    },

    #[error("`{part}` has a second stock pose")]
    #[diagnostic(code(asmc::E0164), help("a part waits at one stock pose"))]
    SecondStock {
        part: String,
        #[label("second stock pose")]
        span: Span,
        #[label("first")]
        first: Span,
    },

    #[error("`{support}` is named twice as a support")]
    #[diagnostic(code(asmc::E0165), help("name each support once"))]
    RepeatedSupport {
        support: String,
        #[label("again here")]
        span: Span,
    },

    // ──────────────────────────── warnings ───────────────────────────
    #[error("the solid `{name}` is never used")]
    #[diagnostic(
        code(asmc::W0170),
        severity(Warning),
        help("use it in a part, or remove it")
    )]
    UnusedSolid {
        name: String,
        #[label("declared here")]
        span: Span,
    },

    #[error("`{part}` is {verb} after it was placed")]
    #[diagnostic(
        code(asmc::E0166),
        help("a placed part is part of the assembly; it cannot be picked or moved again")
    )]
    AfterPlaced {
        part: String,
        verb: &'static str,
        #[label("{verb} here")]
        span: Span,
        #[label("placed here")]
        placed: Span,
    },
}
