//! `asmc render`: the pictures written into a directory, whole or not at all.

use super::args::Format;
use super::console::{read, report, unwritten};
use std::path::Path;
use std::process::ExitCode;

pub(super) fn render(path: &str, dir: &Path) -> ExitCode {
    let file = match read(path, Format::Human) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let (compiled, collision) = match crate::plan_and_compile(&file) {
        Ok((compiled, warnings)) => {
            report(&file, &warnings, Format::Human);
            (compiled, None)
        }
        // A program that fails only for a collision is drawn with it marked
        // (its diagnostic reported first); the exit stays a failure.
        Err(diagnostics) => {
            let code = report(&file, &diagnostics, Format::Human);
            match crate::collided(&file) {
                Some((compiled, hit)) => (compiled, Some(hit)),
                None => return code,
            }
        }
    };
    let crate::Compiled {
        model,
        scene,
        plan,
        trajectory,
    } = compiled;
    // The pictures are drawn from validated samples (E0320–E0325), as the
    // trajectory files are written from them.
    let drawn = crate::emit::render::render(&model, &plan, &trajectory, &scene).and_then(|svg| {
        crate::emit::gltf::glb_marked(&model, &scene, &trajectory, 25.0, collision.as_ref())
            .map(|glb| (svg, glb))
    });
    let (pictures, (glb, warnings)) = match drawn {
        Ok(drawn) => drawn,
        Err(e) => return report(&file, &crate::diagnostics::boxed(vec![*e]), Format::Human),
    };
    if !warnings.is_empty() {
        report(&file, &crate::diagnostics::boxed(warnings), Format::Human);
    }
    let mut files: Vec<(String, Vec<u8>)> = pictures
        .into_iter()
        .map(|(name, text)| (name, text.into_bytes()))
        .collect();
    files.push(("scene.glb".into(), glb));
    // Replaces only a directory of earlier pictures (its manifest says so).
    if let Err(e) = crate::io::write_dir_atomic(dir, &files, "render") {
        return unwritten(e);
    }
    let names: Vec<&str> = files.iter().map(|(name, _)| name.as_str()).collect();
    say!(
        "{}: {} written to {}",
        file.name,
        names.join(", "),
        dir.display()
    );
    match collision {
        Some(hit) => {
            say!(
                "{}: scene.glb marks where `{}` meets `{}`, at {} s",
                file.name,
                hit.what,
                hit.other,
                crate::base::rounded(hit.time, 3)
            );
            ExitCode::from(1)
        }
        None => ExitCode::SUCCESS,
    }
}
