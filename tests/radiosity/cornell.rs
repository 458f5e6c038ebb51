//! Reciprocity, the energy bounds and the direct stand-in against the solution on the Cornell
//! box (assets/scenes/cornell-box.ron, 916
//! patches), ray-cast form factors.

use std::path::PathBuf;
use std::sync::Arc;

use shadelab::radiosity::{FormFactors, PatchMesh, RaycastFormFactors, Solver};
use shadelab::scene::{Scene, load_scene_file};

fn cornell_box() -> (Scene, Arc<PatchMesh>) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/cornell-box.ron");
    let scene = load_scene_file(&path).expect("the Cornell box loads");
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    (scene, mesh)
}

/// SplitMix64, seeded: the same pairs every run.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) % n as u64) as usize
    }
}

/// A_i F_ij = A_j F_ji: both sides are the same double integral over the two patches. With 16 samples, the rows
/// of 24 random patches give their pairs both ways; pairs whose factor is negligible (under
/// 1e-3 of the smaller patch's share, where relative error means nothing) are left out.
#[test]
fn form_factors_are_reciprocal_on_the_cornell_box() {
    let (_, mesh) = cornell_box();
    let n = mesh.patches.len();
    let mut factors = RaycastFormFactors::new(mesh.clone(), 16);
    let mut rng = Rng(13);
    let mut chosen: Vec<usize> = Vec::new();
    while chosen.len() < 24 {
        let i = rng.below(n);
        if !chosen.contains(&i) {
            chosen.push(i);
        }
    }
    let rows: Vec<Vec<f32>> = chosen
        .iter()
        .map(|&i| {
            let mut row = vec![0.0; n];
            factors.row(i, &mut row).expect("form factors");
            row
        })
        .collect();
    let (mut pairs, mut worst) = (0, 0.0f32);
    for (a, &i) in chosen.iter().enumerate() {
        for (b, &j) in chosen.iter().enumerate().skip(a + 1) {
            let (ai, aj) = (mesh.patches[i].area, mesh.patches[j].area);
            let (gij, gji) = (ai * rows[a][j], aj * rows[b][i]);
            if gij.max(gji) < 1e-3 * ai.min(aj) {
                continue;
            }
            pairs += 1;
            let error = (gij - gji).abs() / gij.max(gji);
            worst = worst.max(error);
            assert!(
                error < 0.02,
                "patches {i} and {j}: A_i F_ij = {gij}, A_j F_ji = {gji}"
            );
        }
    }
    eprintln!("reciprocity on {pairs} Cornell pairs: worst error {worst:.5}");
    assert!(pairs >= 30, "only {pairs} pairs see each other");
}

/// Every shot passes on at most ρ_max of the power it shoots (each row sums to at most 1), so
/// what has been shot plus what is left never exceeds the emission times
/// 1 + ρ_max + ρ_max² + … = 1 / (1 − ρ_max), and each shot leaves less unshot than before.
#[test]
fn energy_stays_bounded_and_unshot_power_falls_on_the_cornell_box() {
    let (scene, mesh) = cornell_box();
    let names: Vec<String> = scene.objects.iter().map(|o| o.name.clone()).collect();
    let rho_max = mesh
        .patches
        .iter()
        .map(|p| p.reflectance.max_element())
        .fold(0.0f32, f32::max);
    let mut factors = RaycastFormFactors::new(mesh.clone(), 4);
    let mut solver = Solver::new(mesh.clone(), &names).expect("solvable");
    let bound = solver.emitted_power() / (1.0 - rho_max);
    let mut unshot = solver.unshot_power();
    for _ in 0..120 {
        let shot = solver
            .step(&mut factors)
            .expect("a shot")
            .expect("power left");
        assert!(shot.form_factor_sum <= 1.01, "{shot:?}");
        let total = solver.shot_power() + solver.unshot_power();
        assert!(
            total <= bound,
            "step {}: shot + unshot = {total} > {bound}",
            solver.steps()
        );
        let now = solver.unshot_power();
        assert!(
            now <= unshot,
            "step {}: unshot rose from {unshot} to {now}",
            solver.steps()
        );
        unshot = now;
    }
    // The lamp's 4 patches shoot first; the rest is light bounced off the box.
    assert!(
        solver.unshot_fraction() < 0.5,
        "{}",
        solver.unshot_fraction()
    );
}

/// What the direct view's spot (the lamp's stand-in) gives a patch's centre, by the README's
/// definition of a spot: B = ρ · I · cone(cos θ_l) · cos θ_r / (k_c + k_l·d + k_q·d²), with
/// cone(c) = clamp((c − cos outer) / (cos inner − cos outer), 0, 1)^falloff.
fn stand_in(scene: &Scene, patch: &shadelab::radiosity::Patch) -> glam::Vec3 {
    let light = &scene.lights[0];
    let to_patch = patch.centre - light.position;
    let d = to_patch.length();
    let l = to_patch / d;
    let cos_light = l.dot(light.direction.normalize());
    let cos_receiver = (-l).dot(patch.normal).max(0.0);
    let (cos_inner, cos_outer) = (
        light.inner_cone.to_radians().cos(),
        light.outer_cone.to_radians().cos(),
    );
    let cone = ((cos_light - cos_outer) / (cos_inner - cos_outer))
        .clamp(0.0, 1.0)
        .powf(light.falloff);
    let a = &light.attenuation;
    let falloff = a.constant + a.linear * d + a.quadratic * d * d;
    patch.reflectance * light.diffuse * cone * cos_receiver / falloff
}

/// Issue 23: the direct view's spot stands in for the area lamp, so what it lights must not be
/// brighter than the radiosity solution, which has that direct light and the bounced light
/// besides. A Lambertian lamp's intensity falls as cos θ from its normal: the spot with inner
/// 0°, outer 90° and falloff 1 is exactly that; the file's earlier 60°/89° cone lit the walls
/// with nearly its full intensity, about twice the lamp's. Checked on every wall patch above
/// the blocks (which the lamp sees whole, as the spot does), against B after the solve has
/// shot all but 15 % of the power (B only grows from there).
#[test]
fn the_direct_stand_in_is_nowhere_brighter_than_the_solution() {
    let (scene, mesh) = cornell_box();
    let light = &scene.lights[0];
    assert_eq!(
        (light.inner_cone, light.outer_cone, light.falloff),
        (0.0, 90.0, 1.0),
        "the stand-in's cone is cos θ"
    );
    let names: Vec<String> = scene.objects.iter().map(|o| o.name.clone()).collect();
    let mut factors = RaycastFormFactors::new(mesh.clone(), 8);
    let mut solver = Solver::new(mesh.clone(), &names).expect("solvable");
    while solver.unshot_fraction() > 0.15 {
        solver
            .step(&mut factors)
            .expect("a shot")
            .expect("power left");
    }
    let b = solver.solution().radiosity;
    let walls = ["back wall", "left wall (red)", "right wall (green)"];
    let (mut checked, mut worst) = (0, 0.0f32);
    for (i, patch) in mesh.patches.iter().enumerate() {
        // Above the tall block's top (3.3): nothing stands between the lamp and the patch.
        if !walls.contains(&names[patch.object].as_str()) || patch.centre.y < 3.4 {
            continue;
        }
        let direct = stand_in(&scene, patch);
        for c in 0..3 {
            let ratio = direct[c] / b[i][c];
            worst = worst.max(ratio);
            assert!(
                ratio <= 1.0,
                "patch {i} of the {} at {}: the stand-in gives {direct}, the solution B = {}",
                names[patch.object],
                patch.centre,
                b[i]
            );
        }
        checked += 1;
    }
    eprintln!("{checked} wall patches: the stand-in gives at most {worst:.3} of B");
    assert!(checked > 50, "only {checked} wall patches checked");
}
