//! An environment prepared a slice a frame (issue 24: long work never freezes the window): the
//! window's renderer records at most its budget of samples of the preparation each frame, and
//! until the maps are whole the scene is lit — and its background drawn — as with no
//! environment (never by half-written maps). The frame that finishes them is the image a
//! renderer preparing all at once draws in its first frame, pixel for pixel; the frames in
//! between make no GPU object; another environment picked mid-way starts again.

mod common;

use std::path::{Path, PathBuf};

use shadelab::render::environment::WINDOW_SLICE_SAMPLES;
use shadelab::render::{Msaa, RenderTarget, Renderer, Specialisation};
use shadelab::scene::environment::{EnvironmentBackground, ProceduralSky};
use shadelab::scene::{EnvironmentSource, Scene};
use shadelab::shading::ShadingModel;

const MODEL: ShadingModel = ShadingModel::CookTorrance;

/// A procedural sky of 128×64 with the sun at `azimuth`, as a Radiance file.
fn sky_file(dir: &Path, azimuth: f32) -> PathBuf {
    let image = ProceduralSky {
        sun_azimuth_deg: azimuth,
        ..ProceduralSky::default()
    }
    .image(64);
    let pixels: Vec<image::Rgb<f32>> = image
        .texels
        .iter()
        .map(|t| image::Rgb([t.x, t.y, t.z]))
        .collect();
    let path = dir.join(format!("sky-{azimuth}.hdr"));
    let file = std::fs::File::create(&path).expect("create the sky file");
    image::codecs::hdr::HdrEncoder::new(std::io::BufWriter::new(file))
        .encode(&pixels, image.width as usize, image.height as usize)
        .expect("write the sky file");
    path
}

fn scene(source: EnvironmentSource) -> Scene {
    let mut scene = Scene::default();
    scene.settings.environment.source = source;
    scene.settings.environment.background = EnvironmentBackground::Environment;
    scene
}

/// Generic pipelines: every frame draws with the same one, whatever the builder thread does.
fn renderer(slices: Option<u64>) -> Renderer {
    let mut renderer = common::renderer();
    renderer.set_specialisation(Specialisation::Generic);
    renderer.set_environment_slice_budget(slices);
    renderer
}

fn frame(renderer: &mut Renderer, scene: &Scene, target: &RenderTarget) -> image::RgbaImage {
    let g = common::gpu();
    renderer.render(scene, MODEL, target).expect("a frame");
    target.read_rgba(&g.device, &g.queue).expect("read back")
}

/// The image a renderer preparing all at once draws in its first frame.
fn at_once(scene: &Scene, target: &RenderTarget) -> image::RgbaImage {
    frame(&mut renderer(None), scene, target)
}

#[test]
fn a_preparation_in_slices_lights_as_none_until_whole_then_as_one_prepared_at_once() {
    let dir = common::fresh_output_dir("environment_slicing");
    let g = common::gpu();
    let target = RenderTarget::new(&g.device, 64, 48, Msaa::Off).expect("a target");
    let lit = scene(EnvironmentSource::File(sky_file(&dir, 0.0)));
    let none = at_once(&scene(EnvironmentSource::None), &target);
    let whole = at_once(&lit, &target);
    assert_ne!(none, whole, "the environment lights the scene");

    let mut sliced = renderer(Some(WINDOW_SLICE_SAMPLES));
    let first = frame(&mut sliced, &lit, &target);
    assert_eq!(
        first, none,
        "the first slice's frame is lit as with no environment"
    );
    let progress = sliced.environment_progress().expect("under way");
    assert!(progress.percent() < 100 && progress.done <= WINDOW_SLICE_SAMPLES);
    let frames = progress.frames_left;
    assert!(frames >= 2, "{progress:?}");
    assert!(
        sliced.environment_maps().is_none(),
        "no half-written maps to read"
    );
    let made = sliced.resources_created();
    let mut done = progress.done;
    for k in 1..frames {
        let image = frame(&mut sliced, &lit, &target);
        assert_eq!(
            image, none,
            "frame {k} of {frames}: the fallback, not a partial map"
        );
        let p = sliced.environment_progress().expect("still under way");
        assert!(
            p.done > done && p.done - done <= WINDOW_SLICE_SAMPLES,
            "{p:?}"
        );
        assert_eq!(p.frames_left, frames - k);
        done = p.done;
    }
    assert_eq!(sliced.resources_created(), made, "slicing made GPU objects");
    let last = frame(&mut sliced, &lit, &target);
    assert!(
        sliced.environment_progress().is_none(),
        "whole after {frames} more frames"
    );
    assert_eq!(
        last, whole,
        "the last slice's frame is the whole preparation's"
    );
    let finished = sliced.resources_created();
    assert_eq!(frame(&mut sliced, &lit, &target), whole);
    assert_eq!(
        sliced.resources_created(),
        finished,
        "a steady frame made GPU objects"
    );
}

#[test]
fn another_environment_picked_mid_preparation_starts_again_and_ends_as_itself() {
    let dir = common::fresh_output_dir("environment_slicing_switch");
    let g = common::gpu();
    let target = RenderTarget::new(&g.device, 64, 48, Msaa::Off).expect("a target");
    let first = scene(EnvironmentSource::File(sky_file(&dir, 0.0)));
    let second = scene(EnvironmentSource::File(sky_file(&dir, 150.0)));
    let none = at_once(&scene(EnvironmentSource::None), &target);
    let whole = at_once(&second, &target);

    let mut sliced = renderer(Some(WINDOW_SLICE_SAMPLES / 4));
    for _ in 0..3 {
        frame(&mut sliced, &first, &target);
    }
    let before = sliced.environment_progress().expect("under way");
    assert_eq!(frame(&mut sliced, &second, &target), none);
    let after = sliced.environment_progress().expect("under way again");
    assert!(after.done < before.done, "{before:?} → {after:?}");
    let mut frames = 0;
    while sliced.environment_progress().is_some() {
        let image = frame(&mut sliced, &second, &target);
        frames += 1;
        if sliced.environment_progress().is_some() {
            assert_eq!(image, none, "frame {frames}");
        } else {
            assert_eq!(image, whole, "the second environment's own maps");
        }
    }
    assert_eq!(frames, after.frames_left);
}
