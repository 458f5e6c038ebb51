//! What a timing run measured: one scene at one size, and the settings its rows report.

use crate::render::Specialisation;
use crate::scene::{AoTechnique, MeshKind, PcfKernel, RenderSettings, Scene, ShadowTechnique};

/// What was measured: one scene at one size.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseInfo {
    /// Cases are numbered from 0 in the order they were measured.
    pub index: usize,
    /// The mesh (e.g. "sphere 128×128") or the scene's name.
    pub scene: String,
    /// Vertices and triangles of the scene's objects (indexed meshes).
    pub vertices: u64,
    pub triangles: u64,
    pub width: u32,
    pub height: u32,
    pub lights: usize,
    /// Which pipelines drew: generic, or specialised for the scene's constants (and how).
    pub pipelines: Specialisation,
    /// How the scene's shadows and ambient occlusion were drawn.
    pub lighting: CaseLighting,
}

/// A case's shadow and AO settings, as its rows report them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CaseLighting {
    pub shadows: ShadowTechnique,
    /// The maps' side in texels.
    pub shadow_resolution: u32,
    pub shadow_kernel: PcfKernel,
    pub ao: AoTechnique,
}

impl CaseLighting {
    pub fn of(settings: &RenderSettings) -> Self {
        Self {
            shadows: settings.shadows.technique,
            shadow_resolution: settings.shadows.resolution,
            shadow_kernel: settings.shadows.kernel,
            ao: settings.ambient_occlusion.technique,
        }
    }
}

impl CaseInfo {
    /// `scene` at `width`×`height`, its geometry counted from its meshes, drawn with
    /// `pipelines`.
    pub fn of(
        index: usize,
        name: &str,
        scene: &Scene,
        (width, height): (u32, u32),
        pipelines: Specialisation,
    ) -> Self {
        let (vertices, triangles) = scene
            .objects
            .iter()
            .map(|o| mesh_size(&o.mesh))
            .fold((0, 0), |(v, t), (ov, ot)| (v + ov, t + ot));
        Self {
            index,
            scene: name.to_owned(),
            vertices,
            triangles,
            width,
            height,
            lights: scene.lights.len(),
            pipelines,
            lighting: CaseLighting::of(&scene.settings),
        }
    }
}

/// A mesh's vertices and triangles as the renderer draws it (indexed).
pub fn mesh_size(mesh: &MeshKind) -> (u64, u64) {
    let generated = mesh.generate();
    (
        generated.vertices.len() as u64,
        generated.triangle_count() as u64,
    )
}
