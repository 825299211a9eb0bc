//! The compiled program as an animated 3D scene: glTF 2.0 binary (`.glb`).
//!
//! Parts are meshes (each slab of a solid's stack as a prism: top and bottom
//! triangles, side quads), the table too. The robot is drawn as the
//! cylindrical robot's links — a column, an arm turning and stretching, a
//! wrist rod — driven by the compiled joints; a serial robot as its tool
//! only. Every part follows its stock pose, the gripper while carried, then
//! its final pose. Units are metres, z up (glTF's y up is reached by one
//! rotation at the root).

use crate::geom::{Scene, Stack};
use crate::kin;
use crate::sema::model::{Model, PartId, RobotKind};
use crate::traj::Trajectory;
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
    let (mut p, mut i): (Vec<f32>, Vec<u32>) = (Vec::new(), Vec::new());
    let vertex = |p: &mut Vec<f32>, v: [f64; 3]| -> u32 {
        p.extend(v.map(|c| c as f32));
        (p.len() / 3 - 1) as u32
    };
    for slab in &stack.slabs {
        for [a, b, c] in slab.region.triangles() {
            for (z, flip) in [(slab.z1, false), (slab.z0, true)] {
                let ids = [a, b, c].map(|q| vertex(&mut p, [q[0], q[1], z]));
                if flip {
                    i.extend([ids[0], ids[2], ids[1]]);
                } else {
                    i.extend(ids);
                }
            }
        }
        for outline in slab.region.polygons() {
            for ring in std::iter::once(&outline.exterior).chain(&outline.holes) {
                for w in ring.windows(2) {
                    let (a, b) = (w[0], w[1]);
                    let q = [
                        vertex(&mut p, [a[0], a[1], slab.z0]),
                        vertex(&mut p, [b[0], b[1], slab.z0]),
                        vertex(&mut p, [b[0], b[1], slab.z1]),
                        vertex(&mut p, [a[0], a[1], slab.z1]),
                    ];
                    i.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
                }
            }
        }
    }
    (p, i)
}

/// A box `[0, x] × [−y/2, y/2] × [−z/2, z/2]` (a link along x).
fn bar(x: f64, y: f64, z: f64) -> (Vec<f32>, Vec<u32>) {
    let region = crate::geom::Region::rectangle(x, y).translated(0.0, -y / 2.0);
    stack_mesh(&Stack::prism(region, -z / 2.0, z / 2.0))
}

fn yaw_quaternion(yaw: f64) -> [f32; 4] {
    let h = yaw / 2.0;
    [0.0, 0.0, h.sin() as f32, h.cos() as f32]
}

/// The scene, sampled at `rate` Hz: a complete `.glb` file.
pub fn glb(model: &Model, scene: &Scene, trajectory: &Trajectory, rate: f64) -> Vec<u8> {
    let mut b = Builder::default();
    let palette = [
        [0.27, 0.51, 0.71],
        [0.87, 0.49, 0.20],
        [0.33, 0.66, 0.41],
        [0.60, 0.45, 0.70],
        [0.80, 0.37, 0.37],
        [0.35, 0.70, 0.75],
        [0.85, 0.75, 0.30],
        [0.55, 0.55, 0.55],
    ];
    let mut materials: Vec<Value> = palette
        .iter()
        .map(|c| json!({"pbrMetallicRoughness": {"baseColorFactor": [c[0], c[1], c[2], 1.0], "metallicFactor": 0.1, "roughnessFactor": 0.7}}))
        .collect();
    materials.push(json!({"name": "table", "pbrMetallicRoughness": {"baseColorFactor": [0.85, 0.85, 0.82, 1.0], "metallicFactor": 0.0}}));
    materials.push(json!({"name": "robot", "pbrMetallicRoughness": {"baseColorFactor": [0.25, 0.25, 0.28, 1.0], "metallicFactor": 0.6}}));
    let (table_material, robot_material) = (palette.len(), palette.len() + 1);

    let mut meshes = Vec::new();
    let mut nodes: Vec<Value> = Vec::new();
    let (tp, ti) = stack_mesh(&scene.table);
    meshes.push(b.mesh(&tp, &ti, table_material));
    nodes.push(json!({"name": model.table.name, "mesh": 0}));

    // The samples and, at each, the tool pose and the part in the gripper.
    let samples = trajectory.sample(trajectory.picture_rate(rate));
    let times: Vec<f32> = samples.iter().map(|s| s.time as f32).collect();
    let tools: Vec<kin::ToolPose> = samples
        .iter()
        .map(|s| kin::tool_pose(&model.robot, &s.positions))
        .collect();

    let mut channels = Vec::new();
    let mut samplers = Vec::new();
    let input = b.floats(&times, "SCALAR", 1, None);
    let mut animate = |b: &mut Builder,
                       node: usize,
                       translation: Vec<f32>,
                       rotation: Option<Vec<f32>>,
                       scale: Option<Vec<f32>>| {
        for (path, data, kind, width) in [
            ("translation", Some(translation), "VEC3", 3),
            ("rotation", rotation, "VEC4", 4),
            ("scale", scale, "VEC3", 3),
        ] {
            let Some(data) = data else { continue };
            let output = b.floats(&data, kind, width, None);
            samplers.push(json!({"input": input, "output": output, "interpolation": "LINEAR"}));
            channels.push(
                json!({"sampler": samplers.len() - 1, "target": {"node": node, "path": path}}),
            );
        }
    };

    for (k, (part, shape)) in model.parts.iter().zip(&scene.shapes).enumerate() {
        let (p, i) = stack_mesh(&shape.local);
        meshes.push(b.mesh(&p, &i, k % palette.len()));
        // Where the part is at each sample: in stock until its task (task k)
        // grasps it, in the gripper, then in its final pose.
        let mut released = false;
        let mut translation = Vec::with_capacity(samples.len() * 3);
        let mut rotation = Vec::with_capacity(samples.len() * 4);
        for (s, tool) in samples.iter().zip(&tools) {
            let step = trajectory.step_of(&trajectory.segments[s.segment]);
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
        nodes.push(json!({"name": part.name, "mesh": meshes.len() - 1}));
        animate(&mut b, nodes.len() - 1, translation, Some(rotation), None);
    }

    // The robot's links.
    let base = model.robot.base;
    if let RobotKind::Cylindrical { d1 } = model.robot.kind {
        let (cp, ci) = stack_mesh(&Stack::prism(
            crate::geom::Region::rectangle(0.08, 0.08).translated(-0.04, -0.04),
            0.0,
            d1 + 0.05,
        ));
        meshes.push(b.mesh(&cp, &ci, robot_material));
        nodes.push(json!({"name": "column", "mesh": meshes.len() - 1,
            "translation": base.position.map(|v| v as f32), "rotation": yaw_quaternion(base.yaw)}));
        // The arm: a unit bar along x, turned by θ1, stretched to a2, at the height d1 − d3 … of the carriage.
        let (ap, ai) = bar(1.0, 0.04, 0.04);
        meshes.push(b.mesh(&ap, &ai, robot_material));
        nodes.push(json!({"name": "arm", "mesh": meshes.len() - 1}));
        let (mut t, mut r, mut sc) = (Vec::new(), Vec::new(), Vec::new());
        for s in &samples {
            t.extend([
                base.position[0] as f32,
                base.position[1] as f32,
                (base.position[2] + d1) as f32,
            ]);
            r.extend(yaw_quaternion(base.yaw + s.positions[0]));
            sc.extend([s.positions[1].max(1e-3) as f32, 1.0, 1.0]);
        }
        animate(&mut b, nodes.len() - 1, t, Some(r), Some(sc));
    }
    // The wrist: a rod from the tool point up by d3 (or a short stub).
    let (wp, wi) = stack_mesh(&Stack::prism(
        crate::geom::Region::rectangle(0.02, 0.02).translated(-0.01, -0.01),
        0.0,
        1.0,
    ));
    meshes.push(b.mesh(&wp, &wi, robot_material));
    nodes.push(json!({"name": "wrist", "mesh": meshes.len() - 1}));
    let (mut t, mut r, mut sc) = (Vec::new(), Vec::new(), Vec::new());
    for (s, tool) in samples.iter().zip(&tools) {
        t.extend(tool.position.map(|v| v as f32));
        r.extend(yaw_quaternion(tool.yaw));
        let length = match model.robot.kind {
            RobotKind::Cylindrical { .. } => s.positions[2].max(0.0) + 0.02,
            RobotKind::Serial => 0.1,
        };
        sc.extend([1.0, 1.0, length as f32]);
    }
    animate(&mut b, nodes.len() - 1, t, Some(r), Some(sc));

    let children: Vec<usize> = (0..nodes.len()).collect();
    // glTF is y up: the world's z up is reached by −90° about x at the root.
    let s = std::f64::consts::FRAC_1_SQRT_2 as f32;
    nodes.push(
        json!({"name": model.program.name, "children": children, "rotation": [-s, 0.0, 0.0, s]}),
    );
    let root = nodes.len() - 1;
    let document = json!({
        "asset": {"version": "2.0", "generator": concat!("asmc ", env!("CARGO_PKG_VERSION"))},
        "scene": 0,
        "scenes": [{"name": model.program.name, "nodes": [root]}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "animations": [{"name": "program", "samplers": samplers, "channels": channels}],
        "buffers": [{"byteLength": b.bin.len()}],
        "bufferViews": b.views,
        "accessors": b.accessors,
    });
    pack(&document, b.bin)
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
