//! `scene.glb`'s serial robots (issue 13, `docs/pictures.md`): one node per
//! link moving with its joint, drawn from a URDF's geometry (primitives and
//! STL meshes, binary and ASCII) or as bars; broken and hostile meshes
//! leave their link to the fallback with W0501, never a panic.

use asmc::diagnostics::SourceFile;
use asmc::emit::gltf::MeshNotDrawn;
use asmc::geom::Scene;
use asmc::sema::model::Model;
use asmc::traj::Trajectory;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn compiled(file: &SourceFile) -> (Model, Trajectory, Scene) {
    let Ok((model, trajectory, _)) = asmc::compile(file) else {
        panic!("{}: does not compile", file.name);
    };
    let Ok(scene) = Scene::build(&model) else {
        panic!("{}: no scene", file.name);
    };
    (model, trajectory, scene)
}

fn scene_glb(file: &SourceFile) -> (Model, Trajectory, Vec<u8>, Vec<MeshNotDrawn>) {
    let (model, trajectory, scene) = compiled(file);
    let (bytes, warnings) =
        asmc::emit::gltf::glb(&model, &scene, &trajectory, 25.0).expect("validated");
    (model, trajectory, bytes, warnings)
}

/// The JSON chunk and the BIN chunk of a `.glb`.
fn chunks(bytes: &[u8]) -> (Value, &[u8]) {
    let u32_at = |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4")) as usize;
    assert_eq!(u32_at(0), 0x4654_6C67, "magic glTF");
    let json_len = u32_at(12);
    let doc = serde_json::from_slice(&bytes[20..20 + json_len]).expect("JSON");
    (doc, &bytes[20 + json_len + 8..])
}

/// The floats of accessor `a`.
fn floats(doc: &Value, bin: &[u8], a: usize) -> Vec<f32> {
    let accessor = &doc["accessors"][a];
    let view = &doc["bufferViews"][accessor["bufferView"].as_u64().expect("view") as usize];
    let offset = view["byteOffset"].as_u64().unwrap_or(0) as usize;
    let width = match accessor["type"].as_str() {
        Some("VEC3") => 3,
        Some("VEC4") => 4,
        _ => 1,
    };
    let count = accessor["count"].as_u64().expect("count") as usize;
    (0..count * width)
        .map(|k| {
            f32::from_le_bytes(
                bin[offset + 4 * k..offset + 4 * k + 4]
                    .try_into()
                    .expect("4"),
            )
        })
        .collect()
}

fn node<'a>(doc: &'a Value, name: &str) -> (usize, &'a Value) {
    doc["nodes"]
        .as_array()
        .expect("nodes")
        .iter()
        .enumerate()
        .find(|(_, n)| n["name"] == name)
        .unwrap_or_else(|| panic!("no node {name}: {:?}", node_names(doc)))
}

fn node_names(doc: &Value) -> Vec<String> {
    doc["nodes"]
        .as_array()
        .expect("nodes")
        .iter()
        .map(|n| n["name"].as_str().unwrap_or("").to_string())
        .collect()
}

/// A node's mesh positions: the count, min and max.
fn positions(doc: &Value, name: &str) -> (u64, [f64; 3], [f64; 3]) {
    let (_, n) = node(doc, name);
    let mesh = &doc["meshes"][n["mesh"].as_u64().expect("a mesh") as usize];
    let a = &doc["accessors"][mesh["primitives"][0]["attributes"]["POSITION"]
        .as_u64()
        .expect("positions") as usize];
    let v = |key: &str| -> [f64; 3] { [0, 1, 2].map(|k| a[key][k].as_f64().expect("a bound")) };
    (a["count"].as_u64().expect("count"), v("min"), v("max"))
}

/// The channels of node `i`: path → output accessor.
fn channels(doc: &Value, i: usize) -> Vec<(String, usize)> {
    let animation = &doc["animations"][0];
    animation["channels"]
        .as_array()
        .expect("channels")
        .iter()
        .filter(|c| c["target"]["node"] == i)
        .map(|c| {
            let sampler = &animation["samplers"][c["sampler"].as_u64().expect("sampler") as usize];
            (
                c["target"]["path"].as_str().expect("path").to_string(),
                sampler["output"].as_u64().expect("output") as usize,
            )
        })
        .collect()
}

fn example(name: &str) -> SourceFile {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    SourceFile::new(
        format!("examples/{name}.asm"),
        std::fs::read_to_string(&path).expect("readable"),
    )
}

const UR5E_JOINTS: [&str; 6] = ["base", "shoulder", "elbow", "wrist1", "wrist2", "wrist3"];

#[test]
fn the_ur5e_example_moves_one_node_per_link_with_its_joint() {
    let (model, trajectory, bytes, warnings) = scene_glb(&example("ur5e-pendulum"));
    assert!(warnings.is_empty(), "{warnings:?}");
    let (doc, bin) = chunks(&bytes);
    let samples = trajectory
        .sample(trajectory.picture_rate(25.0))
        .expect("validated");
    assert!(samples.len() > 1000, "{} samples", samples.len());
    // The base (fixed), the six joints and the tool; the old lone "wrist" is gone.
    let mut names: Vec<String> = vec!["Arm".into()];
    names.extend(UR5E_JOINTS.iter().map(|j| format!("Arm/{j}")));
    names.push("Arm/tool".into());
    let all = node_names(&doc);
    let robot: Vec<&String> = all.iter().filter(|n| n.starts_with("Arm")).collect();
    assert_eq!(robot, names.iter().collect::<Vec<_>>());
    assert!(!all.iter().any(|n| n == "wrist"));
    assert!(
        channels(&doc, node(&doc, "Arm").0).is_empty(),
        "the base does not move"
    );
    // The bars' radius: 4 % of the joint origins' distances, DH's d1, |a2|, then
    // (a3, d4) in one row's origin, d5, d6, and the 150 mm tool: 1.351 m, 54 mm.
    let length = 0.1625 + 0.425 + 0.3922f64.hypot(0.1333) + 0.0997 + 0.0996 + 0.150;
    let radius = asmc::emit::gltf::bar_radius(&model.robot);
    assert!((radius - 0.04 * length).abs() < 1e-9, "{radius}");
    assert!((radius - 0.05404).abs() < 1e-5, "{radius}");
    let base = asmc::kin::base_frame(&model.robot);
    for (k, name) in names[1..].iter().enumerate() {
        let (i, _) = node(&doc, name);
        let tracks = channels(&doc, i);
        let paths: Vec<&str> = tracks.iter().map(|(p, _)| p.as_str()).collect();
        assert_eq!(paths, ["translation", "rotation"], "{name}");
        let t = floats(&doc, bin, tracks[0].1);
        let r = floats(&doc, bin, tracks[1].1);
        assert_eq!(t.len(), 3 * samples.len(), "{name}: a key per sample");
        assert_eq!(r.len(), 4 * samples.len(), "{name}: a key per sample");
        // At three samples, the key is the chain's frame (k = 6: the flange).
        for s in [0, samples.len() / 3, samples.len() - 1] {
            let frame = base * model.robot.chain.frames(&samples[s].positions)[k];
            let v = frame.translation.vector;
            for c in 0..3 {
                assert!((t[3 * s + c] as f64 - v[c]).abs() < 1e-6, "{name} at {s}");
            }
            let q = nalgebra::UnitQuaternion::from_rotation_matrix(&frame.rotation);
            let q = [q.i, q.j, q.k, q.w];
            let dot: f64 = (0..4).map(|c| r[4 * s + c] as f64 * q[c]).sum();
            assert!((dot.abs() - 1.0).abs() < 1e-6, "{name} at {s}: {dot}");
        }
        // Neighbouring keys on the same side (interpolation the short way).
        for w in r.chunks(4).collect::<Vec<_>>().windows(2) {
            let dot: f32 = (0..4).map(|c| w[0][c] * w[1][c]).sum();
            assert!(dot >= 0.0, "{name}");
        }
    }
    // The tool bar ends at the tool point: the flange's key moved by the tool frame.
    let (tool_count, _, max) = positions(&doc, "Arm/tool");
    assert!(tool_count > 0);
    assert!((max[2] - (0.150 + 0.5 * radius)).abs() < 1e-6, "{max:?}");
}

/// A binary STL of `triangles`.
fn binary_stl(triangles: &[[f32; 9]]) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend((triangles.len() as u32).to_le_bytes());
    for t in triangles {
        out.extend([0u8; 12]);
        for v in t {
            out.extend(v.to_le_bytes());
        }
        out.extend([0u8; 2]);
    }
    out
}

fn visual(geometry: &str) -> String {
    format!("<visual><geometry>{geometry}</geometry></visual>")
}

/// A directory with the project's UR5e URDF given visual geometry: a box on
/// the base, a cylinder on the shoulder, a binary STL (in mm, scaled) on the
/// forearm, an ASCII STL on wrist 1, a truncated, a hostile, a junk and a
/// 64 MiB + 1 STL on wrist 2 (its collision cylinder removed), a DAE on wrist
/// 3; and a program.
fn urdf_cell(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).expect("a directory");
    let t = [0.0, 0.0, 0.0, 100.0, 0.0, 0.0, 0.0, 50.0, 0.0];
    let u = [0.0, 0.0, 0.0, 0.0, 50.0, 0.0, 0.0, 0.0, 25.0];
    std::fs::write(dir.join("bin.stl"), binary_stl(&[t, u])).expect("write");
    std::fs::write(
        dir.join("text.stl"),
        "solid w\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0.01 0 0\n   vertex 0 0.02 0.03\n  endloop\n endfacet\nendsolid w\n",
    )
    .expect("write");
    let good = binary_stl(&[t, u]);
    std::fs::write(dir.join("cut.stl"), &good[..good.len() - 7]).expect("write");
    let mut huge = good.clone();
    huge[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
    std::fs::write(dir.join("huge.stl"), huge).expect("write");
    std::fs::write(
        dir.join("junk.stl"),
        b"solid x\n facet outer loop vertex 1 2",
    )
    .expect("write");
    std::fs::write(dir.join("m.dae"), "<COLLADA/>").expect("write");
    // 64 MiB + 1 byte (sparse: nothing written), refused before it is read.
    std::fs::File::create(dir.join("big.stl"))
        .and_then(|f| f.set_len(64 * 1024 * 1024 + 1))
        .expect("a large file");
    let urdf = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/urdf/ur5e.urdf"
    ))
    .expect("the URDF");
    let add = |urdf: String, link: &str, extra: &str| {
        let tag = format!("<link name=\"{link}\">");
        assert!(urdf.contains(&tag), "{link}");
        urdf.replacen(&tag, &format!("{tag}\n{extra}"), 1)
    };
    let urdf = add(
        urdf,
        "base_link",
        "<visual><origin xyz=\"0 0 0.01\"/><geometry><box size=\"0.2 0.2 0.02\"/></geometry></visual>",
    );
    let urdf = add(
        urdf,
        "shoulder_link",
        &visual("<cylinder radius=\"0.05\" length=\"0.1\"/>"),
    );
    let urdf = add(
        urdf,
        "forearm_link",
        &visual("<mesh filename=\"bin.stl\" scale=\"0.001 0.001 0.001\"/>"),
    );
    let urdf = add(
        urdf,
        "wrist_1_link",
        &visual("<mesh filename=\"text.stl\"/>"),
    );
    let wrist2 = ["cut.stl", "huge.stl", "junk.stl", "big.stl"]
        .map(|f| visual(&format!("<mesh filename=\"{f}\"/>")))
        .join("\n");
    let start = urdf.find("<link name=\"wrist_2_link\">").expect("wrist 2");
    let end = start + urdf[start..].find("</link>").expect("its end");
    let urdf = format!(
        "{}<link name=\"wrist_2_link\">\n{wrist2}\n{}",
        &urdf[..start],
        &urdf[end..]
    );
    let urdf = add(urdf, "wrist_3_link", &visual("<mesh filename=\"m.dae\"/>"));
    std::fs::write(dir.join("arm.urdf"), urdf).expect("write");
    std::fs::write(
        dir.join("cell.asm"),
        "units mm deg\n\npart P1 = box(40, 40, 20)\n\nworkcell Cell {\n  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)\n  robot Arm urdf \"arm.urdf\" {\n    tool (0, 0, 150)\n    amax 180 deg/s2\n  }\n  gripper Grip opening 0..130 actuation 0.2 s\n  stock P1 at (400, 200, 0)\n}\n\nprogram Move on Cell {\n  T1 \"Move P1.\" {\n    pick P1\n    place P1 on Table at (450, -150, 0)\n  }\n}\n",
    )
    .expect("write");
    dir
}

fn close(a: [f64; 3], b: [f64; 3]) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6)
}

#[test]
fn a_urdf_robot_is_drawn_from_its_visuals_stl_meshes_and_fallbacks() {
    let dir = urdf_cell("render_links_urdf");
    let path = dir.join("cell.asm");
    let file = SourceFile::new(
        path.display().to_string(),
        std::fs::read_to_string(&path).expect("the program"),
    );
    let (_, trajectory, bytes, warnings) = scene_glb(&file);
    let (doc, _) = chunks(&bytes);
    // The base's visual box, 0.2 × 0.2 × 0.02 m raised by 0.01: 8 corners (its
    // collision cylinder is not drawn).
    let (n, lo, hi) = positions(&doc, "Arm/base_link");
    assert_eq!(n, 8);
    assert!(
        close(lo, [-0.1, -0.1, 0.0]) && close(hi, [0.1, 0.1, 0.02]),
        "{lo:?} {hi:?}"
    );
    // The shoulder's visual cylinder r 0.05, length 0.1: 20 segments × 2 rings + 2 poles.
    let (n, lo, hi) = positions(&doc, "Arm/shoulder_link");
    assert_eq!(n, 42);
    assert!(
        close(lo, [-0.05, -0.05, -0.05]) && close(hi, [0.05, 0.05, 0.05]),
        "{lo:?} {hi:?}"
    );
    // The upper arm has no visual: its collision cylinder (r 0.054, length 0.425 along x).
    let (n, lo, hi) = positions(&doc, "Arm/upper_arm_link");
    assert_eq!(n, 42);
    assert!(close(lo, [-0.425, -0.054, 0.138 - 0.054]), "{lo:?}");
    assert!((hi[0] - 0.0).abs() < 1e-6, "{hi:?}");
    // The binary STL: 2 triangles of up to 100 mm, scaled to metres.
    let (n, lo, hi) = positions(&doc, "Arm/forearm_link");
    assert_eq!(n, 6);
    assert!(
        close(lo, [0.0, 0.0, 0.0]) && close(hi, [0.1, 0.05, 0.025]),
        "{lo:?} {hi:?}"
    );
    // The ASCII STL: 1 triangle.
    let (n, _, hi) = positions(&doc, "Arm/wrist_1_link");
    assert_eq!(n, 3);
    assert!(close(hi, [0.01, 0.02, 0.03]), "{hi:?}");
    // Wrist 2 has only broken meshes: its joint drawn as a bar.
    let (n, _, _) = positions(&doc, "Arm/wrist_2_joint");
    assert!(n > 42, "{n}");
    // Wrist 3's DAE is not read: its collision cylinder instead.
    let (n, _, _) = positions(&doc, "Arm/wrist_3_link");
    assert_eq!(n, 42);
    // Every animated robot node has a key per sample.
    let samples = trajectory
        .sample(trajectory.picture_rate(25.0))
        .expect("validated")
        .len();
    for name in [
        "Arm/shoulder_link",
        "Arm/upper_arm_link",
        "Arm/forearm_link",
        "Arm/wrist_1_link",
        "Arm/wrist_2_joint",
        "Arm/wrist_3_link",
        "Arm/tool",
    ] {
        let (i, _) = node(&doc, name);
        let doc_accessors = &doc["accessors"];
        for (_, output) in channels(&doc, i) {
            assert_eq!(doc_accessors[output]["count"], samples, "{name}");
        }
    }
    // Five meshes left out, each with W0501 and why.
    let why: Vec<(String, &str)> = warnings
        .iter()
        .map(|w| {
            (
                Path::new(&w.path)
                    .file_name()
                    .expect("a name")
                    .to_string_lossy()
                    .into_owned(),
                w.why.as_str(),
            )
        })
        .collect();
    assert_eq!(why.len(), 5, "{why:?}");
    assert_eq!(why[0].0, "cut.stl");
    assert!(
        why[0]
            .1
            .contains("2 triangles, which takes 184 bytes, but the file has 177"),
        "{}",
        why[0].1
    );
    assert_eq!(why[1].0, "huge.stl");
    assert!(
        why[1]
            .1
            .contains("4294967295 triangles, over the limit of 2000000"),
        "{}",
        why[1].1
    );
    assert_eq!(why[2].0, "junk.stl");
    assert!(why[2].1.contains("truncated"), "{}", why[2].1);
    assert_eq!(why[3].0, "big.stl");
    assert!(
        why[3]
            .1
            .contains("67108865 bytes, over the limit of 67108864"),
        "{}",
        why[3].1
    );
    assert_eq!(why[4].0, "m.dae");
    assert!(why[4].1.contains("STL meshes only"), "{}", why[4].1);
    let code = miette::Diagnostic::code(&warnings[0]).map(|c| c.to_string());
    assert_eq!(code.as_deref(), Some("asmc::W0501"));

    // Through the binary: the warnings on standard error, exit 0, the scene written.
    let out = dir.join("out");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_asmc"))
        .env("NO_COLOR", "1")
        .args(["render", "-o"])
        .arg(&out)
        .arg(&path)
        .output()
        .expect("asmc runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(0), "{stderr}");
    assert_eq!(stderr.matches("asmc::W0501").count(), 5, "{stderr}");
    assert_eq!(
        std::fs::read(out.join("scene.glb")).expect("scene.glb"),
        bytes
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_urdf_without_geometry_is_drawn_as_bars() {
    let dir = urdf_cell("render_links_bare");
    // The shipped UR5e URDF, its collision geometry stripped.
    let urdf = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/urdf/ur5e.urdf"
    ))
    .expect("the URDF");
    let mut bare = String::new();
    let mut rest = urdf.as_str();
    while let Some(start) = rest.find("<collision>") {
        bare.push_str(&rest[..start]);
        let end = rest[start..].find("</collision>").expect("its end") + start;
        rest = &rest[end + "</collision>".len()..];
    }
    bare.push_str(rest);
    std::fs::write(dir.join("arm.urdf"), bare).expect("write");
    let path = dir.join("cell.asm");
    let file = SourceFile::new(
        path.display().to_string(),
        std::fs::read_to_string(&path).expect("the program"),
    );
    let (model, _, bytes, warnings) = scene_glb(&file);
    assert!(model.robot.meshes.is_empty());
    assert!(warnings.is_empty());
    let (doc, _) = chunks(&bytes);
    let names = node_names(&doc);
    let robot: Vec<&str> = names
        .iter()
        .filter(|n| n.starts_with("Arm"))
        .map(|n| n.as_str())
        .collect();
    assert_eq!(
        robot,
        [
            "Arm",
            "Arm/shoulder_pan_joint",
            "Arm/shoulder_lift_joint",
            "Arm/elbow_joint",
            "Arm/wrist_1_joint",
            "Arm/wrist_2_joint",
            "Arm/wrist_3_joint",
            "Arm/tool"
        ]
    );
    // The elbow's bar runs 0.3922 m along −x to wrist 1 (its housing and caps around it).
    let r = asmc::emit::gltf::bar_radius(&model.robot);
    let (_, lo, _) = positions(&doc, "Arm/elbow_joint");
    assert!((lo[0] - (-0.3922 - r)).abs() < 1e-6, "{lo:?}");
    std::fs::remove_dir_all(&dir).ok();
}
