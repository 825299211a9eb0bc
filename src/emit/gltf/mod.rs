//! The compiled program as an animated 3D scene: glTF 2.0 binary (`.glb`).
//!
//! Parts are meshes (each slab of a solid's stack as a prism: top and bottom
//! triangles, side quads), the table too. The robot is drawn as the
//! cylindrical robot's links — a column, an arm turning and stretching, a
//! wrist rod — driven by the compiled joints; any other robot as its links
//! (`links.rs`), each moved to its joint's frame at every sample. Every part
//! follows its stock pose, the gripper while carried, then its final pose.
//! The gripper is drawn as the collision checks see it (its body and two
//! fingers, open or closed), and a collision found is a red cube where and
//! from when it happens ([`glb_marked`]). Units are metres, z up (glTF's y up is reached by one rotation at the
//! root).

mod links;
pub use crate::geom::{mesh, stl};

pub use links::{MAX_SCENE_TRIANGLES, MeshNotDrawn, bar_radius};

use crate::geom::{Form, Scene, Shape, Stack};
use crate::kin;
use crate::sema::model::{Model, Part, PartId, RobotKind};
use crate::traj::collide::bodies::{self, Frames, Mount};
use crate::traj::collide::{self, Collision};
use crate::traj::{KinError, Trajectory};
use serde_json::{Value, json};

/// A growing binary buffer and the glTF views and accessors into it.
#[derive(Default)]
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        let mut view = json!({"buffer": 0, "byteOffset": offset, "byteLength": bytes.len()});
        if let Some(t) = target {
            view["target"] = json!(t);
        }
        self.views.push(view);
        self.views.len() - 1
    }

    /// Floats as an accessor of `kind` ("SCALAR", "VEC3", "VEC4"), with min and max.
    fn floats(&mut self, data: &[f32], kind: &str, width: usize, target: Option<u32>) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, target);
        let mut min = vec![f32::INFINITY; width];
        let mut max = vec![f32::NEG_INFINITY; width];
        for chunk in data.chunks(width) {
            for k in 0..width {
                min[k] = min[k].min(chunk[k]);
                max[k] = max[k].max(chunk[k]);
            }
        }
        self.accessors.push(json!({
            "bufferView": view, "componentType": 5126, "count": data.len() / width,
            "type": kind, "min": min, "max": max
        }));
        self.accessors.len() - 1
    }

    fn indices(&mut self, data: &[u32]) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(34963));
        self.accessors.push(json!({
            "bufferView": view, "componentType": 5125, "count": data.len(), "type": "SCALAR"
        }));
        self.accessors.len() - 1
    }

    /// A triangle mesh: positions (x, y, z triples) and indices.
    fn mesh(&mut self, positions: &[f32], indices: &[u32], material: usize) -> Value {
        let p = self.floats(positions, "VEC3", 3, Some(34962));
        let i = self.indices(indices);
        json!({"primitives": [{"attributes": {"POSITION": p}, "indices": i, "material": material}]})
    }
}

/// The triangles of a stack: each slab's faces, outward.
fn stack_mesh(stack: &Stack) -> (Vec<f32>, Vec<u32>) {
    triangles_mesh(stack.surface())
}

/// Triangles as flat positions (three corners each) and indices.
fn triangles_mesh(triangles: impl IntoIterator<Item = [[f64; 3]; 3]>) -> (Vec<f32>, Vec<u32>) {
    let positions: Vec<f32> = triangles
        .into_iter()
        .flatten()
        .flat_map(|p| p.map(|c| c as f32))
        .collect();
    let indices = (0..(positions.len() / 3) as u32).collect();
    (positions, indices)
}

/// A box `[0, x] × [−y/2, y/2] × [−z/2, z/2]` (a link along x).
fn bar(x: f64, y: f64, z: f64) -> Stack {
    let region = crate::geom::Region::rectangle(x, y).translated(0.0, -y / 2.0);
    Stack::prism(region, -z / 2.0, z / 2.0)
}

fn yaw_quaternion(yaw: f64) -> [f32; 4] {
    let h = yaw / 2.0;
    [0.0, 0.0, h.sin() as f32, h.cos() as f32]
}

/// The parts' colours, in turn.
const PALETTE: [[f64; 3]; 8] = [
    [0.27, 0.51, 0.71],
    [0.87, 0.49, 0.20],
    [0.33, 0.66, 0.41],
    [0.60, 0.45, 0.70],
    [0.80, 0.37, 0.37],
    [0.35, 0.70, 0.75],
    [0.85, 0.75, 0.30],
    [0.55, 0.55, 0.55],
];
/// The materials after the palette's.
const TABLE_MATERIAL: usize = PALETTE.len();
const ROBOT_MATERIAL: usize = PALETTE.len() + 1;
const COLLISION_MATERIAL: usize = PALETTE.len() + 2;

fn materials() -> Vec<Value> {
    let mut materials: Vec<Value> = PALETTE
        .iter()
        .map(|c| json!({"pbrMetallicRoughness": {"baseColorFactor": [c[0], c[1], c[2], 1.0], "metallicFactor": 0.1, "roughnessFactor": 0.7}}))
        .collect();
    materials.push(json!({"name": "table", "pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.85, 0.82, 1.0], "metallicFactor": 0.0}}));
    materials.push(json!({"name": "robot", "pbrMetallicRoughness": {"baseColorFactor": [0.25, 0.25, 0.28, 1.0], "metallicFactor": 0.6}}));
    materials.push(json!({"name": "collision", "pbrMetallicRoughness": {"baseColorFactor": [0.9, 0.1, 0.1, 1.0], "metallicFactor": 0.0}}));
    materials
}

/// The scene as it is built: the buffer, meshes and nodes, and the
/// animation's samplers and channels over one input of sample times.
struct Animated {
    b: Builder,
    meshes: Vec<Value>,
    nodes: Vec<Value>,
    samplers: Vec<Value>,
    channels: Vec<Value>,
    /// The accessor of the sample times.
    input: usize,
}

impl Animated {
    fn mesh(&mut self, stack: &Stack, material: usize) -> usize {
        let (p, i) = stack_mesh(stack);
        self.meshes.push(self.b.mesh(&p, &i, material));
        self.meshes.len() - 1
    }

    /// A part's mesh: the triangles of its surface.
    fn form_mesh(&mut self, form: &Form, material: usize) -> usize {
        let (p, i) = triangles_mesh(form.surface());
        self.meshes.push(self.b.mesh(&p, &i, material));
        self.meshes.len() - 1
    }

    fn link_mesh(&mut self, mesh: &mesh::Mesh, material: usize) -> usize {
        let (p, i) = mesh.flat();
        self.meshes.push(self.b.mesh(&p, &i, material));
        self.meshes.len() - 1
    }

    fn node(&mut self, node: Value) -> usize {
        self.nodes.push(node);
        self.nodes.len() - 1
    }

    /// Key frames of `node` at every sample: its translation, and its
    /// rotation and scale where given.
    fn animate(
        &mut self,
        node: usize,
        translation: Vec<f32>,
        rotation: Option<Vec<f32>>,
        scale: Option<Vec<f32>>,
    ) {
        for (path, data, kind, width) in [
            ("translation", Some(translation), "VEC3", 3),
            ("rotation", rotation, "VEC4", 4),
            ("scale", scale, "VEC3", 3),
        ] {
            let Some(data) = data else { continue };
            let output = self.b.floats(&data, kind, width, None);
            self.samplers
                .push(json!({"input": self.input, "output": output, "interpolation": "LINEAR"}));
            self.channels.push(
                json!({"sampler": self.samplers.len() - 1, "target": {"node": node, "path": path}}),
            );
        }
    }
}

/// The scene, sampled at `rate` Hz: a complete `.glb` file and the
/// warnings of the robot's meshes it leaves out (W0501), or the violation
/// of a joint's limits that refuses its samples.
pub fn glb(
    model: &Model,
    scene: &Scene,
    trajectory: &Trajectory,
    rate: f64,
) -> Result<(Vec<u8>, Vec<MeshNotDrawn>), Box<KinError>> {
    glb_marked(model, scene, trajectory, rate, None)
}

/// [`glb`], with a collision marked: a red cube at where it is, named after
/// the two bodies and the time, shown from that time on.
pub fn glb_marked(
    model: &Model,
    scene: &Scene,
    trajectory: &Trajectory,
    rate: f64,
    collision: Option<&Collision>,
) -> Result<(Vec<u8>, Vec<MeshNotDrawn>), Box<KinError>> {
    let mut b = Builder::default();
    let (tp, ti) = stack_mesh(&scene.table);
    let table = b.mesh(&tp, &ti, TABLE_MATERIAL);
    // The samples and, at each, the tool pose.
    let samples = trajectory.sample(trajectory.picture_rate(rate))?;
    let times: Vec<f32> = samples.iter().map(|s| s.time as f32).collect();
    let tools: Vec<kin::ToolPose> = samples
        .iter()
        .map(|s| kin::tool_pose(&model.robot, &s.positions))
        .collect();
    let input = b.floats(&times, "SCALAR", 1, None);
    let mut a = Animated {
        b,
        meshes: vec![table],
        nodes: vec![json!({"name": model.table.name, "mesh": 0})],
        samplers: Vec::new(),
        channels: Vec::new(),
        input,
    };
    for (k, (part, shape)) in model.parts.iter().zip(&scene.shapes).enumerate() {
        let mesh = a.form_mesh(&shape.local, k % PALETTE.len());
        let (translation, rotation) = part_track(trajectory, &samples, &tools, k, shape, part);
        let node = a.node(json!({"name": part.name, "mesh": mesh}));
        a.animate(node, translation, Some(rotation), None);
    }
    let mut warnings = Vec::new();
    if let RobotKind::Cylindrical { d1 } = model.robot.kind {
        cylindrical_links(&mut a, model, &samples, d1);
        wrist(&mut a, model, &samples, &tools);
    } else {
        warnings = serial_links(&mut a, model, &samples);
    }
    gripper(&mut a, model, scene, trajectory, &samples);
    if let Some(hit) = collision {
        marker(&mut a, hit, &samples);
    }
    Ok((document(a, model), warnings))
}

/// The gripper as the collision checks see it: its body and fingers, boxes
/// in the tool frame, the fingers open or closed on the task's part.
fn gripper(
    a: &mut Animated,
    model: &Model,
    scene: &Scene,
    trajectory: &Trajectory,
    samples: &[crate::traj::Sample],
) {
    let shape = collide::gripper_shape(model, scene);
    let cube = a.link_mesh(&mesh::Mesh::cuboid([1.0; 3]), ROBOT_MATERIAL);
    let boxes: Vec<_> = samples
        .iter()
        .map(|s| {
            let step = trajectory.step_at(s);
            let jaws = collide::jaws(model, scene, &shape, step, s.closed);
            let tool = *Frames::new(&model.robot, &s.positions).get(Mount::Tool);
            (tool, bodies::gripper_boxes(&shape, jaws))
        })
        .collect();
    for k in 0..3 {
        let name = format!(
            "{}/{}",
            model.gripper.name,
            ["body", "finger 1", "finger 2"][k]
        );
        let node = a.node(json!({"name": name, "mesh": cube}));
        let (mut t, mut r, mut sc) = (Vec::new(), Vec::new(), Vec::new());
        let mut previous = None;
        for (tool, b) in &boxes {
            let (_, size, centre) = b[k];
            let at = tool * nalgebra::Translation3::new(centre[0], centre[1], centre[2]);
            let (ti, ri) = links::trs(&at, previous);
            previous = Some(ri);
            t.extend(ti);
            r.extend(ri);
            sc.extend(size.map(|v| v as f32));
        }
        a.animate(node, t, Some(r), Some(sc));
    }
}

/// A collision: a red cube of 20 mm where it is, from its time on (before,
/// scaled to a millionth).
fn marker(a: &mut Animated, hit: &Collision, samples: &[crate::traj::Sample]) {
    let cube = a.link_mesh(&mesh::Mesh::cuboid([0.02; 3]), COLLISION_MATERIAL);
    let name = format!(
        "collision: {} with {} at {} s",
        hit.what,
        hit.other,
        crate::base::rounded(hit.time, 3)
    );
    let node = a.node(json!({"name": name, "mesh": cube}));
    let at = hit.at.map(|v| v as f32);
    let t: Vec<f32> = samples.iter().flat_map(|_| at).collect();
    let sc: Vec<f32> = samples
        .iter()
        .flat_map(|s| [if s.time >= hit.time { 1.0f32 } else { 1e-6 }; 3])
        .collect();
    a.animate(node, t, None, Some(sc));
}

/// A serial robot's links, each node at its joint's frame at every sample
/// (the base's fixed).
fn serial_links(
    a: &mut Animated,
    model: &Model,
    samples: &[crate::traj::Sample],
) -> Vec<MeshNotDrawn> {
    let robot = &model.robot;
    let (nodes, warnings) = links::link_nodes(robot);
    let frames: Vec<Vec<kin::Frame>> = samples
        .iter()
        .map(|s| links::frames(robot, &s.positions))
        .collect();
    for link in nodes {
        let mesh = a.link_mesh(&link.mesh, ROBOT_MATERIAL);
        let Some(i) = link.frame else {
            let (t, r) = links::trs(&kin::base_frame(robot), None);
            a.node(json!({"name": link.name, "mesh": mesh, "translation": t, "rotation": r}));
            continue;
        };
        let node = a.node(json!({"name": link.name, "mesh": mesh}));
        let (mut t, mut r) = (Vec::new(), Vec::new());
        let mut previous = None;
        for f in &frames {
            let (ti, ri) = links::trs(&f[i], previous);
            previous = Some(ri);
            t.extend(ti);
            r.extend(ri);
        }
        a.animate(node, t, Some(r), None);
    }
    warnings
}

/// Where part `k` is at each sample (translations and rotations): in stock
/// until its task (task k) grasps it, in the gripper, then in its final pose.
fn part_track(
    trajectory: &Trajectory,
    samples: &[crate::traj::Sample],
    tools: &[kin::ToolPose],
    k: usize,
    shape: &Shape,
    part: &Part,
) -> (Vec<f32>, Vec<f32>) {
    let mut released = false;
    let mut translation = Vec::with_capacity(samples.len() * 3);
    let mut rotation = Vec::with_capacity(samples.len() * 4);
    for (s, tool) in samples.iter().zip(tools) {
        let step = trajectory.step_at(s);
        let pose = if step.carried == Some(PartId(k)) {
            released = true;
            shape.held_at(tool.position, tool.yaw)
        } else if released || step.task.is_none_or(|t| t > k) {
            shape.final_pose
        } else {
            part.stock
        };
        translation.extend(pose.position.map(|v| v as f32));
        rotation.extend(yaw_quaternion(pose.yaw));
    }
    (translation, rotation)
}

/// The cylindrical robot's column, and its arm turning by θ1 and stretching to a2.
fn cylindrical_links(a: &mut Animated, model: &Model, samples: &[crate::traj::Sample], d1: f64) {
    let base = model.robot.base;
    let column = a.mesh(
        &Stack::prism(
            crate::geom::Region::rectangle(0.08, 0.08).translated(-0.04, -0.04),
            0.0,
            d1 + 0.05,
        ),
        ROBOT_MATERIAL,
    );
    a.node(json!({"name": "column", "mesh": column,
        "translation": base.position.map(|v| v as f32), "rotation": yaw_quaternion(base.yaw)}));
    // The arm: a unit bar along x, turned by θ1, stretched to a2, at the height d1 of the carriage.
    let mesh = a.mesh(&bar(1.0, 0.04, 0.04), ROBOT_MATERIAL);
    let arm = a.node(json!({"name": "arm", "mesh": mesh}));
    let (mut t, mut r, mut sc) = (Vec::new(), Vec::new(), Vec::new());
    for s in samples {
        t.extend([
            base.position[0] as f32,
            base.position[1] as f32,
            (base.position[2] + d1) as f32,
        ]);
        r.extend(yaw_quaternion(base.yaw + s.positions[0]));
        sc.extend([s.positions[1].max(1e-3) as f32, 1.0, 1.0]);
    }
    a.animate(arm, t, Some(r), Some(sc));
}

/// The wrist: a rod from the tool point up by d3 (or a short stub).
fn wrist(
    a: &mut Animated,
    model: &Model,
    samples: &[crate::traj::Sample],
    tools: &[kin::ToolPose],
) {
    let mesh = a.mesh(
        &Stack::prism(
            crate::geom::Region::rectangle(0.02, 0.02).translated(-0.01, -0.01),
            0.0,
            1.0,
        ),
        ROBOT_MATERIAL,
    );
    let node = a.node(json!({"name": "wrist", "mesh": mesh}));
    let (mut t, mut r, mut sc) = (Vec::new(), Vec::new(), Vec::new());
    for (s, tool) in samples.iter().zip(tools) {
        t.extend(tool.position.map(|v| v as f32));
        r.extend(yaw_quaternion(tool.yaw));
        let length = match model.robot.kind {
            RobotKind::Cylindrical { .. } => s.positions[2].max(0.0) + 0.02,
            _ => 0.1,
        };
        sc.extend([1.0, 1.0, length as f32]);
    }
    a.animate(node, t, Some(r), Some(sc));
}

/// The glTF document of the scene, under a root node that turns z up to
/// glTF's y up, packed as GLB.
fn document(mut a: Animated, model: &Model) -> Vec<u8> {
    let children: Vec<usize> = (0..a.nodes.len()).collect();
    let s = std::f64::consts::FRAC_1_SQRT_2 as f32;
    let root = a.node(
        json!({"name": model.program.name, "children": children, "rotation": [-s, 0.0, 0.0, s]}),
    );
    let document = json!({
        "asset": {"version": "2.0", "generator": concat!("asmc ", env!("CARGO_PKG_VERSION"))},
        "scene": 0,
        "scenes": [{"name": model.program.name, "nodes": [root]}],
        "nodes": a.nodes,
        "meshes": a.meshes,
        "materials": materials(),
        "animations": [{"name": "program", "samplers": a.samplers, "channels": a.channels}],
        "buffers": [{"byteLength": a.b.bin.len()}],
        "bufferViews": a.b.views,
        "accessors": a.b.accessors,
    });
    pack(&document, a.b.bin)
}

/// The GLB container: header, JSON chunk, BIN chunk, each 4-byte aligned.
fn pack(document: &Value, mut bin: Vec<u8>) -> Vec<u8> {
    let mut text = serde_json::to_vec(document).unwrap_or_default();
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + text.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend(0x4654_6C67u32.to_le_bytes());
    out.extend(2u32.to_le_bytes());
    out.extend((total as u32).to_le_bytes());
    out.extend((text.len() as u32).to_le_bytes());
    out.extend(0x4E4F_534Au32.to_le_bytes());
    out.extend(text);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(0x004E_4942u32.to_le_bytes());
    out.extend(bin);
    out
}
