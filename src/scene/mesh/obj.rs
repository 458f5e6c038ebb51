//! Wavefront OBJ files, read with `tobj`: polygons split into triangle fans, normals taken from
//! the file or computed, the model centred and scaled to unit size. Materials, texture
//! coordinates, points and lines are ignored.

use std::collections::HashMap;
use std::io::Cursor;
use std::path::Path;

use glam::Vec3;

use super::{Mesh, MeshError, MeshVertex};

/// What an OBJ file may hold. A file over any limit is refused with a [`MeshError`] before it is
/// parsed (its size before it is even read), so a huge or hostile file costs an error message,
/// not the memory to hold it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ObjLimits {
    /// File size in bytes.
    pub bytes: u64,
    /// Vertex positions: `v` lines.
    pub vertices: usize,
    /// Triangles, counting a polygon of n corners as n − 2.
    pub triangles: usize,
}

impl ObjLimits {
    /// 64 MiB, 2 million vertices and 2 million triangles: more than an interactive explorer
    /// wants to draw, and parsing such a file stays within a few hundred MB.
    pub const DEFAULT: ObjLimits = ObjLimits {
        bytes: 64 * 1024 * 1024,
        vertices: 2_000_000,
        triangles: 2_000_000,
    };
}

impl Default for ObjLimits {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Checks, without reading it, that `path` is a regular file within `limits.bytes`, and returns
/// its size.
pub fn check_obj_file(path: &Path, limits: &ObjLimits) -> Result<u64, MeshError> {
    let path_buf = || path.to_path_buf();
    if path.as_os_str().is_empty() {
        return Err(MeshError::Missing { path: path_buf() });
    }
    // The user's files: the file system natively, the files picked in the page in a browser.
    let meta = crate::platform::user_file::metadata(path).map_err(|error| {
        if error.kind() == std::io::ErrorKind::NotFound {
            MeshError::Missing { path: path_buf() }
        } else {
            MeshError::Unreadable {
                path: path_buf(),
                error,
            }
        }
    })?;
    if !meta.is_file() {
        return Err(MeshError::Unreadable {
            path: path_buf(),
            error: std::io::Error::new(std::io::ErrorKind::InvalidInput, "not a regular file"),
        });
    }
    if meta.len() > limits.bytes {
        return Err(MeshError::TooLarge {
            path: path_buf(),
            bytes: meta.len(),
            limit: limits.bytes,
        });
    }
    Ok(meta.len())
}

/// Loads an OBJ file within [`ObjLimits::DEFAULT`]. See [`load_obj_limited`].
pub fn load_obj(path: &Path, smooth: bool) -> Result<Mesh, MeshError> {
    load_obj_limited(path, smooth, &ObjLimits::DEFAULT)
}

/// Loads an OBJ file as one mesh (all its objects and groups together), centred on its bounding
/// box and scaled so that its longest side is 1.
///
/// Normals: with `smooth`, the file's normals where it has them (one vertex per distinct
/// position and normal, so authored hard edges stay), else the area-weighted average of the
/// faces around each position (one vertex per position). Without `smooth`, every triangle gets
/// its own three vertices with its face normal, whatever the file says.
pub fn load_obj_limited(path: &Path, smooth: bool, limits: &ObjLimits) -> Result<Mesh, MeshError> {
    check_obj_file(path, limits)?;
    let unreadable = |error| MeshError::Unreadable {
        path: path.to_path_buf(),
        error,
    };
    // The file may have grown since it was checked: never read more than the limit allows.
    let data =
        crate::platform::user_file::read_up_to(path, limits.bytes + 1).map_err(unreadable)?;
    if data.len() as u64 > limits.bytes {
        return Err(MeshError::TooLarge {
            path: path.to_path_buf(),
            bytes: data.len() as u64,
            limit: limits.bytes,
        });
    }
    let not_obj = |reason: String| MeshError::NotObj {
        path: path.to_path_buf(),
        reason,
    };
    let text = std::str::from_utf8(&data).map_err(|e| {
        not_obj(format!(
            "binary data, not text (byte {} is not UTF-8)",
            e.valid_up_to()
        ))
    })?;
    if let Some(at) = text.find('\0') {
        return Err(not_obj(format!(
            "binary data, not text (a NUL byte on line {})",
            line_of(text.as_bytes(), at + 1).unwrap_or(1)
        )));
    }
    let counts = count(text);
    if let Some(line) = counts.non_finite_line {
        return Err(MeshError::Parse {
            path: path.to_path_buf(),
            line: Some(line),
            message: "a vertex coordinate is not a finite number".into(),
        });
    }
    for (what, count, limit) in [
        ("vertices", counts.positions, limits.vertices),
        ("triangles", counts.triangles, limits.triangles),
    ] {
        if count > limit {
            return Err(MeshError::TooComplex {
                path: path.to_path_buf(),
                what,
                count,
                limit,
            });
        }
    }
    if counts.triangles == 0 {
        return Err(not_obj(
            "no faces (`f` lines with three or more vertices)".into(),
        ));
    }
    let models = parse(path, text)?;
    build(path, &models, smooth)
}

/// What a quick pass over the text finds before tobj parses it.
struct Counts {
    positions: usize,
    triangles: usize,
    /// The first `v` line with a NaN or infinite coordinate (Rust reads "nan" and "inf").
    non_finite_line: Option<usize>,
}

fn count(text: &str) -> Counts {
    let mut counts = Counts {
        positions: 0,
        triangles: 0,
        non_finite_line: None,
    };
    for (i, line) in text.lines().enumerate() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                counts.positions += 1;
                let bad = words
                    .take(4)
                    .any(|w| w.parse::<f32>().is_ok_and(|x| !x.is_finite()));
                if bad && counts.non_finite_line.is_none() {
                    counts.non_finite_line = Some(i + 1);
                }
            }
            Some("f") => counts.triangles += words.count().saturating_sub(2),
            _ => {}
        }
    }
    counts
}

/// The 1-based line that ends at byte `end` (exclusive), as a `Cursor` leaves it after reading
/// that line.
fn line_of(data: &[u8], end: usize) -> Option<usize> {
    let read = data.get(..end).filter(|r| !r.is_empty())?;
    let newlines = read.iter().filter(|&&b| b == b'\n').count();
    Some(if read.ends_with(b"\n") {
        newlines
    } else {
        newlines + 1
    })
}

fn parse(path: &Path, text: &str) -> Result<Vec<tobj::Model>, MeshError> {
    let options = tobj::LoadOptions {
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let mut cursor = Cursor::new(text.as_bytes());
    // Materials are not used: a missing .mtl file is no error.
    let result = tobj::load_obj_buf(&mut cursor, &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    });
    result.map(|(models, _materials)| models).map_err(|error| {
        use tobj::LoadError as E;
        let (line, message) = match error {
            // Found at the end of an object, not at the face: look for the face.
            E::FaceVertexOutOfBounds | E::FaceNormalOutOfBounds | E::FaceTexCoordOutOfBounds => (
                first_out_of_bounds(text),
                "a face refers to a vertex, normal or texture coordinate that the file does not have"
                    .to_string(),
            ),
            E::InvalidPolygon | E::GenericFailure | E::InvalidLoadOptionConfig => {
                (None, error.to_string())
            }
            // The rest are found on the line tobj was reading.
            E::PositionParseError => (
                line_of(text.as_bytes(), cursor.position() as usize),
                "a `v` line needs three numbers".to_string(),
            ),
            E::FaceParseError => (
                line_of(text.as_bytes(), cursor.position() as usize),
                "an `f` line needs vertex numbers (1-based, or negative from the end)".to_string(),
            ),
            _ => (
                line_of(text.as_bytes(), cursor.position() as usize),
                error.to_string(),
            ),
        };
        MeshError::Parse {
            path: path.to_path_buf(),
            line,
            message,
        }
    })
}

/// The first `f` line with a positive index beyond the file's `v`, `vt` or `vn` lines.
fn first_out_of_bounds(text: &str) -> Option<usize> {
    let mut totals = [0usize; 3];
    for line in text.lines() {
        match line.split_whitespace().next() {
            Some("v") => totals[0] += 1,
            Some("vt") => totals[1] += 1,
            Some("vn") => totals[2] += 1,
            _ => {}
        }
    }
    text.lines().enumerate().find_map(|(i, line)| {
        let mut words = line.split_whitespace();
        if words.next() != Some("f") {
            return None;
        }
        let beyond = words.any(|corner| {
            corner
                .split('/')
                .zip(totals)
                .any(|(index, total)| index.parse::<usize>().is_ok_and(|k| k > total))
        });
        beyond.then_some(i + 1)
    })
}

/// Marks a triangle corner that has no normal in the file.
const NO_NORMAL: u32 = u32::MAX;

fn build(path: &Path, models: &[tobj::Model], smooth: bool) -> Result<Mesh, MeshError> {
    let mut positions: Vec<Vec3> = Vec::new();
    let mut normals: Vec<Vec3> = Vec::new();
    // (position, normal or NO_NORMAL) at each triangle corner.
    let mut corners: Vec<(u32, u32)> = Vec::new();
    for model in models {
        let m = &model.mesh;
        let (p0, n0) = (positions.len() as u32, normals.len() as u32);
        positions.extend(
            m.positions
                .chunks_exact(3)
                .map(|c| Vec3::new(c[0], c[1], c[2])),
        );
        normals.extend(
            m.normals
                .chunks_exact(3)
                .map(|c| Vec3::new(c[0], c[1], c[2])),
        );
        let has_normals = m.normal_indices.len() == m.indices.len();
        for (k, &i) in m.indices.iter().enumerate() {
            let normal = if has_normals {
                n0 + m.normal_indices[k]
            } else {
                NO_NORMAL
            };
            corners.push((p0 + i, normal));
        }
    }
    corners.truncate(corners.len() / 3 * 3);
    if corners.is_empty() {
        return Err(MeshError::NotObj {
            path: path.to_path_buf(),
            reason: "no faces".into(),
        });
    }
    let degenerate = |reason: &str| MeshError::Degenerate {
        path: path.to_path_buf(),
        reason: reason.into(),
    };
    // Centre on the bounding box; the longest side becomes 1.
    let (min, max) = positions
        .iter()
        .fold((Vec3::MAX, Vec3::MIN), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
    let extent = (max - min).max_element();
    if !extent.is_finite() {
        return Err(degenerate("coordinates too large to scale"));
    }
    if extent <= 0.0 {
        return Err(degenerate("every vertex is at the same point"));
    }
    let centre = (min + max) / 2.0;
    for p in &mut positions {
        *p = (*p - centre) / extent;
    }

    let face = |t: &[(u32, u32)]| {
        let [a, b, c] = [0, 1, 2].map(|k| positions[t[k].0 as usize]);
        (b - a).cross(c - a)
    };
    let mut mesh = Mesh::default();
    if !smooth {
        for t in corners.chunks_exact(3) {
            let normal = face(t).normalize_or(Vec3::Y);
            for &(p, _) in t {
                mesh.indices.push(mesh.vertices.len() as u32);
                mesh.vertices.push(MeshVertex {
                    position: positions[p as usize],
                    normal,
                });
            }
        }
        return Ok(mesh);
    }
    // Area-weighted: the cross product's length is twice the triangle's area.
    let mut averaged = vec![Vec3::ZERO; positions.len()];
    for t in corners.chunks_exact(3) {
        let n = face(t);
        for &(p, _) in t {
            averaged[p as usize] += n;
        }
    }
    let mut vertex_of: HashMap<(u32, u32), u32> = HashMap::new();
    for &(p, n) in &corners {
        let index = *vertex_of.entry((p, n)).or_insert_with(|| {
            let from_file = normals
                .get(n as usize)
                .filter(|v| v.is_finite() && v.length_squared() > 1e-12)
                .map(|v| v.normalize());
            mesh.vertices.push(MeshVertex {
                position: positions[p as usize],
                normal: from_file.unwrap_or_else(|| averaged[p as usize].normalize_or(Vec3::Y)),
            });
            mesh.vertices.len() as u32 - 1
        });
        mesh.indices.push(index);
    }
    Ok(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_counted_from_one() {
        let data = b"v 0 0 0\nv x\nf 1 2 3";
        assert_eq!(line_of(data, 0), None);
        assert_eq!(line_of(data, 8), Some(1));
        assert_eq!(line_of(data, 12), Some(2));
        assert_eq!(line_of(data, data.len()), Some(3));
    }

    #[test]
    fn quick_count_sees_polygons_as_fans() {
        let counts = count("v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nf 1 2 3\nf 1 2 3 4 5\nf 1 2\n");
        assert_eq!(counts.positions, 4);
        assert_eq!(counts.triangles, 1 + 3);
        assert_eq!(counts.non_finite_line, Some(4));
    }

    #[test]
    fn out_of_bounds_face_is_found() {
        let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 2//2 3//1\n";
        assert_eq!(first_out_of_bounds(text), Some(6));
    }
}
