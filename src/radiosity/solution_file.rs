//! A solution written out for use elsewhere: the per-vertex radiosity as CSV.
//!
//! ```text
//! # shadelab radiosity solution: ...
//! # status: complete
//! # steps: 412
//! # unshot_fraction: 0.0099
//! object,object_name,vertex,x,y,z,nx,ny,nz,r,g,b
//! 0,floor,0,0,0,5.592,0,1,0,0.61,0.58,0.43
//! ```
//!
//! One row per vertex of the patch mesh that some patch uses: the object it belongs to (its
//! index in the scene's `objects`, and its name, quoted CSV-style when it holds a comma, a quote
//! or a line break), the vertex's index in the mesh, its world position and unit normal, and
//! its radiosity B per channel: the area-weighted mean of the patches around it (what the
//! radiosity view interpolates), linear and not bounded by 1. Lines starting with `#` are
//! comments.
//!
//! `# status:` is `complete`, or `partial: <why>` for a solve stopped early (Ctrl+C or
//! SIGTERM): the rows are then the solution so far, in the same format, so a reader that
//! skips the comments loads either; one that needs a converged solution checks the status.

use std::fmt::Write;

use serde::Serialize;

use super::{PatchMesh, Solution};
use crate::scene::Scene;

/// One vertex's record; the csv crate writes the header row from these field names.
#[derive(Serialize)]
struct SolutionRow<'a> {
    object: usize,
    object_name: &'a str,
    vertex: usize,
    #[serde(serialize_with = "shortest")]
    x: f32,
    #[serde(serialize_with = "shortest")]
    y: f32,
    #[serde(serialize_with = "shortest")]
    z: f32,
    #[serde(serialize_with = "shortest")]
    nx: f32,
    #[serde(serialize_with = "shortest")]
    ny: f32,
    #[serde(serialize_with = "shortest")]
    nz: f32,
    #[serde(serialize_with = "shortest")]
    r: f32,
    #[serde(serialize_with = "shortest")]
    g: f32,
    #[serde(serialize_with = "shortest")]
    b: f32,
}

/// As Rust prints an f32 (`0`, `5.592`), the format README.md shows; the csv crate's own
/// writes `0.0`.
fn shortest<S: serde::Serializer>(v: &f32, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.collect_str(v)
}

/// Whether a written solution is the whole solve's.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SolutionStatus {
    Complete,
    /// Stopped before its stop criterion, for the reason given.
    Partial(String),
}

/// `solution` on `mesh` (made from `scene`) as CSV text, in the format above.
pub fn solution_csv(
    scene: &Scene,
    mesh: &PatchMesh,
    solution: &Solution,
    status: &SolutionStatus,
) -> String {
    let values = mesh.vertex_values(&solution.radiosity);
    // Vertices are never shared between objects, so any patch at a vertex names its object.
    let mut object_of = vec![None; mesh.vertices.len()];
    for patch in &mesh.patches {
        for &c in patch.corners.iter().filter(|&&c| c != super::NO_CORNER) {
            object_of[c as usize] = Some(patch.object);
        }
    }
    let mut out = String::with_capacity(64 * mesh.vertices.len() + 512);
    out.push_str(
        "# shadelab radiosity solution: per-vertex radiosity B (linear, not bounded by 1), the \
         area-weighted mean of the patches at each vertex.\n\
         # columns: object = index in the scene's objects, object_name, vertex = index in the \
         patch mesh, x,y,z = world position, nx,ny,nz = world unit normal, r,g,b = radiosity.\n",
    );
    match status {
        SolutionStatus::Complete => out.push_str("# status: complete\n"),
        // One line, whatever the reason holds.
        SolutionStatus::Partial(why) => {
            let _ = writeln!(out, "# status: partial: {}", why.replace(['\n', '\r'], " "));
        }
    }
    let _ = writeln!(out, "# steps: {}", solution.steps);
    let _ = writeln!(out, "# unshot_fraction: {}", solution.unshot_fraction);
    let mut writer = csv::Writer::from_writer(out.into_bytes());
    for (v, object) in object_of.iter().enumerate() {
        let Some(object) = *object else { continue };
        let (p, n, b) = (mesh.vertices[v], mesh.normals[v], values[v]);
        let row = SolutionRow {
            object,
            object_name: scene.objects.get(object).map_or("", |o| o.name.as_str()),
            vertex: v,
            x: p.x,
            y: p.y,
            z: p.z,
            nx: n.x,
            ny: n.y,
            nz: n.z,
            r: b.x,
            g: b.y,
            b: b.z,
        };
        // Into memory, of numbers and a string: a write cannot fail.
        let _ = writer.serialize(row);
    }
    let bytes = writer.into_inner().unwrap_or_default();
    String::from_utf8(bytes).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use glam::Vec3;

    use super::*;
    use crate::scene::{MeshKind, Object};

    /// Splits one CSV record, undoing its RFC 4180 quoting.
    fn parse_record(line: &str) -> Vec<String> {
        let (mut fields, mut field, mut quoted) = (Vec::new(), String::new(), false);
        let mut chars = line.chars().peekable();
        while let Some(c) = chars.next() {
            match (c, quoted) {
                ('"', true) if chars.peek() == Some(&'"') => {
                    field.push('"');
                    chars.next();
                }
                ('"', _) => quoted = !quoted,
                (',', false) => fields.push(std::mem::take(&mut field)),
                _ => field.push(c),
            }
        }
        fields.push(field);
        fields
    }

    #[test]
    fn a_solution_parses_back_one_row_per_vertex() {
        let name = "lamp, \"warm\"";
        let scene = Scene {
            objects: vec![Object {
                name: name.into(),
                mesh: MeshKind::Plane { subdivisions: 1 },
                patch_subdivision: 2,
                ..Object::default()
            }],
            ..Scene::default()
        };
        let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
        let radiosity: Vec<Vec3> = (0..mesh.patches.len())
            .map(|i| Vec3::new(i as f32, 2.0 * i as f32, 10.5))
            .collect();
        let solution = Solution {
            revision: mesh.revision,
            steps: 7,
            unshot_fraction: 0.25,
            direct: radiosity.clone(),
            indirect: vec![Vec3::ZERO; radiosity.len()],
            radiosity,
        };
        let text = solution_csv(&scene, &mesh, &solution, &SolutionStatus::Complete);
        assert!(text.contains("# status: complete\n"), "{text}");
        assert!(text.contains("# steps: 7\n"), "{text}");
        let partial = SolutionStatus::Partial("stopped\nby SIGTERM".into());
        let partial = solution_csv(&scene, &mesh, &solution, &partial);
        assert!(
            partial.contains("# status: partial: stopped by SIGTERM\n"),
            "{partial}"
        );
        // The same rows: a reader that skips comments loads a partial solution as a whole one.
        let rows = |t: &str| -> Vec<String> {
            t.lines()
                .filter(|l| !l.starts_with('#'))
                .map(String::from)
                .collect()
        };
        assert_eq!(rows(&text), rows(&partial));
        assert!(text.contains("# unshot_fraction: 0.25\n"), "{text}");
        let rows: Vec<&str> = text.lines().filter(|l| !l.starts_with('#')).collect();
        assert_eq!(rows[0], "object,object_name,vertex,x,y,z,nx,ny,nz,r,g,b");
        // A 2×2 grid of patches has 3×3 vertices.
        assert_eq!(rows.len() - 1, 9, "{text}");
        let expected = mesh.vertex_values(&solution.radiosity);
        for row in &rows[1..] {
            let f = parse_record(row);
            assert_eq!(f.len(), 12, "{row}");
            assert_eq!(f[0], "0");
            assert_eq!(f[1], name);
            let v: usize = f[2].parse().expect("vertex");
            let num = |i: usize| f[i].parse::<f32>().expect("a number");
            assert_eq!(Vec3::new(num(3), num(4), num(5)), mesh.vertices[v]);
            assert_eq!(Vec3::new(num(6), num(7), num(8)), mesh.normals[v]);
            assert_eq!(Vec3::new(num(9), num(10), num(11)), expected[v]);
            // Blue is 10.5 on every patch, so at every vertex: unbounded, not clamped to 1.
            assert_eq!(num(11), 10.5);
        }
        // The centre vertex averages all four patches: r = (0+1+2+3)/4.
        assert!(rows[1..].iter().any(|r| parse_record(r)[9] == "1.5"));
    }
}
