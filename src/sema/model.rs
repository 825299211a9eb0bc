//! The checked model: what every later phase consumes.
//!
//! All values are in SI units (metres, radians, seconds) and all names are
//! resolved. Parts are numbered in the taught order: `PartId(0)` is the part
//! the first task places (the thesis' P1), and the table is not a part.

use crate::kin::Frame;
use crate::kin::chain::Chain;
use crate::kin::opw::Opw;
use crate::kin::solve::ConfigChoice;
use crate::kin::ur::Ur;
use crate::syntax::Span;
use std::sync::Arc;

/// A part's index in the taught order: `PartId(0)` is the thesis' P1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PartId(pub usize);

/// A checked program with its workcell and parts.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Parts in the taught order (the order the program places them).
    pub parts: Vec<Part>,
    pub table: Table,
    pub robot: Robot,
    pub gripper: Gripper,
    pub program: Program,
    /// The distance kept between everything in free motion, m (the cell's
    /// `clearance`; 0 when none is given).
    pub clearance: f64,
}

impl Model {
    pub fn part(&self, id: PartId) -> &Part {
        &self.parts[id.0]
    }

    /// The part of that name, if any.
    pub fn part_named(&self, name: &str) -> Option<PartId> {
        self.parts.iter().position(|p| p.name == name).map(PartId)
    }
}

/// A part to assemble.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    pub name: String,
    /// The shape in the part's own frame, named solids expanded.
    pub solid: Solid,
    /// Where the part waits to be picked: every part has one (a part without
    /// a `stock` line is E0158 and there is no model).
    pub stock: Pose,
    pub span: Span,
    /// The stock line's pose in the source (`at (…)`), for the stock checks.
    pub stock_span: Span,
}

/// A CSG solid with every length in metres and every angle in radians.
///
/// Operands are shared: every use of a named solid points at the one tree
/// resolved for it, so the model is a DAG (`S2 = S1 & S1` holds `S1` once) and
/// the geometry builds each shared operand once (`geom::build::form`).
#[derive(Clone, Debug, PartialEq)]
pub enum Solid {
    /// `[0, x] × [0, y] × [0, z]`.
    Box {
        size: [f64; 3],
    },
    /// A disc of radius `radius` about the z axis, `z ∈ [0, height]`.
    Cylinder {
        radius: f64,
        height: f64,
    },
    /// The polygon (counter-clockwise) extruded over `z ∈ [0, height]`.
    Prism {
        polygon: Vec<[f64; 2]>,
        height: f64,
    },
    Boolean {
        op: crate::base::BoolOp,
        lhs: Arc<Solid>,
        rhs: Arc<Solid>,
    },
    Translate {
        solid: Arc<Solid>,
        offset: [f64; 3],
    },
    Rotate {
        solid: Arc<Solid>,
        axis: Axis,
        angle: f64,
    },
    /// A solid read from an STL file (`mesh("…")`).
    Mesh(Arc<MeshSolid>),
}

/// A mesh part's triangles as read, and what the geometry needs to check
/// them and to say where.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshSolid {
    /// The file as written.
    pub file: String,
    /// The triangles as read (three corners each, not yet shared).
    pub mesh: crate::geom::mesh::Mesh,
    /// Metres per unit of the file's coordinates.
    pub scale: f64,
    /// The `mesh(…)` call.
    pub span: crate::syntax::Span,
}

/// A coordinate axis with a sense.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Axis {
    pub dim: crate::base::Dim,
    pub negative: bool,
}

impl Axis {
    pub const NEG_Z: Axis = Axis {
        dim: crate::base::Dim::Z,
        negative: true,
    };

    /// The unit vector along the axis.
    pub fn vector(self) -> [f64; 3] {
        let mut v = [0.0; 3];
        v[self.dim.index()] = if self.negative { -1.0 } else { 1.0 };
        v
    }
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.negative {
            f.write_str("-")?;
        }
        f.write_str(self.dim.name())
    }
}

/// A position (metres) and a turn about z (radians): a rigid motion that
/// turns about the vertical, then moves. The one place a pose is applied.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub position: [f64; 3],
    pub yaw: f64,
}

impl Pose {
    /// The pose that turns by `yaw` only.
    pub fn turn(yaw: f64) -> Pose {
        Pose {
            position: [0.0; 3],
            yaw,
        }
    }

    /// A point of the pose's own frame (x, y), in the frame it is given in.
    pub fn apply_xy(&self, p: [f64; 2]) -> [f64; 2] {
        let (s, c) = self.yaw.sin_cos();
        [
            self.position[0] + (c * p[0] - s * p[1]),
            self.position[1] + (s * p[0] + c * p[1]),
        ]
    }

    /// A point of the pose's own frame, in the frame it is given in.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let [x, y] = self.apply_xy([p[0], p[1]]);
        [x, y, self.position[2] + p[2]]
    }

    /// The pose at yaw `yaw` that takes the point `local` of its frame to
    /// `world`: where a part held at `local` is when the holder is at `world`.
    pub fn holding(local: [f64; 3], world: [f64; 3], yaw: f64) -> Pose {
        let turned = Pose::turn(yaw).apply(local);
        Pose {
            position: [0, 1, 2].map(|k| world[k] - turned[k]),
            yaw,
        }
    }
}

/// The stable workstation P0.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub name: String,
    /// In world coordinates.
    pub solid: Solid,
    pub span: Span,
}

/// The robot arm.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    pub name: String,
    /// How its inverse kinematics is solved.
    pub kind: RobotKind,
    /// Where the robot's base frame sits in the world.
    pub base: Pose,
    /// Joints from the base outwards: names and limits.
    pub joints: Vec<Joint>,
    /// The geometry: a joint's frame and axis each, and the flange.
    pub chain: Chain,
    /// The tool frame (TCP) in the flange frame: the grasp point, z along
    /// the gripper's approach.
    pub tool: Frame,
    /// The joint values the program starts and ends at, one per joint.
    pub home: Vec<f64>,
    /// The arm configuration every solution keeps to, if one is chosen.
    pub config: Option<ConfigChoice>,
    /// The links' geometry from a URDF (for drawing and collision checks).
    pub meshes: Vec<crate::kin::urdf::LinkMesh>,
    /// The radius of each link drawn and checked as a bar (the base's, then
    /// one per joint: the link it moves), where the maker's drawings give
    /// them; empty for a radius from the arm's length.
    pub link_radii: Vec<f64>,
    /// The name of its base frame, as the controller's messages give it:
    /// the URDF's root link, else `base_link` (the ROS-Industrial name).
    pub base_frame: String,
    pub span: Span,
}

impl Robot {
    /// The radius of link `k` as a bar (0 the base's, `k` the link joint
    /// `k − 1` moves): the maker's where given, else 4 % of the arm's
    /// length (base to tool point, joint origin to joint origin), at least
    /// 10 mm.
    pub fn link_radius(&self, k: usize) -> f64 {
        self.link_radii
            .get(k)
            .copied()
            .unwrap_or_else(|| self.default_link_radius())
    }

    /// 4 % of the arm's length, at least 10 mm: the bars' radius where the
    /// robot gives none.
    pub fn default_link_radius(&self) -> f64 {
        let chain = &self.chain;
        let length: f64 = chain
            .links
            .iter()
            .map(|l| l.origin.translation.vector.norm())
            .sum::<f64>()
            + chain.flange.translation.vector.norm()
            + self.tool.translation.vector.norm();
        (0.04 * length).max(0.01)
    }
}

/// How a robot's inverse kinematics is solved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RobotKind {
    /// The thesis robot: T = Trans(0,0,d1) Rot(z,θ1) Trans(a2,0,0) Trans(0,0,−d3),
    /// joints θ1, a2, d3 and an optional wrist roll about z; in closed form.
    Cylindrical { d1: f64 },
    /// Any chain: numerically.
    Chain,
    /// The Universal Robots family, in closed form.
    Ur(Ur),
    /// A 6-axis arm with an ortho-parallel base and a spherical wrist, in closed form.
    Opw(Opw),
}

/// A joint and its limits (SI: rad or m, per second).
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    pub range: (f64, f64),
    pub vmax: f64,
    pub amax: f64,
    pub jmax: Option<f64>,
    pub span: Span,
}

pub use crate::base::JointKind;

impl Joint {
    /// The joint's range as a user would write it: `-170..170 deg`, `0..600 mm`.
    pub fn range_text(&self) -> String {
        use crate::base::number;
        match self.kind {
            JointKind::Revolute => format!(
                "{}..{} deg",
                number((self.range.0.to_degrees() * 1e6).round() / 1e6),
                number((self.range.1.to_degrees() * 1e6).round() / 1e6)
            ),
            JointKind::Prismatic => format!(
                "{}..{} mm",
                number((self.range.0 * 1e6).round() / 1e3),
                number((self.range.1 * 1e6).round() / 1e3)
            ),
        }
    }

    /// The SI unit of the joint's position, for headers and messages.
    pub fn unit(&self) -> &'static str {
        match self.kind {
            JointKind::Revolute => "rad",
            JointKind::Prismatic => "m",
        }
    }
}

/// The end effector.
#[derive(Clone, Debug, PartialEq)]
pub struct Gripper {
    pub name: String,
    /// Jaw travel, metres.
    pub opening: (f64, f64),
    /// Time to close or open, seconds.
    pub actuation: f64,
    /// Its shape, for the collision checks.
    pub shape: GripperShape,
    pub span: Span,
}

/// A parallel gripper's shape in the tool frame (whose z points from the
/// gripper to the part): a body, and two fingers under it that close on the
/// part's narrower side. The fingertips reach `reach` below the grasp point
/// (at most half the part's height), so the body's underside is
/// `finger[2] − reach` above it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GripperShape {
    /// Width (along the jaws), depth and height of the body, m.
    pub body: [f64; 3],
    /// Thickness (along the jaws), width and length of a finger, m.
    pub finger: [f64; 3],
    /// How far the fingertips reach below the grasp point, m.
    pub reach: f64,
    /// Whether the body's width is fitted to the parts (no `body` given):
    /// as wide as the jaws open for the widest part grasped, and the fingers.
    pub fitted: bool,
}

impl GripperShape {
    /// The shape of a gripper that opens to `opening` when none is given:
    /// 5 mm fingers 20 mm wide and 30 mm long reaching 5 mm down, on a body
    /// 40 mm deep and high as wide as the open jaws (fitted to the parts
    /// when they are known: [`GripperShape::fitted_to`]).
    pub fn default_for(opening: f64) -> GripperShape {
        let finger = [0.005, 0.02, 0.03];
        GripperShape {
            body: [opening + 2.0 * finger[0], 0.04, 0.04],
            finger,
            reach: 0.005,
            fitted: true,
        }
    }

    /// The shape with a fitted body as wide as the jaws open (`gap`) for
    /// the widest part grasped, at most `opening`, and both fingers.
    pub fn fitted_to(&self, gap: f64, opening: f64) -> GripperShape {
        let mut g = *self;
        if g.fitted {
            g.body[0] = gap.min(opening) + 2.0 * g.finger[0];
        }
        g
    }

    /// How far the gripper rises above the grasp point, m.
    pub fn height(&self) -> f64 {
        self.finger[2] - self.reach + self.body[2]
    }
}

/// The taught program.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    pub name: String,
    pub cell: String,
    /// The radius every `move` rounds its via points within (m), unless it
    /// gives its own; 0 when the header gives none.
    pub blend: f64,
    /// One task per part, in the taught order: `tasks[i]` places `PartId(i)`.
    pub tasks: Vec<Task>,
    pub span: Span,
    /// `NAME on CELL`: where a diagnostic about the whole program points.
    pub head: Span,
}

/// An assembly task (AT): the operations that pick and place one part.
#[derive(Clone, Debug, PartialEq)]
pub struct Task {
    pub label: String,
    pub description: Option<String>,
    /// The part this task places.
    pub part: PartId,
    /// Where and how it places it: the task's one [`OpKind::Place`].
    pub placement: Placement,
    pub ops: Vec<Op>,
    pub span: Span,
}

/// The placement of a task's part.
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// What the part rests on.
    pub supports: Vec<Support>,
    /// Its final pose.
    pub at: Pose,
    /// The direction it is inserted along.
    pub along: Axis,
    /// The last stretch slowly, with compliance.
    pub compliance: bool,
    /// How far from the goal the straight insertion starts, m (`from`);
    /// `None`: from the travel height above it, or 50 mm beside it for a side
    /// insertion.
    pub from: Option<f64>,
    /// How far the empty gripper backs straight off, m (`depart`); `None`:
    /// up to the travel height.
    pub depart: Option<f64>,
    /// The `place` operation.
    pub span: Span,
}

/// An elementary robot task operation (ERATO).
#[derive(Clone, Debug, PartialEq)]
pub struct Op {
    pub kind: OpKind,
    /// The fraction of the robot's limits its motions keep to (`speed`), in
    /// (0, 1]; 1 when none is written.
    pub speed: f64,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum OpKind {
    /// `approach`, `depart`: the straight stretches down to the grasp and up
    /// from it, m; `None`: from and to the travel height.
    Pick {
        approach: Option<f64>,
        depart: Option<f64>,
    },
    Move {
        via: Vec<[f64; 3]>,
        to: Pose,
        linear: bool,
        /// Its own `blend` radius, m (the program's when `None`).
        blend: Option<f64>,
    },
    Rotate {
        angle: f64,
        axis: Axis,
    },
    /// The task's placement, in [`Task::placement`].
    Place,
}

/// What a placed part rests on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Support {
    Table,
    Part(PartId),
}
