//! The robots asmc knows by name: `robot Arm ur5e at (…) { … }`. Each keeps
//! its maker's joint names, zero position and joint directions, so that a
//! joint value in a compiled trajectory means what it means on the robot's
//! own pendant; the figures come from the makers' published data, cited per robot.
//!
//! Makers publish ranges and top speeds but rarely acceleration limits; where
//! none is published, a default is given and said so (a program may lower or
//! raise it per joint: `joint elbow amax 120 deg/s2`).

use super::chain::{Chain, Dh, DhRow, Link, dh_chain, shift};
use super::{Frame, opw, ur};
use crate::base::JointKind;
use nalgebra::{Rotation3, Vector3};
use std::f64::consts::{FRAC_PI_2, PI};

/// A robot of the library.
pub struct Entry {
    pub name: &'static str,
    /// One line saying what it is, for listings and messages.
    pub title: &'static str,
    pub joints: Vec<JointSpec>,
    pub chain: Chain,
    /// How its inverse kinematics is solved.
    pub solver: Solver,
    /// The flange's tool frame when the program gives no `tool`.
    pub tool: Frame,
    /// The joint values a program starts from when it gives no `home`.
    pub home: Vec<f64>,
    /// The radii of its links as bars (the base's, then one per joint),
    /// taken off the maker's dimension drawings: the checked shape is a
    /// capsule around each link's axis, a little larger than the casting.
    pub radii: Vec<f64>,
}

/// A joint's name and limits (SI).
pub struct JointSpec {
    pub name: &'static str,
    pub kind: JointKind,
    pub range: (f64, f64),
    pub vmax: f64,
    pub amax: f64,
}

/// The closed-form solver of a library robot.
pub enum Solver {
    Cylindrical {
        d1: f64,
    },
    Ur(ur::Ur),
    Opw(opw::Opw),
    /// Numeric (the SCARA's four joints have no closed form here).
    Chain,
}

/// The names of the library's robots, in the order they are listed.
pub const NAMES: [&str; 7] = [
    "ur3e",
    "ur5e",
    "ur10e",
    "irb120",
    "kr6_r900",
    "ls6_602",
    "thesis_cylindrical",
];

/// The robot of that name.
pub fn get(name: &str) -> Option<Entry> {
    Some(match name {
        "ur3e" => universal(
            "ur3e",
            "Universal Robots UR3e",
            ur::UR3E,
            [180.0, 180.0, 180.0, 360.0, 360.0, 360.0],
            [0.064, 0.064, 0.045, 0.04, 0.032, 0.032, 0.032],
        ),
        "ur5e" => universal(
            "ur5e",
            "Universal Robots UR5e",
            ur::UR5E,
            [180.0; 6],
            [0.075, 0.075, 0.06, 0.045, 0.045, 0.045, 0.045],
        ),
        "ur10e" => universal(
            "ur10e",
            "Universal Robots UR10e",
            ur::UR10E,
            [120.0, 120.0, 180.0, 180.0, 180.0, 180.0],
            [0.095, 0.095, 0.075, 0.06, 0.05, 0.05, 0.05],
        ),
        "irb120" => irb120(),
        "kr6_r900" => kr6_r900(),
        "ls6_602" => ls6_602(),
        "thesis_cylindrical" => thesis_cylindrical(),
        _ => return None,
    })
}

fn deg(v: f64) -> f64 {
    v.to_radians()
}

fn revolute(name: &'static str, range: (f64, f64), vmax: f64, amax: f64) -> JointSpec {
    JointSpec {
        name,
        kind: JointKind::Revolute,
        range: (deg(range.0), deg(range.1)),
        vmax: deg(vmax),
        amax: deg(amax),
    }
}

/// A UR e-Series arm. Geometry: "DH parameters for calculations of
/// kinematics and dynamics", Universal Robots (universal-robots.com,
/// articles/ur/application-installation/dh-parameters-for-calculations-of-kinematics-and-dynamics):
/// standard DH, α = (90°, 0, 0, 90°, −90°, 0), no θ offsets, so that all
/// zeros is UR's zero pose (the arm stretched out horizontally along the base's
/// −x... as UR's own DH frame 0 has it). Ranges ±360° and top speeds per joint
/// from the e-Series data sheets (UR3e: base, shoulder, elbow 180°/s, wrists
/// 360°/s; UR5e 180°/s; UR10e base and shoulder 120°/s, the rest 180°/s).
/// Acceleration: UR publishes none as a limit; the default is URScript's
/// `movej` default joint acceleration, 1.4 rad/s² (URScript manual, e-Series).
/// Link radii: the footprints (UR3e Ø128 mm, UR5e Ø149 mm, UR10e Ø190 mm)
/// for the base and shoulder, the arm tubes and wrists from the data sheets'
/// dimension drawings, rounded up.
fn universal(
    name: &'static str,
    title: &'static str,
    g: ur::Ur,
    speeds: [f64; 6],
    radii: [f64; 7],
) -> Entry {
    let names = ["base", "shoulder", "elbow", "wrist1", "wrist2", "wrist3"];
    let joints = names
        .iter()
        .zip(speeds)
        .map(|(n, v)| JointSpec {
            amax: 1.4,
            ..revolute(n, (-360.0, 360.0), v, 0.0)
        })
        .collect();
    let row = |a, alpha, d| DhRow {
        a,
        alpha,
        d,
        theta: 0.0,
        kind: JointKind::Revolute,
    };
    let chain = dh_chain(
        &[
            row(0.0, FRAC_PI_2, g.d1),
            row(g.a2, 0.0, 0.0),
            row(g.a3, 0.0, 0.0),
            row(0.0, FRAC_PI_2, g.d4),
            row(0.0, -FRAC_PI_2, g.d5),
            row(0.0, 0.0, g.d6),
        ],
        Dh::Standard,
    );
    Entry {
        name,
        title,
        joints,
        chain,
        solver: Solver::Ur(g),
        tool: Frame::identity(),
        // UR's "home" of the ROS drivers: the arm upright-folded, the tool down.
        home: [0.0, -90.0, 90.0, -90.0, -90.0, 0.0].map(deg).to_vec(),
        radii: radii.to_vec(),
    }
}

/// The chain of an OPW arm. In the paper's convention all zeros stands the
/// arm straight up: axis 2 at (a1, b, c1), axis 3 c2 above it, the wrist
/// centre a2 forward and c3 up from axis 3, the flange c4 above the wrist
/// centre; a joint's paper angle is `sign·q − offset` of the maker's value q.
fn opw_chain(g: &opw::Opw) -> Chain {
    let z = Vector3::z_axis();
    let y = Vector3::y_axis();
    let link = |origin: Frame, a: nalgebra::Unit<Vector3<f64>>, k: usize| Link {
        origin,
        // Rot(s·a, q − s·offset) = Rot(a, s·q − offset), s = ±1.
        axis: if g.signs[k] < 0.0 { -a } else { a },
        kind: JointKind::Revolute,
        zero: -g.offsets[k] * g.signs[k],
    };
    Chain {
        links: vec![
            link(Frame::identity(), z, 0),
            link(shift(g.a1, g.b, g.c1), y, 1),
            link(shift(0.0, 0.0, g.c2), y, 2),
            link(shift(g.a2, 0.0, g.c3), z, 3),
            link(Frame::identity(), y, 4),
            link(Frame::identity(), z, 5),
        ],
        flange: shift(0.0, 0.0, g.c4),
    }
}

/// ABB IRB 120-3/0.6. Product specification IRB 120, 3HAC035960-001: the
/// dimensions of the working-range drawing (290 mm to axis 2, 270 mm upper
/// arm, 70 mm from axis 3 to the forearm's axis, 302 mm forearm, 72 mm to the
/// flange), ranges axis 1 ±165°, 2 ±110°, 3 −110..+70°, 4 ±160°, 5 ±120°,
/// 6 ±400°, top speeds 250, 250, 250, 320, 320, 420 °/s. Acceleration is not
/// published: the default reaches the top speed in 0.25 s.
fn irb120() -> Entry {
    let spec = [
        ("axis1", (-165.0, 165.0), 250.0),
        ("axis2", (-110.0, 110.0), 250.0),
        ("axis3", (-110.0, 70.0), 250.0),
        ("axis4", (-160.0, 160.0), 320.0),
        ("axis5", (-120.0, 120.0), 320.0),
        ("axis6", (-400.0, 400.0), 420.0),
    ];
    let home = [0.0, 0.0, 0.0, 0.0, 30.0, 0.0];
    // The base 180 mm square, the arms' castings about 120 and 100 mm across.
    let radii = [0.09, 0.09, 0.06, 0.05, 0.04, 0.04, 0.04];
    spherical_wrist(
        "irb120",
        "ABB IRB 120-3/0.6",
        opw::IRB120,
        spec,
        home,
        radii,
    )
}

/// KUKA KR 6 R900 sixx (KR AGILUS). Specification KR AGILUS sixx, KUKA
/// Roboter GmbH: 400 mm to axis 2 with a 25 mm offset, 455 mm link arm,
/// 420 mm arm with a 35 mm offset, 80 mm to the flange; ranges A1 ±170°,
/// A2 −190..+45°, A3 −120..+156°, A4 ±185°, A5 ±120°, A6 ±350°; speeds
/// 360, 300, 360, 381, 388, 615 °/s. Acceleration is not published: the
/// default reaches the top speed in 0.25 s.
fn kr6_r900() -> Entry {
    let spec = [
        ("a1", (-170.0, 170.0), 360.0),
        ("a2", (-190.0, 45.0), 300.0),
        ("a3", (-120.0, 156.0), 360.0),
        ("a4", (-185.0, 185.0), 381.0),
        ("a5", (-120.0, 120.0), 388.0),
        ("a6", (-350.0, 350.0), 615.0),
    ];
    let home = [0.0, -90.0, 90.0, 0.0, 30.0, 0.0];
    // The base 320 mm square (its round part about 200 mm), the link arm
    // about 140 mm across, the arm 120 mm, the wrist 90 mm.
    let radii = [0.1, 0.1, 0.07, 0.06, 0.045, 0.045, 0.045];
    spherical_wrist(
        "kr6_r900",
        "KUKA KR 6 R900 sixx",
        opw::KR6_R900,
        spec,
        home,
        radii,
    )
}

/// A spherical-wrist arm: its joints (name, range and top speed in degrees,
/// the acceleration reaching the top speed in 0.25 s), its chain and its
/// home (degrees).
fn spherical_wrist(
    name: &'static str,
    title: &'static str,
    g: opw::Opw,
    spec: [(&'static str, (f64, f64), f64); 6],
    home: [f64; 6],
    radii: [f64; 7],
) -> Entry {
    Entry {
        name,
        title,
        joints: spec
            .iter()
            .map(|(n, r, v)| revolute(n, *r, *v, 4.0 * v))
            .collect(),
        chain: opw_chain(&g),
        solver: Solver::Opw(g),
        tool: Frame::identity(),
        home: home.map(deg).to_vec(),
        radii: radii.to_vec(),
    }
}

/// Epson LS6-B602S, a 4-axis SCARA. Specifications, Epson LS-B series
/// manual: arm #1 325 mm and arm #2 275 mm (600 mm reach), joint #3 stroke
/// 200 mm, ranges J1 ±132°, J2 ±150°, J4 ±360°; top speeds J3 1100 mm/s and
/// J4 2600 °/s. Epson gives J1 and J2 only as a combined 5800 mm/s at the
/// tool: the joint speeds here (300 and 500 °/s) are chosen below it; the
/// accelerations (top speed in 0.25 s) are not published. The height of the
/// arm above the base (the quill's end at J3 = 0) is taken as 380 mm. The
/// flange faces down: the tool's z is the world's −z at every joint value.
fn ls6_602() -> Entry {
    let z = Vector3::z_axis();
    let link = |origin, kind| Link {
        origin,
        axis: z,
        kind,
        zero: 0.0,
    };
    let chain = Chain {
        links: vec![
            link(shift(0.0, 0.0, 0.38), JointKind::Revolute),
            link(shift(0.325, 0.0, 0.0), JointKind::Revolute),
            Link {
                axis: -z,
                ..link(shift(0.275, 0.0, 0.0), JointKind::Prismatic)
            },
            Link {
                // J4 turns the quill, seen from above clockwise for +: Epson's sense.
                axis: -z,
                ..link(Frame::identity(), JointKind::Revolute)
            },
        ],
        flange: Frame::from_parts(
            nalgebra::Translation3::identity(),
            Rotation3::from_axis_angle(&Vector3::x_axis(), PI),
        ),
    };
    Entry {
        name: "ls6_602",
        title: "Epson LS6-B602S SCARA",
        joints: vec![
            revolute("j1", (-132.0, 132.0), 300.0, 1200.0),
            revolute("j2", (-150.0, 150.0), 500.0, 2000.0),
            JointSpec {
                name: "j3",
                kind: JointKind::Prismatic,
                range: (0.0, 0.2),
                vmax: 1.1,
                amax: 4.4,
            },
            revolute("j4", (-360.0, 360.0), 2600.0, 10400.0),
        ],
        chain,
        solver: Solver::Chain,
        tool: Frame::identity(),
        home: vec![0.0, deg(90.0), 0.0, 0.0],
        // The base column about 150 mm across, arm #1 120 mm, arm #2 100
        // mm, the quill (the ball screw spline) 20 mm.
        radii: vec![0.075, 0.06, 0.05, 0.01, 0.01],
    }
}

/// The thesis' cylindrical robot (§4.3, Eq. 4.8) with the wrist roll of
/// the shipped examples: d1 600 mm, θ1 ±170° at 90°/s, a2 100..700 mm at
/// 400 mm/s, d3 0..600 mm at 300 mm/s, roll ±180° at 180°/s; each joint
/// reaches its top speed in 0.5 s.
fn thesis_cylindrical() -> Entry {
    let d1 = 0.6;
    let prismatic = |name, range, vmax: f64| JointSpec {
        name,
        kind: JointKind::Prismatic,
        range,
        vmax,
        amax: 2.0 * vmax,
    };
    Entry {
        name: "thesis_cylindrical",
        title: "the thesis' cylindrical robot",
        joints: vec![
            revolute("theta1", (-170.0, 170.0), 90.0, 180.0),
            prismatic("a2", (0.1, 0.7), 0.4),
            prismatic("d3", (0.0, 0.6), 0.3),
            revolute("roll", (-180.0, 180.0), 180.0, 360.0),
        ],
        chain: cylindrical_chain(d1, 4),
        solver: Solver::Cylindrical { d1 },
        tool: super::downward_tool([0.0; 3]),
        home: vec![0.0, 0.3, 0.0, 0.0],
        radii: CYLINDRICAL_RADII.to_vec(),
    }
}

/// The radii of the cylindrical robot's links as bars: the column 40 mm,
/// the arm 20 mm, the quill 10 mm (the thesis gives no dimensions: these are
/// the pictures' proportions, the column 80 mm across).
pub const CYLINDRICAL_RADII: [f64; 5] = [0.04, 0.02, 0.02, 0.01, 0.01];

/// The cylindrical robot's chain: Trans(0,0,d1) Rot(z,θ1) Trans(a2,0,0)
/// Trans(0,0,−d3) [Rot(z,roll)], with `joints` 3 or 4.
pub fn cylindrical_chain(d1: f64, joints: usize) -> Chain {
    let z = Vector3::z_axis();
    let link = |origin, axis, kind| Link {
        origin,
        axis,
        kind,
        zero: 0.0,
    };
    let mut links = vec![
        link(shift(0.0, 0.0, d1), z, JointKind::Revolute),
        link(Frame::identity(), Vector3::x_axis(), JointKind::Prismatic),
        link(Frame::identity(), -z, JointKind::Prismatic),
        link(Frame::identity(), z, JointKind::Revolute),
    ];
    links.truncate(joints);
    Chain {
        links,
        flange: Frame::identity(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kin::branch::testing::Rng;
    use crate::kin::chain::rotation_angle;

    fn gap(a: &Frame, b: &Frame) -> f64 {
        let dp = (a.translation.vector - b.translation.vector).norm();
        dp.max(rotation_angle((a.rotation.inverse() * b.rotation).matrix()))
    }

    #[test]
    fn the_library_chains_are_their_closed_forms() {
        let mut rng = Rng(7);
        let mut worst: f64 = 0.0;
        for name in NAMES {
            let entry = get(name).expect("a library robot");
            assert_eq!(entry.joints.len(), entry.chain.links.len(), "{name}");
            for _ in 0..1000 {
                let q = rng.joints();
                let closed = match entry.solver {
                    Solver::Ur(g) => ur::forward(&g, &q),
                    Solver::Opw(g) => opw::forward(&g, &q),
                    _ => continue,
                };
                worst = worst.max(gap(&entry.chain.forward(&q), &closed));
            }
        }
        assert!(worst < 1e-12, "{worst}");
    }

    #[test]
    fn the_makers_zero_poses() {
        let zero = |name: &str| {
            let e = get(name).expect("a library robot");
            e.chain.forward(&vec![0.0; e.joints.len()])
        };
        // UR5e at all zeros: the arm stretched out along the base's −x,
        // a2 + a3 = −817.2 mm, the flange d1 − d5 = 62.8 mm up, d4 + d6 = 232.9 mm aside.
        let p = zero("ur5e").translation.vector;
        assert!(
            (p - Vector3::new(-0.8172, -0.2329, 0.0628)).norm() < 1e-12,
            "{p}"
        );
        // IRB 120 at all zeros: ABB's calibration pose, the flange at (374, 0, 630) mm.
        let p = zero("irb120").translation.vector;
        assert!((p - Vector3::new(0.374, 0.0, 0.630)).norm() < 1e-12, "{p}");
    }
}
