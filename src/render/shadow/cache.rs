//! Drawing a layer only when what it holds would change. Each frame, prepare computes a key
//! per layer from everything its depth pass reads — the layer's view (view-projection, eye,
//! far, projection), the map's resolution and cull mode, and each caster that meets the
//! layer's frustum: its mesh and model matrix — and the layer is drawn only where the key
//! differs from the one it was last drawn with. A still scene draws no depth pass; a light
//! that moves redraws its own layers; a caster that moves redraws the layers it was in or is
//! in now (its entry leaves or joins their keys, or changes in them).
//!
//! A key is marked drawn when its pass is recorded, not in prepare, so a frame prepared and
//! never recorded (a refused frame, the bench's first prepare of a case) leaves the layer
//! to be drawn by the next frame. Through atomics, since recording has only `&self`.

use std::hash::{DefaultHasher, Hash, Hasher};
use std::sync::atomic::{AtomicU64, Ordering};

use super::culling::{self, CasterSet};
use super::uniforms::{LayerUniforms, MAX_SHADOW_LAYERS};
use crate::scene::{Bounds, LightView, Scene, ShadowCull};

/// No key: the layer holds nothing drawn (new maps, or marked stale). A computed key is never
/// this.
const NOTHING: u64 = 0;

/// One casting object of the frame: its box and the hash of what its depth draw reads.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Caster {
    /// Its index in `scene.objects` (its draw's slot).
    pub object: usize,
    pub bounds: Bounds,
    key: u64,
}

/// Every layer's key as last drawn, and the frame's casters (reused every frame).
pub(crate) struct LayerCache {
    drawn: [AtomicU64; MAX_SHADOW_LAYERS],
    casters: Vec<Caster>,
    /// Depth passes recorded since start-up.
    passes_drawn: AtomicU64,
}

impl LayerCache {
    pub fn new() -> Self {
        Self {
            drawn: std::array::from_fn(|_| AtomicU64::new(NOTHING)),
            casters: Vec::with_capacity(crate::render::frame::geometry::MAX_OBJECTS),
            passes_drawn: AtomicU64::new(0),
        }
    }

    /// Every layer stale: the maps were made again, or the depth pipelines rebuilt.
    pub fn forget(&self) {
        for key in &self.drawn {
            key.store(NOTHING, Ordering::Relaxed);
        }
    }

    /// The scene's casting objects, with their boxes and keys, for this frame's layers.
    pub fn gather_casters(&mut self, scene: &Scene) {
        self.casters.clear();
        for (object, o) in scene.objects.iter().enumerate() {
            if !o.casts_shadows {
                continue;
            }
            let mut hasher = DefaultHasher::new();
            o.mesh.hash(&mut hasher);
            hash_floats(&mut hasher, &o.transform.matrix().to_cols_array());
            o.transform.mirrors().hash(&mut hasher);
            self.casters.push(Caster {
                object,
                bounds: culling::world_bounds(o),
                key: hasher.finish(),
            });
        }
    }

    /// Layer `view`'s casters (those meeting its frustum) and its key, with the map's
    /// `resolution` and `cull`.
    pub fn layer(&self, view: &LightView, resolution: u32, cull: ShadowCull) -> (CasterSet, u64) {
        let mut hasher = DefaultHasher::new();
        bytemuck::bytes_of(&LayerUniforms::from(view)).hash(&mut hasher);
        resolution.hash(&mut hasher);
        cull.hash(&mut hasher);
        let mut set = CasterSet::default();
        for caster in &self.casters {
            if culling::meets_frustum(&view.view_projection, &caster.bounds) {
                set.insert(caster.object);
                caster.key.hash(&mut hasher);
            }
        }
        let key = hasher.finish();
        (set, if key == NOTHING { 1 } else { key })
    }

    /// Whether `layer` holds what `key` describes.
    pub fn holds(&self, layer: u32, key: u64) -> bool {
        self.drawn
            .get(layer as usize)
            .is_some_and(|drawn| drawn.load(Ordering::Relaxed) == key)
    }

    /// `layer`'s pass with `key` was recorded.
    pub fn mark_drawn(&self, layer: u32, key: u64) {
        if let Some(drawn) = self.drawn.get(layer as usize) {
            drawn.store(key, Ordering::Relaxed);
        }
        self.passes_drawn.fetch_add(1, Ordering::Relaxed);
    }

    pub fn passes_drawn(&self) -> u64 {
        self.passes_drawn.load(Ordering::Relaxed)
    }
}

/// By their bits: a value that compares equal but is written differently (−0 and 0) only
/// redraws a layer once more.
fn hash_floats(hasher: &mut DefaultHasher, values: &[f32]) {
    for v in values {
        v.to_bits().hash(hasher);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Light, LightKind, MeshKind, Object, Transform, light_views};
    use glam::Vec3;

    fn scene() -> Scene {
        let object = |translation: Vec3| Object {
            mesh: MeshKind::Cube { subdivisions: 1 },
            transform: Transform {
                translation,
                scale: Vec3::splat(0.4),
                ..Transform::default()
            },
            ..Object::default()
        };
        Scene {
            objects: vec![
                object(Vec3::new(2.0, 0.0, 0.0)),
                object(Vec3::new(0.0, 0.0, 2.0)),
            ],
            ..Scene::default()
        }
    }

    /// The keys of a point light's six faces.
    fn keys(cache: &mut LayerCache, scene: &Scene) -> Vec<u64> {
        cache.gather_casters(scene);
        let light = Light {
            kind: LightKind::Point,
            position: Vec3::ZERO,
            ..Light::default()
        };
        // Fixed bounds, so that moving an object changes no view.
        let bounds = Bounds {
            min: Vec3::splat(-4.0),
            max: Vec3::splat(4.0),
        };
        light_views(&light, &bounds)
            .iter()
            .map(|v| cache.layer(v, 512, ShadowCull::Back).1)
            .collect()
    }

    #[test]
    fn moving_a_caster_changes_the_keys_of_the_faces_it_leaves_and_enters_only() {
        let mut cache = LayerCache::new();
        let mut scene = scene();
        let before = keys(&mut cache, &scene);
        assert_eq!(before, keys(&mut cache, &scene), "same scene, same keys");
        // The first cube goes from the +X face to the −Y face; the one at +Z stays.
        scene.objects[0].transform.translation = Vec3::new(0.0, -2.0, 0.0);
        let after = keys(&mut cache, &scene);
        let changed: Vec<usize> = (0..6).filter(|&f| before[f] != after[f]).collect();
        assert_eq!(changed, [0, 3], "+X and −Y");
    }

    #[test]
    fn a_layer_is_held_once_marked_drawn_until_forgotten() {
        let cache = LayerCache::new();
        assert!(!cache.holds(3, 42));
        cache.mark_drawn(3, 42);
        assert!(cache.holds(3, 42) && !cache.holds(3, 43) && !cache.holds(2, 42));
        assert_eq!(cache.passes_drawn(), 1);
        cache.forget();
        assert!(!cache.holds(3, 42));
        assert!(!cache.holds(MAX_SHADOW_LAYERS as u32, 42), "no such layer");
    }
}
