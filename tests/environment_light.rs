//! The environment in the lit pass against the same approximation on the CPU (issue 24, "GPU
//! vs reference, two ways", part a): a row of smooth spheres under the shipped lobby, turned by
//! 30° and at intensity 0.8, no punctual light, linear output through the clip operator at
//! 0 EV. After the first frame the maps the GPU made are read back
//! (`Renderer::environment_maps`), and every covered pixel away from a triangle edge is
//! evaluated by `shading::ibl::split_sum` from those maps where the model evaluates (the
//! pixel's interpolated point and normal from `ReferenceRenderer`; each vertex, clamped and
//! blended, for Gouraud; the centroid for Flat), in the env-diffuse, env-specular and full term
//! views, each drawn with every kind of pipeline. Bound: 2/255 per channel on every such pixel;
//! the worst and mean are printed.
//!
//! This checks the implementation — directions, the turn, mips, filtering, the DFG lookup and
//! each lobe's factors — not the approximation (the Monte Carlo reference measures that).

mod common;

use glam::{Vec2, Vec3};
use shadelab::render::environment::readback::read_half_texels;
use shadelab::render::{Renderer, Specialisation};
use shadelab::scene::environment::{ShippedEnvironment, SpecularMethod};
use shadelab::scene::{
    BlinnFactor, Camera, EnvironmentSource, OutputMode, RenderSettings, Scene, TermView,
};
use shadelab::shading::evaluation::{face, interpolate};
use shadelab::shading::ibl::{CubeImage, Dfg, EnvironmentLobe, Lookup, SplitSumMaps};
use shadelab::shading::reference::ReferenceRenderer;
use shadelab::shading::{Evaluation, LightingTerms, ShadingModel, shown_value};

const WIDTH: u32 = 512;
const HEIGHT: u32 = 176;
/// As tests/gpu_reference.rs: the GPU against the CPU, per channel, in 1/255.
const TOLERANCE: i32 = 2;
/// Pixels whose centre is this close to an edge of the triangle the ray hit are skipped: the
/// rasteriser may take the neighbour there. A smooth sphere's point and normal are continuous
/// across its edges, so the neighbour's value is nearly the same and a quarter pixel suffices
/// (a whole pixel, as the flat-plane tests skip, would leave little of a sphere whose
/// triangles are 3 pixels across).
const EDGE_MARGIN_PX: f32 = 0.25;
const VIEWS: [TermView; 3] = [TermView::EnvDiffuse, TermView::EnvSpecular, TermView::Full];

fn scene() -> Scene {
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.45, 2.5),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    let mut scene = Scene {
        objects: common::environment::spheres(),
        camera,
        settings: RenderSettings {
            output: OutputMode::Linear,
            show_light_markers: false,
            background: Vec3::ZERO,
            ..RenderSettings::default()
        },
        ..Scene::default()
    };
    for light in &mut scene.lights {
        light.enabled = false;
    }
    let environment = &mut scene.settings.environment;
    environment.source = EnvironmentSource::Shipped(ShippedEnvironment::Lobby);
    environment.rotation_deg = 30.0;
    environment.intensity = 0.8;
    scene
}

/// Every mip of every face of `texture`, a cube of Rgba16Float.
fn read_cube(texture: &wgpu::Texture) -> CubeImage {
    let g = common::gpu();
    let mips = (0..texture.mip_level_count())
        .map(|mip| {
            std::array::from_fn(|layer| {
                read_half_texels(&g.device, &g.queue, texture, layer as u32, mip, 4)
                    .expect("read a cube face back")
                    .chunks_exact(4)
                    .map(|c| Vec3::new(c[0], c[1], c[2]))
                    .collect()
            })
        })
        .collect();
    CubeImage::new(texture.width(), mips).expect("a whole cube")
}

/// The maps the renderer's lit pass reads, read back after a frame that prepared them.
fn read_maps(renderer: &Renderer) -> SplitSumMaps {
    let g = common::gpu();
    let maps = renderer
        .environment_maps()
        .expect("the first frame prepared the environment");
    let textures = maps.textures().expect("the maps' textures");
    let dfg = read_half_texels(&g.device, &g.queue, textures.dfg, 0, 0, 2)
        .expect("read the DFG table back")
        .chunks_exact(2)
        .map(|c| Vec2::new(c[0], c[1]))
        .collect();
    SplitSumMaps {
        irradiance: read_cube(textures.irradiance),
        lobe: read_cube(textures.lobe),
        prefiltered: read_cube(textures.prefiltered),
        dfg: Dfg::new(textures.dfg.width() as usize, dfg).expect("a whole table"),
        lobe_top_exponent: shadelab::render::environment::lobe_exponent(0),
        source: read_cube(textures.source),
    }
}

/// How one image compared.
#[derive(Default)]
struct Comparison {
    compared: u32,
    worst: i32,
    worst_at: (u32, u32),
    sum: f64,
    /// Pixels whose expected value is above 1 in a channel (clipped: they compare trivially).
    clipped: u32,
    brightest: f32,
}

/// `gpu` against the split sum evaluated from `maps` at each covered pixel.
fn compare(
    scene: &Scene,
    model: ShadingModel,
    maps: &SplitSumMaps,
    gpu: &image::RgbaImage,
) -> Comparison {
    let spec = model.spec();
    let lobe = EnvironmentLobe::of(spec.lobe).expect("every lobe has an environment term");
    let mut reference = ReferenceRenderer::new(scene, WIDTH, HEIGHT);
    // Only its geometry is used: one environment sample per site keeps it quick.
    reference.set_untraced_samples(1);
    let ctx = reference.context();
    let look = Lookup::from(&scene.settings.environment);
    let term = scene.settings.term;
    let mut c = Comparison::default();
    for y in 0..HEIGHT {
        for x in 0..WIDTH {
            let Some(px) = reference.pixel(model, x, y) else {
                continue;
            };
            if px.edge_distance_px < EDGE_MARGIN_PX {
                continue;
            }
            // Where the model evaluates: the interpolated point and normal, each vertex
            // (its colour clamped as fixed function did, then blended), or the face's centroid.
            let sites: Vec<(Vec3, Vec3, f32)> = match spec.evaluation {
                Evaluation::PerFragment => {
                    let (point, n) = interpolate(&px.triangle, px.bary);
                    vec![(point, n, 1.0)]
                }
                Evaluation::PerVertex => px
                    .triangle
                    .iter()
                    .zip(px.bary.to_array())
                    .map(|(v, w)| (v.position, v.normal.normalize(), w))
                    .collect(),
                Evaluation::PerFace => {
                    let (point, n) = face(&px.triangle);
                    vec![(point, n, 1.0)]
                }
            };
            let material = &scene.objects[px.object].material;
            let radiance: Vec3 = sites
                .iter()
                .map(|&(point, n, weight)| {
                    let env = maps.terms(&look, lobe, point, n, material, &ctx);
                    let terms = LightingTerms {
                        env_diffuse: env.diffuse,
                        env_specular: env.specular,
                        ..LightingTerms::default()
                    };
                    let value = term.pick(&terms, n);
                    let value = if spec.evaluation == Evaluation::PerVertex {
                        value.clamp(Vec3::ZERO, Vec3::splat(ctx.vertex_white))
                    } else {
                        value
                    };
                    weight * value
                })
                .sum();
            c.brightest = c.brightest.max(radiance.max_element());
            c.clipped += u32::from(radiance.max_element() > 1.0);
            let want = (shown_value(radiance, term, &scene.settings) * 255.0).round();
            let got = gpu.get_pixel(x, y);
            let d = (0..3)
                .map(|k| (i32::from(got[k]) - want[k] as i32).abs())
                .max()
                .unwrap_or(0);
            if d > c.worst {
                (c.worst, c.worst_at) = (d, (x, y));
            }
            c.sum += f64::from(d);
            c.compared += 1;
        }
    }
    c
}

/// Draws each case's three views with each kind of pipeline (generic, specialised by
/// constants, by overrides), compares them, prints each and the whole run's worst and mean, and
/// fails naming every image over the bound.
fn check(cases: &[(String, ShadingModel, Scene)]) {
    let mut renderer = common::renderer();
    let mut maps = None;
    let mut failures = Vec::new();
    let (mut worst, mut sum, mut compared) = (0, 0.0, 0u64);
    for (name, model, base) in cases {
        for view in VIEWS {
            let mut scene = base.clone();
            scene.settings.term = view;
            for pipelines in Specialisation::ALL {
                renderer.set_specialisation(pipelines);
                let gpu = common::render(&mut renderer, &scene, *model, WIDTH, HEIGHT);
                let maps = maps.get_or_insert_with(|| read_maps(&renderer));
                let c = compare(&scene, *model, maps, &gpu);
                let what = format!("{name}, {}, {}", view.label(), pipelines.name());
                eprintln!(
                    "{what}: worst {}/255 at {:?}, mean {:.3}/255 over {} pixels \
                     (brightest {:.3}, {} clipped)",
                    c.worst,
                    c.worst_at,
                    c.sum / f64::from(c.compared.max(1)),
                    c.compared,
                    c.brightest,
                    c.clipped
                );
                assert!(
                    c.compared > 6000,
                    "{what}: only {} pixels compared",
                    c.compared
                );
                worst = worst.max(c.worst);
                sum += c.sum;
                compared += u64::from(c.compared);
                if c.worst > TOLERANCE {
                    let file = format!("environment_light_{what}");
                    common::save(&gpu, &format!("{}.png", file.replace([' ', '.', ','], "_")));
                    failures.push(format!("{what}: {}/255 at {:?}", c.worst, c.worst_at));
                }
            }
        }
    }
    eprintln!(
        "all {} images: worst {worst}/255, mean {:.3}/255 over {compared} pixels",
        cases.len() * VIEWS.len() * Specialisation::ALL.len(),
        sum / compared.max(1) as f64
    );
    assert!(
        failures.is_empty(),
        "over {TOLERANCE}/255:\n{}",
        failures.join("\n")
    );
}

#[test]
fn cook_torrance_and_lambert_are_the_split_sum_of_the_gpus_own_maps() {
    let mut cases = Vec::new();
    for roughness in [0.1, 0.3, 0.6, 1.0] {
        let mut scene = scene();
        scene.settings.roughness = Some(roughness);
        cases.push((
            format!("cook-torrance at {roughness}"),
            ShadingModel::CookTorrance,
            scene,
        ));
    }
    cases.push(("lambert".to_owned(), ShadingModel::Lambert, scene()));
    check(&cases);
}

#[test]
fn phong_blinn_and_their_kin_are_their_lobes_over_the_gpus_own_maps() {
    let mut cases = Vec::new();
    let with = |shininess: f32, normalised: bool| {
        let mut scene = scene();
        scene.settings.energy_normalised = normalised;
        for object in &mut scene.objects {
            object.material.shininess = shininess;
        }
        scene
    };
    for exponent in [8.0, 64.0, 512.0] {
        for model in [ShadingModel::Phong, ShadingModel::BlinnPhong] {
            cases.push((
                format!("{} at {exponent}", model.name()),
                model,
                with(exponent, true),
            ));
        }
    }
    // With k = 4 Blinn's e/(4·N·V) is Phong's n where N·V = 1, and the lookups differ only
    // by N·V: k = 2 tells the exponent's own factor apart.
    let mut two = with(64.0, true);
    two.settings.blinn_factor = BlinnFactor::Two;
    cases.push((
        "blinn-phong at 64, k = 2".to_owned(),
        ShadingModel::BlinnPhong,
        two,
    ));
    // Not normalised: the lobe's integral 2π/(n+1) (Blinn's 8π·N·V/(e+2)) and the toon spot's cone.
    for model in [
        ShadingModel::Phong,
        ShadingModel::BlinnPhongFresnel,
        ShadingModel::Toon,
    ] {
        cases.push((
            format!("{} at 64, not normalised", model.name()),
            model,
            with(64.0, false),
        ));
    }
    check(&cases);
}

#[test]
fn per_vertex_and_per_face_models_take_the_environment_at_their_sites() {
    let mut scene = scene();
    scene.settings.energy_normalised = true;
    for object in &mut scene.objects {
        object.material.shininess = 8.0;
    }
    let cases: Vec<_> = [
        ShadingModel::Gouraud,
        ShadingModel::GouraudBlinn,
        ShadingModel::Flat,
    ]
    .into_iter()
    .map(|model| (format!("{} at 8", model.name()), model, scene.clone()))
    .collect();
    check(&cases);
}

#[test]
fn the_sampled_lobes_are_the_cpus_sampling_of_the_gpus_own_source_cube() {
    // The specular's other method (`SpecularMethod::Sampled`): each model's lobe drawn at 64
    // points and read from the source cube at each sample's footprint mip, on both sides.
    let sampled = |mut scene: Scene, shininess: f32, normalised: bool| {
        scene.settings.environment.specular = SpecularMethod::Sampled;
        scene.settings.energy_normalised = normalised;
        for object in &mut scene.objects {
            object.material.shininess = shininess;
        }
        scene
    };
    let mut cases = Vec::new();
    for roughness in [0.1, 0.6, 1.0] {
        let mut scene = sampled(scene(), 64.0, true);
        scene.settings.roughness = Some(roughness);
        cases.push((
            format!("cook-torrance at {roughness}, sampled"),
            ShadingModel::CookTorrance,
            scene,
        ));
    }
    for exponent in [8.0, 512.0] {
        for model in [ShadingModel::Phong, ShadingModel::BlinnPhong] {
            cases.push((
                format!("{} at {exponent}, sampled", model.name()),
                model,
                sampled(scene(), exponent, true),
            ));
        }
    }
    for model in [ShadingModel::Phong, ShadingModel::BlinnPhongFresnel] {
        cases.push((
            format!("{} at 64, not normalised, sampled", model.name()),
            model,
            sampled(scene(), 64.0, false),
        ));
    }
    cases.push((
        "gouraud at 8, sampled".to_owned(),
        ShadingModel::Gouraud,
        sampled(scene(), 8.0, true),
    ));
    check(&cases);
}
