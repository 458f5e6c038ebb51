//! The renderer's pipeline statistics on scenes whose counts can be worked out by hand.
//!
//! The exact counts below are what Mesa's software rasteriser (llvmpipe, via lavapipe) reports,
//! and why; the Vulkan spec lets an implementation count vertex and fragment invocations
//! differently, so on other adapters the same tests check the bounds every implementation
//! obeys instead.
//!
//! - Vertex shader invocations. llvmpipe's draw module splits an indexed draw into segments of
//!   1023 indices (341 triangles; `SEGMENT_SIZE` 1024 trimmed to whole triangles) and shades
//!   the vertices of each segment through a 256-entry direct-mapped cache (slot = index % 256)
//!   that starts empty in every segment (`draw_pt_vsplit.c`). A mesh whose whole index list
//!   fits in one segment and whose indices are all below 256 is therefore shaded exactly once
//!   per distinct vertex it uses; a larger mesh is shaded again wherever a vertex reappears in
//!   a later segment or collides in the cache. [`llvmpipe_vertex_invocations`] replays that
//!   and matches the reported counts exactly. Non-indexed draws (Flat) shade every vertex.
//! - Fragment shader invocations depend on the Mesa version ([`FragmentCounting`]). Mesa 22
//!   (22.3) shades in 4×4 blocks and counts 16 invocations per block a triangle touches,
//!   covered or not, before the depth test: a full-target quad made of two triangles counts
//!   every block once, plus the blocks its diagonal cuts once more (64×64: 4352). Mesa 25
//!   (25.0) counts one per covered pixel (64×64: 4096; 50×30: 1500, not whole blocks).
//! - Clipper invocations are the triangles drawn (culling comes after clipping); the clipper
//!   may emit more primitives than it receives where it splits a triangle at the frustum.

mod common;

use common::measuring::{
    all_modes, counts, driver_description, full_target_plane, is_llvmpipe, measure, object,
    scene_of, target,
};
use glam::Vec3;
use shadelab::render::DrawMode;
use shadelab::render::driver::mesa_major;
use shadelab::scene::MeshKind;
use shadelab::shading::{Evaluation, ShadingModel};

/// Distinct vertices an index list uses.
fn distinct(indices: &[u32]) -> u64 {
    let mut v = indices.to_vec();
    v.sort_unstable();
    v.dedup();
    v.len() as u64
}

/// What llvmpipe's draw module shades for one indexed triangle-list draw (see the top).
fn llvmpipe_vertex_invocations(indices: &[u32]) -> u64 {
    const SEGMENT: usize = 1023;
    const CACHE: usize = 256;
    let mut shaded = 0;
    for segment in indices.chunks(SEGMENT) {
        let mut cache = [u32::MAX; CACHE];
        for &index in segment {
            let slot = &mut cache[index as usize % CACHE];
            if *slot != index {
                *slot = index;
                shaded += 1;
            }
        }
    }
    shaded
}

/// How an llvmpipe counts the fragment shader invocations of a full-target quad.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum FragmentCounting {
    /// Mesa 22 (seen on 22.3): 16 per 4×4 block each triangle touches.
    BlocksTouched,
    /// Mesa 25 (seen on 25.0): one per covered pixel.
    PixelsCovered,
}

impl FragmentCounting {
    /// The ways the driver may count, from its Mesa version: both where the version is one
    /// nobody has measured (23, 24) or cannot be read.
    fn of(driver_info: &str) -> Vec<Self> {
        match mesa_major(driver_info) {
            Some(major) if major <= 22 => vec![Self::BlocksTouched],
            Some(major) if major >= 25 => vec![Self::PixelsCovered],
            _ => vec![Self::BlocksTouched, Self::PixelsCovered],
        }
    }

    /// Whether `count` invocations for the quad at `width`×`height` is this way's count.
    fn allows(self, width: u32, height: u32, count: u64) -> bool {
        let pixels = u64::from(width * height);
        let blocks = u64::from(width.div_ceil(4) * height.div_ceil(4));
        match self {
            Self::PixelsCovered => count == pixels,
            Self::BlocksTouched if width == height && width.is_multiple_of(4) => {
                // The quad's diagonal runs corner to corner through width/4 blocks, which both
                // triangles touch: 64×64 → 16 × (256 + 16) = 4352.
                count == 16 * (blocks + u64::from(width / 4))
            }
            Self::BlocksTouched => count.is_multiple_of(16) && count >= 16 * blocks,
        }
    }
}

#[test]
fn the_mesa_version_decides_how_fragments_are_counted() {
    assert_eq!(mesa_major("Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)"), Some(25));
    assert_eq!(mesa_major("Mesa 22.3.6 (LLVM 15.0.6)"), Some(22));
    assert_eq!(mesa_major("NVIDIA 550.54"), None);
    assert_eq!(
        FragmentCounting::of("Mesa 22.3.6 (LLVM 15.0.6)"),
        [FragmentCounting::BlocksTouched]
    );
    assert_eq!(
        FragmentCounting::of("Mesa 25.0.7"),
        [FragmentCounting::PixelsCovered]
    );
    assert_eq!(FragmentCounting::of("Mesa 24.2.8").len(), 2);
    // The counts each version was seen to report.
    assert!(FragmentCounting::BlocksTouched.allows(64, 64, 4352));
    assert!(!FragmentCounting::BlocksTouched.allows(64, 64, 4096));
    assert!(FragmentCounting::PixelsCovered.allows(64, 64, 4096));
    assert!(FragmentCounting::PixelsCovered.allows(50, 30, 1500));
    assert!(!FragmentCounting::PixelsCovered.allows(50, 30, 1664));
    assert!(FragmentCounting::BlocksTouched.allows(50, 30, 1664));
}

#[test]
fn a_full_target_plane_runs_the_fragment_shader_for_every_pixel() {
    let mut renderer = common::renderer();
    let scene = full_target_plane();
    let driver = driver_description();
    let countings = if is_llvmpipe() {
        FragmentCounting::of(&common::gpu().adapter.get_info().driver_info)
    } else {
        Vec::new()
    };
    // 50×30 ends in partial 4×4 blocks: pixels and whole blocks differ.
    for (width, height) in [(64, 64), (128, 128), (100, 60), (256, 128), (50, 30)] {
        let target = target(width, height);
        let pixels = u64::from(width * height);
        let mut per_mode = Vec::new();
        for mode in all_modes() {
            let m = measure(&mut renderer, &scene, mode, &target);
            let Some(c) = counts(&m) else { return };
            assert!(
                c.fragment_invocations >= pixels,
                "{width}×{height} {mode:?} on {driver}: {} fragment invocations for {pixels} \
                 pixels",
                c.fragment_invocations
            );
            assert_eq!(c.clipper_invocations, 2, "the plane is two triangles");
            per_mode.push(c.fragment_invocations);
        }
        // The rasteriser's work is the same whichever model shades it.
        assert!(
            per_mode.windows(2).all(|w| w[0] == w[1]),
            "{width}×{height} on {driver}: {per_mode:?}"
        );
        if !countings.is_empty() {
            let count = per_mode[0];
            assert!(
                countings.iter().any(|c| c.allows(width, height, count)),
                "{width}×{height} on {driver}: {count} fragment invocations, not what \
                 {countings:?} count ({pixels} pixels)"
            );
        }
    }
}

#[test]
fn gouraud_runs_the_vertex_shader_once_per_vertex_of_each_instance() {
    let mut renderer = common::renderer();
    let target = target(128, 128);
    let meshes = [
        MeshKind::Cube { subdivisions: 1 },
        MeshKind::Plane { subdivisions: 8 },
        MeshKind::Sphere {
            segments: 8,
            rings: 8,
        },
        MeshKind::Sphere {
            segments: 64,
            rings: 64,
        },
        MeshKind::Sphere {
            segments: 256,
            rings: 256,
        },
    ];
    for mesh in meshes {
        let geometry = mesh.generate();
        let used = distinct(&geometry.indices);
        let triangles = geometry.triangle_count() as u64;
        for instances in [1u64, 2] {
            let objects = (0..instances)
                .map(|i| {
                    // Side by side and wholly in view, so the clipper drops nothing.
                    let x = if instances == 1 {
                        0.0
                    } else {
                        0.8 * i as f32 - 0.4
                    };
                    object(
                        mesh.clone(),
                        Vec3::new(x, 0.0, 0.0),
                        Vec3::new(30.0, 40.0, 0.0),
                        0.35,
                    )
                })
                .collect();
            let scene = scene_of(objects);
            let m = measure(&mut renderer, &scene, ShadingModel::Gouraud.into(), &target);
            let Some(c) = counts(&m) else { return };
            let what = format!("{} ×{instances}", mesh.describe());
            assert_eq!(c.clipper_invocations, triangles * instances, "{what}");
            assert_eq!(
                c.clipper_primitives_out,
                triangles * instances,
                "{what}: nothing clipped"
            );
            if is_llvmpipe() {
                let expected = llvmpipe_vertex_invocations(&geometry.indices) * instances;
                assert_eq!(c.vertex_invocations, expected, "{what}");
            } else {
                assert!(c.vertex_invocations >= used * instances, "{what}: {c:?}");
                assert!(
                    c.vertex_invocations <= 3 * triangles * instances,
                    "{what}: {c:?}"
                );
            }
            let fits_one_segment = geometry.indices.len() <= 1023 && geometry.vertices.len() <= 256;
            if fits_one_segment && is_llvmpipe() {
                // Exactly the mesh's vertex count per instance. The UV sphere's generator keeps a
                // seam vertex at each pole that no triangle uses: 8×8 has 81 vertices, 79 used.
                assert_eq!(c.vertex_invocations, used * instances, "{what}");
            }

            // Every other mode draws the same triangles; the baseline and the per-fragment and
            // per-vertex models share Gouraud's indexed vertices, Flat has three of its own per
            // triangle.
            for mode in all_modes() {
                let other = measure(&mut renderer, &scene, mode, &target);
                let Some(o) = counts(&other) else { return };
                assert_eq!(
                    o.clipper_invocations, c.clipper_invocations,
                    "{what} {mode:?}"
                );
                assert_eq!(
                    o.fragment_invocations, c.fragment_invocations,
                    "{what} {mode:?}"
                );
                let per_face =
                    matches!(mode, DrawMode::Lit(m) if m.evaluation() == Evaluation::PerFace);
                if per_face {
                    if is_llvmpipe() {
                        assert_eq!(o.vertex_invocations, 3 * triangles * instances, "{what}");
                    }
                } else {
                    assert_eq!(
                        o.vertex_invocations, c.vertex_invocations,
                        "{what} {mode:?}"
                    );
                }
            }
        }
        if matches!(mesh, MeshKind::Cube { subdivisions: 1 }) {
            assert_eq!(used, 24, "the thesis cube");
        }
    }
}

#[test]
fn the_llvmpipe_vertex_cache_model_matches_hand_counts() {
    // One segment, indices below 256: each distinct vertex once.
    assert_eq!(llvmpipe_vertex_invocations(&[0, 1, 2, 2, 1, 3]), 4);
    // Index 256 lands in slot 0 and evicts index 0, which is then shaded again.
    assert_eq!(llvmpipe_vertex_invocations(&[0, 256, 1, 0, 1, 2]), 5);
    // A vertex in two segments is shaded in each.
    let mut indices: Vec<u32> = (0..1023).map(|i| i % 3).collect();
    indices.extend([0, 1, 2]);
    assert_eq!(llvmpipe_vertex_invocations(&indices), 6);
}
