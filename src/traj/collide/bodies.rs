//! What moves with the robot, as parry shapes: its links, its gripper and
//! the part it carries; where each is at joint values `q`; and how far any of
//! its points can move for a joint step (the bound the continuous check
//! advances by).
//!
//! A link is its URDF collision geometry where it has some (boxes,
//! cylinders, spheres, capsules, STL meshes as their convex hulls), else a
//! bar: a capsule from its joint's origin to the next joint's, plus, where
//! the next joint slides, a capsule along the slide (the thesis robot's arm
//! and quill, a SCARA's quill). The bars' radii are the maker's where the
//! library gives them, else 4 % of the arm's length (at least 10 mm).

use super::shapes::{cuboid, iso};
use crate::base::JointKind;
use crate::geom::stl;
use crate::kin::urdf::{Geometry, LinkMesh, Role};
use crate::kin::{self, Frame};
use crate::sema::model::{GripperShape, Robot};
use nalgebra::{Point3, Vector3};
use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Isometry, Point};
use parry3d_f64::shape::{Capsule, ConvexPolyhedron, SharedShape};

/// The frame a body rides on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mount {
    /// The robot's base.
    Base,
    /// The frame after joint `i`'s motion.
    Joint(usize),
    /// The flange.
    Flange,
    /// The tool frame (TCP).
    Tool,
}

/// A body's form.
#[derive(Clone)]
pub enum Form {
    /// A shape fixed in its mount's frame at `local`.
    Rigid {
        mount: Mount,
        local: Isometry<f64>,
        shape: SharedShape,
        /// Its convex hull, where it is not convex itself.
        hull: Option<SharedShape>,
    },
    /// A capsule between a point of one mount's frame and a point of
    /// another's: a link whose length a sliding joint changes.
    Bar {
        from: (Mount, Vector3<f64>),
        to: (Mount, Vector3<f64>),
        radius: f64,
    },
}

/// One body of the robot.
#[derive(Clone)]
pub struct Body {
    pub name: String,
    pub form: Form,
    /// How far a point of the body moves at most per unit of each joint's
    /// motion (m/rad for a revolute joint, 1 for a sliding one): it moves at
    /// most `Σ reach[j] · |Δq_j|` for any path of total variation `|Δq_j|`.
    pub reach: Vec<f64>,
    /// The link it belongs to, counted from the base (0); bodies of the same
    /// or of consecutive links (counting only links that have bodies) may
    /// touch.
    pub link: usize,
    /// Whether it is a slide: a bar along a sliding joint.
    pub slide: bool,
}

/// Every mount's frame in the world at some joint values.
pub struct Frames {
    base: Frame,
    joints: Vec<Frame>,
    flange: Frame,
    tool: Frame,
}

impl Frames {
    pub fn new(robot: &Robot, q: &[f64]) -> Frames {
        let base = kin::base_frame(robot);
        let mut joints: Vec<Frame> = robot
            .chain
            .frames(q)
            .into_iter()
            .map(|f| base * f)
            .collect();
        let flange = joints.pop().unwrap_or(base);
        // The gripper hangs along the tool's z, down into the part. A tool
        // frame whose z looks up (a chain without a `tool`, its flange
        // looking up, that the solver holds to position and yaw) is turned
        // half a turn about its x, as the targets are.
        let mut tool = flange * robot.tool;
        if (tool.rotation * Vector3::z()).z > 0.0 {
            tool *= Frame::from_parts(
                nalgebra::Translation3::identity(),
                nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI),
            );
        }
        Frames {
            base,
            tool,
            joints,
            flange,
        }
    }

    pub fn get(&self, mount: Mount) -> &Frame {
        match mount {
            Mount::Base => &self.base,
            Mount::Joint(i) => self.joints.get(i).unwrap_or(&self.flange),
            Mount::Flange => &self.flange,
            Mount::Tool => &self.tool,
        }
    }
}

/// A body where it is: a shape and its pose in the world, its hull where
/// it is not convex, its box.
pub struct Placed {
    pub pose: Isometry<f64>,
    pub shape: SharedShape,
    pub hull: Option<SharedShape>,
    pub aabb: Aabb,
}

impl Placed {
    pub fn new(pose: Isometry<f64>, shape: SharedShape, hull: Option<SharedShape>) -> Placed {
        Placed {
            aabb: shape.compute_aabb(&pose),
            pose,
            shape,
            hull,
        }
    }
}

impl Body {
    /// The body at `frames`.
    pub fn placed(&self, frames: &Frames) -> Placed {
        match &self.form {
            Form::Rigid {
                mount,
                local,
                shape,
                hull,
            } => Placed::new(iso(frames.get(*mount)) * local, shape.clone(), hull.clone()),
            Form::Bar { from, to, radius } => {
                let a = frames.get(from.0) * Point3::from(from.1);
                let b = frames.get(to.0) * Point3::from(to.1);
                Placed::new(
                    Isometry::identity(),
                    SharedShape::new(Capsule::new(a, b, *radius)),
                    None,
                )
            }
        }
    }

    /// A bound on the speed of any of its points when joint `j` moves at
    /// most at `speeds[j]`.
    pub fn speed(&self, speeds: &[f64]) -> f64 {
        self.reach.iter().zip(speeds).map(|(r, v)| r * v).sum()
    }
}

/// The distance bound from each joint's axis to a point at `offset` from
/// the origin of `mount`'s frame: the lengths of the links between them,
/// each sliding joint's longest extension, and the offset, added up (the
/// triangle inequality at every joint value).
pub fn reach(robot: &Robot, mount: Mount, offset: f64) -> Vec<f64> {
    let links = &robot.chain.links;
    let n = links.len();
    let last = match mount {
        Mount::Base => return vec![0.0; n],
        Mount::Joint(i) => i.min(n.saturating_sub(1)),
        Mount::Flange | Mount::Tool => n.saturating_sub(1),
    };
    let extension = |k: usize| match links[k].kind {
        JointKind::Revolute => 0.0,
        JointKind::Prismatic => robot.joints.get(k).map_or(0.0, |j| {
            (j.range.0 + links[k].zero)
                .abs()
                .max((j.range.1 + links[k].zero).abs())
        }),
    };
    let mut tail = offset
        + match mount {
            Mount::Base | Mount::Joint(_) => 0.0,
            Mount::Flange => robot.chain.flange.translation.vector.norm(),
            Mount::Tool => {
                robot.chain.flange.translation.vector.norm() + robot.tool.translation.vector.norm()
            }
        };
    let mut out = vec![0.0; n];
    for j in (0..=last).rev() {
        out[j] = match links[j].kind {
            JointKind::Revolute => tail,
            JointKind::Prismatic => 1.0,
        };
        tail += links[j].origin.translation.vector.norm() + extension(j);
    }
    out
}

/// The robot's links as bodies (not the gripper), base first, and the
/// collision meshes that could not be read (the link, and why; each link
/// then checked as a bar).
pub fn links(robot: &Robot, gripper: &GripperShape) -> (Vec<Body>, Vec<(String, String)>) {
    let n = robot.chain.links.len();
    let mut bodies = Vec::new();
    let mut unread = Vec::new();
    let mut geometry_of = vec![false; n + 1];
    for m in robot.meshes.iter().filter(|m| m.role == Role::Collision) {
        let mount = m.after.map_or(Mount::Base, Mount::Joint);
        match urdf_shape(m) {
            Ok(shape) => {
                let link = m.after.map_or(0, |i| i + 1);
                geometry_of[link] = true;
                bodies.push(rigid(robot, &m.link, mount, iso(&m.origin), shape, link));
            }
            Err(why) => unread.push((m.link.clone(), why)),
        }
    }
    let radius = |k: usize| robot.link_radius(k);
    let mount_of = |i: Option<usize>| i.map_or(Mount::Base, Mount::Joint);
    let name_of = |k: usize| match k {
        0 => format!("{}/base", robot.name),
        k => format!("{}/{}", robot.name, robot.joints[k - 1].name),
    };
    for i in std::iter::once(None).chain((0..n).map(Some)) {
        let link = i.map_or(0, |i| i + 1);
        let next = i.map_or(0, |i| i + 1);
        let end = robot
            .chain
            .links
            .get(next)
            .map_or(robot.chain.flange.translation.vector, |l| {
                l.origin.translation.vector
            });
        if !geometry_of[link] && end.norm() > 1e-6 {
            bodies.push(bar(
                robot,
                name_of(link),
                (mount_of(i), Vector3::zeros()),
                (mount_of(i), end),
                radius(link),
                link,
            ));
        }
        // The slide of the next joint, where it slides.
        if let Some(l) = robot.chain.links.get(next)
            && l.kind == JointKind::Prismatic
            && !geometry_of[link + 1]
        {
            bodies.push(bar(
                robot,
                name_of(link + 1),
                (mount_of(i), end),
                (Mount::Joint(next), Vector3::zeros()),
                radius(link + 1),
                link + 1,
            ));
            if let Some(b) = bodies.last_mut() {
                b.slide = true;
            }
        }
    }
    mount_the_gripper(robot, gripper, &mut bodies);
    (bodies, unread)
}

/// The last bar ends at the gripper's top where the flange is inside the
/// gripper (a tool frame closer to the flange than the gripper is high, as
/// the thesis robot's, whose tool point is its flange); otherwise a bar of
/// the gripper's mounting joins the flange to the gripper's top.
fn mount_the_gripper(robot: &Robot, gripper: &GripperShape, bodies: &mut Vec<Body>) {
    let top = (Mount::Tool, Vector3::new(0.0, 0.0, -gripper.height()));
    let depth = robot.tool.translation.vector.norm();
    let link = bodies.iter().map(|b| b.link).max().unwrap_or(0);
    if depth > gripper.height() + 1e-3 {
        let radius = 0.25 * gripper.body[1].min(gripper.body[0]);
        bodies.push(bar(
            robot,
            format!("{}/tool", robot.name),
            (Mount::Flange, Vector3::zeros()),
            top,
            radius.max(0.005),
            link + 1,
        ));
        return;
    }
    // Does the last bar end where the flange is (nothing but turns between)?
    let n = robot.chain.links.len();
    let flange_fixed = |i: usize| {
        robot.chain.links[i + 1..]
            .iter()
            .all(|l| l.kind == JointKind::Revolute && l.origin.translation.vector.norm() < 1e-6)
            && robot.chain.flange.translation.vector.norm() < 1e-6
    };
    if let Some(last) = bodies.last_mut()
        && let Form::Bar { to, .. } = &mut last.form
        && let Mount::Joint(i) = to.0
        && i < n
        && flange_fixed(i)
    {
        *to = top;
        last.reach = reach_of_bar(robot, &last.form);
    }
}

fn bar(
    robot: &Robot,
    name: String,
    from: (Mount, Vector3<f64>),
    to: (Mount, Vector3<f64>),
    radius: f64,
    link: usize,
) -> Body {
    let form = Form::Bar { from, to, radius };
    Body {
        name,
        reach: reach_of_bar(robot, &form),
        form,
        link,
        slide: false,
    }
}

fn reach_of_bar(robot: &Robot, form: &Form) -> Vec<f64> {
    let Form::Bar { from, to, radius } = form else {
        return Vec::new();
    };
    let a = reach(robot, from.0, from.1.norm() + radius);
    let b = reach(robot, to.0, to.1.norm() + radius);
    a.iter().zip(&b).map(|(a, b)| a.max(*b)).collect()
}

/// A rigid body; its reach from the farthest corner of its box.
pub fn rigid(
    robot: &Robot,
    name: &str,
    mount: Mount,
    local: Isometry<f64>,
    shape: SharedShape,
    link: usize,
) -> Body {
    let b = shape.compute_aabb(&local);
    let far = (0..8)
        .map(|i| {
            let pick = |bit: usize, k: usize| if i & bit == 0 { b.mins[k] } else { b.maxs[k] };
            Vector3::new(pick(1, 0), pick(2, 1), pick(4, 2)).norm()
        })
        .fold(0.0, f64::max);
    Body {
        name: name.to_string(),
        reach: reach(robot, mount, far),
        form: Form::Rigid {
            mount,
            local,
            shape,
            hull: None,
        },
        link,
        slide: false,
    }
}

/// A URDF geometry as a parry shape in its own frame (URDF's cylinders and
/// capsules run along z, parry's along y); a mesh as its convex hull.
fn urdf_shape(m: &LinkMesh) -> Result<SharedShape, String> {
    let along_z = |shape: SharedShape| {
        let turn = Isometry::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
        SharedShape::compound(vec![(turn, shape)])
    };
    Ok(match &m.geometry {
        Geometry::Box { size } => SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0),
        Geometry::Sphere { radius } => SharedShape::ball(*radius),
        Geometry::Cylinder { radius, length } => {
            along_z(SharedShape::cylinder(length / 2.0, *radius))
        }
        Geometry::Capsule { radius, length } => SharedShape::capsule_z(length / 2.0, *radius),
        Geometry::Mesh { path, scale } => {
            let is_stl = path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("stl"));
            if !is_stl {
                return Err("asmc reads STL meshes only".into());
            }
            let mesh = stl::read(path).map_err(|e| e.to_string())?;
            let points: Vec<Point<f64>> = mesh
                .positions
                .iter()
                .map(|p| {
                    Point::new(
                        f64::from(p[0]) * scale[0],
                        f64::from(p[1]) * scale[1],
                        f64::from(p[2]) * scale[2],
                    )
                })
                .collect();
            let hull = ConvexPolyhedron::from_convex_hull(&points)
                .ok_or_else(|| "its vertices span no volume".to_string())?;
            SharedShape::new(hull)
        }
    })
}

/// The gripper's bodies, in the tool frame, for a part `width` wide whose
/// narrower side is along the tool's x (`along_x`) or y; the jaws `closed`
/// on it, or open a little wider (at most to `opening`); the fingertips
/// `reach` below the grasp point.
pub fn gripper(robot: &Robot, name: &str, g: &GripperShape, jaws: Jaws, link: usize) -> Vec<Body> {
    gripper_boxes(g, jaws)
        .into_iter()
        .map(|(part, size, centre)| {
            let (shape, local) = cuboid(size.map(|s| s / 2.0), centre);
            rigid(
                robot,
                &format!("{name}/{part}"),
                Mount::Tool,
                local,
                shape,
                link,
            )
        })
        .collect()
}

/// The gripper's three boxes in the tool frame: name, size and centre (the
/// body, then the fingers).
pub fn gripper_boxes(g: &GripperShape, jaws: Jaws) -> [(&'static str, [f64; 3], [f64; 3]); 3] {
    let [t, w, l] = g.finger;
    let [bw, bd, bh] = g.body;
    // Tool z points down, into the part: the fingers span z ∈ [reach − l, reach].
    let finger_z = jaws.reach - l / 2.0;
    let body_z = jaws.reach - l - bh / 2.0;
    let swap = |v: [f64; 3]| if jaws.along_x { v } else { [v[1], v[0], v[2]] };
    let x = jaws.gap / 2.0 + t / 2.0;
    [
        ("body", swap([bw, bd, bh]), [0.0, 0.0, body_z]),
        ("finger 1", swap([t, w, l]), swap([-x, 0.0, finger_z])),
        ("finger 2", swap([t, w, l]), swap([x, 0.0, finger_z])),
    ]
}

/// How the jaws stand: the gap between the fingers, the side they close
/// across, how deep the fingertips reach below the grasp point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jaws {
    pub gap: f64,
    pub along_x: bool,
    pub reach: f64,
}

/// How much wider than the part the jaws open to pick or release it, each side, m.
pub const OPEN_GAP: f64 = 0.003;

#[cfg(test)]
mod tests {
    use super::*;

    fn thesis() -> Robot {
        let source = crate::SourceFile::new("t.asm", include_str!("../../../examples/sample4.asm"));
        let Ok((model, _, _)) = crate::checked_program(&source, "a test") else {
            panic!("the example checks");
        };
        model.robot
    }

    #[test]
    fn the_thesis_robot_is_a_column_an_arm_and_a_quill() {
        let robot = thesis();
        let g = GripperShape::default_for(0.15);
        let (bodies, unread) = links(&robot, &g);
        assert!(unread.is_empty());
        let names: Vec<&str> = bodies.iter().map(|b| b.name.as_str()).collect();
        assert_eq!(names, ["Arm/base", "Arm/a2", "Arm/d3"]);
        // θ1 0, a2 300 mm, d3 200 mm: the column to 600 mm, the arm to
        // x = 300 mm, the quill down to the gripper's top, 65 mm above the
        // tool point at z = 400 mm.
        let frames = Frames::new(&robot, &[0.0, 0.3, 0.2, 0.0]);
        let quill = bodies[2].placed(&frames);
        assert!((quill.aabb.maxs.z - 0.6 - 0.01).abs() < 1e-9);
        assert!((quill.aabb.mins.z - (0.4 + 0.065 - 0.01)).abs() < 1e-9);
        assert!((quill.aabb.mins.x - 0.29).abs() < 1e-9);
        let arm = bodies[1].placed(&frames);
        assert!((arm.aabb.maxs.x - 0.32).abs() < 1e-9);
    }

    #[test]
    fn reach_adds_the_links_up() {
        let robot = thesis();
        // The tool point of the thesis robot: from θ1's axis at most a2's
        // 700 mm and d3's 600 mm away; a2, d3 slide (1 m per m); the roll
        // turns it about its own axis (0 away).
        let r = reach(&robot, Mount::Tool, 0.0);
        assert_eq!(r.len(), 4);
        assert!((r[0] - 1.3).abs() < 1e-12, "{r:?}");
        assert_eq!(r[1..], [1.0, 1.0, 0.0]);
        assert_eq!(reach(&robot, Mount::Base, 1.0), vec![0.0; 4]);
    }
}
