//! Mesh parts (docs/geometry.md, section 11): STL files checked, made exact
//! prisms where their faces allow, parry3d bodies otherwise; footprints and
//! volumes against closed forms; a mesh of a box planned and checked as the
//! box; parts turned off the vertical; and the meshes of the shipped example
//! `examples/meshes.asm`, which this file generates (`ASMC_BLESS=1` writes
//! them again).

use asmc::diagnostics::SourceFile;
use asmc::geom::{Form, import};
use asmc::sema::model::MeshSolid;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// A triangle soup, wound counter-clockwise seen from outside (mm).
type Soup = Vec<[[f64; 3]; 3]>;

/// The polygon (counter-clockwise, convex or not, fanned from its first
/// corner only when convex: an L is cut at its inner corner) extruded over
/// `z ∈ [0, h]`.
fn extrusion(polygon: &[[f64; 2]], h: f64) -> Soup {
    let region = asmc::geom::Region::polygon(polygon);
    let mut out = Soup::new();
    for [a, b, c] in region.triangles() {
        out.push([[a[0], a[1], h], [b[0], b[1], h], [c[0], c[1], h]]);
        out.push([[a[0], a[1], 0.0], [c[0], c[1], 0.0], [b[0], b[1], 0.0]]);
    }
    let n = polygon.len();
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        let q = [
            [a[0], a[1], 0.0],
            [b[0], b[1], 0.0],
            [b[0], b[1], h],
            [a[0], a[1], h],
        ];
        out.push([q[0], q[1], q[2]]);
        out.push([q[0], q[2], q[3]]);
    }
    out
}

/// A solid of revolution about z: the profile's `(radius, z)` corners from
/// the bottom of the axis around to its top, `n` facets around.
fn lathe(profile: &[(f64, f64)], n: usize) -> Soup {
    let at = |r: f64, z: f64, k: usize| {
        // The seam's corners are the first ones, exactly.
        let a = 2.0 * PI * (k % n) as f64 / n as f64;
        [r * a.cos(), r * a.sin(), z]
    };
    let mut out = Soup::new();
    for w in profile.windows(2) {
        let ((r0, z0), (r1, z1)) = (w[0], w[1]);
        for k in 0..n {
            let (p00, p01) = (at(r0, z0, k), at(r0, z0, k + 1));
            let (p10, p11) = (at(r1, z1, k), at(r1, z1, k + 1));
            if r0 > 0.0 {
                out.push([p00, p01, p11]);
            }
            if r1 > 0.0 {
                out.push([p00, p11, p10]);
            }
        }
    }
    out
}

/// Turned by a quarter turn about y: (x, y, z) → (z, y, −x), then raised by `lift`.
fn lying(soup: Soup, lift: f64) -> Soup {
    soup.into_iter()
        .map(|t| t.map(|p| [p[2], p[1], lift - p[0]]))
        .collect()
}

fn translated(soup: Soup, d: [f64; 3]) -> Soup {
    soup.into_iter()
        .map(|t| t.map(|p| [p[0] + d[0], p[1] + d[1], p[2] + d[2]]))
        .collect()
}

/// A binary STL of the soup.
fn stl(soup: &Soup) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out[..24].copy_from_slice(b"asmc tests/meshes.rs    ");
    out.extend((soup.len() as u32).to_le_bytes());
    for t in soup {
        out.extend([0u8; 12]);
        for p in t {
            for c in p {
                out.extend((*c as f32).to_le_bytes());
            }
        }
        out.extend([0u8; 2]);
    }
    out
}

/// The checked form of a soup in mm.
fn form(soup: &Soup) -> Form {
    let mesh = asmc::geom::stl::parse(&stl(soup)).expect("a binary STL");
    let solid = MeshSolid {
        file: "test.stl".into(),
        mesh,
        scale: 1e-3,
        span: Default::default(),
    };
    import::form(&import::weld(&solid).expect("a closed mesh")).expect("a form")
}

/// The shipped example's meshes: the bracket (an L standing up), the motor
/// housing (a flange under a body, 48 facets around) and the shaft (a
/// cylinder of 24 facets lying along x).
fn example_meshes() -> Vec<(&'static str, Soup)> {
    let bracket = extrusion(
        &[
            [0.0, 0.0],
            [60.0, 0.0],
            [60.0, 10.0],
            [10.0, 10.0],
            [10.0, 50.0],
            [0.0, 50.0],
        ],
        40.0,
    );
    let housing = lathe(
        &[
            (0.0, 0.0),
            (30.0, 0.0),
            (30.0, 8.0),
            (22.0, 8.0),
            (22.0, 58.0),
            (0.0, 58.0),
        ],
        48,
    );
    let shaft = lying(
        lathe(&[(0.0, 0.0), (6.0, 0.0), (6.0, 80.0), (0.0, 80.0)], 24),
        0.0,
    );
    vec![
        ("bracket", bracket),
        ("housing", housing),
        // Its axis on x from 0 to 80 mm, its bottom at z = 0.
        ("shaft", translated(shaft, [0.0, 0.0, 6.0])),
    ]
}

/// The housing with 520 facets around, tilted 30° about x: concave, slanted,
/// 4 160 triangles — more than the decomposition takes (E0216, the golden
/// `tests/ui/geom/mesh_too_large.asm`).
fn too_large() -> Soup {
    let housing = lathe(
        &[
            (0.0, 0.0),
            (30.0, 0.0),
            (30.0, 8.0),
            (22.0, 8.0),
            (22.0, 58.0),
            (0.0, 58.0),
        ],
        520,
    );
    let (c, s) = ((PI / 6.0).cos(), (PI / 6.0).sin());
    housing
        .into_iter()
        .map(|t| t.map(|p| [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]]))
        .collect()
}

#[test]
fn the_shipped_meshes_are_the_generated_ones() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = root.join("examples/meshes");
    let generated = example_meshes()
        .into_iter()
        .map(|(name, soup)| (dir.join(format!("{name}.stl")), soup))
        .chain([(root.join("tests/ui/geom/meshes/large.stl"), too_large())]);
    for (path, soup) in generated {
        let dir = path.parent().expect("a directory").to_path_buf();
        let bytes = stl(&soup);
        if std::env::var_os("ASMC_BLESS").is_some() {
            std::fs::create_dir_all(&dir).expect("examples/meshes");
            std::fs::write(&path, &bytes).expect("written");
        }
        let shipped = std::fs::read(&path).expect("the shipped mesh");
        assert!(
            shipped == bytes,
            "{} differs from its generator",
            path.display()
        );
    }
}

#[test]
fn a_box_mesh_is_the_box_prism_exactly() {
    let soup = extrusion(&[[0.0, 0.0], [40.0, 0.0], [40.0, 30.0], [0.0, 30.0]], 20.0);
    let Form::Prisms(stack) = form(&soup) else {
        panic!("a box's faces are horizontal or vertical: prisms");
    };
    assert_eq!(stack.slabs.len(), 1);
    assert!((stack.volume() - 40.0 * 30.0 * 20.0 * 1e-9).abs() < 1e-15);
    assert!((stack.footprint().area() - 1200.0 * 1e-6).abs() < 1e-15);
    // Four corners: the diagonals' crossings are not corners.
    assert_eq!(stack.slabs[0].region.vertex_count(), 5);
}

#[test]
fn a_standing_cylinder_mesh_is_its_polygon_prism() {
    // 48 facets of r = 22 mm: the polygon's area is n/2 r² sin(2π/n).
    let (n, r, h) = (48usize, 22.0f64, 50.0f64);
    let area = 0.5 * n as f64 * r * r * (2.0 * PI / n as f64).sin();
    let f = form(&lathe(&[(0.0, 0.0), (r, 0.0), (r, h), (0.0, h)], n));
    assert!(matches!(f, Form::Prisms(_)));
    assert!(
        (f.volume() * 1e9 - area * h).abs() < 1e-6 * area * h,
        "{}",
        f.volume()
    );
    assert!((f.footprint().area() * 1e6 - area).abs() < 1e-6 * area);
}

#[test]
fn a_lying_cylinder_mesh_is_a_convex_body_of_its_closed_forms() {
    // 24 facets, r = 6 mm, 80 mm long, its axis along x: the footprint is the
    // polygon's width (2r: a corner at each side) by the length.
    let (n, r, l) = (24usize, 6.0f64, 80.0f64);
    let area = 0.5 * n as f64 * r * r * (2.0 * PI / n as f64).sin();
    let f = form(&lying(
        lathe(&[(0.0, 0.0), (r, 0.0), (r, l), (0.0, l)], n),
        0.0,
    ));
    let Form::Body(body) = &f else {
        panic!("slanted facets: a body");
    };
    assert_eq!(body.pieces().count(), 1, "convex: one piece");
    assert!((f.volume() * 1e9 - area * l).abs() < 1e-6 * area * l);
    assert!((f.footprint().area() * 1e6 - 2.0 * r * l).abs() < 1e-6 * r * l);
}

#[test]
fn a_concave_slanted_mesh_is_decomposed_with_its_exact_volume() {
    // The L bracket lying on its side: concave and slanted (turned about x
    // by 30°): parry's convex decomposition, volume from the triangles.
    let l = extrusion(
        &[
            [0.0, 0.0],
            [60.0, 0.0],
            [60.0, 10.0],
            [10.0, 10.0],
            [10.0, 50.0],
            [0.0, 50.0],
        ],
        40.0,
    );
    let (c, s) = ((PI / 6.0).cos(), (PI / 6.0).sin());
    let turned: Soup = l
        .into_iter()
        .map(|t| t.map(|p| [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]]))
        .collect();
    let f = form(&turned);
    let Form::Body(body) = &f else {
        panic!("a body");
    };
    assert!(body.pieces().count() >= 2, "concave: several pieces");
    let volume = (60.0 * 10.0 + 10.0 * 40.0) * 40.0;
    assert!(
        (f.volume() * 1e9 - volume).abs() < 1e-6 * volume,
        "{}",
        f.volume() * 1e9
    );
}

/// A scratch directory of this test binary.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::create_dir_all(&dir).expect("scratch");
    dir
}

/// The model and scene of the program at `path`, which must check clean.
fn checked(path: &Path, text: &str) -> (asmc::sema::Model, asmc::geom::Scene) {
    let c = asmc::check(&SourceFile::new(path.display().to_string(), text));
    let messages: Vec<String> = c.diagnostics.iter().map(|d| d.to_string()).collect();
    assert!(messages.is_empty(), "{messages:?}");
    (c.model.expect("a model"), c.scene.expect("a scene"))
}

/// The diagnostics' codes of a program in `dir`.
fn codes(dir: &Path, text: &str) -> Vec<String> {
    let path = dir.join("program.asm");
    let c = asmc::check(&SourceFile::new(path.display().to_string(), text));
    c.diagnostics
        .iter()
        .map(|d| d.code().map_or("none".into(), |c| c.to_string()))
        .collect()
}

const SAMPLE4: &str = include_str!("../examples/sample4.asm");

#[test]
fn a_mesh_of_a_box_plans_and_checks_as_the_box() {
    let dir = scratch("mesh-box");
    let p1 = extrusion(&[[0.0, 0.0], [40.0, 0.0], [40.0, 40.0], [0.0, 40.0]], 20.0);
    std::fs::write(dir.join("p1.stl"), stl(&p1)).expect("written");
    let meshed = SAMPLE4.replace("part P1 = box(40, 40, 20)", "part P1 = mesh(\"p1.stl\")");
    assert_ne!(meshed, SAMPLE4);
    let plan = |text: &str| {
        let (model, scene) = checked(&dir.join("program.asm"), text);
        let (plan, _) = asmc::plan::plan(&model, &scene).expect("plans");
        (plan.sequence_count().map(|c| c.to_string()), plan.matrices)
    };
    let (count, matrices) = plan(&meshed);
    // The sample's 5 sequences (P1 and P2 either way, P4 anywhere after P2).
    assert_eq!(count.as_deref(), Some("5"));
    assert_eq!((count, matrices), plan(SAMPLE4));
    // The same placement checks: lowered 5 mm into the table, both overlap
    // it, and P3 no longer touches P1.
    let sunk = |t: &str| {
        t.replace(
            "place P1 on Table at (200, -20, 0)",
            "place P1 on Table at (200, -20, -5)",
        )
    };
    assert_eq!(codes(&dir, &sunk(&meshed)), codes(&dir, &sunk(SAMPLE4)));
    assert_eq!(codes(&dir, &sunk(&meshed)), ["asmc::E0204", "asmc::E0201"]);
}

#[test]
fn the_example_checks_and_the_collar_must_follow_the_shaft() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/meshes.asm");
    let text = std::fs::read_to_string(&path).expect("examples/meshes.asm");
    let (model, scene) = checked(&path, &text);
    // The bracket and the housing are exact prisms, the shaft a body.
    let kinds: Vec<&str> = scene
        .parts
        .iter()
        .map(|f| match f {
            Form::Prisms(_) => "prisms",
            Form::Body(_) => "body",
        })
        .collect();
    assert_eq!(
        kinds,
        ["prisms", "prisms", "prisms", "prisms", "body", "prisms"]
    );
    let (plan, _) = asmc::plan::plan(&model, &scene).expect("plans");
    let constraints: Vec<String> = plan
        .constraints()
        .into_iter()
        .map(|(a, b)| format!("{a} -> {b}"))
        .collect();
    assert!(
        constraints.contains(&"Shaft -> Collar".to_string()),
        "{constraints:?}"
    );
    let (footprints, _) =
        asmc::plan::plan_by(&model, &scene, asmc::plan::Rule::Footprints).expect("plans");
    assert!(
        !footprints.constraints().contains(&("Shaft", "Collar")),
        "the collar is beside the shaft in plan: the thesis' rule misses it"
    );
}

mod against_the_prisms {
    //! The parry3d queries (bodies) against the exact slab queries (stacks),
    //! on random pairs of boxes at whole millimetres, so that faces touch
    //! exactly: both must say the same about overlap, resting contact, the
    //! gap below, and blocking along each of the six directions.
    use asmc::base::Dim;
    use asmc::geom::body::Body;
    use asmc::geom::form::{self, Form};
    use asmc::geom::{Region, Stack};
    use asmc::sema::model::Axis;
    use proptest::prelude::*;

    /// A box of whole millimetres: corner (x, y, z), size (w, d, h).
    fn boxes() -> impl Strategy<Value = [i32; 6]> {
        (0..6i32, 0..6i32, 0..6i32, 1..5i32, 1..5i32, 1..5i32)
            .prop_map(|(x, y, z, w, d, h)| [x, y, z, w, d, h])
    }

    fn stack(b: [i32; 6]) -> Stack {
        let mm = |v: i32| v as f64 * 1e-3;
        Stack::prism(Region::rectangle(mm(b[3]), mm(b[4])), 0.0, mm(b[5])).translated([
            mm(b[0]),
            mm(b[1]),
            mm(b[2]),
        ])
    }

    fn body(b: [i32; 6]) -> Form {
        let mm = |v: i32| v as f64 * 1e-3;
        Form::Body(Body::cuboid([mm(b[3]), mm(b[4]), mm(b[5])])).translated([
            mm(b[0]),
            mm(b[1]),
            mm(b[2]),
        ])
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1000))]
        #[test]
        fn bodies_agree_with_stacks(a in boxes(), b in boxes()) {
            let (sa, sb) = (Form::Prisms(stack(a)), Form::Prisms(stack(b)));
            let (ba, bb) = (body(a), body(b));
            prop_assert_eq!(form::overlap(&sa, &sb).is_some(), form::overlap(&ba, &bb).is_some());
            prop_assert_eq!(form::overlap(&sa, &sb).is_some(), form::overlap(&sa, &bb).is_some());
            prop_assert_eq!(form::contact(&sa, &sb).is_some(), form::contact(&ba, &bb).is_some());
            // The gap below is measured between solids apart.
            let gaps = (form::gap_below(&sa, &sb), form::gap_below(&ba, &bb));
            match gaps {
                _ if form::overlap(&sa, &sb).is_some() => {}
                (Some(g), Some(h)) => prop_assert!((g - h).abs() < 1e-9, "{g} {h}"),
                (None, None) => {}
                // A box beside the other in plan, or under it.
                (g, h) => prop_assert!(false, "{g:?} {h:?}"),
            }
            for dim in [Dim::X, Dim::Y, Dim::Z] {
                for negative in [false, true] {
                    let along = Axis { dim, negative };
                    prop_assert_eq!(
                        form::blocks_insertion(&sa, &sb, along),
                        form::blocks_insertion(&ba, &bb, along),
                        "{:?}", along
                    );
                }
            }
        }
    }
}

/// A mesh that is a device, a directory or a FIFO is refused (E0174) at
/// once: none is opened (a FIFO's open would wait for a writer, a device's
/// read never end).
#[test]
fn a_mesh_that_is_no_regular_file_is_refused_at_once() {
    let dir = scratch("mesh-hostile");
    let fifo = dir.join("pipe.stl");
    let _ = std::fs::remove_file(&fifo);
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    let mut files = vec!["/dev/zero".to_string(), dir.display().to_string()];
    if made {
        files.push(fifo.display().to_string());
    }
    for file in files {
        let text = format!("units mm\npart P = mesh(\"{file}\")\n");
        assert_eq!(codes(&dir, &text), ["asmc::E0174"], "{file}");
    }
}
