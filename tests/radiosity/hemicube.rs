//! The GPU hemicube form factors (Cohen & Greenberg 1985) against closed forms: two parallel
//! coaxial squares, a closed furnace box, reciprocity on the Cornell box. Each test runs in a
//! few seconds on llvmpipe.

use std::sync::Arc;

use glam::Vec3;
use shadelab::radiosity::NO_CORNER;
use shadelab::radiosity::{FormFactors, PatchMesh, Solver};
use shadelab::render::{HemicubeFormFactors, RenderError};
use shadelab::scene::{Material, load_scene_file};
use shadelab::shading::trace::{Bvh, BvhTriangle, Occluders};

use super::common::gpu;
use super::scenes::{closed_box, grey, parallel_rectangles, plane, scene_of};

fn hemicube(mesh: &Arc<PatchMesh>, resolution: u32) -> HemicubeFormFactors {
    let gpu = gpu();
    HemicubeFormFactors::new(&gpu.device, &gpu.queue, Arc::clone(mesh), resolution)
        .expect("hemicube")
}

fn row(source: &mut HemicubeFormFactors, shooter: usize, n: usize) -> Vec<f32> {
    let mut out = vec![0.0; n];
    source.row(shooter, &mut out).expect("form factors");
    out
}

/// Two 2 × 2 squares 2 apart, facing each other (X = Y = 1: F ≈ 0.19982). The shooting square
/// is cut 8 × 8 (64 patches, each a point-to-area hemicube at resolution 256) and their rows
/// averaged by area; the receiving square is one patch.
#[test]
fn hemicube_parallel_coaxial_squares_match_the_closed_form_within_one_percent() {
    const RESOLUTION: u32 = 256;
    const SHOOTING_PATCHES: u32 = 8;
    let scene = scene_of(vec![
        plane(
            "below",
            Vec3::ZERO,
            Vec3::ZERO,
            1.0,
            SHOOTING_PATCHES,
            &Material::default(),
        ),
        plane(
            "above",
            Vec3::new(0.0, 2.0, 0.0),
            Vec3::new(180.0, 0.0, 0.0),
            1.0,
            1,
            &Material::default(),
        ),
    ]);
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let n = mesh.patches.len();
    assert_eq!(n, (SHOOTING_PATCHES * SHOOTING_PATCHES + 1) as usize);
    let above = n - 1;
    assert!(mesh.patches[above].normal.dot(Vec3::NEG_Y) > 0.999);
    let mut source = hemicube(&mesh, RESOLUTION);
    let (mut weighted, mut area) = (0.0f64, 0.0f64);
    for (i, patch) in mesh
        .patches
        .iter()
        .enumerate()
        .filter(|(_, p)| p.object == 0)
    {
        let out = row(&mut source, i, n);
        weighted += f64::from(patch.area) * f64::from(out[above]);
        area += f64::from(patch.area);
        // Nothing else is in front of a shooter: its own square is coplanar.
        let others: f32 = out.iter().take(above).sum();
        assert!(others == 0.0, "patch {i} sees its own square: {others}");
    }
    let measured = weighted / area;
    let exact = parallel_rectangles(2.0, 2.0, 2.0);
    assert!((exact - 0.19982).abs() < 1e-4, "closed form {exact}");
    let error = (measured - exact).abs() / exact;
    assert!(
        error < 0.01,
        "hemicube {measured:.5}, closed form {exact:.5}: {:.2}% off",
        100.0 * error
    );
    eprintln!(
        "parallel squares: hemicube {measured:.5}, closed form {exact:.5} ({:.3}% off)",
        100.0 * error
    );
}

/// In a closed box every texel of every hemicube sees a patch, so each row sums to 1; with
/// every patch at reflectance ρ and emission E the solution is B = E / (1 − ρ) everywhere.
/// 6 × 3 × 3 = 54 patches, resolution 64, 2 × 2 hemicubes per shooter, shot until 0.01% of
/// the power is unshot (about 400 steps).
///
/// Uniform B is the answer only where reciprocity holds, which one hemicube at each centre
/// breaks between patches near a crease of the box: with it (4 × 4 patches a side, ρ = 0.5)
/// the worst patch was 2.2% off at any resolution; 2 × 2 hemicubes per shooter, 0.4%.
#[test]
fn hemicube_furnace_converges_to_e_over_one_minus_rho() {
    const RESOLUTION: u32 = 64;
    const SHOOTER_SAMPLES: u32 = 2;
    const RHO: f32 = 0.5;
    const E: f32 = 1.0;
    let scene = closed_box(3, &grey(RHO, E));
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let n = mesh.patches.len();
    assert_eq!(n, 54);
    for p in &mesh.patches {
        assert!(p.normal.dot(p.centre) < -0.99, "faces inwards: {p:?}");
    }
    let mut source = hemicube(&mesh, RESOLUTION);
    source.set_shooter_samples(SHOOTER_SAMPLES);
    assert_eq!(source.shooter_samples(), SHOOTER_SAMPLES);
    for shooter in [0, 17, 40, 53] {
        let sum: f32 = row(&mut source, shooter, n).iter().sum();
        // Only cracks between the sides would lose any; f32 sums keep ~1e-6.
        assert!((sum - 1.0).abs() < 1e-4, "row {shooter} sums to {sum}");
    }
    let names: Vec<String> = scene.objects.iter().map(|o| o.name.clone()).collect();
    let mut solver = Solver::new(Arc::clone(&mesh), &names).expect("solver");
    while solver.unshot_fraction() > 1e-4 {
        assert!(solver.steps() < 5_000, "not converged after 5000 steps");
        if solver.step(&mut source).expect("step").is_none() {
            break;
        }
    }
    let expected = E / (1.0 - RHO);
    let worst = solver
        .radiosity()
        .iter()
        .map(|b| ((b.x - expected) / expected).abs())
        .fold(0.0f32, f32::max);
    assert!(
        worst < 0.01,
        "after {} steps the worst patch is {:.2}% from B = {expected}",
        solver.steps(),
        100.0 * worst
    );
    eprintln!(
        "furnace: {} steps, worst patch {:.3}% from E/(1-ρ)",
        solver.steps(),
        100.0 * worst
    );
}

/// Every patch triangle in a BVH, to check visibility without the code under test.
fn bvh_of(mesh: &PatchMesh) -> Bvh {
    let triangles = (0..mesh.triangles.len())
        .map(|t| BvhTriangle {
            corners: mesh.triangle(t),
            object: mesh.triangle_patch[t],
            index: t as u32,
            casts_shadows: true,
        })
        .collect();
    Bvh::new(triangles)
}

/// Points spread over patch `p`: its centre and 8 points near its corners and edge middles
/// (pulled 10% in towards the centre, off the edges).
fn spread(mesh: &PatchMesh, p: usize) -> Vec<Vec3> {
    let patch = &mesh.patches[p];
    let corners: Vec<Vec3> = patch
        .corners
        .iter()
        .filter(|&&c| c != NO_CORNER)
        .map(|&c| mesh.vertices[c as usize])
        .collect();
    let mut points = vec![patch.centre];
    for (k, &a) in corners.iter().enumerate() {
        let b = corners[(k + 1) % corners.len()];
        for q in [a, (a + b) / 2.0] {
            points.push(q.lerp(patch.centre, 0.1));
        }
    }
    points
}

/// Whether no segment between the spread points of i and j is blocked: the two see each other
/// whole, so the point at either centre sees what the whole patch sees.
fn in_full_view(bvh: &Bvh, mesh: &PatchMesh, i: usize, j: usize) -> bool {
    let lift = |p: usize, x: Vec3| x + mesh.patches[p].normal * 1e-3;
    let to = spread(mesh, j);
    spread(mesh, i).into_iter().all(|a| {
        to.iter().all(|&b| {
            let (a, b) = (lift(i, a), lift(j, b));
            let d = b - a;
            let length = d.length();
            !bvh.occluded(a, d / length, length - 2e-3, Occluders::All)
        })
    })
}

/// A_i F_ij = A_j F_ji within 2% on 12 seeded random pairs of the Cornell box that see each
/// other whole (no segment between them blocked, checked with the BVH), at least 4 patch sides
/// apart, with F ≥ 0.005 both ways. Resolution 1024, 2 × 2 hemicubes per shooter.
///
/// Outside these the hemicube breaks reciprocity by design, and by how much was measured:
/// from one centre a partly hidden receiver is seen as the point sees it, not the area (up to
/// 20%), and a near one (a floor patch beside a wall) as point-to-area (up to 50%). Inside
/// them the classic single hemicube at 256 is within 1% of a numerical point-to-area integral
/// for receivers seen face-on but off by up to 3–5% for receivers seen obliquely in a side
/// face (aliasing), and the point-to-area asymmetry at 4 sides apart is about 1.5%: together
/// 2–5%, so this checks the resolution and shooter sampling that keep within 2%.
#[test]
fn hemicube_reciprocity_holds_on_cornell_box_pairs() {
    const RESOLUTION: u32 = 1024;
    const PAIRS: usize = 12;
    const MIN_FACTOR: f32 = 0.005;
    const MIN_DISTANCE: f32 = 4.0;
    const SHOOTER_SAMPLES: u32 = 2;
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/cornell-box.ron");
    let scene = load_scene_file(&path).expect("the Cornell box loads");
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let n = mesh.patches.len();
    let bvh = bvh_of(&mesh);
    let mut source = hemicube(&mesh, RESOLUTION);
    source.set_shooter_samples(SHOOTER_SAMPLES);
    // SplitMix64: seeded, so a failure names the same pairs every run.
    let mut state = 0x5eed_u64;
    let mut next = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    let mut checked = Vec::new();
    let mut tries = 0;
    while checked.len() < PAIRS {
        tries += 1;
        assert!(
            tries < 400,
            "only {} pairs found in 400 tries",
            checked.len()
        );
        let i = (next() % n as u64) as usize;
        let from_i = row(&mut source, i, n);
        let (pi, patches) = (&mesh.patches[i], &mesh.patches);
        let far = |j: usize| {
            let size = pi.area.max(patches[j].area).sqrt();
            pi.centre.distance(patches[j].centre) >= MIN_DISTANCE * size
        };
        let candidates: Vec<usize> = (0..n)
            .filter(|&j| from_i[j] >= MIN_FACTOR && far(j) && in_full_view(&bvh, &mesh, i, j))
            .collect();
        if candidates.is_empty() {
            continue;
        }
        let j = candidates[(next() % candidates.len() as u64) as usize];
        let from_j = row(&mut source, j, n);
        if from_j[i] < MIN_FACTOR {
            continue;
        }
        let forward = mesh.patches[i].area * from_i[j];
        let backward = mesh.patches[j].area * from_j[i];
        let error = (forward - backward).abs() / forward.max(backward);
        checked.push((i, j, forward, backward, error));
    }
    let report: Vec<String> = checked
        .iter()
        .map(|(i, j, f, b, e)| format!("{i}→{j}: {f:.5} vs {b:.5} ({:.2}%)", 100.0 * e))
        .collect();
    eprintln!("reciprocity:\n{}", report.join("\n"));
    assert!(
        checked.iter().all(|c| c.4 < 0.02),
        "A_i F_ij ≠ A_j F_ji beyond 2%:\n{}",
        report.join("\n")
    );
}

/// Every GPU object is made in `new`: shots create none.
#[test]
fn hemicube_shots_create_no_gpu_objects() {
    let scene = closed_box(2, &grey(0.5, 1.0));
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let mut source = hemicube(&mesh, 32);
    let before = source.resource_counts();
    assert!(before.total() >= 8, "{before:?}");
    for shooter in 0..mesh.patches.len() {
        let sum: f32 = row(&mut source, shooter, mesh.patches.len()).iter().sum();
        assert!((sum - 1.0).abs() < 1e-2, "row {shooter} sums to {sum}");
    }
    assert_eq!(source.resource_counts(), before);
    let timestamps = gpu()
        .device
        .features()
        .contains(wgpu::Features::TIMESTAMP_QUERY);
    assert_eq!(source.last_gpu_time().is_some(), timestamps);
}

/// Resolutions that are not powers of two in 16..=1024 are refused, naming the number.
#[test]
fn hemicube_refuses_bad_resolutions() {
    let scene = closed_box(1, &grey(0.5, 1.0));
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let gpu = gpu();
    for bad in [0, 8, 100, 2048] {
        match HemicubeFormFactors::new(&gpu.device, &gpu.queue, Arc::clone(&mesh), bad) {
            Err(e @ RenderError::HemicubeResolution { resolution, .. }) => {
                assert_eq!(resolution, bad);
                assert!(e.to_string().contains(&bad.to_string()), "{e}");
            }
            Err(e) => panic!("{bad}: wrong error {e}"),
            Ok(_) => panic!("{bad} was accepted"),
        }
    }
}

/// The browser's way: a shot in parts, a hemicube a unit, its read-back polled for (never
/// waited on), gives the row the blocking shot gives, exactly (the same
/// hemicubes summed in the same order), and makes no GPU objects either.
#[test]
fn hemicube_rows_in_parts_are_the_blocking_rows() {
    use shadelab::platform::runner::{Budget, Limit};
    use shadelab::radiosity::RowPart;
    let scene = closed_box(2, &grey(0.5, 1.0));
    let mesh = Arc::new(PatchMesh::from_scene(&scene).expect("patches"));
    let n = mesh.patches.len();
    let mut source = hemicube(&mesh, 64);
    // 2 × 2 hemicubes a shot: four units.
    source.set_shooter_samples(2);
    let before = source.resource_counts();
    for shooter in [0, 5, n - 1] {
        let blocking = row(&mut source, shooter, n);
        let mut parts = vec![0.0; n];
        let (mut calls, mut units) = (0, 0);
        loop {
            calls += 1;
            assert!(calls < 10_000, "the read-back never came");
            let mut budget = Budget::new(Limit::Units(1));
            let part = source
                .row_part(shooter, &mut parts, &mut budget)
                .expect("form factors");
            assert!(
                budget.spent() <= 1,
                "{} hemicubes in a call",
                budget.spent()
            );
            units += budget.spent();
            if part == RowPart::Complete {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        assert_eq!(units, 4, "a unit per hemicube");
        assert!(calls >= 4, "{calls} calls");
        assert_eq!(parts, blocking, "row {shooter}");
    }
    assert_eq!(source.resource_counts(), before);
}

/// The window's job with the hemicube on the GPU, run in the browser's slices (a unit each: a
/// hemicube per slice at most, its read-back polled in later ones) and on a thread: the same
/// solution after the same steps, exactly.
#[test]
fn a_hemicube_solution_in_slices_is_the_threaded_one() {
    use shadelab::app::radiosity::{
        GpuHandles, JobStatus, Phase, RadiosityJob, UserCommand, form_factors,
    };
    use shadelab::platform::runner::{Limit, Runner};
    use shadelab::scene::{FormFactorMethod, StopCriterion};
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/cornell-box.ron");
    let mut scene = load_scene_file(&path).expect("the Cornell box loads");
    for object in &mut scene.objects {
        object.patch_subdivision = 3;
    }
    scene.settings.radiosity.method = FormFactorMethod::Hemicube;
    scene.settings.radiosity.hemicube_resolution = 64;
    scene.settings.radiosity.stop = StopCriterion::Steps(6);
    let solve = |runner: Runner| {
        let gpu = gpu();
        let handles = GpuHandles {
            device: gpu.device.clone(),
            queue: gpu.queue.clone(),
            hemicube: shadelab::render::shaders::embedded_source(
                shadelab::render::shaders::Module::Hemicube,
            ),
        };
        let mut job = RadiosityJob::new(form_factors, Some(handles), None).with_runner(runner);
        job.command(UserCommand::Start, &scene);
        for _ in 0..20_000 {
            job.update(&scene, 0.0);
            if matches!(job.status(), JobStatus::Working(Phase::Met | Phase::Failed)) {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(1));
        }
        assert_eq!(job.latest().error, None);
        let frame = job.frame().expect("solved").clone();
        (frame, job.slice_stats())
    };
    let (threaded, _) = solve(Runner::Thread);
    let (sliced, stats) = solve(Runner::Sliced(Limit::Units(1)));
    assert_eq!(threaded.solution.steps, 6);
    assert_eq!(sliced.solution.steps, 6);
    assert_eq!(sliced.solution.radiosity, threaded.solution.radiosity);
    assert!(stats.max_units <= 1, "{stats:?}");
    assert!(stats.slices > 6, "{stats:?}");
}
