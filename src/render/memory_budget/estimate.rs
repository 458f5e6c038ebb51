//! What a frame's textures and buffers will take, part by part, from the scene and the view.

use super::budget::{GpuMemoryBudget, Need, OverBudget};
use crate::render::core::target::Msaa;
use crate::render::core::vertex::GpuVertex;
use crate::scene::{
    AoResolution, AoTechnique, FormFactorMethod, Light, LightKind, MeshKind, RadiosityView, Scene,
    ShadowTechnique,
};
use crate::shading::shadow_filter::BOUNDS_TILE;

/// Bytes of one PCF bounds tile (render/shadow/bounds.rs: Rg32Float, least and greatest depth).
const BOUNDS_TEXEL_BYTES: u64 = 8;

/// The views a frame is drawn into.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ViewPlan {
    pub size: [u32; 2],
    pub msaa: Msaa,
    /// Targets of that size (the window's split view has two).
    pub targets: u32,
}

/// What a frame will take, part by part: the bytes of each, with the numbers that make them.
/// The sentences ([`Need`]) are written only for a frame the budget refuses, so the check that
/// every prepared frame runs formats nothing.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct GpuMemoryEstimate {
    parts: Vec<Part>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
struct Part {
    bytes: u64,
    of: Of,
}

/// What a [`Part`] is, as the numbers its sentence names.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Of {
    Targets {
        view: ViewPlan,
        per_pixel: u64,
    },
    /// The scene pass's float colour (render/tone/), one for every view of the size.
    SceneTarget {
        view: ViewPlan,
        per_pixel: u64,
    },
    ShadowMaps {
        points: u64,
        others: u64,
        resolution: u64,
    },
    Ssao {
        /// SSAO's own size (half the view's, rounded up, at half resolution).
        size: [u32; 2],
        per_pixel: u64,
    },
    Hemicube {
        resolution: u64,
    },
    Meshes {
        triangles: u64,
        distinct: usize,
    },
}

impl GpuMemoryEstimate {
    /// The textures of `view`'s targets, the scene's shadow maps, SSAO's textures and the
    /// hemicube's, and the meshes' buffers, from the scene alone (nothing is made).
    pub fn of(scene: &Scene, view: ViewPlan) -> Self {
        let mut parts = Vec::with_capacity(5);
        parts.push(targets(view));
        parts.push(scene_target(view));
        parts.extend(shadow_maps(scene));
        parts.extend(ssao(scene, view.size));
        parts.extend(hemicube(scene));
        parts.extend(meshes(scene));
        Self { parts }
    }

    /// Checks `scene` in `view` against `budget`, before anything is made.
    pub fn check(
        scene: &Scene,
        view: ViewPlan,
        budget: &GpuMemoryBudget,
    ) -> Result<(), OverBudget> {
        let estimate = Self::of(scene, view);
        if estimate.total() <= budget.bytes {
            return Ok(());
        }
        budget.check(&estimate.needs())
    }

    pub fn total(&self) -> u64 {
        self.parts.iter().map(|p| p.bytes).sum()
    }

    /// Each part with what it is and the setting that lowers it.
    pub fn needs(&self) -> Vec<Need> {
        self.parts.iter().map(Part::need).collect()
    }
}

impl Part {
    fn need(&self) -> Need {
        let (what, remedy) = match &self.of {
            Of::Targets { view, per_pixel } => {
                let [w, h] = view.size;
                let msaa = view.msaa != Msaa::Off;
                (
                    format!(
                        "{} render target{} of {w}×{h}{} ({per_pixel} bytes per pixel)",
                        view.targets,
                        if view.targets == 1 { "" } else { "s" },
                        if msaa { " with 4× MSAA" } else { "" },
                    ),
                    if msaa {
                        "lower the size or leave MSAA off"
                    } else {
                        "lower the size"
                    },
                )
            }
            Of::SceneTarget { view, per_pixel } => (
                format!(
                    "the scene target of {}×{}{} (half-float RGBA, {per_pixel} bytes per pixel)",
                    view.size[0],
                    view.size[1],
                    if view.msaa == Msaa::Off {
                        ""
                    } else {
                        " with 4× MSAA"
                    },
                ),
                "lower the size or leave MSAA off",
            ),
            Of::ShadowMaps {
                points,
                others,
                resolution: r,
            } => {
                let mut lights = Vec::new();
                if *points > 0 {
                    lights.push(format!(
                        "{points} casting point light{} × 6 faces",
                        plural(*points)
                    ));
                }
                if *others > 0 {
                    lights.push(format!(
                        "{others} casting spot or directional light{}",
                        plural(*others)
                    ));
                }
                if lights.is_empty() {
                    lights.push("1 unused layer".into());
                }
                let tiles = r.div_ceil(u64::from(BOUNDS_TILE));
                (
                    format!(
                        "the shadow maps: {} × ({r}² texels × 4 bytes + their PCF bounds, \
                         {tiles}² tiles × {BOUNDS_TEXEL_BYTES} bytes)",
                        lights.join(" + ")
                    ),
                    "lower settings.shadows.resolution, or set casts_shadows: false on some lights",
                )
            }
            Of::Ssao { size, per_pixel } => (
                format!(
                    "SSAO's textures at {}×{} ({per_pixel} bytes per pixel)",
                    size[0], size[1]
                ),
                "lower the size or switch ambient occlusion off",
            ),
            Of::Hemicube { resolution: r } => (
                format!("the hemicube: {r} × {} texels × 8 bytes", 3 * r),
                "lower settings.radiosity.hemicube_resolution",
            ),
            Of::Meshes {
                triangles,
                distinct,
            } => (
                format!(
                    "the meshes' GPU buffers ({:.1} M triangles in {distinct} distinct mesh{})",
                    *triangles as f64 / 1e6,
                    if *distinct == 1 { "" } else { "es" }
                ),
                "lower the objects' detail (segments, rings, subdivisions, level) or remove some",
            ),
        };
        Need {
            what,
            bytes: self.bytes,
            remedy,
        }
    }
}

fn pixels(size: [u32; 2]) -> u64 {
    u64::from(size[0]) * u64::from(size[1])
}

/// Colour (RGBA8) and depth (32-bit) per target; with MSAA the depth and a colour texture are
/// multisampled beside the resolved colour.
fn targets(view: ViewPlan) -> Part {
    let samples = u64::from(view.msaa.sample_count());
    let per_pixel = 4 + 4 * samples + if samples > 1 { 4 * samples } else { 0 };
    Part {
        bytes: u64::from(view.targets) * pixels(view.size) * per_pixel,
        of: Of::Targets { view, per_pixel },
    }
}

/// The scene target: 8 bytes (Rgba16Float; the 8-bit fallback takes less) resolved, and with
/// MSAA 8 per sample multisampled. The views of one size share it.
fn scene_target(view: ViewPlan) -> Part {
    let samples = u64::from(view.msaa.sample_count());
    let per_pixel = 8 + if samples > 1 { 8 * samples } else { 0 };
    Part {
        bytes: pixels(view.size) * per_pixel,
        of: Of::SceneTarget { view, per_pixel },
    }
}

/// One 32-bit depth layer per directional or spot light, six per point light, of the
/// resolution², each with its PCF early-out bounds, one 8-byte texel per BOUNDS_TILE² tile (as
/// `shadow::storage` and `shadow::bounds` make them, for every kernel).
fn shadow_maps(scene: &Scene) -> Option<Part> {
    let settings = &scene.settings.shadows;
    if settings.technique == ShadowTechnique::Off {
        return None;
    }
    let (mut points, mut others) = (0u64, 0u64);
    for light in Light::active(&scene.lights).filter(|l| l.casts_shadows) {
        if light.kind == LightKind::Point {
            points += 1;
        } else {
            others += 1;
        }
    }
    let layers = (6 * points + others).max(1);
    let r = u64::from(settings.resolution);
    let tiles = r.div_ceil(u64::from(BOUNDS_TILE));
    Some(Part {
        bytes: layers * (r * r * 4 + tiles * tiles * BOUNDS_TEXEL_BYTES),
        of: Of::ShadowMaps {
            points,
            others,
            resolution: r,
        },
    })
}

fn plural(n: u64) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// SSAO's textures (as `ambient_occlusion::targets` makes them), all at SSAO's own size (half
/// the view's, rounded up, at half resolution): the pre-pass's normal and depth (RGBA32F), depth
/// (R32F) and depth buffer (32-bit), the raw A with its depth (RG32F); then at full resolution
/// the blurred A (R16F); at half the blur across and down, each A with its depth (RG32F).
fn ssao(scene: &Scene, size: [u32; 2]) -> Option<Part> {
    let ao = &scene.settings.ambient_occlusion;
    if ao.technique != AoTechnique::Ssao {
        return None;
    }
    let per_pixel = match ao.resolution {
        AoResolution::Full => 16 + 4 + 4 + 8 + 2,
        AoResolution::Half => 16 + 4 + 4 + 8 + 8 + 8,
    };
    let working = ao.resolution.working_size(size);
    Some(Part {
        bytes: pixels(working) * per_pixel,
        of: Of::Ssao {
            size: working,
            per_pixel,
        },
    })
}

/// The hemicube's id (R32Uint) and depth textures, resolution × 3·resolution, when a radiosity
/// view solves with it.
fn hemicube(scene: &Scene) -> Option<Part> {
    let radiosity = &scene.settings.radiosity;
    if radiosity.method != FormFactorMethod::Hemicube || radiosity.view == RadiosityView::Direct {
        return None;
    }
    let r = u64::from(radiosity.hemicube_resolution);
    Some(Part {
        bytes: r * 3 * r * 8,
        of: Of::Hemicube { resolution: r },
    })
}

/// The scene's distinct meshes on the GPU, as `mesh_cache` uploads them: a vertex per vertex
/// and three indices per triangle, the per-face copy Flat draws with (three vertices of its own
/// per triangle), and for a mirrored mesh its reversed indices of both. An OBJ mesh counts
/// nothing here: its size is known only once it is read (it has its own caps, and the scene's
/// CPU budget counts it then).
fn meshes(scene: &Scene) -> Option<Part> {
    let vertex = std::mem::size_of::<GpuVertex>() as u64;
    let index = std::mem::size_of::<u32>() as u64;
    let mut seen: Vec<(&MeshKind, bool)> = Vec::new();
    let (mut bytes, mut triangles, mut distinct) = (0u64, 0u64, 0usize);
    for object in &scene.objects {
        let mirrored = object.transform.mirrors();
        let Some(size) = object.mesh.estimated_size() else {
            continue;
        };
        if !seen.iter().any(|(kind, _)| **kind == object.mesh) {
            bytes += size.vertices * vertex + size.triangles * 3 * (index + vertex);
            triangles += size.triangles;
            distinct += 1;
        }
        if mirrored && !seen.iter().any(|(kind, m)| **kind == object.mesh && *m) {
            bytes += size.triangles * 3 * index * 2;
        }
        seen.push((&object.mesh, mirrored));
    }
    (bytes > 0).then_some(Part {
        bytes,
        of: Of::Meshes {
            triangles,
            distinct,
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::memory_budget::budget::{BudgetOrigin, GIB, MIB, bytes, parse_bytes};

    fn six_point_lights(resolution: u32) -> Scene {
        let mut scene = Scene {
            lights: (0..6)
                .map(|i| Light {
                    kind: LightKind::Point,
                    position: glam::Vec3::new(i as f32, 3.0, 0.0),
                    casts_shadows: true,
                    ..Light::default()
                })
                .collect(),
            ..Scene::default()
        };
        scene.settings.shadows.technique = ShadowTechnique::Map;
        scene.settings.shadows.resolution = resolution;
        scene
    }

    const VIEW: ViewPlan = ViewPlan {
        size: [800, 600],
        msaa: Msaa::Off,
        targets: 1,
    };

    #[test]
    fn six_casting_point_lights_at_4096_need_36_layers_of_64_mib_and_their_bounds() {
        let estimate = GpuMemoryEstimate::of(&six_point_lights(4096), VIEW);
        let needs = estimate.needs();
        let maps = needs
            .iter()
            .find(|n| n.what.starts_with("the shadow maps"))
            .expect("shadow maps counted");
        // Per layer 4096² × 4 bytes (64 MiB) and 2048² 2×2 tiles × 8 bytes (32 MiB) of bounds.
        assert_eq!(BOUNDS_TILE, 2, "the figures below are for 2×2 tiles");
        assert_eq!(maps.bytes, 36 * 96 * MIB);
        assert!(
            maps.what.contains("6 casting point lights × 6 faces"),
            "{}",
            maps.what
        );
        assert!(maps.what.contains("2048² tiles × 8 bytes"), "{}", maps.what);
        let software = GpuMemoryBudget {
            bytes: GpuMemoryBudget::SOFTWARE_DEFAULT,
            origin: BudgetOrigin::SoftwareDefault,
        };
        let refusal = software
            .check(&estimate.needs())
            .expect_err("3.375 GiB > 1 GiB");
        let sentence = refusal.to_string();
        assert!(sentence.contains("3.38 GiB"), "{sentence}");
        assert!(
            sentence.contains("settings.shadows.resolution"),
            "{sentence}"
        );
        assert!(sentence.contains("1.00 GiB"), "{sentence}");
        // At 1024 the same lights take 36 × (4 + 2) MiB.
        assert!(
            software
                .check(&GpuMemoryEstimate::of(&six_point_lights(1024), VIEW).needs())
                .is_ok()
        );
    }

    #[test]
    fn msaa_targets_count_their_samples() {
        let view = ViewPlan {
            size: [11585, 11585],
            msaa: Msaa::X4,
            targets: 1,
        };
        let estimate = GpuMemoryEstimate::of(&Scene::default(), view);
        // Resolved colour 4 + depth 4×4 + multisampled colour 4×4 bytes per pixel.
        assert_eq!(estimate.needs()[0].bytes, 11585 * 11585 * 36);
        // The scene target: resolved half-float 8 + multisampled 8×4 bytes per pixel.
        assert_eq!(estimate.needs()[1].bytes, 11585 * 11585 * 40);
        let refusal = GpuMemoryBudget::chosen(GIB)
            .check(&estimate.needs())
            .expect_err("4.5 GiB");
        assert!(refusal.to_string().contains("MSAA"), "{refusal}");
        assert!(refusal.to_string().contains("as chosen"), "{refusal}");
    }

    #[test]
    fn effects_that_are_off_take_nothing() {
        let scene = Scene::default();
        let estimate = GpuMemoryEstimate::of(&scene, VIEW);
        // The target, the scene target (8 bytes a pixel) and the pearl cube's mesh: 24
        // vertices of 36 bytes, 12 triangles of three 4-byte indices and three 36-byte
        // per-face vertices.
        assert_eq!(estimate.needs().len(), 3, "{estimate:?}");
        assert_eq!(
            estimate.total(),
            800 * 600 * (8 + 8) + 24 * 36 + 12 * 3 * 40
        );
    }

    #[test]
    fn half_resolution_ssao_counts_its_half_size_textures() {
        let view = ViewPlan {
            size: [1401, 881],
            msaa: Msaa::Off,
            targets: 1,
        };
        let mut scene = Scene::default();
        scene.settings.ambient_occlusion.technique = AoTechnique::Ssao;
        let ssao_bytes = |scene: &Scene| {
            let with = GpuMemoryEstimate::of(scene, view).total();
            let mut off = scene.clone();
            off.settings.ambient_occlusion.technique = AoTechnique::Off;
            with - GpuMemoryEstimate::of(&off, view).total()
        };
        scene.settings.ambient_occlusion.resolution = AoResolution::Full;
        // Normal/depth RGBA32F, depth R32F, the depth buffer 32-bit, raw A and depth RG32F,
        // blurred A R16F.
        assert_eq!(ssao_bytes(&scene), 1401 * 881 * (16 + 4 + 4 + 8 + 2));
        scene.settings.ambient_occlusion.resolution = AoResolution::Half;
        // Nothing at the view's size; at 701×441 (rounded up) the same pre-pass textures; raw,
        // across and smooth, each A and depth RG32F.
        assert_eq!(ssao_bytes(&scene), 701 * 441 * (16 + 4 + 4 + 8 + 8 + 8));
    }

    #[test]
    fn a_mesh_counts_once_however_many_objects_draw_it_and_a_mirror_adds_its_indices() {
        let sphere = MeshKind::Sphere {
            segments: 1024,
            rings: 1024,
        };
        let mut scene = Scene::default();
        scene.objects[0].mesh = sphere.clone();
        let mut copy = scene.objects[0].clone();
        scene.objects.push(copy.clone());
        let one = GpuMemoryEstimate::of(&scene, VIEW);
        // 1025² vertices, 2·1024·1023 triangles (the poles' degenerate ones left out).
        let (v, t) = (1025 * 1025, 2 * 1024 * 1023);
        let one = one.needs();
        let meshes = one.last().expect("the meshes");
        assert_eq!(meshes.bytes, v * 36 + t * 3 * 40);
        assert!(meshes.what.contains("1 distinct mesh"), "{}", meshes.what);
        copy.transform.scale.x = -1.0;
        scene.objects.push(copy);
        let mirrored = GpuMemoryEstimate::of(&scene, VIEW);
        assert_eq!(
            mirrored.needs().last().map(|n| n.bytes),
            Some(meshes.bytes + t * 3 * 8)
        );
    }

    #[test]
    fn sizes_are_read_in_mib_or_gib() {
        assert_eq!(parse_bytes("512"), Ok(512 * MIB));
        assert_eq!(parse_bytes("512MiB"), Ok(512 * MIB));
        assert_eq!(parse_bytes("2GiB"), Ok(2 * GIB));
        assert_eq!(parse_bytes("1.5g"), Ok(3 * GIB / 2));
        assert!(
            parse_bytes("2TB")
                .expect_err("no such unit")
                .contains("unknown unit")
        );
        assert!(parse_bytes("lots").is_err());
        assert!(parse_bytes("0").is_err());
        assert_eq!(bytes(36 * 64 * MIB), "2.25 GiB");
        assert_eq!(bytes(64 * MIB), "64.0 MiB");
    }
}
