//! The meshes: every closed built-in mesh faces outward and has the volume geometry says it
//! should; the teapot is closed enough to have its volume; OBJ files load with the counts one can
//! see in the file, and every kind of bad file gives its error, never a panic.

use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::PathBuf;

use glam::{DVec3, Vec3};
use shadelab::scene::mesh::{MeshError, ObjLimits, load_obj, load_obj_limited};
use shadelab::scene::{Mesh, MeshKind};

// ---------------------------------------------------------------------------------------------
// Geometry helpers, in f64.

fn d(v: Vec3) -> DVec3 {
    v.as_dvec3()
}

fn triangles(mesh: &Mesh) -> impl Iterator<Item = [DVec3; 3]> + '_ {
    mesh.triangles()
        .map(|t| [d(t[0].position), d(t[1].position), d(t[2].position)])
}

/// Σ a·(b×c)/6: the enclosed volume of a closed mesh, positive when its triangles wind
/// counter-clockwise seen from outside.
fn signed_volume(mesh: &Mesh) -> f64 {
    triangles(mesh)
        .map(|[a, b, c]| a.dot(b.cross(c)) / 6.0)
        .sum()
}

/// How many times the surface winds around `q` (1 inside a closed outward mesh, 0 outside),
/// from the triangles' solid angles (Van Oosterom & Strackee). Meaningful near any patch of an
/// oriented surface, closed or not: it drops by one on crossing the surface along its outward
/// side.
fn winding_number(mesh: &Mesh, q: DVec3) -> f64 {
    let total: f64 = triangles(mesh)
        .map(|[a, b, c]| {
            let (a, b, c) = (a - q, b - q, c - q);
            let (la, lb, lc) = (a.length(), b.length(), c.length());
            let num = a.dot(b.cross(c));
            let den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
            2.0 * num.atan2(den)
        })
        .sum();
    total / (4.0 * PI)
}

/// Groups positions closer than `tolerance` (seams and shared patch edges are evaluated twice,
/// and may differ in the last bit): the id of each position's group.
fn weld(positions: &[DVec3], tolerance: f64) -> Vec<usize> {
    let cell = |p: DVec3| (p / (tolerance * 4.0)).floor().as_i64vec3();
    let mut grid: HashMap<glam::I64Vec3, Vec<usize>> = HashMap::new();
    let mut reps: Vec<DVec3> = Vec::new();
    positions
        .iter()
        .map(|&p| {
            let c = cell(p);
            let mut found = None;
            'search: for dx in -1..=1 {
                for dy in -1..=1 {
                    for dz in -1..=1 {
                        let key = c + glam::I64Vec3::new(dx, dy, dz);
                        for &r in grid.get(&key).into_iter().flatten() {
                            if reps[r].distance(p) < tolerance {
                                found = Some(r);
                                break 'search;
                            }
                        }
                    }
                }
            }
            found.unwrap_or_else(|| {
                reps.push(p);
                grid.entry(c).or_default().push(reps.len() - 1);
                reps.len() - 1
            })
        })
        .collect()
}

/// Directed edges between welded positions: how often each is used.
fn directed_edges(mesh: &Mesh) -> HashMap<(usize, usize), usize> {
    let positions: Vec<DVec3> = mesh.vertices.iter().map(|v| d(v.position)).collect();
    let id = weld(&positions, 1e-5);
    let mut edges = HashMap::new();
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [0, 1, 2].map(|k| id[t[k] as usize]);
        for (from, to) in [(a, b), (b, c), (c, a)] {
            if from != to {
                *edges.entry((from, to)).or_insert(0) += 1;
            }
        }
    }
    edges
}

/// Neighbouring triangles traverse their shared edge in opposite directions: no directed edge
/// is used twice.
fn assert_consistently_wound(name: &str, mesh: &Mesh) {
    let edges = directed_edges(mesh);
    let twice = edges.values().filter(|&&n| n > 1).count();
    assert_eq!(
        twice, 0,
        "{name}: {twice} edges wound the same way by two triangles"
    );
}

/// Every edge has a partner going the other way: no holes.
fn assert_closed(name: &str, mesh: &Mesh) {
    let edges = directed_edges(mesh);
    let open = edges
        .keys()
        .filter(|&&(a, b)| !edges.contains_key(&(b, a)))
        .count();
    assert_eq!(open, 0, "{name}: {open} edges on a hole");
}

/// The share of non-degenerate triangles with a vertex normal on the wrong side of the face.
fn normals_against_winding(mesh: &Mesh) -> f64 {
    let (mut bad, mut total) = (0usize, 0usize);
    for [a, b, c] in mesh.triangles() {
        let face = (d(b.position) - d(a.position)).cross(d(c.position) - d(a.position));
        if face.length() < 1e-12 {
            continue;
        }
        total += 1;
        if [a, b, c].iter().any(|v| face.dot(d(v.normal)) <= 0.0) {
            bad += 1;
        }
    }
    bad as f64 / total.max(1) as f64
}

/// At the centre of a sample of triangles, the point a little way against the interpolated
/// normal is inside the surface (winding number about 1) and, for a closed mesh, the point a
/// little way along it outside (about 0). The teapot is not closed and its handle and spout
/// reach into its body, so there the outside point may be inside another part (winding number
/// 1, or 2 within both), but never at −1 as in a part turned inside out.
fn assert_normals_point_out(name: &str, mesh: &Mesh, samples: usize, closed: bool) {
    let count = mesh.triangle_count();
    let step = (count / samples).max(1);
    let mut wrong = Vec::new();
    for (k, [a, b, c]) in mesh.triangles().enumerate().step_by(step) {
        let centre = (d(a.position) + d(b.position) + d(c.position)) / 3.0;
        let normal = (d(a.normal) + d(b.normal) + d(c.normal)).normalize_or_zero();
        let eps = 1e-4;
        let inside = winding_number(mesh, centre - normal * eps);
        let outside = winding_number(mesh, centre + normal * eps);
        let out_ok = if closed {
            outside < 0.5
        } else {
            outside > -0.5
        };
        if !(inside > 0.5 && out_ok) {
            wrong.push((k, inside, outside));
        }
    }
    assert!(
        wrong.is_empty(),
        "{name}: normals point inward at (triangle, winding inside, outside) {wrong:?}"
    );
}

fn bounds(mesh: &Mesh) -> (Vec3, Vec3) {
    mesh.vertices.iter().fold(
        (Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)),
        |(lo, hi), v| (lo.min(v.position), hi.max(v.position)),
    )
}

fn assert_unit_normals(name: &str, mesh: &Mesh) {
    for v in &mesh.vertices {
        assert!(
            (v.normal.length() - 1.0).abs() < 1e-4,
            "{name}: normal {} is not unit length",
            v.normal
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Built-in meshes.

/// Closed built-in meshes with the volume geometry gives them, and how close the tessellation
/// should come to it.
fn closed_meshes() -> Vec<(MeshKind, f64, f64)> {
    let sphere = 4.0 / 3.0 * PI * 0.5f64.powi(3);
    vec![
        (MeshKind::Cube { subdivisions: 1 }, 1.0, 1e-6),
        (MeshKind::Cube { subdivisions: 3 }, 1.0, 1e-6),
        // Polyhedra inscribed in the sphere: a little less than the sphere.
        (
            MeshKind::Sphere {
                segments: 64,
                rings: 32,
            },
            sphere,
            0.02,
        ),
        (MeshKind::Icosphere { detail: 0 }, sphere, 0.45),
        (MeshKind::Icosphere { detail: 4 }, sphere, 0.01),
        // π r² h with r = 0.5, h = 1.
        (MeshKind::Cylinder { segments: 64 }, PI * 0.25, 0.01),
        // Pappus: 2π R · π r² with R = 0.35, r = 0.15.
        (
            MeshKind::Torus {
                segments: 64,
                rings: 32,
            },
            2.0 * PI * PI * 0.35 * 0.15 * 0.15,
            0.02,
        ),
    ]
}

#[test]
fn closed_meshes_enclose_their_volume_and_face_outward() {
    for (kind, expected, tolerance) in closed_meshes() {
        let name = kind.describe();
        let mesh = kind
            .try_generate()
            .expect("built-in meshes always generate");
        assert_closed(&name, &mesh);
        assert_consistently_wound(&name, &mesh);
        assert_unit_normals(&name, &mesh);
        let volume = signed_volume(&mesh);
        assert!(
            volume > 0.0 && (volume / expected - 1.0).abs() < tolerance,
            "{name}: signed volume {volume}, expected {expected} within {tolerance:.0e}"
        );
        assert_eq!(normals_against_winding(&mesh), 0.0, "{name}");
        assert_normals_point_out(&name, &mesh, 60, true);
        let (lo, hi) = bounds(&mesh);
        assert!(lo.min_element() >= -0.5 - 1e-6 && hi.max_element() <= 0.5 + 1e-6);
        assert!(((lo + hi) / 2.0).length() < 1e-5, "{name} is centred");
    }
}

#[test]
fn new_kinds_have_the_hand_counted_sizes() {
    // Icosahedron split twice: 20·16 faces; 12 + 30 + 120 vertices (one per edge per split).
    let ico = MeshKind::Icosphere { detail: 2 }.generate();
    assert_eq!((ico.vertices.len(), ico.triangle_count()), (162, 320));
    // Cylinder of 6: side rows 2×7, caps (centre + 6) × 2; side 12 triangles, caps 6 each.
    let cyl = MeshKind::Cylinder { segments: 6 }.generate();
    assert_eq!(
        (cyl.vertices.len(), cyl.triangle_count()),
        (14 + 14, 12 + 12)
    );
    // Torus 8×4: 9×5 grid, 2 triangles per quad.
    let torus = MeshKind::Torus {
        segments: 8,
        rings: 4,
    }
    .generate();
    assert_eq!((torus.vertices.len(), torus.triangle_count()), (45, 64));
    // Teapot level 3: 32 patches of 4×4 vertices; 18 triangles each, less 3 at each of the 4
    // lid-top and 4 bottom patches whose first row is a single point.
    let pot = MeshKind::Teapot { level: 3 }.generate();
    assert_eq!(pot.vertices.len(), 32 * 16);
    assert_eq!(pot.triangle_count(), 32 * 18 - 8 * 3);
}

#[test]
fn teapot_is_closed_enough_and_faces_outward() {
    let mesh = MeshKind::Teapot { level: 10 }.generate();
    let name = "teapot";
    assert_consistently_wound(name, &mesh);
    assert_unit_normals(name, &mesh);
    // Normals from the patch derivatives against the flat faces: at level 10 they agree
    // everywhere; coarse levels (4 and less) have a few quads spanning so much curvature that a
    // corner's normal leans past its face. Allow 0.5 %.
    let against = normals_against_winding(&mesh);
    assert!(
        against < 0.005,
        "{name}: {:.2} % of normals against the winding",
        against * 100.0
    );
    assert_normals_point_out(name, &mesh, 150, false);

    // Size: Newell's teapot is 3.15 units high (base at 0, knob top at 3.15), so the mesh's
    // height gives the scale it was drawn at.
    let (lo, hi) = bounds(&mesh);
    let size = hi - lo;
    assert!((size.max_element() - 1.0).abs() < 1e-4, "longest side is 1");
    assert_eq!(size.max_element(), size.x, "handle to spout along X");
    let scale = size.y as f64 / 3.15;
    // Its body is a solid of revolution, radius 1.5 at the rim growing to 2.0 at z ≈ 1.1 and
    // back to 1.5 at the base, 2.4 high: a little more than a 1.8-radius cylinder,
    // π·1.8²·2.4 ≈ 24.4, plus a lid (≈ 0.85 above z = 2.4) and handle and spout (about 1 between
    // them): 25 to 27. The open ring between lid and rim and the open spout tip shift that by
    // well under one unit.
    let volume = signed_volume(&mesh) / scale.powi(3);
    assert!(
        (24.0..28.5).contains(&volume),
        "teapot volume {volume} in the data's units, expected about 26"
    );
}

#[test]
fn teapot_lid_and_base_poles_are_shaded_along_the_axis() {
    let mesh = MeshKind::Teapot { level: 5 }.generate();
    let (lo, hi) = bounds(&mesh);
    for v in &mesh.vertices {
        if v.position.y == hi.y {
            assert!(v.normal.dot(Vec3::Y) > 0.99, "knob top normal {}", v.normal);
        }
        if v.position.y == lo.y {
            assert!(v.normal.dot(Vec3::NEG_Y) > 0.99, "base normal {}", v.normal);
        }
    }
}

#[test]
fn new_kinds_are_range_checked() {
    assert!(MeshKind::Icosphere { detail: 0 }.check().is_ok());
    assert!(MeshKind::Icosphere { detail: 99 }.check().is_err());
    assert!(MeshKind::Cylinder { segments: 2 }.check().is_err());
    let torus = MeshKind::Torus {
        segments: 16,
        rings: 2,
    };
    let message = torus.check().expect_err("two rings are too few");
    assert!(message.contains("rings is 2"), "{message}");
    assert!(MeshKind::Teapot { level: 0 }.check().is_err());
    assert!(MeshKind::Teapot { level: 8 }.check().is_ok());
}

#[test]
fn kinds_are_spelled_in_kebab_case() {
    let parse = |s: &str| ron::from_str::<MeshKind>(s).expect(s);
    assert_eq!(
        parse("icosphere(detail: 3)"),
        MeshKind::Icosphere { detail: 3 }
    );
    assert_eq!(
        parse("cylinder(segments: 32)"),
        MeshKind::Cylinder { segments: 32 }
    );
    assert_eq!(
        parse("torus(segments: 48, rings: 24)"),
        MeshKind::Torus {
            segments: 48,
            rings: 24
        }
    );
    assert_eq!(parse("teapot(level: 8)"), MeshKind::Teapot { level: 8 });
    assert_eq!(
        parse(r#"obj(path: "models/bunny.obj", smooth: false)"#),
        MeshKind::Obj {
            path: "models/bunny.obj".into(),
            smooth: false
        }
    );
    // `smooth` may be left out: smooth.
    assert_eq!(
        parse(r#"obj(path: "a.obj")"#),
        MeshKind::Obj {
            path: "a.obj".into(),
            smooth: true
        }
    );
    let kind = MeshKind::Teapot { level: 12 };
    let text = ron::to_string(&kind).expect("serialise");
    assert_eq!(parse(&text), kind);
}

// ---------------------------------------------------------------------------------------------
// OBJ files.

fn output(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/test-output/meshes");
    std::fs::create_dir_all(&dir).expect("create target/test-output/meshes");
    dir.join(name)
}

fn write(name: &str, contents: &[u8]) -> PathBuf {
    let path = output(name);
    std::fs::write(&path, contents).expect("write test file");
    path
}

/// A 2-unit cube centred at (10, 11, 12): 8 corners, 6 quads wound counter-clockwise from
/// outside.
const CUBE_CORNERS: &str = "\
v 9 10 11
v 11 10 11
v 11 12 11
v 9 12 11
v 9 10 13
v 11 10 13
v 11 12 13
v 9 12 13
";

fn cube_obj(with_normals: bool) -> String {
    // (corners, normal) per face, as 1-based indices.
    let faces = [
        ([1, 4, 3, 2], 1), // -Z
        ([5, 6, 7, 8], 2), // +Z
        ([1, 2, 6, 5], 3), // -Y
        ([4, 8, 7, 3], 4), // +Y
        ([1, 5, 8, 4], 5), // -X
        ([2, 3, 7, 6], 6), // +X
    ];
    let mut text = format!("# a cube\no cube\n{CUBE_CORNERS}");
    if with_normals {
        text += "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n";
    }
    for (corners, n) in faces {
        text += "f";
        for c in corners {
            text += &if with_normals {
                format!(" {c}//{n}")
            } else {
                format!(" {c}")
            };
        }
        text += "\n";
    }
    text
}

#[test]
fn obj_cube_without_normals_loads_smooth_and_flat() {
    let path = write("cube-plain.obj", cube_obj(false).as_bytes());
    // Smooth: one vertex per corner; each quad is two triangles.
    let smooth = load_obj(&path, true).expect("cube loads");
    assert_eq!(smooth.vertices.len(), 8);
    assert_eq!(smooth.triangle_count(), 12);
    for v in &smooth.vertices {
        // Centred and scaled: the corners are at ±0.5.
        assert!((v.position.abs() - Vec3::splat(0.5)).length() < 1e-6);
        // Averaged normals lean out of the corner, into none of the faces' directions.
        assert!(v.normal.dot(v.position) > 0.0);
        assert!(v.normal.abs().max_element() < 0.99);
        assert!((v.normal.length() - 1.0).abs() < 1e-5);
    }
    assert!((signed_volume(&smooth) - 1.0).abs() < 1e-5);
    assert_closed("obj cube", &smooth);

    // Flat: three vertices of its own per triangle, with the face's normal.
    let flat = MeshKind::Obj {
        path: path.clone(),
        smooth: false,
    }
    .try_generate()
    .expect("cube loads");
    assert_eq!(flat.vertices.len(), 36);
    assert_eq!(flat.triangle_count(), 12);
    for v in &flat.vertices {
        assert!(
            (v.normal.abs().max_element() - 1.0).abs() < 1e-6,
            "{}",
            v.normal
        );
    }
    assert_eq!(normals_against_winding(&flat), 0.0);
    assert!((signed_volume(&flat) - 1.0).abs() < 1e-5);
}

#[test]
fn obj_cube_with_normals_keeps_them() {
    let path = write("cube-normals.obj", cube_obj(true).as_bytes());
    // Each corner meets three faces with three normals: 8 × 3 vertices.
    let smooth = load_obj(&path, true).expect("cube loads");
    assert_eq!(smooth.vertices.len(), 24);
    assert_eq!(smooth.triangle_count(), 12);
    assert_eq!(normals_against_winding(&smooth), 0.0);
    for v in &smooth.vertices {
        // The file's axis normals, each on the face it belongs to.
        assert!((v.normal.abs().max_element() - 1.0).abs() < 1e-6);
        assert!((v.position.dot(v.normal) - 0.5).abs() < 1e-6);
    }
    let flat = load_obj(&path, false).expect("cube loads");
    assert_eq!((flat.vertices.len(), flat.triangle_count()), (36, 12));
}

#[test]
fn obj_smooth_normals_are_averaged_over_the_faces() {
    // An octahedron: each corner is shared by four equal triangles placed symmetrically around
    // it, so the averaged normal at (±1, 0, 0) is exactly (±1, 0, 0).
    let text = "\
v 1 0 0
v -1 0 0
v 0 1 0
v 0 -1 0
v 0 0 1
v 0 0 -1
f 1 3 5
f 3 2 5
f 2 4 5
f 4 1 5
f 3 1 6
f 2 3 6
f 4 2 6
f 1 4 6
";
    let path = write("octahedron.obj", text.as_bytes());
    let mesh = load_obj(&path, true).expect("octahedron loads");
    assert_eq!((mesh.vertices.len(), mesh.triangle_count()), (6, 8));
    for v in &mesh.vertices {
        assert!((v.position.length() - 0.5).abs() < 1e-6);
        assert!(
            (v.normal - v.position * 2.0).length() < 1e-6,
            "{}",
            v.normal
        );
    }
    assert_closed("octahedron", &mesh);
    // Volume of an octahedron with vertices at ±0.5: 4/3 · 0.5³.
    assert!((signed_volume(&mesh) - 4.0 / 3.0 * 0.125).abs() < 1e-6);
    let flat = load_obj(&path, false).expect("octahedron loads");
    assert_eq!(flat.vertices.len(), 24);
}

#[test]
fn obj_polygons_and_negative_indices() {
    // A hexagon (4 triangles as a fan) and a triangle given by negative (relative) indices.
    let text = "\
v 0 0 0
v 1 0 0
v 1.5 1 0
v 1 2 0
v 0 2 0
v -0.5 1 0
f 1 2 3 4 5 6
v 0 0 1
v 1 0 1
v 0 1 1
f -3 -2 -1
l 1 2
";
    let path = write("polygons.obj", text.as_bytes());
    let mesh = load_obj(&path, true).expect("polygons load");
    assert_eq!(mesh.triangle_count(), 4 + 1);
    assert_eq!(mesh.vertices.len(), 6 + 3);
    assert!(mesh.vertices.iter().all(|v| v.normal.z > 0.99));
}

fn assert_error(result: Result<Mesh, MeshError>, expected: fn(&MeshError) -> bool, what: &str) {
    match result {
        Ok(mesh) => panic!("{what}: loaded {} vertices", mesh.vertices.len()),
        Err(e) => {
            assert!(expected(&e), "{what}: wrong error {e:?}");
            // Every message names the file.
            let name = e
                .path()
                .file_name()
                .map(|n| n.to_string_lossy().into_owned());
            assert!(
                name.is_none_or(|n| e.to_string().contains(&n)),
                "{what}: {e} does not name the file"
            );
        }
    }
}

#[test]
fn missing_obj_is_an_error_everywhere() {
    let path = output("does-not-exist.obj");
    let _ = std::fs::remove_file(&path);
    let kind = MeshKind::Obj {
        path: path.clone(),
        smooth: true,
    };
    assert_error(
        kind.try_generate(),
        |e| matches!(e, MeshError::Missing { .. }),
        "missing",
    );
    let message = kind.check().expect_err("check sees a missing file");
    assert!(message.contains("no such file"), "{message}");
    // generate() gives an empty mesh, not a panic.
    assert_eq!(kind.generate().triangle_count(), 0);
    let empty = MeshKind::Obj {
        path: PathBuf::new(),
        smooth: true,
    };
    assert!(empty.check().is_err());
    // A directory is not a file.
    assert_error(
        load_obj(&output(""), true),
        |e| matches!(e, MeshError::Unreadable { .. }),
        "directory",
    );
}

#[test]
fn files_that_are_not_obj_are_refused() {
    // The first bytes of a PNG file: not text.
    let png = write(
        "image.obj",
        b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x01\0\0\0\x01\x08\x02\0\0\0",
    );
    assert_error(
        load_obj(&png, true),
        |e| matches!(e, MeshError::NotObj { .. }),
        "PNG",
    );
    // Text, but nothing an OBJ file says.
    let prose = write(
        "prose.obj",
        b"It was a dark and stormy night.\nThe teapot whistled.\n",
    );
    assert_error(
        load_obj(&prose, true),
        |e| matches!(e, MeshError::NotObj { .. }),
        "prose",
    );
    // UTF-16 text has NUL bytes.
    let utf16 = write("utf16.obj", b"v\0 \x001\0 \x000\0 \x000\0\n\0");
    assert_error(
        load_obj(&utf16, true),
        |e| matches!(e, MeshError::NotObj { .. }),
        "UTF-16",
    );
}

#[test]
fn obj_parse_errors_name_the_line() {
    let cases: [(&str, &str, usize); 4] = [
        ("short-vertex.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", 2),
        (
            "bad-face.obj",
            "# comment\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 two 3\n",
            5,
        ),
        (
            "out-of-range.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\ng more\n",
            5,
        ),
        (
            "not-a-number.obj",
            "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n",
            3,
        ),
    ];
    for (name, text, line) in cases {
        let path = write(name, text.as_bytes());
        match load_obj(&path, true) {
            Err(MeshError::Parse { line: got, .. }) => assert_eq!(got, Some(line), "{name}"),
            other => panic!("{name}: expected a parse error on line {line}, got {other:?}"),
        }
    }
    let flat = write("one-point.obj", b"v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n");
    assert_error(
        load_obj(&flat, true),
        |e| matches!(e, MeshError::Degenerate { .. }),
        "one point",
    );
}

#[test]
fn oversize_obj_is_refused_before_reading() {
    // A sparse file one byte over the limit: no disk space used, and read it would be 64 MiB
    // of NUL bytes.
    let path = output("huge.obj");
    let file = std::fs::File::create(&path).expect("create huge.obj");
    file.set_len(ObjLimits::DEFAULT.bytes + 1)
        .expect("size huge.obj");
    drop(file);
    let kind = MeshKind::Obj {
        path: path.clone(),
        smooth: true,
    };
    assert_error(
        kind.try_generate(),
        |e| matches!(e, MeshError::TooLarge { bytes, limit, .. } if bytes > limit),
        "oversize",
    );
    assert!(
        kind.check()
            .expect_err("check sees the size")
            .contains("limit")
    );
    std::fs::remove_file(&path).expect("remove huge.obj");

    // The vertex and triangle limits are counted before parsing.
    let cube = write("cube-limits.obj", cube_obj(false).as_bytes());
    let small = |bytes, vertices, triangles| ObjLimits {
        bytes,
        vertices,
        triangles,
    };
    assert_error(
        load_obj_limited(&cube, true, &small(100, 1000, 1000)),
        |e| matches!(e, MeshError::TooLarge { limit: 100, .. }),
        "bytes",
    );
    assert_error(
        load_obj_limited(&cube, true, &small(1 << 20, 7, 1000)),
        |e| {
            matches!(
                e,
                MeshError::TooComplex {
                    what: "vertices",
                    count: 8,
                    ..
                }
            )
        },
        "vertices",
    );
    assert_error(
        load_obj_limited(&cube, true, &small(1 << 20, 1000, 11)),
        |e| {
            matches!(
                e,
                MeshError::TooComplex {
                    what: "triangles",
                    count: 12,
                    ..
                }
            )
        },
        "triangles",
    );
    assert!(load_obj_limited(&cube, true, &small(1 << 20, 8, 12)).is_ok());
}
