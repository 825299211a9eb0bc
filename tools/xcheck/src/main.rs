//! Cross-check of asmc's collision distances against python-fcl: dumps, at
//! samples of each example's trajectory, every robot bar (capsule), gripper
//! box and carried part, and every part present and the table (as their
//! slabs' triangles × z-intervals, in world coordinates), with the distance
//! asmc's parry shapes give for each pair.
use asmc::diagnostics::SourceFile;
use asmc::traj::collide::{self, bodies, shapes};
use nalgebra::Point3;
use parry3d_f64::query;
use serde_json::{Value, json};

fn prisms(stack: &asmc::geom::Stack, pose: &parry3d_f64::math::Isometry<f64>) -> Value {
    let mut out = Vec::new();
    for s in &stack.slabs {
        for t in s.region.triangles() {
            let pts: Vec<[f64; 3]> = [s.z0, s.z1]
                .iter()
                .flat_map(|&z| t.iter().map(move |p| (p[0], p[1], z)))
                .map(|(x, y, z)| {
                    let w = pose * Point3::new(x, y, z);
                    [w.x, w.y, w.z]
                })
                .collect();
            out.push(json!(pts));
        }
    }
    json!(out)
}

fn main() {
    let mut cases = Vec::new();
    for name in [
        "examples/pendulum",
        "examples/ur5e-pendulum",
        "tests/ui/kin/detour_around_wall",
    ] {
        let path = format!("{}/../../{name}.asm", env!("CARGO_MANIFEST_DIR"));
        let file = SourceFile::new(name, std::fs::read_to_string(path).unwrap());
        let (model, scene, _) = asmc::checked_program(&file, "x").ok().unwrap();
        let c = asmc::traj::lower(&model, &scene).ok().unwrap();
        let t = &c.trajectory;
        let shape = collide::gripper_shape(&model, &scene);
        let (links, _) = bodies::links(&model.robot, &shape);
        let samples = t.sample(2.0).unwrap();
        for s in samples.iter().step_by(3) {
            let step = t.step_at(s);
            let frames = bodies::Frames::new(&model.robot, &s.positions);
            let jaws = collide::jaws(&model, &scene, &shape, step, s.closed);
            let grip = bodies::gripper(&model.robot, "Grip", &shape, jaws, 0);
            // Movers: links and gripper boxes.
            let mut movers = Vec::new();
            for b in links.iter().chain(&grip) {
                let p = b.placed(&frames);
                let desc = match &b.form {
                    bodies::Form::Bar { from, to, radius } => {
                        let a = frames.get(from.0) * Point3::from(from.1);
                        let e = frames.get(to.0) * Point3::from(to.1);
                        json!({"kind": "capsule", "a": [a.x, a.y, a.z], "b": [e.x, e.y, e.z], "r": radius})
                    }
                    bodies::Form::Rigid { .. } => {
                        let cub = p.shape.as_cuboid().map(|c| c.half_extents);
                        match cub {
                            Some(h) => {
                                let m = p.pose.to_homogeneous();
                                json!({"kind": "box", "half": [h.x, h.y, h.z], "m": m.as_slice().to_vec()})
                            }
                            None => continue,
                        }
                    }
                };
                movers.push((b.name.clone(), p, desc));
            }
            // What stands: the table and every part not in this task's hands.
            let task = step.task.unwrap_or(model.program.tasks.len());
            let mut standing = Vec::new();
            if let Some(t) = shapes::solid(&scene.table) {
                standing.push((
                    "table".to_string(),
                    t,
                    parry3d_f64::math::Isometry::identity(),
                    &scene.table,
                ));
            }
            for (p, part) in model.parts.iter().enumerate() {
                if p == task {
                    continue;
                }
                let pose = if p < task {
                    scene.shapes[p].final_pose
                } else {
                    part.stock
                };
                let iso = shapes::pose_iso(&pose);
                if let Some(solid) = shapes::solid(&scene.shapes[p].local) {
                    standing.push((part.name.clone(), solid, iso, &scene.shapes[p].local));
                }
            }
            for (mname, p, desc) in &movers {
                for (oname, solid, iso, stack) in &standing {
                    let d = query::distance(&p.pose, &*p.shape, iso, &*solid.shape).unwrap();
                    if d > 0.08 {
                        continue;
                    }
                    cases.push(
                        json!({"case": name, "t": s.time, "mover": mname, "other": oname,
                        "shape": desc, "prisms": prisms(stack, iso), "parry": d}),
                    );
                }
            }
        }
    }
    println!("{}", serde_json::to_string(&cases).unwrap());
}
