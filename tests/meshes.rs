//! The built-in meshes: every closed one faces outward and has the volume geometry says it
//! should; the teapot is closed enough to have its volume; each kind has its hand-counted size
//! and range checks. (OBJ files: `obj_files.rs`.)

mod mesh_checks;

use std::f64::consts::PI;

use glam::Vec3;
use mesh_checks::*;
use shadelab::scene::MeshKind;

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
