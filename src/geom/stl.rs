//! STL meshes (binary and ASCII), as URDFs give their links' shapes, read
//! under bounds: a file over [`MAX_BYTES`] or of more than [`MAX_TRIANGLES`]
//! triangles is refused before it is parsed, and a broken file (truncated,
//! a word where a number goes, a facet without three vertices, a coordinate
//! that is not finite) is an error, never a panic.

use super::mesh::Mesh;
use std::io::Read;
use std::path::Path;

/// The largest STL file read: 64 MiB (a binary STL of 1.3 million triangles).
pub const MAX_BYTES: u64 = 64 * 1024 * 1024;
/// The most triangles read from one file.
pub const MAX_TRIANGLES: usize = 2_000_000;

/// Why an STL file gives no mesh.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StlError {
    #[error("cannot read it: {0}")]
    Read(String),
    #[error("it is {0} bytes, over the limit of {MAX_BYTES} (64 MiB)")]
    TooLarge(u64),
    #[error("it has {0} triangles, over the limit of {MAX_TRIANGLES}")]
    TooManyTriangles(u64),
    #[error(
        "it is a binary STL of {count} triangles, which takes {needed} bytes, but the file has {bytes}"
    )]
    BadLength { count: u64, needed: u64, bytes: u64 },
    #[error("it is neither a binary STL (it is shorter than the 84-byte header) nor an ASCII one")]
    NotStl,
    #[error("its ASCII text {0}")]
    BadText(String),
    #[error("a vertex is not finite")]
    NotFinite,
}

/// The mesh of an STL file, read whole (at most [`MAX_BYTES`]).
pub fn read(path: &Path) -> Result<Mesh, StlError> {
    // Only a regular file is opened: a FIFO would block the open, a device
    // (`/dev/zero`) never end.
    let kind = std::fs::metadata(path).map_err(|e| StlError::Read(e.to_string()))?;
    if !kind.is_file() {
        return Err(StlError::Read(if kind.is_dir() {
            "it is a directory".into()
        } else {
            "it is not a regular file".into()
        }));
    }
    let file = std::fs::File::open(path).map_err(|e| StlError::Read(e.to_string()))?;
    let size = file
        .metadata()
        .map_err(|e| StlError::Read(e.to_string()))?
        .len();
    if size > MAX_BYTES {
        return Err(StlError::TooLarge(size));
    }
    // The size may grow after the check (or be 0 for a device): bound the read too.
    let mut bytes = Vec::new();
    file.take(MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| StlError::Read(e.to_string()))?;
    if bytes.len() as u64 > MAX_BYTES {
        return Err(StlError::TooLarge(bytes.len() as u64));
    }
    parse(&bytes)
}

/// The mesh of an STL file's bytes: binary when its length is that of the
/// triangle count in its header (a binary header may begin with `solid`
/// too), else ASCII when it begins with `solid`.
pub fn parse(bytes: &[u8]) -> Result<Mesh, StlError> {
    let ascii = bytes.trim_ascii_start().starts_with(b"solid");
    if bytes.len() >= 84 {
        let count = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        let needed = 84 + 50 * count;
        if needed == bytes.len() as u64 || !ascii {
            if count > MAX_TRIANGLES as u64 {
                return Err(StlError::TooManyTriangles(count));
            }
            if needed != bytes.len() as u64 {
                return Err(StlError::BadLength {
                    count,
                    needed,
                    bytes: bytes.len() as u64,
                });
            }
            return binary(&bytes[84..]);
        }
    }
    if ascii {
        text(bytes)
    } else {
        Err(StlError::NotStl)
    }
}

/// Binary triangles: a normal and three vertices of little-endian f32, then
/// two bytes of attributes, 50 bytes each.
fn binary(body: &[u8]) -> Result<Mesh, StlError> {
    let mut vertices = Vec::with_capacity(body.len() / 50 * 9);
    for record in body.chunks_exact(50) {
        for k in 0..9 {
            let at = 12 + 4 * k;
            vertices.push(f32::from_le_bytes([
                record[at],
                record[at + 1],
                record[at + 2],
                record[at + 3],
            ]));
        }
    }
    soup(vertices)
}

/// ASCII: `solid NAME`, then `facet normal … outer loop vertex x y z` ×3
/// `endloop endfacet` for each triangle, then `endsolid`. The normals and
/// names are not read.
fn text(bytes: &[u8]) -> Result<Mesh, StlError> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| StlError::BadText(format!("is not UTF-8 at byte {}", e.valid_up_to())))?;
    let mut words = text.split_ascii_whitespace();
    let mut vertices: Vec<f32> = Vec::new();
    let mut in_loop = 0usize;
    let mut ended = false;
    while let Some(word) = words.next() {
        match word {
            "vertex" => {
                for _ in 0..3 {
                    let number = words.next().ok_or_else(|| {
                        StlError::BadText("ends inside a vertex (it is truncated)".into())
                    })?;
                    let v: f32 = number.parse().map_err(|_| {
                        StlError::BadText(format!(
                            "has `{}` where a coordinate goes",
                            short(number)
                        ))
                    })?;
                    vertices.push(v);
                }
                in_loop += 1;
            }
            "outer" => in_loop = 0,
            "endloop" => {
                if in_loop != 3 {
                    return Err(StlError::BadText(format!(
                        "has a facet of {in_loop} vertices, not 3"
                    )));
                }
                in_loop = 0;
                if vertices.len() / 9 > MAX_TRIANGLES {
                    return Err(StlError::TooManyTriangles(vertices.len() as u64 / 9));
                }
            }
            "endsolid" => {
                ended = true;
                break;
            }
            _ => {}
        }
    }
    if !ended {
        return Err(StlError::BadText(
            "has no `endsolid` (it is truncated)".into(),
        ));
    }
    if !vertices.len().is_multiple_of(9) {
        return Err(StlError::BadText(
            "ends inside a facet (it is truncated)".into(),
        ));
    }
    soup(vertices)
}

/// At most 20 characters of a word, for a message.
fn short(word: &str) -> String {
    let mut s: String = word.chars().take(20).collect();
    if s.len() < word.len() {
        s.push('…');
    }
    s
}

/// Triangles of three vertices each (x, y, z), as read.
fn soup(vertices: Vec<f32>) -> Result<Mesh, StlError> {
    if !vertices.iter().all(|v| v.is_finite()) {
        return Err(StlError::NotFinite);
    }
    let positions: Vec<[f32; 3]> = vertices
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let triangles = (0..positions.len() as u32 / 3)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    Ok(Mesh {
        positions,
        triangles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn binary_stl(triangles: &[[f32; 9]], header: &[u8]) -> Vec<u8> {
        let mut out = vec![0u8; 80];
        out[..header.len()].copy_from_slice(header);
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

    const T: [f32; 9] = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];

    #[test]
    fn binary_and_ascii_give_their_triangles() {
        // Two triangles, binary, even with a header that begins with `solid`.
        for header in [&b""[..], b"solid but binary"] {
            let m = parse(&binary_stl(&[T, T], header)).expect("binary");
            assert_eq!((m.positions.len(), m.triangles.len()), (6, 2));
            assert_eq!(m.positions[1], [1.0, 0.0, 0.0]);
        }
        let ascii = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1.5e0 0\n  endloop\n endfacet\nendsolid t\n";
        let m = parse(ascii.as_bytes()).expect("ascii");
        assert_eq!(m.triangles, [[0, 1, 2]]);
        assert_eq!(m.positions[2], [0.0, 1.5, 0.0]);
        // An empty solid is an empty mesh.
        assert!(
            parse(b"solid cube\nendsolid cube\n")
                .expect("empty")
                .is_empty()
        );
    }

    #[test]
    fn broken_files_are_errors() {
        let good = binary_stl(&[T, T], b"");
        // Truncated by one byte: the length no longer matches the count.
        assert_eq!(
            parse(&good[..good.len() - 1]),
            Err(StlError::BadLength {
                count: 2,
                needed: 184,
                bytes: 183
            })
        );
        // A count of 4 billion triangles in a 184-byte file: refused, nothing allocated.
        let mut huge = good.clone();
        huge[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
        assert_eq!(
            parse(&huge),
            Err(StlError::TooManyTriangles(u32::MAX as u64))
        );
        let mut nan = good.clone();
        nan[96..100].copy_from_slice(&f32::NAN.to_le_bytes());
        assert_eq!(parse(&nan), Err(StlError::NotFinite));
        assert_eq!(parse(b"\x00\x01"), Err(StlError::NotStl));
        for (text, why) in [
            (
                "solid t facet normal 0 0 1 outer loop vertex 0 0",
                "ends inside a vertex",
            ),
            ("solid t outer loop vertex 0 0 x", "has `x` where"),
            ("solid t outer loop vertex 0 0 0 endloop", "of 1 vertices"),
            (
                "solid t outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop",
                "no `endsolid`",
            ),
        ] {
            match parse(text.as_bytes()) {
                Err(StlError::BadText(m)) => assert!(m.contains(why), "{text}: {m}"),
                other => panic!("{text}: {other:?}"),
            }
        }
    }
}
