//! The pictures of `asmc render` on the examples: well-formed SVG, one
//! footprint per part, one edge per constraint, one plot per joint and one
//! boundary per task change, the pendulum's 18 overlaps, byte-identical runs.

use asmc::diagnostics::SourceFile;
use asmc::geom::Scene;
use asmc::plan::Plan;
use asmc::sema::model::Model;
use asmc::traj::Trajectory;

const EXAMPLES: [&str; 5] = ["sample4", "random8", "best7", "worst7", "pendulum"];

fn source(name: &str) -> SourceFile {
    let path = format!("{}/examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    SourceFile::new(
        format!("examples/{name}.asm"),
        std::fs::read_to_string(&path).expect("readable"),
    )
}

struct Compiled {
    model: Model,
    plan: Plan,
    trajectory: Trajectory,
    scene: Scene,
}

fn compiled(name: &str) -> Compiled {
    let file = source(name);
    let Ok((_, plan, _)) = asmc::plan(&file) else {
        panic!("{name}: does not plan");
    };
    let Ok((model, trajectory, _)) = asmc::compile(&file) else {
        panic!("{name}: does not compile");
    };
    let Ok(scene) = Scene::build(&model) else {
        panic!("{name}: no scene");
    };
    Compiled {
        model,
        plan,
        trajectory,
        scene,
    }
}

fn render(c: &Compiled) -> Vec<(String, String)> {
    asmc::emit::render::render(&c.model, &c.plan, &c.trajectory, &c.scene)
        .expect("the samples pass the validator")
}

fn file<'a>(files: &'a [(String, String)], name: &str) -> &'a str {
    files
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, text)| text.as_str())
        .unwrap_or_else(|| panic!("no {name}"))
}

/// Check that `text` is well-formed enough: one root element, tags balanced
/// and named alike, quoted attributes, entities known; the XML declaration
/// and comments skipped. Returns the number of elements.
fn well_formed(text: &str) -> Result<usize, String> {
    let mut stack: Vec<&str> = Vec::new();
    let mut elements = 0;
    let mut roots = 0;
    let mut rest = text;
    let check_text = |t: &str| -> Result<(), String> {
        let mut s = t;
        while let Some(at) = s.find('&') {
            s = &s[at..];
            let end = s.find(';').ok_or("`&` without `;`")?;
            let entity = &s[1..end];
            let known = matches!(entity, "amp" | "lt" | "gt" | "quot" | "apos")
                || (entity.starts_with('#') && entity.len() > 1);
            if !known {
                return Err(format!("unknown entity &{entity};"));
            }
            s = &s[end + 1..];
        }
        if t.contains('>') {
            return Err("a raw `>` in text".into());
        }
        Ok(())
    };
    if let Some(after) = rest.strip_prefix("<?xml") {
        let end = after.find("?>").ok_or("unterminated XML declaration")?;
        rest = &after[end + 2..];
    }
    while let Some(open) = rest.find('<') {
        let (before, after) = rest.split_at(open);
        if stack.is_empty() && !before.trim().is_empty() {
            return Err(format!("text outside the root: {:?}", before.trim()));
        }
        check_text(before)?;
        if let Some(comment) = after.strip_prefix("<!--") {
            let end = comment.find("-->").ok_or("unterminated comment")?;
            rest = &comment[end + 3..];
            continue;
        }
        // The end of the tag, outside quoted attribute values.
        let mut quoted = false;
        let mut end = None;
        for (k, c) in after.char_indices() {
            match c {
                '"' => quoted = !quoted,
                '<' if !quoted && k > 0 => return Err("`<` inside a tag".into()),
                '>' if !quoted => {
                    end = Some(k);
                    break;
                }
                _ => {}
            }
        }
        let end = end.ok_or("unterminated tag")?;
        let tag = &after[1..end];
        rest = &after[end + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            match stack.pop() {
                Some(open) if open == name.trim() => {}
                Some(open) => return Err(format!("</{name}> closes <{open}>")),
                None => return Err(format!("</{name}> closes nothing")),
            }
            continue;
        }
        let empty = tag.ends_with('/');
        let body = tag.trim_end_matches('/');
        let name = body
            .split_whitespace()
            .next()
            .ok_or("a tag without a name")?;
        if !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | ':' | '.'))
        {
            return Err(format!("bad tag name {name:?}"));
        }
        // Attributes: name="value" pairs.
        let mut attrs = body[name.len()..].trim();
        while !attrs.is_empty() {
            let eq = attrs
                .find("=\"")
                .ok_or(format!("bad attribute in <{name}>"))?;
            let close = attrs[eq + 2..]
                .find('"')
                .ok_or(format!("unquoted attribute in <{name}>"))?;
            check_text(&attrs[eq + 2..eq + 2 + close])?;
            attrs = attrs[eq + 2 + close + 1..].trim_start();
        }
        elements += 1;
        if stack.is_empty() {
            roots += 1;
        }
        if !empty {
            stack.push(name);
        }
    }
    if !rest.trim().is_empty() {
        return Err("text after the root".into());
    }
    if let Some(open) = stack.last() {
        return Err(format!("<{open}> is never closed"));
    }
    if roots != 1 {
        return Err(format!("{roots} root elements"));
    }
    Ok(elements)
}

#[test]
fn the_checker_rejects_what_it_should() {
    assert_eq!(
        well_formed("<?xml version=\"1.0\"?>\n<svg><g/></svg>\n"),
        Ok(2)
    );
    assert!(well_formed("<svg><g></svg>").is_err());
    assert!(well_formed("<svg><g></h></svg>").is_err());
    assert!(well_formed("<svg>a & b</svg>").is_err());
    assert!(well_formed("<svg a=b/>").is_err());
    assert!(well_formed("<svg/><svg/>").is_err());
    assert!(well_formed("<svg>").is_err());
}

#[test]
fn every_example_gives_every_picture_well_formed() {
    for name in EXAMPLES {
        let files = render(&compiled(name));
        let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "cg.dot",
                "cg.svg",
                "joints.svg",
                "topview.svg",
                "tree.dot",
                "tree.svg"
            ],
            "{name}"
        );
        for (file, text) in &files {
            if file.ends_with(".svg") {
                assert!(text.starts_with("<?xml"), "{name}/{file}: the header");
                let elements = well_formed(text).unwrap_or_else(|e| panic!("{name}/{file}: {e}"));
                assert!(elements > 3, "{name}/{file}: something is drawn");
                assert!(!text.contains("NaN"), "{name}/{file}");
            }
        }
    }
}

#[test]
fn the_top_view_has_one_footprint_per_part() {
    for name in EXAMPLES {
        let c = compiled(name);
        let files = render(&c);
        let top = file(&files, "topview.svg");
        assert_eq!(
            top.matches("class=\"footprint\"").count(),
            c.model.parts.len(),
            "{name}"
        );
        for part in &c.model.parts {
            let tag = format!("class=\"footprint\" data-part=\"{}\"", part.name);
            assert_eq!(top.matches(&tag).count(), 1, "{name}: {}", part.name);
        }
        assert!(top.contains("fill-rule=\"evenodd\""), "{name}");
        assert!(top.contains(" mm</text>"), "{name}: a scale bar");
        let pairs = c.scene.overlapping_footprints().len();
        assert_eq!(top.matches("class=\"overlap\"").count(), pairs, "{name}");
        assert_eq!(top.matches("class=\"pair\"").count(), pairs, "{name}");
    }
}

#[test]
fn the_pendulum_top_view_highlights_18_overlapping_pairs() {
    let files = render(&compiled("pendulum"));
    let top = file(&files, "topview.svg");
    assert_eq!(top.matches("class=\"overlap\"").count(), 18);
    assert!(top.contains("Overlapping footprints: 18 pairs"));
    assert!(top.contains("data-parts=\"Splate1 Splate2\""));
    assert!(top.contains("data-parts=\"Shaft Lever\""));
    // Every overlap is drawn: no path data is empty.
    for path in top.split("class=\"overlap\"").skip(1) {
        let d = path.split(" d=\"").nth(1).expect("path data");
        assert!(d.starts_with('M'), "{}", &path[..40]);
    }
}

#[test]
fn the_constraint_graph_has_one_edge_per_direct_constraint() {
    for name in EXAMPLES {
        let c = compiled(name);
        let files = render(&c);
        let constraints = c.plan.matrices.direct_constraints();
        let svg = file(&files, "cg.svg");
        assert_eq!(
            svg.matches("class=\"edge\"").count(),
            constraints.len(),
            "{name}"
        );
        assert_eq!(
            svg.matches("class=\"node\"").count(),
            c.plan.parts.len() + 1,
            "{name}"
        );
        let dot = file(&files, "cg.dot");
        for &(i, j) in &constraints {
            assert!(
                dot.contains(&format!("  n{i} -> n{j};\n")),
                "{name}: {i} -> {j}"
            );
            let edge = format!(
                "class=\"edge\" data-from=\"{}\" data-to=\"{}\"",
                c.plan.name(i),
                c.plan.name(j)
            );
            assert!(svg.contains(&edge), "{name}: {edge}");
        }
        assert_eq!(dot.matches(" -> ").count(), constraints.len(), "{name}");
    }
}

#[test]
fn the_assembly_tree_is_cut_at_200_nodes() {
    // sample4: the whole tree of Fig. 5.4, the table and 2 + 3 + 5 + 5 = 15 nodes below it.
    let files = render(&compiled("sample4"));
    let tree = file(&files, "tree.svg");
    assert_eq!(tree.matches("class=\"tree-node").count(), 16);
    assert_eq!(tree.matches("class=\"tree-edge\"").count(), 15);
    assert!(!tree.contains("cut after") && !tree.contains("cut-here"));
    assert!(file(&files, "tree.dot").contains("t15 [label="));
    // worst7 and the pendulum: 5040 and 840 sequences, cut.
    for name in ["worst7", "pendulum"] {
        let files = render(&compiled(name));
        let tree = file(&files, "tree.svg");
        assert_eq!(tree.matches("class=\"tree-node").count(), 201, "{name}");
        assert!(tree.contains("cut after 200 nodes"), "{name}");
        assert!(
            file(&files, "tree.dot").contains("cut after 500 nodes"),
            "{name}"
        );
    }
}

#[test]
fn the_joints_have_one_plot_each_and_a_line_per_task_change() {
    for name in EXAMPLES {
        let c = compiled(name);
        let files = render(&c);
        let joints = file(&files, "joints.svg");
        let samples = c
            .trajectory
            .sample(asmc::emit::render::JOINT_RATE)
            .expect("validated");
        let changes: Vec<&str> = samples
            .windows(2)
            .filter(|w| w[0].task != w[1].task)
            .map(|w| w[1].task.as_str())
            .collect();
        // Each task once, then home.
        assert_eq!(changes.len(), c.model.program.tasks.len(), "{name}");
        assert_eq!(changes.last(), Some(&"home"), "{name}");
        assert_eq!(c.model.robot.joints.len(), 4, "{name}");
        let plots: Vec<&str> = joints.split("<g class=\"plot\"").skip(1).collect();
        assert_eq!(plots.len(), 4, "{name}");
        for (plot, joint) in plots.iter().zip(&c.model.robot.joints) {
            assert!(
                plot.starts_with(&format!(" data-joint=\"{}\"", joint.name)),
                "{name}"
            );
            assert_eq!(
                plot.matches("class=\"boundary\"").count(),
                changes.len(),
                "{name}: {}",
                joint.name
            );
            for task in &changes {
                assert!(
                    plot.contains(&format!("class=\"boundary\" data-task=\"{task}\"")),
                    "{name}: {task}"
                );
            }
            let (unit, speed) = match joint.unit() {
                "rad" => ("position [deg]", "velocity [deg/s]"),
                _ => ("position [mm]", "velocity [mm/s]"),
            };
            assert!(plot.contains(unit) && plot.contains(speed), "{name}");
            assert!(plot.contains("time [s]"), "{name}");
            assert_eq!(plot.matches("class=\"position\"").count(), 1, "{name}");
            assert_eq!(plot.matches("class=\"velocity\"").count(), 1, "{name}");
        }
    }
}

#[test]
fn pictures_are_byte_identical_across_runs() {
    for name in EXAMPLES {
        let first = render(&compiled(name));
        let second = render(&compiled(name));
        assert_eq!(first, second, "{name}");
    }
}

#[test]
fn asmc_render_writes_the_directory() {
    let dir = std::env::temp_dir().join(format!("asmc-render-{}", std::process::id()));
    let out = dir.join("pictures");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args([
            "render",
            &format!("{}/examples/sample4.asm", env!("CARGO_MANIFEST_DIR")),
        ])
        .arg("-o")
        .arg(&out)
        .output()
        .expect("runs");
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let mut written: Vec<String> = std::fs::read_dir(&out)
        .expect("written")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(
        written,
        [
            ".asmc-manifest",
            "cg.dot",
            "cg.svg",
            "joints.svg",
            "scene.glb",
            "topview.svg",
            "tree.dot",
            "tree.svg"
        ]
    );
    let c = compiled("sample4");
    for (name, text) in render(&c) {
        assert_eq!(
            std::fs::read_to_string(out.join(&name)).expect("read"),
            text
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// Check a `.glb` against the glTF 2.0 rules that can be checked offline;
/// returns the JSON document and the animation's times.
fn validate_glb(bytes: &[u8]) -> (serde_json::Value, Vec<f32>) {
    let u32_at =
        |i: usize| u32::from_le_bytes(bytes[i..i + 4].try_into().expect("4 bytes")) as usize;
    assert_eq!(u32_at(0), 0x4654_6C67, "magic glTF");
    assert_eq!(u32_at(4), 2, "version 2");
    assert_eq!(u32_at(8), bytes.len(), "total length");
    let json_len = u32_at(12);
    assert_eq!(u32_at(16), 0x4E4F_534A, "JSON chunk");
    assert_eq!(json_len % 4, 0);
    let doc: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_len]).expect("JSON");
    let bin_at = 20 + json_len;
    let bin_len = u32_at(bin_at);
    assert_eq!(u32_at(bin_at + 4), 0x004E_4942, "BIN chunk");
    assert_eq!(bin_at + 8 + bin_len, bytes.len());
    let bin = &bytes[bin_at + 8..];
    assert!(doc["buffers"][0]["byteLength"].as_u64().expect("a buffer") as usize <= bin_len);
    let views = doc["bufferViews"].as_array().expect("views");
    for v in views {
        let end = v["byteOffset"].as_u64().unwrap_or(0) + v["byteLength"].as_u64().expect("length");
        assert!(end as usize <= bin_len, "a view inside the buffer");
    }
    let floats = |accessor: &serde_json::Value| -> Vec<f32> {
        let view = &views[accessor["bufferView"].as_u64().expect("a view") as usize];
        let offset = view["byteOffset"].as_u64().unwrap_or(0) as usize;
        let width = match accessor["type"].as_str() {
            Some("SCALAR") => 1,
            Some("VEC3") => 3,
            Some("VEC4") => 4,
            other => panic!("type {other:?}"),
        };
        let count = accessor["count"].as_u64().expect("a count") as usize;
        assert!(
            count * width * 4 <= view["byteLength"].as_u64().expect("length") as usize,
            "count fits its view"
        );
        (0..count * width)
            .map(|k| {
                f32::from_le_bytes(
                    bin[offset + 4 * k..offset + 4 * k + 4]
                        .try_into()
                        .expect("4 bytes"),
                )
            })
            .collect()
    };
    for a in doc["accessors"].as_array().expect("accessors") {
        if a["componentType"] == 5126 {
            let data = floats(a);
            let width = a["min"].as_array().expect("min").len();
            for k in 0..width {
                let lo = data
                    .iter()
                    .skip(k)
                    .step_by(width)
                    .copied()
                    .fold(f32::INFINITY, f32::min);
                let hi = data
                    .iter()
                    .skip(k)
                    .step_by(width)
                    .copied()
                    .fold(f32::NEG_INFINITY, f32::max);
                assert_eq!(
                    a["min"][k].as_f64().expect("min") as f32,
                    lo,
                    "min is the data's"
                );
                assert_eq!(
                    a["max"][k].as_f64().expect("max") as f32,
                    hi,
                    "max is the data's"
                );
            }
        }
    }
    let nodes = doc["nodes"].as_array().expect("nodes").len();
    let animation = &doc["animations"][0];
    for c in animation["channels"].as_array().expect("channels") {
        assert!((c["target"]["node"].as_u64().expect("a node") as usize) < nodes);
    }
    let input =
        &doc["accessors"][animation["samplers"][0]["input"].as_u64().expect("input") as usize];
    let times = floats(input);
    (doc, times)
}

#[test]
fn the_animated_scene_is_valid_gltf_timed_like_the_trajectory() {
    for name in ["sample4", "random8", "best7", "worst7", "pendulum"] {
        let Compiled {
            model,
            trajectory,
            scene,
            ..
        } = compiled(name);
        let bytes = asmc::emit::gltf::glb(&model, &scene, &trajectory, 25.0)
            .expect("validated")
            .0;
        let (doc, times) = validate_glb(&bytes);
        assert!(
            times.windows(2).all(|w| w[1] > w[0]),
            "{name}: times increase"
        );
        assert_eq!(times[0], 0.0);
        assert_eq!(
            *times.last().expect("times"),
            trajectory.duration() as f32,
            "{name}"
        );
        let samples = trajectory.sample(25.0).expect("validated");
        assert_eq!(times.len(), samples.len());
        // The table, every part, the robot's column, arm and wrist, the
        // gripper's body and two fingers, the root.
        let nodes = doc["nodes"].as_array().expect("nodes");
        assert_eq!(nodes.len(), 1 + model.parts.len() + 3 + 3 + 1, "{name}");
        assert!(nodes.iter().any(|n| n["name"] == "Grip/finger 2"), "{name}");
        assert_eq!(
            bytes,
            asmc::emit::gltf::glb(&model, &scene, &trajectory, 25.0)
                .expect("validated")
                .0,
            "{name}: deterministic"
        );
    }
}
