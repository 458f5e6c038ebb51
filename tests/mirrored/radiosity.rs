//! Radiosity on a mirrored object: its patches face the way its mesh's normals do
//! (src/radiosity/patches.rs), so the GPU hemicube (which tells a receiver's front from its back
//! by winding) shoots from it and sees it as its mirror image. Two 2 × 2 squares 2 apart face
//! each other; the upper one is turned to face down by a mirror (`scale: (1, -1, 1)`) or, as its
//! mirror image, by a half turn about X. Every row of form factors is the same for both.

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::{FormFactors, PatchMesh};
use shadelab::render::HemicubeFormFactors;
use shadelab::scene::{MeshKind, Object, Scene, Transform};

use crate::common::gpu;

const RESOLUTION: u32 = 128;

fn square(translation: Vec3, rotation: Vec3, scale: Vec3, patch_subdivision: u32) -> Object {
    Object {
        mesh: MeshKind::Plane { subdivisions: 1 },
        transform: Transform {
            translation,
            rotation,
            scale,
        },
        patch_subdivision,
        ..Object::default()
    }
}

/// Every patch's row of form factors, the mesh's patches with them.
fn rows(upper: Object) -> (Arc<PatchMesh>, Vec<Vec<f32>>) {
    let scene = Scene {
        objects: vec![square(Vec3::ZERO, Vec3::ZERO, Vec3::ONE, 4), upper],
        ..Scene::default()
    };
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let gpu = gpu();
    let mut source =
        HemicubeFormFactors::new(&gpu.device, &gpu.queue, Arc::clone(&mesh), RESOLUTION)
            .expect("hemicube");
    let n = mesh.patches.len();
    let rows = (0..n)
        .map(|shooter| {
            let mut out = vec![0.0; n];
            source.row(shooter, &mut out).expect("form factors");
            out
        })
        .collect();
    (mesh, rows)
}

#[test]
fn the_hemicube_shoots_from_and_sees_a_mirrored_square_as_its_mirror_image() {
    let up = Vec3::new(0.0, 2.0, 0.0);
    let mirrored = square(up, Vec3::ZERO, Vec3::new(1.0, -1.0, 1.0), 2);
    assert!(mirrored.transform.mirrors());
    let (mesh, got) = rows(mirrored);
    let (image_mesh, want) = rows(square(up, Vec3::new(180.0, 0.0, 0.0), Vec3::ONE, 2));
    assert_eq!(mesh.patches.len(), 16 + 4);
    // The same patches in another order (the half turn takes z to −z): each patch's image is
    // the one at its centre, facing its way.
    let image: Vec<usize> = (mesh.patches.iter())
        .map(|p| {
            (image_mesh.patches.iter())
                .position(|q| p.centre.distance(q.centre) < 1e-5 && p.normal.dot(q.normal) > 0.9999)
                .unwrap_or_else(|| panic!("no image of {p:?}"))
        })
        .collect();
    // The lower square's shooters see the upper one, and the upper one's see the lower.
    let (lower, upper) = (0..16, 16..20);
    for i in 0..mesh.patches.len() {
        let seen: f32 = if lower.contains(&i) {
            got[i][upper.clone()].iter().sum()
        } else {
            got[i][lower.clone()].iter().sum()
        };
        assert!(seen > 0.1, "patch {i} sees {seen} of the other square");
        for j in 0..mesh.patches.len() {
            let turned = want[image[i]][image[j]];
            assert!(
                (got[i][j] - turned).abs() < 1e-4,
                "F[{i}][{j}]: {} mirrored, {turned} turned",
                got[i][j]
            );
        }
    }
}
