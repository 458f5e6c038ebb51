//! Where new things go, so that they can be seen: objects beside the selection (or in front of
//! the camera) where they overlap nothing and the camera sees them; lights in front of and
//! above what is in view; spots aimed at the selection or the scene's centre. And the names of
//! copies: "sphere 2", not "sphere copy copy".

use glam::Vec3;

use crate::scene::{Camera, Light, LightKind, MeshKind, Object, Scene};

/// The view's shape assumed when checking that a place is in view: the narrowest a window is
/// likely to be, so a place in view here is in view in a wider window too.
const ASPECT: f32 = 1.0;
/// How far inside the view's edges a new object's centre must be, in NDC (1 = the edge).
const IN_VIEW: f32 = 0.8;
/// Space left between a new object and its neighbours, in scene units.
const GAP: f32 = 0.25;

/// The radius of a sphere round the object's centre that holds all of it.
pub fn bounding_radius(object: &Object) -> f32 {
    mesh_radius(&object.mesh) * object.transform.scale.abs().max_element()
}

fn mesh_radius(mesh: &MeshKind) -> f32 {
    // A file that will not load has no size; one unit keeps its neighbours clear of it.
    match mesh.try_generate() {
        Ok(mesh) => mesh
            .vertices
            .iter()
            .map(|v| v.position.length())
            .fold(0.0, f32::max)
            .max(1e-3),
        Err(_) => 1.0,
    }
}

/// Where a new object of bounding radius `radius` goes: beside `anchor` (the selection, or
/// the point in front of the camera when there is none), on the same level, at the first place
/// that overlaps no object and is in view; else in front of the camera.
pub fn place_object(scene: &Scene, anchor: Option<usize>, radius: f32) -> Vec3 {
    let camera = &scene.camera;
    let neighbours: Vec<(Vec3, f32)> = scene
        .objects
        .iter()
        .map(|o| (o.transform.translation, bounding_radius(o)))
        .collect();
    let ahead = camera.position + camera.forward() * (2.5 + radius);
    let (centre, anchor_radius) = anchor
        .and_then(|i| neighbours.get(i).copied())
        .unwrap_or((ahead, 0.0));
    // Sideways and back along the ground as the camera sees it, so rows stay in view.
    let right = flat(camera.right()).unwrap_or(Vec3::X);
    let back = flat(-camera.forward()).unwrap_or(Vec3::Z);
    let step = anchor_radius.max(radius) + radius + GAP;
    let free = |p: Vec3| {
        neighbours
            .iter()
            .all(|&(q, r)| p.distance(q) >= r + radius + GAP * 0.5)
    };
    let candidates = (1..=6).flat_map(|ring| {
        let d = step * ring as f32;
        [right, -right, -back, back, right - back, -right - back]
            .into_iter()
            .map(move |dir| centre + dir.normalize() * d)
    });
    // Best a place in view and hidden behind nothing, then one in view, then any free one.
    let unhidden = |p: Vec3| {
        neighbours
            .iter()
            .all(|&(q, r)| !hides(camera.position, p, q, r + radius * 0.5))
    };
    let places: Vec<Vec3> = std::iter::once(centre)
        .chain(candidates)
        .filter(|&p| free(p))
        .collect();
    let best = places
        .iter()
        .find(|&&p| in_view(camera, p) && unhidden(p))
        .or_else(|| places.iter().find(|&&p| in_view(camera, p)))
        .or(places.first());
    round(best.copied().unwrap_or(ahead))
}

/// Whether a sphere at `q` of radius `r` stands between `eye` and `p`.
fn hides(eye: Vec3, p: Vec3, q: Vec3, r: f32) -> bool {
    let ray = p - eye;
    let t = (q - eye).dot(ray) / ray.length_squared().max(1e-9);
    // Only what is in front of `p` hides it.
    (0.0..1.0).contains(&t) && (eye + ray * t).distance(q) < r
}

/// What the view looks at: the selection, else the middle of the objects, else the point in
/// front of the camera.
pub fn focus_point(scene: &Scene, selected: Option<usize>) -> Vec3 {
    if let Some(object) = selected.and_then(|i| scene.objects.get(i)) {
        return object.transform.translation;
    }
    if scene.objects.is_empty() {
        let camera = &scene.camera;
        return camera.position + camera.forward() * 3.0;
    }
    scene
        .objects
        .iter()
        .map(|o| o.transform.translation)
        .sum::<Vec3>()
        / scene.objects.len() as f32
}

/// A new light that lights the side of `target` the camera sees: between the camera and the
/// target, up and to one side (the side without a light yet), aimed at the target.
pub fn new_light(scene: &Scene, target: Vec3) -> Light {
    let camera = &scene.camera;
    let to_camera = (camera.position - target).normalize_or(Vec3::Z);
    let right = flat(camera.right()).unwrap_or(Vec3::X);
    let distance = (camera.position - target).length().max(1.0);
    // Alternate sides, so a second light does not sit on the first.
    let side = if scene.lights.len().is_multiple_of(2) {
        -1.0
    } else {
        1.0
    };
    // Half way to the camera, then up and sideways as far as the view still shows it.
    let place = |spread: f32| {
        target
            + to_camera * distance * 0.5
            + (right * side * 0.6 + Vec3::Y * 0.5) * distance * spread
    };
    let position = [0.5, 0.4, 0.3, 0.2, 0.1]
        .into_iter()
        .map(place)
        .find(|&p| in_view(camera, p))
        .unwrap_or_else(|| place(0.0));
    let position = round(position);
    // Half grey with a trace of ambient: added to a lit scene, a full white light (the
    // thesis's lamp) saturates everything it reaches. Brighter is one intensity field away.
    Light {
        position,
        direction: target - position,
        ambient: Vec3::splat(NEW_LIGHT_AMBIENT),
        diffuse: Vec3::splat(NEW_LIGHT_INTENSITY),
        specular: Vec3::splat(NEW_LIGHT_INTENSITY),
        ..Light::default()
    }
}

/// A new light's diffuse and specular, each channel.
pub const NEW_LIGHT_INTENSITY: f32 = 0.5;
/// A new light's ambient, each channel.
pub const NEW_LIGHT_AMBIENT: f32 = 0.05;

/// Aims a light that has just become a spot or directional light at `target`, so that it
/// shines on the scene and not wherever its old direction pointed.
pub fn aim_at(light: &mut Light, target: Vec3) {
    if light.kind == LightKind::Point {
        return;
    }
    let towards = target - light.position;
    if towards.length() > 1e-4 {
        light.direction = towards.normalize();
    }
}

/// `base` numbered so that no name in `taken` is the same: "sphere", then "sphere 2",
/// "sphere 3"… A copy's name drops the number (and any "copy") of the name it copies.
pub fn numbered_name<'a>(base: &str, taken: impl Iterator<Item = &'a str> + Clone) -> String {
    let stem = stem(base);
    if !taken.clone().any(|n| n == stem) {
        return stem.to_owned();
    }
    (2..)
        .map(|k| format!("{stem} {k}"))
        .find(|candidate| !taken.clone().any(|n| n == candidate))
        .unwrap_or_else(|| stem.to_owned())
}

/// "sphere 3 copy copy" → "sphere".
fn stem(name: &str) -> &str {
    let mut stem = name.trim();
    loop {
        let trimmed = stem.trim_end_matches(" copy").trim_end();
        let trimmed = match trimmed.rsplit_once(' ') {
            Some((head, tail)) if !head.is_empty() && tail.chars().all(|c| c.is_ascii_digit()) => {
                head.trim_end()
            }
            _ => trimmed,
        };
        if trimmed == stem {
            return stem;
        }
        stem = trimmed;
    }
}

fn flat(v: Vec3) -> Option<Vec3> {
    let flat = Vec3::new(v.x, 0.0, v.z);
    (flat.length() > 1e-3).then(|| flat.normalize())
}

fn in_view(camera: &Camera, p: Vec3) -> bool {
    let clip = camera.view_projection(ASPECT) * p.extend(1.0);
    clip.w > camera.near && {
        let ndc = clip.truncate() / clip.w;
        ndc.x.abs() < IN_VIEW && ndc.y.abs() < IN_VIEW
    }
}

/// To a tenth of a unit: positions a person can read and type.
fn round(p: Vec3) -> Vec3 {
    (p * 10.0).round() / 10.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn copies_are_numbered_from_their_stem() {
        let taken = ["sphere", "sphere 2", "cube"];
        assert_eq!(numbered_name("sphere", taken.into_iter()), "sphere 3");
        assert_eq!(numbered_name("sphere 2", taken.into_iter()), "sphere 3");
        assert_eq!(
            numbered_name("sphere copy copy", taken.into_iter()),
            "sphere 3"
        );
        assert_eq!(numbered_name("torus", taken.into_iter()), "torus");
        assert_eq!(numbered_name("cube", taken.into_iter()), "cube 2");
        // A name that is only a number keeps it.
        assert_eq!(numbered_name("42", taken.into_iter()), "42");
    }
}
