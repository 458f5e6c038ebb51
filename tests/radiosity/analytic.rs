//! The ray-cast form factors and the solver against closed-form results: a closed box
//! (every row of form factors sums to 1, and the furnace B = E / (1 − ρ)) and two parallel
//! coaxial squares (Howell's catalogue).

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::{FormFactors, PatchMesh, RaycastFormFactors, Solver};
use shadelab::scene::{Material, MeshKind, Object, Scene, Transform};

use super::scenes::{closed_box, grey, names, parallel_rectangles, plane};

/// Inside a closed box every bit of light leaving a patch lands on another: each row of form
/// factors sums to exactly 1. The sums are what the furnace's accuracy rests on
/// (B = E / (1 − ρ·sum) for a uniform box).
#[test]
fn rows_of_a_closed_box_sum_to_one() {
    let scene = closed_box(4, &grey(0.5, 1.0));
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    assert_eq!(mesh.patches.len(), 6 * 16);
    for p in &mesh.patches {
        assert!(p.normal.dot(p.centre) < 0.0, "faces inwards: {p:?}");
    }
    let mut factors = RaycastFormFactors::new(mesh.clone(), 16);
    let mut row = vec![0.0; mesh.patches.len()];
    let mut worst = 0.0f32;
    for i in 0..mesh.patches.len() {
        row.fill(0.0);
        factors.row(i, &mut row).expect("form factors");
        let sum: f32 = row.iter().sum();
        worst = worst.max((sum - 1.0).abs());
    }
    eprintln!("closed box, 6×4×4 patches, 16 samples: worst |row sum − 1| = {worst:.5}");
    assert!(worst < 0.005, "a row sums to 1 ± {worst}");
}

/// With a cube inside, the enclosure is still closed (the cube's faces face out, into the
/// box; it floats 0.1 above the floor), so every row still sums to 1; now shadows cut many pairs, which the rays resolve on
/// a k×k grid, so this bounds the visibility error (16 samples, a 4×4 grid).
#[test]
fn rows_sum_to_one_around_an_occluder() {
    let scene = box_with_block(4, &grey(0.5, 1.0));
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let mut factors = RaycastFormFactors::new(mesh.clone(), 16);
    let mut row = vec![0.0; mesh.patches.len()];
    let (mut worst, mut total) = (0.0f32, 0.0f32);
    for i in 0..mesh.patches.len() {
        row.fill(0.0);
        factors.row(i, &mut row).expect("form factors");
        let error = (row.iter().sum::<f32>() - 1.0).abs();
        worst = worst.max(error);
        total += error;
    }
    let mean = total / mesh.patches.len() as f32;
    eprintln!(
        "box with a block, 96 + 24 patches, 16 samples: |row sum − 1| worst {worst:.5}, mean {mean:.5}"
    );
    assert!(worst < 0.02, "a row sums to 1 ± {worst}");
}

/// The closed box with a block inside, floating 0.1 above the floor and turned 23° so that its
/// edges cross the box's patches.
fn box_with_block(n: u32, material: &Material) -> Scene {
    let mut scene = closed_box(n, material);
    scene.objects.push(Object {
        name: "block".into(),
        mesh: MeshKind::Cube { subdivisions: 1 },
        transform: Transform {
            translation: Vec3::new(0.1, -0.3, 0.05),
            rotation: Vec3::new(0.0, 23.0, 0.0),
            scale: Vec3::new(0.7, 1.2, 0.5),
        },
        material: material.clone(),
        patch_subdivision: 2,
        ..Object::default()
    });
    scene
}

/// The furnace: a closed box whose every patch reflects ρ and emits E. Each patch receives
/// ρ times the mean radiosity around it, so the uniform solution B = E + ρB, B = E / (1 − ρ),
/// is the only one, in any closed enclosure: a bare box, and one with a block inside to cast
/// shadows. Solved until 1e-3 of the power is left unshot (what is left would add about
/// that share again, 0.1%).
#[test]
fn the_furnace_converges_to_e_over_one_minus_rho() {
    let (rho, e) = (0.5f32, 1.0f32);
    for (what, scene) in [
        ("box 6×3×3", closed_box(3, &grey(rho, e))),
        ("box 6×3×3 + block", box_with_block(3, &grey(rho, e))),
    ] {
        let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
        let mut factors = RaycastFormFactors::new(mesh.clone(), 16);
        let mut solver = Solver::new(mesh.clone(), &names(&scene)).expect("solvable");
        while solver.unshot_fraction() > 1e-3 {
            solver
                .step(&mut factors)
                .expect("a shot")
                .expect("power left");
            assert!(solver.steps() < 5_000, "converges in fewer steps");
        }
        let expected = e / (1.0 - rho);
        let mut worst = 0.0f32;
        for (i, b) in solver.radiosity().iter().enumerate() {
            let error = (*b - Vec3::splat(expected)).abs().max_element() / expected;
            worst = worst.max(error);
            assert!(
                error < 0.01,
                "{what}, patch {i}: B = {b}, expected {expected}"
            );
        }
        eprintln!(
            "furnace ρ {rho}, {what}, {} steps: worst |B − E/(1−ρ)| / B = {worst:.5}",
            solver.steps()
        );
    }
}

/// Two unit squares facing each other on a common axis, each cut 4×4 into patches, 16 samples:
/// the area-to-area factor Σ_i A_i Σ_j F_ij / A_1 against the closed form, 1% (far: c = 1,
/// F = 0.1998; near: c = 0.25, F = 0.6320, where the near-field handling matters).
#[test]
fn parallel_squares_match_the_closed_form() {
    let material = grey(0.5, 1.0);
    for c in [1.0f32, 0.25] {
        let scene = Scene {
            objects: vec![
                plane("lower", Vec3::ZERO, Vec3::ZERO, 0.5, 4, &material),
                plane(
                    "upper",
                    Vec3::Y * c,
                    Vec3::new(180.0, 0.0, 0.0),
                    0.5,
                    4,
                    &material,
                ),
            ],
            lights: Vec::new(),
            ..Scene::default()
        };
        let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
        let mut factors = RaycastFormFactors::new(mesh.clone(), 16);
        let mut row = vec![0.0; mesh.patches.len()];
        let (mut power, mut area) = (0.0f64, 0.0f64);
        for (i, p) in mesh
            .patches
            .iter()
            .enumerate()
            .filter(|(_, p)| p.object == 0)
        {
            row.fill(0.0);
            factors.row(i, &mut row).expect("form factors");
            let to_upper: f32 = row
                .iter()
                .zip(&mesh.patches)
                .filter(|(_, q)| q.object == 1)
                .map(|(f, _)| f)
                .sum();
            power += f64::from(p.area * to_upper);
            area += f64::from(p.area);
        }
        let got = power / area;
        let expected = parallel_rectangles(1.0, 1.0, f64::from(c));
        let error = (got - expected).abs() / expected;
        eprintln!(
            "parallel unit squares {c} apart, 2×16 patches: F {got:.5}, closed form {expected:.5}, error {error:.5}"
        );
        assert!(error < 0.01, "c = {c}: F = {got}, expected {expected}");
    }
    // The formula itself: the catalogue's tabulated value for X = Y = 1 is 0.1998.
    assert!((parallel_rectangles(1.0, 1.0, 1.0) - 0.1998).abs() < 1e-4);
}
