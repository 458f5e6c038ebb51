//! OBJ files load with the counts one can see in the file, their normals kept, averaged or
//! made flat, and every kind of bad file gives its error, never a panic.

mod mesh_checks;

use std::path::PathBuf;

use glam::Vec3;
use mesh_checks::{assert_closed, normals_against_winding, signed_volume};
use shadelab::scene::mesh::{MeshError, ObjLimits, load_obj, load_obj_limited};
use shadelab::scene::{Mesh, MeshKind};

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
