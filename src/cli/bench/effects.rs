//! `--case effects`: what each of the window's effects costs on its own example,
//! assets/scenes/shadows.ron at the window's default 1400×880 with the file's own settings,
//! each effect off in turn, with the camera still and orbiting, and with one light moving.
//!
//! The still and moving rows differ on purpose: a renderer that caches what did not change
//! (shadow maps drawn only when a light or caster moves) shows its gain in the still rows and
//! must still pay in the orbiting and moving-light ones.

use glam::{Quat, Vec3};

use super::cases::{Case, shadows_scene};
use crate::render::{DrawMode, Specialisation};
use crate::scene::{AoTechnique, LightKind, PcfKernel, Scene, ShadowTechnique};

/// The window's default view size: what a new user sees.
pub const EFFECTS_SIZE: (u32, u32) = (1400, 880);
/// The orbit's step: small enough to look like a drag, large enough that every frame's view
/// (and so its depth, SSAO and shading) differs from the last.
const ORBIT_DEGREES_PER_FRAME: f32 = 0.5;
/// The moving light's circle: its radius and step.
const LIGHT_CIRCLE_RADIUS: f32 = 0.3;
const LIGHT_DEGREES_PER_FRAME: f32 = 3.0;

/// How the scene changes from one frame of a case to the next; the same frame number always
/// gives the same scene, so a run can be repeated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Motion {
    /// Nothing moves.
    #[default]
    Still,
    /// The camera orbits about the vertical axis through the point it looks at on the floor.
    Orbit,
    /// Light `n` circles its position (its direction kept).
    Light(usize),
    /// Nothing moves, but every shadow-map layer is drawn and SSAO run again each frame, as
    /// if everything had moved: the shadow sweep times what the effects cost to draw, which a
    /// still scene's kept maps and occlusion would otherwise hide.
    Redraw,
}

impl Motion {
    /// As the row's name says it.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Still => "still",
            Motion::Orbit => "orbit",
            Motion::Light(_) => "light moving",
            Motion::Redraw => "effects redrawn",
        }
    }

    /// Sets in `scene` what frame `frame` changes of `base`, writing only those fields (no
    /// allocation per frame).
    pub fn apply(self, base: &Scene, scene: &mut Scene, frame: u32) {
        // Whole turns repeat: keep the angle small so f32 keeps its precision.
        let turn = |degrees_per_frame: f32| {
            let steps = (360.0 / degrees_per_frame) as u32;
            ((frame % steps) as f32 * degrees_per_frame).to_radians()
        };
        match self {
            // The renderer, not the scene, is told to redraw: see `Frames::draw`.
            Motion::Still | Motion::Redraw => {}
            Motion::Orbit => {
                let camera = &base.camera;
                let forward = camera.forward();
                // Where the view's centre meets the floor (y = 0), else a point ahead.
                let centre = if forward.y < -1e-3 {
                    camera.position + forward * (-camera.position.y / forward.y)
                } else {
                    camera.position + forward * 5.0
                };
                let spin = Quat::from_axis_angle(Vec3::Y, turn(ORBIT_DEGREES_PER_FRAME));
                scene.camera.position = centre + spin * (camera.position - centre);
                scene.camera.look_at(centre);
            }
            Motion::Light(n) => {
                let (Some(light), Some(moved)) = (base.lights.get(n), scene.lights.get_mut(n))
                else {
                    return;
                };
                let a = turn(LIGHT_DEGREES_PER_FRAME);
                moved.position =
                    light.position + LIGHT_CIRCLE_RADIUS * Vec3::new(a.cos() - 1.0, 0.0, a.sin());
            }
        }
    }
}

/// The effects case at each size: shadows.ron with nothing, shadow maps only (its own
/// kernel), SSAO only, and both (its own settings), each still and orbiting; maps with every
/// other PCF kernel, still and orbiting; and both with the spot light moving (the camera
/// still). Each times the unlit baseline and the scene's own model.
pub fn effects_cases(sizes: &[(u32, u32)]) -> Vec<Case> {
    let base = shadows_scene();
    let own = base.settings.shadows.kernel;
    let variant = |maps: Option<PcfKernel>, ssao: bool| {
        let mut scene = base.clone();
        let s = &mut scene.settings;
        s.shadows.technique = ShadowTechnique::Off;
        s.ambient_occlusion.technique = AoTechnique::Off;
        let mut effects = Vec::new();
        if let Some(kernel) = maps {
            s.shadows.technique = ShadowTechnique::Map;
            s.shadows.kernel = kernel;
            effects.push(format!("maps {}", kernel.name()));
        }
        if ssao {
            s.ambient_occlusion.technique = AoTechnique::Ssao;
            effects.push("ssao".to_owned());
        }
        let name = if effects.is_empty() {
            "none".to_owned()
        } else {
            effects.join(" + ")
        };
        (name, scene)
    };
    let mut variants = vec![
        variant(None, false),
        variant(Some(own), false),
        variant(None, true),
        variant(Some(own), true),
    ];
    variants.extend(
        PcfKernel::ALL
            .into_iter()
            .filter(|&k| k != own)
            .map(|k| variant(Some(k), false)),
    );
    let mut runs: Vec<(String, Scene, Motion)> = Vec::new();
    for (name, scene) in &variants {
        for motion in [Motion::Still, Motion::Orbit] {
            runs.push((name.clone(), scene.clone(), motion));
        }
    }
    // A moving light: cached maps must redraw that light's, and only its. The spot light has
    // one map, so "only its" is one pass of the eight.
    let spot = base
        .lights
        .iter()
        .position(|l| l.kind == LightKind::Spot)
        .unwrap_or(0);
    let (name, scene) = variant(Some(own), true);
    runs.push((name, scene, Motion::Light(spot)));

    let modes = vec![DrawMode::UnlitBaseline, DrawMode::Lit(base.settings.model)];
    let mut cases = Vec::new();
    for (name, scene, motion) in runs {
        for &(width, height) in sizes {
            cases.push(Case {
                name: format!("effects: {name}, {}", motion.name()),
                scene: scene.clone(),
                width,
                height,
                pipelines: Specialisation::default(),
                modes: modes.clone(),
                motion,
            });
        }
    }
    cases
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_effect_is_off_in_turn_still_and_orbiting() {
        let cases = effects_cases(&[EFFECTS_SIZE]);
        let names: Vec<&str> = cases.iter().map(|c| c.name.as_str()).collect();
        for name in [
            "effects: none, still",
            "effects: none, orbit",
            "effects: maps hard, still",
            "effects: ssao, orbit",
            "effects: maps hard + ssao, still",
            "effects: maps hard + ssao, orbit",
            "effects: maps 3x3, still",
            "effects: maps 5x5, orbit",
            "effects: maps poisson, still",
            "effects: maps hard + ssao, light moving",
        ] {
            assert!(names.contains(&name), "{name} missing: {names:?}");
        }
        // None, SSAO, both, and maps with every kernel; still and orbiting; one light moving.
        assert_eq!(cases.len(), (3 + PcfKernel::ALL.len()) * 2 + 1, "{names:?}");
        for kernel in PcfKernel::ALL {
            let name = format!("effects: maps {}, orbit", kernel.name());
            assert!(names.contains(&name.as_str()), "{name} missing: {names:?}");
        }
        let both = cases
            .iter()
            .find(|c| c.name == "effects: maps hard + ssao, still")
            .expect("both");
        // "Both" is the file's own settings, untouched.
        assert_eq!(both.scene.settings, shadows_scene().settings);
        assert!(cases.iter().all(|c| (c.width, c.height) == (1400, 880)));
        assert!(cases.iter().all(|c| c.modes[0] == DrawMode::UnlitBaseline));
    }

    #[test]
    fn the_orbit_changes_the_view_every_frame_and_keeps_its_centre() {
        let base = shadows_scene();
        let mut scene = base.clone();
        let mut views = Vec::new();
        for frame in 0..4 {
            Motion::Orbit.apply(&base, &mut scene, frame);
            views.push(scene.camera.view());
        }
        for pair in views.windows(2) {
            assert_ne!(pair[0], pair[1], "the view must change each frame");
        }
        // Frame 0 is the file's own view; the orbit keeps the camera's height and its
        // distance from the centre (both rotate about a vertical axis).
        Motion::Orbit.apply(&base, &mut scene, 0);
        assert!((scene.camera.position - base.camera.position).length() < 1e-4);
        assert!(scene.camera.forward().distance(base.camera.forward()) < 1e-4);
        Motion::Orbit.apply(&base, &mut scene, 30);
        assert!((scene.camera.position.y - base.camera.position.y).abs() < 1e-5);
        // 30 frames of 0.5°: 15° about the vertical.
        let flat = |v: Vec3| Vec3::new(v.x, 0.0, v.z).normalize();
        let turned = flat(scene.camera.forward()).angle_between(flat(base.camera.forward()));
        assert!(
            (turned.to_degrees() - 15.0).abs() < 0.01,
            "{}",
            turned.to_degrees()
        );
        // The same frame gives the same scene.
        let again = scene.camera.clone();
        Motion::Orbit.apply(&base, &mut scene, 30);
        assert_eq!(scene.camera, again);
    }

    #[test]
    fn a_moving_light_moves_only_itself() {
        let base = shadows_scene();
        let mut scene = base.clone();
        Motion::Light(2).apply(&base, &mut scene, 0);
        assert_eq!(scene.lights, base.lights, "frame 0 is the file's own scene");
        Motion::Light(2).apply(&base, &mut scene, 5);
        assert_ne!(scene.lights[2].position, base.lights[2].position);
        assert_eq!(scene.lights[2].direction, base.lights[2].direction);
        assert_eq!(scene.lights[..2], base.lights[..2]);
        assert_eq!(scene.camera, base.camera);
        Motion::Still.apply(&base, &mut scene, 9);
        Motion::Light(7).apply(&base, &mut scene, 9);
    }
}
