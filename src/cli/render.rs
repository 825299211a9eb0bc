//! `asmc render`: the pictures written into a directory, whole or not at all.

use super::args::Format;
use super::console::{Envelope, failing, read, report, unwritten_in};
use crate::diagnostics;
use std::path::Path;
use std::process::ExitCode;

pub(super) fn render(path: &str, dir: &Path, format: Format) -> ExitCode {
    let file = match read(path, format) {
        Ok(file) => file,
        Err(code) => return code,
    };
    let human = format == Format::Human;
    // What the envelope carries (`met`): the warnings, or the collision's diagnostic.
    let (compiled, collision, mut met) = match crate::plan_and_compile(&file) {
        Ok((compiled, warnings)) if !failing(&warnings) => {
            if human {
                report(&file, &warnings, Format::Human);
            }
            (compiled, None, warnings)
        }
        // A program that fails only for a collision is drawn with it marked
        // (its diagnostic reported first); the exit stays a failure.
        Ok((_, diagnostics)) | Err(diagnostics) => match crate::collided(&file) {
            Some((compiled, hit)) if diagnostics::has_errors(&diagnostics) => {
                if human {
                    report(&file, &diagnostics, Format::Human);
                }
                (compiled, Some(hit), diagnostics)
            }
            _ => return report(&file, &diagnostics, format),
        },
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
        Err(e) => return report(&file, &diagnostics::boxed(vec![*e]), format),
    };
    let warnings = diagnostics::boxed(warnings);
    if human && !warnings.is_empty() {
        report(&file, &warnings, Format::Human);
    }
    met.extend(warnings);
    let mut files: Vec<(String, Vec<u8>)> = pictures
        .into_iter()
        .map(|(name, text)| (name, text.into_bytes()))
        .collect();
    files.push(("scene.glb".into(), glb));
    // Replaces only a directory of earlier pictures (its manifest says so).
    if let Err(e) = crate::io::write_dir_atomic(dir, &files, "render") {
        return unwritten_in(format, e);
    }
    let names: Vec<&str> = files.iter().map(|(name, _)| name.as_str()).collect();
    if !human {
        let result = serde_json::json!({
            "output": dir.display().to_string(),
            "files": names,
            "collision": collision.as_ref().map(|hit| serde_json::json!({
                "what": hit.what, "other": hit.other, "time": hit.time,
            })),
        });
        let ok = collision.is_none() && !failing(&met);
        let envelope = Envelope::new(ok, diagnostics::to_json(&file, &met)).with("render", result);
        if let Err(code) = envelope.print() {
            return code;
        }
        return if ok {
            ExitCode::SUCCESS
        } else {
            ExitCode::FAILURE
        };
    }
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
