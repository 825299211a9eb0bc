//! A serial robot's links in the 3D scene: one node for the base, one per
//! moving joint (the links that move with it) and one for the tool, each
//! moved at every sample to its frame, `base_frame · Chain::frames(q)[i]`.
//!
//! A link is drawn from its URDF geometry, the visual one where it has one
//! that can be drawn, else its collision one: boxes, cylinders, spheres and capsules as meshes
//! made here, STL files read (under the bounds of [`crate::geom::stl`]). A mesh
//! that cannot be drawn (another format, a broken or too large file) is left
//! out with the warning W0501. Where a joint has nothing left to draw (a
//! library, DH or `serial` robot, a URDF without geometry), it is drawn as a
//! bar: a capsule from its origin to the next joint's (to the flange for the
//! last), with a short cylinder along its axis for the joint itself.

use crate::geom::mesh::{Mesh, along};
use crate::geom::stl;
use crate::kin::urdf::{Geometry, LinkMesh, Role};
use crate::kin::{self, Frame};
use crate::sema::model::Robot;
use crate::syntax::Span;
use miette::Diagnostic;
use nalgebra::{Translation3, UnitQuaternion, Vector3};
use std::collections::BTreeSet;

/// The most triangles drawn from mesh files in one scene: a mesh past it is
/// left out (W0501), so that the scene stays under a few hundred megabytes.
pub const MAX_SCENE_TRIANGLES: usize = 4_000_000;

/// A link's mesh that the scene leaves out.
#[derive(Clone, Debug, Diagnostic, thiserror::Error, PartialEq)]
#[error("the mesh `{path}` of link `{link}` is not drawn: {why}")]
#[diagnostic(code(asmc::W0501), severity(Warning))]
pub struct MeshNotDrawn {
    pub path: String,
    pub link: String,
    pub why: String,
    #[label("the robot whose link it is")]
    pub span: Span,
    #[help]
    pub help: String,
}

/// One node of the robot: what it draws, in the frame it moves with.
pub struct LinkNode {
    pub name: String,
    /// `None`: the base frame (the node does not move); `Some(i)`: the frame
    /// of joint `i` after its motion; `Some(n)` (n joints): the flange.
    pub frame: Option<usize>,
    pub mesh: Mesh,
}

/// The robot's nodes, base first, then one per joint, then the tool; and the
/// meshes it left out. A node is named `ROBOT/LINK` after the URDF links it
/// draws (joined by `+`), else `ROBOT` for the base, `ROBOT/JOINT` for a
/// joint's bar and `ROBOT/tool`.
pub fn link_nodes(robot: &Robot) -> (Vec<LinkNode>, Vec<MeshNotDrawn>) {
    let n = robot.chain.links.len();
    let radius = bar_radius(robot);
    let mut warnings = Vec::new();
    let mut budget = MAX_SCENE_TRIANGLES;
    let mut nodes = Vec::with_capacity(n + 2);
    for frame in std::iter::once(None).chain((0..n).map(Some)) {
        let (mut names, mut mesh) = (Vec::new(), Mesh::default());
        for link in links_after(&robot.meshes, frame) {
            let drawn = link_mesh(robot, &link, &mut budget, &mut warnings);
            if !drawn.is_empty() {
                mesh.add(&drawn, &Frame::identity());
                names.push(link);
            }
        }
        let name = if !names.is_empty() {
            format!("{}/{}", robot.name, names.join("+"))
        } else {
            // The bar's radius: the link's, where the maker's drawings give
            // it (the collision checks use the same).
            let link = frame.map_or(0, |i| i + 1);
            mesh = bar_mesh(robot, frame, robot.link_radius(link));
            match frame {
                None => robot.name.clone(),
                Some(i) => format!("{}/{}", robot.name, robot.joints[i].name),
            }
        };
        nodes.push(LinkNode { name, frame, mesh });
    }
    nodes.push(LinkNode {
        name: format!("{}/tool", robot.name),
        frame: Some(n),
        mesh: tool_mesh(robot, radius),
    });
    (nodes, warnings)
}

/// The names of the links that move with `frame`, in the URDF's order.
fn links_after(meshes: &[LinkMesh], frame: Option<usize>) -> Vec<String> {
    let mut seen = BTreeSet::new();
    meshes
        .iter()
        .filter(|m| m.after == frame && seen.insert(m.link.clone()))
        .map(|m| m.link.clone())
        .collect()
}

/// A link's geometry in its joint's frame: its visual geometries, or where
/// none can be drawn, its collision ones (empty if neither can).
fn link_mesh(
    robot: &Robot,
    link: &str,
    budget: &mut usize,
    warnings: &mut Vec<MeshNotDrawn>,
) -> Mesh {
    for role in [Role::Visual, Role::Collision] {
        let mut out = Mesh::default();
        for m in robot
            .meshes
            .iter()
            .filter(|m| m.link == link && m.role == role)
        {
            if let Some(shape) = geometry_mesh(robot, m, budget, warnings) {
                out.add(&shape, &m.origin);
            }
        }
        if !out.is_empty() {
            return out;
        }
    }
    Mesh::default()
}

/// One geometry as a mesh in its own frame, or `None` (and a warning, once
/// per file and link) where it cannot be drawn.
fn geometry_mesh(
    robot: &Robot,
    m: &LinkMesh,
    budget: &mut usize,
    warnings: &mut Vec<MeshNotDrawn>,
) -> Option<Mesh> {
    Some(match &m.geometry {
        Geometry::Box { size } => Mesh::cuboid(*size),
        Geometry::Cylinder { radius, length } => Mesh::cylinder(*radius, *length),
        Geometry::Sphere { radius } => Mesh::sphere(*radius),
        Geometry::Capsule { radius, length } => Mesh::capsule(*radius, *length),
        Geometry::Mesh { path, scale } => match mesh_file(path, *budget) {
            Ok(mut mesh) => {
                *budget -= mesh.triangles.len();
                mesh.scale(*scale);
                mesh
            }
            Err((why, help)) => {
                let warning = MeshNotDrawn {
                    path: path.display().to_string(),
                    link: m.link.clone(),
                    why,
                    span: robot.span,
                    help,
                };
                if !warnings.contains(&warning) {
                    warnings.push(warning);
                }
                return None;
            }
        },
    })
}

/// The mesh of a file, or why it is not drawn and what to do.
fn mesh_file(path: &std::path::Path, budget: usize) -> Result<Mesh, (String, String)> {
    let fallback =
        "the link is drawn from its collision geometry if it can be, else its joint as a bar";
    let is_stl = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("stl"));
    if !is_stl {
        let format = path
            .extension()
            .map_or("without an extension".to_string(), |e| {
                format!("`.{}`", e.to_string_lossy())
            });
        return Err((
            format!("asmc reads STL meshes only, and this file is {format}"),
            format!("convert the mesh to STL (e.g. with meshlab or blender); {fallback}"),
        ));
    }
    let mesh = stl::read(path).map_err(|e| {
        (
            e.to_string(),
            format!("check the file, or point the URDF at a smaller or repaired STL; {fallback}"),
        )
    })?;
    if mesh.triangles.len() > budget {
        return Err((
            format!(
                "the scene's meshes would pass {MAX_SCENE_TRIANGLES} triangles with its {}",
                mesh.triangles.len()
            ),
            format!(
                "use coarser meshes (the URDF's collision meshes are usually lighter); {fallback}"
            ),
        ));
    }
    Ok(mesh)
}

/// The radius of the bars where the robot gives none (the library's
/// robots give theirs, `Robot::link_radii`): 4 % of the arm's length (base
/// to tool point, joint origin to joint origin), at least 10 mm.
pub fn bar_radius(robot: &Robot) -> f64 {
    robot.default_link_radius()
}

/// The bar of the base (a plinth and a rod to the first joint) or of joint
/// `i` (a short cylinder along its axis and a bar to the next joint).
fn bar_mesh(robot: &Robot, frame: Option<usize>, r: f64) -> Mesh {
    let chain = &robot.chain;
    let mut mesh = Mesh::default();
    let next = |i: usize| {
        chain
            .links
            .get(i)
            .map_or(chain.flange.translation.vector, |l| {
                l.origin.translation.vector
            })
    };
    match frame {
        None => {
            let plinth = Frame::from_parts(
                Translation3::new(0.0, 0.0, r / 2.0),
                nalgebra::Rotation3::identity(),
            );
            mesh.add(&Mesh::cylinder(1.6 * r, r), &plinth);
            if next(0).norm() > 0.0 {
                mesh.add(&Mesh::rod(Vector3::zeros(), next(0), r), &Frame::identity());
            }
        }
        Some(i) => {
            let axis = chain.links[i].axis.into_inner();
            let housing = Frame::from_parts(Translation3::identity(), along(axis));
            mesh.add(&Mesh::cylinder(1.25 * r, 2.5 * r), &housing);
            mesh.add(
                &Mesh::bar(Vector3::zeros(), next(i + 1), r),
                &Frame::identity(),
            );
        }
    }
    mesh
}

/// The tool: a disc on the flange and a thinner bar to the tool point.
fn tool_mesh(robot: &Robot, r: f64) -> Mesh {
    let mut mesh = Mesh::default();
    let disc = Frame::from_parts(
        Translation3::new(0.0, 0.0, 0.2 * r),
        nalgebra::Rotation3::identity(),
    );
    mesh.add(&Mesh::cylinder(r, 0.4 * r), &disc);
    mesh.add(
        &Mesh::bar(Vector3::zeros(), robot.tool.translation.vector, 0.5 * r),
        &Frame::identity(),
    );
    mesh
}

/// Every moving node's frame in the world at joint values `q`: the joints'
/// frames, then the flange's.
pub fn frames(robot: &Robot, q: &[f64]) -> Vec<Frame> {
    let base = kin::base_frame(robot);
    robot
        .chain
        .frames(q)
        .into_iter()
        .map(|f| base * f)
        .collect()
}

/// A frame as glTF's translation and rotation (x, y, z, w), the quaternion's
/// sign chosen next to `previous` so that interpolation takes the short way.
pub fn trs(frame: &Frame, previous: Option<[f32; 4]>) -> ([f32; 3], [f32; 4]) {
    let t = frame.translation.vector;
    let q = UnitQuaternion::from_rotation_matrix(&frame.rotation);
    let mut r = [q.i as f32, q.j as f32, q.k as f32, q.w as f32];
    if let Some(p) = previous
        && p.iter().zip(&r).map(|(a, b)| a * b).sum::<f32>() < 0.0
    {
        r = r.map(|c| -c);
    }
    ([t.x as f32, t.y as f32, t.z as f32], r)
}
