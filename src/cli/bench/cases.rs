//! What the bench measures: the sphere sweep, or a scene file at each size.

use std::path::Path;

use glam::Vec3;

use super::effects::{Motion, effects_cases};
use super::environment::environment_cases;
use super::{QUICK_DETAIL, QUICK_LIGHTS, SWEEP_DETAIL, SWEEP_LIGHTS, UsageError};
use crate::measure::timed_modes;
use crate::render::{DrawMode, Specialisation};
use crate::scene::{
    AoTechnique, Camera, Light, MAX_LIGHTS, MaterialLibrary, MeshKind, Object, PcfKernel,
    RenderSettings, Scene, ShadowTechnique, Transform, load_scene_file, parse_scene,
};
use crate::shading::ShadingModel;

/// One scene at one size, drawn with one kind of pipeline.
#[derive(Clone)]
pub struct Case {
    pub name: String,
    pub scene: Scene,
    pub width: u32,
    pub height: u32,
    pub pipelines: Specialisation,
    /// What the case times, the unlit baseline first.
    pub modes: Vec<DrawMode>,
    /// What changes from frame to frame (the effects case's camera or light).
    pub motion: Motion,
}

impl Case {
    /// A still case that times the unlit baseline and every model ([`timed_modes`]) on
    /// `scene` at `size`, with the default pipelines.
    pub fn timed(name: String, scene: Scene, (width, height): (u32, u32)) -> Self {
        Self {
            name,
            scene,
            width,
            height,
            pipelines: Specialisation::default(),
            modes: timed_modes(),
            motion: Motion::Still,
        }
    }
}

/// The named cases `--case` takes.
pub const NAMED_CASES: [&str; 5] = [SPHERE_FILL, SHADOWS, EFFECTS, ENVIRONMENT, RADIOSITY];
const SPHERE_FILL: &str = "sphere-fill";
pub const SHADOWS: &str = "shadows";
/// Each of the window's effects off in turn, still and moving: see `super::effects`.
pub const EFFECTS: &str = "effects";
/// Every model lit by the environment, and the maps' preparation: see `super::environment`.
pub const ENVIRONMENT: &str = "environment";
/// Times radiosity shots rather than frames: see `super::radiosity`.
pub const RADIOSITY: &str = "radiosity";
/// assets/scenes/shadows.ron, built in so the bench runs anywhere.
const SHADOWS_SCENE: &str = include_str!("../../../assets/scenes/shadows.ron");
/// The shadow sweep's map sides, and its frame unless --size says otherwise.
pub const SHADOW_SWEEP_RESOLUTIONS: [u32; 5] = [256, 512, 1024, 2048, 4096];
pub const SHADOW_SWEEP_SIZE: (u32, u32) = (1280, 720);
/// sphere-fill's frame, unless --size says otherwise.
pub const SPHERE_FILL_SIZE: (u32, u32) = (1920, 1080);

/// `--case NAME [--lights N]` at each size.
pub fn named_cases(
    name: &str,
    lights: Option<usize>,
    detail: Option<u32>,
    sizes: &[(u32, u32)],
) -> Result<Vec<Case>, UsageError> {
    if name == SHADOWS || name == EFFECTS {
        if lights.is_some() || detail.is_some() {
            return Err(UsageError(format!(
                "--lights and --detail are for --case sphere-fill; the {name} case uses \
                 assets/scenes/shadows.ron's own lights and meshes"
            )));
        }
        return Ok(if name == SHADOWS {
            shadow_cases(false, sizes)
        } else {
            effects_cases(sizes)
        });
    }
    if name != SPHERE_FILL && name != ENVIRONMENT {
        return Err(UsageError(format!(
            "unknown --case '{name}': the cases are {}",
            NAMED_CASES.join(", ")
        )));
    }
    let lights = lights.unwrap_or(1);
    if !(1..=MAX_LIGHTS).contains(&lights) {
        return Err(UsageError(format!(
            "bad --lights {lights}: expected 1..={MAX_LIGHTS}"
        )));
    }
    let detail = detail.unwrap_or(64);
    if !(4..=1024).contains(&detail) {
        return Err(UsageError(format!(
            "bad --detail {detail}: expected 4..=1024"
        )));
    }
    if name == ENVIRONMENT {
        return Ok(environment_cases(lights, detail, sizes));
    }
    Ok(sizes
        .iter()
        .map(|&size| {
            Case::timed(
                SPHERE_FILL.to_owned(),
                sphere_fill_scene(lights, detail),
                size,
            )
        })
        .collect())
}

/// A UV sphere (64×64 by default) of radius 1 at distance 3 with a 45° field of view: its
/// silhouette spans 2·asin(1/3) = 38.9° of the 45°, 85 % of the frame's height. Point lights
/// as in the sweep.
pub fn sphere_fill_scene(lights: usize, detail: u32) -> Scene {
    let mesh = MeshKind::Sphere {
        segments: detail,
        rings: detail,
    };
    let mut scene = sweep_scene(mesh, lights);
    // The generated sphere has radius 0.5.
    scene.objects[0].transform.scale = Vec3::splat(2.0);
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.0, 3.0),
        fov_y: 45.0,
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    scene.camera = camera;
    scene
}

/// Each case once per kind of pipeline, in that order.
pub fn per_specialisation(cases: Vec<Case>, kinds: &[Specialisation]) -> Vec<Case> {
    kinds
        .iter()
        .flat_map(|&pipelines| {
            cases.iter().map(move |c| Case {
                pipelines,
                ..c.clone()
            })
        })
        .collect()
}

/// `--specialise generic,constants` → the kinds, each once, in the order given.
pub fn parse_specialisations(list: &str) -> Result<Vec<Specialisation>, UsageError> {
    let mut kinds = Vec::new();
    for name in list.split(',').map(str::trim) {
        let kind = Specialisation::from_name(name).ok_or_else(|| {
            let names: Vec<&str> = Specialisation::ALL.iter().map(|s| s.name()).collect();
            UsageError(format!(
                "bad --specialise '{name}': expected a comma-separated list of {}",
                names.join(", ")
            ))
        })?;
        if !kinds.contains(&kind) {
            kinds.push(kind);
        }
    }
    Ok(kinds)
}

/// The sphere sweep: detail × size × light count.
pub fn sweep_cases(quick: bool, sizes: &[(u32, u32)]) -> Vec<Case> {
    let (detail, lights): (&[u32], &[usize]) = if quick {
        (&QUICK_DETAIL, &QUICK_LIGHTS)
    } else {
        (&SWEEP_DETAIL, &SWEEP_LIGHTS)
    };
    let mut cases = Vec::new();
    for &d in detail {
        let mesh = MeshKind::Sphere {
            segments: d,
            rings: d,
        };
        for &(width, height) in sizes {
            for &count in lights {
                let scene = sweep_scene(mesh.clone(), count);
                cases.push(Case::timed(mesh.describe(), scene, (width, height)));
            }
        }
    }
    cases
}

/// assets/scenes/shadows.ron under each shadow and AO setting the bench compares, at each size:
/// nothing; shadow maps at every resolution of [`SHADOW_SWEEP_RESOLUTIONS`] with the hard
/// kernel; every PCF kernel at 2048; SSAO alone; maps and SSAO together. `quick`: nothing,
/// maps at 1024 (hard), and maps at 2048 (5×5) with SSAO. Each case times the unlit baseline,
/// Phong (lit per fragment) and Gouraud (its shadows looked up per vertex). Nothing moves, but
/// every frame draws the maps and runs SSAO again ([`Motion::Redraw`]), so each row times what
/// its effects cost to draw; the effects case's still rows show what keeping them saves.
pub fn shadow_cases(quick: bool, sizes: &[(u32, u32)]) -> Vec<Case> {
    let base = shadows_scene();
    let variant = |shadows: Option<(u32, PcfKernel)>, ssao: bool| {
        let mut scene = base.clone();
        let s = &mut scene.settings;
        s.shadows.technique = ShadowTechnique::Off;
        let mut name = String::from("shadows.ron");
        if let Some((resolution, kernel)) = shadows {
            s.shadows.technique = ShadowTechnique::Map;
            s.shadows.resolution = resolution;
            s.shadows.kernel = kernel;
            name += &format!(" map {resolution} {}", kernel.name());
        }
        s.ambient_occlusion.technique = if ssao {
            name += " ssao";
            AoTechnique::Ssao
        } else {
            AoTechnique::Off
        };
        if shadows.is_none() && !ssao {
            name += " off";
        }
        (name, scene)
    };
    let mut variants = vec![variant(None, false)];
    if quick {
        variants.push(variant(Some((1024, PcfKernel::Hard)), false));
        variants.push(variant(Some((2048, PcfKernel::Box5)), true));
    } else {
        for resolution in SHADOW_SWEEP_RESOLUTIONS {
            variants.push(variant(Some((resolution, PcfKernel::Hard)), false));
        }
        for kernel in PcfKernel::ALL.into_iter().skip(1) {
            variants.push(variant(Some((2048, kernel)), false));
        }
        variants.push(variant(None, true));
        variants.push(variant(Some((2048, PcfKernel::Box3)), true));
    }
    let modes = vec![
        DrawMode::UnlitBaseline,
        DrawMode::Lit(ShadingModel::Phong),
        DrawMode::Lit(ShadingModel::Gouraud),
    ];
    let mut cases = Vec::new();
    for (name, scene) in variants {
        for &(width, height) in sizes {
            cases.push(Case {
                name: name.clone(),
                scene: scene.clone(),
                width,
                height,
                pipelines: Specialisation::default(),
                modes: modes.clone(),
                motion: Motion::Redraw,
            });
        }
    }
    cases
}

/// assets/scenes/shadows.ron as it ships.
pub fn shadows_scene() -> Scene {
    #[allow(clippy::expect_used)]
    parse_scene(SHADOWS_SCENE, Path::new("assets/scenes/shadows.ron"))
        .expect("assets/scenes/shadows.ron is built in and tested")
}

/// A white-plastic sphere filling most of the frame's height, lit by `lights` point lights
/// spread on a ring in front of it; no light markers.
pub fn sweep_scene(mesh: MeshKind, lights: usize) -> Scene {
    let material = MaterialLibrary::builtin()
        .get("white-plastic")
        .cloned()
        .unwrap_or_default();
    let mut camera = Camera {
        position: Vec3::new(0.0, 0.0, 2.4),
        ..Camera::default()
    };
    camera.look_at(Vec3::ZERO);
    // The lights share the brightness of one, so a case with more lights is not brighter.
    let share = 1.0 / lights.max(1) as f32;
    let lights = (0..lights)
        .map(|i| {
            let angle = std::f32::consts::TAU * i as f32 / lights as f32;
            Light {
                position: Vec3::new(2.0 * angle.cos(), 2.0 * angle.sin() + 0.5, 2.5),
                ambient: Vec3::splat(0.1 * share),
                diffuse: Vec3::splat(share),
                specular: Vec3::splat(share),
                ..Light::default()
            }
        })
        .collect();
    Scene {
        objects: vec![Object {
            name: mesh.describe(),
            mesh,
            transform: Transform {
                scale: Vec3::splat(1.6),
                ..Transform::default()
            },
            material,
            ..Object::default()
        }],
        lights,
        camera,
        settings: RenderSettings {
            show_light_markers: false,
            ..RenderSettings::default()
        },
        ..Scene::default()
    }
}

/// `--scene FILE`: that scene at each size, checked before the GPU is touched.
pub fn scene_file_cases(path: &Path, sizes: &[(u32, u32)]) -> Result<Vec<Case>, UsageError> {
    let scene = load_scene_file(path).map_err(|e| UsageError(e.to_string()))?;
    if let Some(bad) = scene.objects.iter().find_map(|o| o.mesh.check().err()) {
        return Err(UsageError(format!("bad mesh in {}: {bad}", path.display())));
    }
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scene".into());
    Ok(sizes
        .iter()
        .map(|&size| Case::timed(name.clone(), scene.clone(), size))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::super::{QUICK_SIZES, SWEEP_SIZES};
    use super::*;

    #[test]
    fn quick_sweep_is_small_and_full_sweep_covers_the_issue() {
        assert_eq!(sweep_cases(true, &QUICK_SIZES).len(), 3 * 2);
        let full = sweep_cases(false, &SWEEP_SIZES);
        assert_eq!(full.len(), 5 * 3 * 3);
        assert!(full.iter().all(|c| !c.scene.settings.show_light_markers));
        assert!(
            full.iter()
                .any(|c| c.scene.lights.len() == crate::scene::MAX_LIGHTS)
        );
    }

    #[test]
    fn sphere_fill_fills_85_percent_of_the_frame_height() {
        let scene = sphere_fill_scene(8, 64);
        assert_eq!(scene.lights.len(), 8);
        // The silhouette's half-angle from the camera is asin(r / d).
        let d = scene.camera.position.length();
        let r = 0.5 * scene.objects[0].transform.scale.x;
        let share = (r / d).asin().to_degrees() * 2.0 / scene.camera.fov_y;
        assert!((share - 0.85).abs() < 0.02, "{share}");
        let cases = named_cases("sphere-fill", None, None, &[SPHERE_FILL_SIZE]).expect("known");
        assert_eq!(cases[0].scene.lights.len(), 1);
        assert!(named_cases("sphere", None, None, &[SPHERE_FILL_SIZE]).is_err());
        let err = named_cases("sphere-fill", Some(9), None, &[SPHERE_FILL_SIZE]).err();
        assert!(err.is_some_and(|e| e.0.contains("--lights 9")));
    }

    #[test]
    fn shadow_cases_sweep_resolution_and_kernel() {
        let full = shadow_cases(false, &[SHADOW_SWEEP_SIZE]);
        let maps: Vec<_> = full
            .iter()
            .filter(|c| c.scene.settings.shadows.technique == ShadowTechnique::Map)
            .collect();
        for resolution in SHADOW_SWEEP_RESOLUTIONS {
            assert!(
                maps.iter()
                    .any(|c| c.scene.settings.shadows.resolution == resolution),
                "{resolution}"
            );
        }
        for kernel in PcfKernel::ALL {
            assert!(
                maps.iter()
                    .any(|c| c.scene.settings.shadows.kernel == kernel),
                "{kernel:?}"
            );
        }
        assert!(full.iter().any(|c| {
            c.scene.settings.ambient_occlusion.technique == AoTechnique::Ssao
                && c.scene.settings.shadows.technique == ShadowTechnique::Off
        }));
        let quick = shadow_cases(true, &[(640, 360)]);
        assert_eq!(quick.len(), 3);
        assert!(quick.iter().any(|c| {
            c.scene.settings.ambient_occlusion.technique == AoTechnique::Ssao
                && c.scene.settings.shadows.technique == ShadowTechnique::Map
        }));
        assert!(full.iter().all(|c| c.modes[0] == DrawMode::UnlitBaseline));
        let named = named_cases("shadows", None, None, &[SHADOW_SWEEP_SIZE]).expect("known");
        assert_eq!(named.len(), full.len());
        assert!(named_cases("shadows", Some(2), None, &[SHADOW_SWEEP_SIZE]).is_err());
    }

    #[test]
    fn specialisation_lists() {
        use Specialisation::*;
        let parsed = parse_specialisations("generic, constants,generic").expect("valid");
        assert_eq!(parsed, vec![Generic, Constants]);
        let err = parse_specialisations("constants,fast").expect_err("unknown");
        assert!(
            err.0.contains("'fast'") && err.0.contains("overrides"),
            "{err}"
        );
        let cases = named_cases("sphere-fill", Some(2), None, &[(64, 32)]).expect("known");
        let both = per_specialisation(cases, &parsed);
        assert_eq!(both.len(), 2);
        assert_eq!(both[0].pipelines, Generic);
        assert_eq!(both[1].pipelines, Constants);
    }
}
