//! The values a scene file may hold: what the parser accepts but the program cannot draw (or
//! hold in memory) is refused here, as (field path, why).

use super::mesh::MeshSize;
use super::numbers::vector;
use super::{
    Light, MAX_COORDINATE, MAX_LIGHTS, MAX_OBJECTS, MAX_SHADOW_CASTERS, MeshKind,
    SCENE_FILE_VERSION, Scene,
};

/// Versions this build reads; older ones are migrated by `file::migrate`.
const READABLE_VERSIONS: std::ops::RangeInclusive<u32> = 1..=SCENE_FILE_VERSION;

/// Every check, cheapest first: the memory budget is checked from the mesh parameters before
/// any OBJ file is read, and again with each file's size once it is.
pub(super) fn check(scene: &Scene) -> Result<(), (String, String)> {
    if !READABLE_VERSIONS.contains(&scene.version) {
        return Err((
            "version".into(),
            format!(
                "is {}, this build reads versions {}..={SCENE_FILE_VERSION}",
                scene.version,
                READABLE_VERSIONS.start()
            ),
        ));
    }
    if scene.objects.len() > MAX_OBJECTS {
        return Err((
            "objects".into(),
            format!(
                "has {} objects, at most {MAX_OBJECTS} can be drawn (remove {} or merge them \
                 into an OBJ file)",
                scene.objects.len(),
                scene.objects.len() - MAX_OBJECTS
            ),
        ));
    }
    check_lights(scene)?;
    scene
        .settings
        .check()
        .map_err(|(f, m)| (format!("settings.{f}"), m))?;
    scene
        .camera
        .check()
        .map_err(|(f, m)| (format!("camera.{f}"), m))?;
    for (i, object) in scene.objects.iter().enumerate() {
        let at = |field: &str| format!("objects[{i}].{field}");
        object.mesh.check().map_err(|m| (at("mesh"), m))?;
        object
            .material
            .check()
            .map_err(|(f, m)| (at(&format!("material.{f}")), m))?;
        object
            .transform
            .check()
            .map_err(|(f, m)| (at(&format!("transform.{f}")), m))?;
        if !super::PATCH_SUBDIVISION.contains(&object.patch_subdivision) {
            return Err((
                at("patch_subdivision"),
                format!(
                    "is {}, expected {}..={}",
                    object.patch_subdivision,
                    super::PATCH_SUBDIVISION.start(),
                    super::PATCH_SUBDIVISION.end()
                ),
            ));
        }
    }
    super::budget::check(scene, &[])?;
    check_obj_files(scene)
}

/// Reads each OBJ file (a file that exists but is not an OBJ is refused here, at load), and
/// counts what it holds against the budget.
fn check_obj_files(scene: &Scene) -> Result<(), (String, String)> {
    let mut sizes: Vec<(usize, MeshSize)> = Vec::new();
    for (i, object) in scene.objects.iter().enumerate() {
        if let MeshKind::Obj { .. } = object.mesh {
            let mesh = object
                .mesh
                .try_generate()
                .map_err(|e| (format!("objects[{i}].mesh"), e.to_string()))?;
            sizes.push((
                i,
                MeshSize {
                    vertices: mesh.vertices.len() as u64,
                    triangles: mesh.triangle_count() as u64,
                },
            ));
            super::budget::check(scene, &sizes)?;
        }
    }
    Ok(())
}

fn check_lights(scene: &Scene) -> Result<(), (String, String)> {
    let casters = scene.lights.iter().filter(|l| l.casts_shadows).count();
    if scene.settings.shadows.technique != super::ShadowTechnique::Off
        && casters > MAX_SHADOW_CASTERS
    {
        return Err((
            "lights".into(),
            format!(
                "has {casters} lights that cast shadows, at most {MAX_SHADOW_CASTERS} can \
                 (set casts_shadows: false on the others)"
            ),
        ));
    }
    if scene.lights.len() > MAX_LIGHTS {
        return Err((
            "lights".into(),
            format!(
                "has {} lights, at most {MAX_LIGHTS} are drawn",
                scene.lights.len()
            ),
        ));
    }
    for (i, light) in scene.lights.iter().enumerate() {
        check_light(light).map_err(|(field, m)| (format!("lights[{i}].{field}"), m))?;
    }
    Ok(())
}

/// The shortest light direction that still gives a direction: below it `normalize` loses the
/// direction in rounding, and the light contributes nothing, not even ambient.
const MIN_DIRECTION_LENGTH: f32 = 1e-6;

/// A light's values, as (field within the light, why). Every field is checked whatever the
/// kind, since the panel can switch the kind.
fn check_light(light: &Light) -> Result<(), (String, String)> {
    let vectors = [
        ("position", light.position),
        ("direction", light.direction),
        ("ambient", light.ambient),
        ("diffuse", light.diffuse),
        ("specular", light.specular),
    ];
    for (field, v) in vectors {
        if !v.is_finite() {
            return Err((
                field.into(),
                format!("is {}, expected finite numbers", vector(v)),
            ));
        }
    }
    for (field, v) in &vectors[2..] {
        if v.min_element() < 0.0 {
            return Err(((*field).into(), format!("is {v}, expected colours ≥ 0")));
        }
    }
    for (field, v) in &vectors[..2] {
        if v.abs().max_element() > MAX_COORDINATE {
            return Err((
                (*field).into(),
                format!(
                    "is {}, expected coordinates within ±{MAX_COORDINATE:e}",
                    vector(*v)
                ),
            ));
        }
    }
    if light.direction.length() < MIN_DIRECTION_LENGTH {
        return Err((
            "direction".into(),
            format!(
                "is {}, expected a vector of length ≥ {MIN_DIRECTION_LENGTH:e} (only its \
                 direction counts: (0, -1, 0) points straight down)",
                vector(light.direction)
            ),
        ));
    }
    let range = &crate::scene::INTENSITY_RANGE;
    if !(light.intensity.is_finite() && range.contains(&light.intensity)) {
        return Err((
            "intensity".into(),
            format!(
                "is {}, expected a multiplier in {}..={} (1 is the colours as they are)",
                light.intensity,
                range.start(),
                range.end()
            ),
        ));
    }
    let a = &light.attenuation;
    for (field, k) in [
        ("constant", a.constant),
        ("linear", a.linear),
        ("quadratic", a.quadratic),
    ] {
        if !(k.is_finite() && k >= 0.0) {
            return Err((
                format!("attenuation.{field}"),
                format!("is {k}, expected a number ≥ 0"),
            ));
        }
    }
    if a.constant == 0.0 && a.linear == 0.0 && a.quadratic == 0.0 {
        return Err((
            "attenuation".into(),
            "is (0, 0, 0), expected at least one of constant, linear, quadratic > 0".into(),
        ));
    }
    for (field, degrees) in [
        ("inner_cone", light.inner_cone),
        ("outer_cone", light.outer_cone),
    ] {
        if !(degrees.is_finite() && (0.0..=90.0).contains(&degrees)) {
            return Err((
                field.into(),
                format!("is {degrees}, expected degrees in 0..=90"),
            ));
        }
    }
    if light.inner_cone > light.outer_cone {
        return Err((
            "inner_cone".into(),
            format!(
                "is {}, larger than outer_cone {}",
                light.inner_cone, light.outer_cone
            ),
        ));
    }
    if !(light.falloff.is_finite() && light.falloff >= 0.0) {
        return Err((
            "falloff".into(),
            format!("is {}, expected a number ≥ 0", light.falloff),
        ));
    }
    Ok(())
}
