//! GPU shadow maps: the depth of the casting objects seen from each casting light (one layer
//! for a directional or spot light, six for a point light), drawn before the scene pass into
//! one texture array, and the group 2 bind group through which the lit pass compares with it
//! (shaders/shadow.wgsl). A layer is drawn only when what it would hold changes, with only the
//! casters that meet its frustum: a still scene draws no depth pass.
//!
//! - [`storage`]: the map array, its views and the group 2 bind group;
//! - [`bounds`]: each layer's tile depth bounds, the PCF early-out's, computed when it is drawn;
//! - [`depth_pass`]: the depth pipelines, one per cull mode, built when first needed;
//! - [`cache`]: each layer's key, and which layers hold what the frame needs;
//! - [`culling`]: the casters that meet a layer's frustum;
//! - [`uniforms`]: the structs the lit and depth shaders read.
//!
//! A [`Feature`]: its depth passes run in [`Stage::Pre`], once per prepared frame (a frame
//! that draws none says so to the span recorder: "shadow" skipped, not a pass of no cost); its
//! group ([`SceneGroup::Shadows`]) is read by the lit models in the scene pass.
//!
//! Nothing is created in a steady frame: the maps are made again only when the resolution or
//! the layer count changes (in prepare), a depth pipeline the first time its cull mode is used;
//! bias and kernel are uniforms.

mod bounds;
mod cache;
mod culling;
mod depth_pass;
mod storage;
mod uniforms;

pub use culling::CasterSet;
pub use uniforms::{LayerUniforms, MAX_SHADOW_LAYERS, ShadowLightUniform, ShadowUniforms};

use super::core::Creator;
use super::core::bind_groups::{SceneGroup, SceneLayouts};
use super::core::stage::Stage;
use super::frame::{Feature, FeaturePass, Objects, Prepare, SceneGeometry, View, draw_mesh};
use super::shaders::{Module, ShaderSource};
use super::timing::SpanRecorder;
use crate::render::error::RenderError;
use crate::scene::{Bounds, Light, LightView, Scene, ShadowCull, ShadowTechnique, light_views};
use bounds::BoundsPipeline;
use cache::LayerCache;
use depth_pass::DepthPipelines;
use storage::MapStorage;

/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
const LAYER_SLOT_SIZE: u64 = 256;

/// One casting light's layers in this frame's maps.
#[derive(Clone, Debug, PartialEq)]
pub struct ShadowLightLayers {
    /// Its index in `scene.lights`.
    pub light: usize,
    /// Its index among the active lights (`Light::active`, the order of the frame uniforms).
    pub active_index: usize,
    /// Its first layer in the array; a point light's six faces follow in `CUBE_FACES` order.
    pub first_layer: u32,
    /// The views its layers were drawn with, one per layer.
    pub views: Vec<LightView>,
}

/// This frame's shadow maps, for the shadow-map panel and the tests.
pub struct ShadowMapView<'a> {
    /// The Depth32Float 2D array (`TEXTURE_BINDING | COPY_SRC`); linear depth in 0..1.
    pub texture: &'a wgpu::Texture,
    /// The whole array as a `D2Array` view.
    pub array_view: &'a wgpu::TextureView,
    /// A `D2` view of each layer.
    pub layer_views: &'a [wgpu::TextureView],
    /// Side of each layer in texels.
    pub resolution: u32,
    /// The casting lights, in active-light order.
    pub lights: &'a [ShadowLightLayers],
}

impl ShadowMapView<'_> {
    /// The layers of `scene.lights[light]`, if it cast shadows this frame.
    pub fn layers_of(&self, light: usize) -> Option<&ShadowLightLayers> {
        self.lights.iter().find(|l| l.light == light)
    }
}

/// Why a frame draws no depth pass, as the frame-time plot says it.
const SKIPPED: &str = "nothing moved";

/// One depth pass of the prepared frame: a layer whose contents change, and the casters drawn
/// into it (those whose box meets its frustum).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowDepthPass {
    /// Its light's index in `scene.lights`.
    pub light: usize,
    /// Its layer in the map array.
    pub layer: u32,
    /// Which of its light's views: 0, or a point light's face in `CUBE_FACES` order.
    pub view: usize,
    /// The objects it draws, by index in `scene.objects`.
    pub casters: CasterSet,
    /// Its layer uniforms' offset in the layer buffer.
    offset: u32,
    /// What the layer holds once it is drawn ([`cache`]).
    key: u64,
}

pub(crate) struct Shadows {
    layout: wgpu::BindGroupLayout,
    uniform_buffer: wgpu::Buffer,
    layer_buffer: wgpu::Buffer,
    layer_bind_group: wgpu::BindGroup,
    sampler: storage::ComparisonSamplers,
    /// 1×1, one layer: what group 2 binds while shadows are off.
    dummy: MapStorage,
    maps: Option<MapStorage>,
    depth: DepthPipelines,
    bounds: BoundsPipeline,
    uniforms: Box<ShadowUniforms>,
    /// Reused every frame.
    layer_bytes: Vec<u8>,
    lights: Vec<ShadowLightLayers>,
    /// The layers this frame draws (those whose key changed).
    passes: Vec<ShadowDepthPass>,
    cache: LayerCache,
    cull: ShadowCull,
    active: bool,
}

impl Shadows {
    pub fn new(creator: &mut Creator<'_>, layouts: &SceneLayouts) -> Self {
        let uniform_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("Shadows::uniforms"),
            size: std::mem::size_of::<ShadowUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let layer_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("Shadows::layer_uniforms"),
            size: LAYER_SLOT_SIZE * MAX_SHADOW_LAYERS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let depth = DepthPipelines::new(creator, &layouts.frame, &layouts.object);
        let layer_bind_group = creator.bind_group(&wgpu::BindGroupDescriptor {
            label: Some("Shadows::layer_bind_group"),
            layout: &depth.layer_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &layer_buffer,
                    offset: 0,
                    size: wgpu::BufferSize::new(std::mem::size_of::<LayerUniforms>() as u64),
                }),
            }],
        });
        let sampler = storage::comparison_sampler(creator);
        let layout = storage::bind_group_layout(creator);
        let bounds = BoundsPipeline::new(creator);
        // A 1×1 map always fits the device.
        #[allow(clippy::expect_used)]
        let dummy = MapStorage::new(creator, &layout, &uniform_buffer, &sampler, &bounds, 1, 1)
            .expect("a 1×1 map fits every device");
        Self {
            layout,
            uniform_buffer,
            layer_buffer,
            layer_bind_group,
            sampler,
            dummy,
            maps: None,
            depth,
            bounds,
            uniforms: Box::new(ShadowUniforms::off()),
            layer_bytes: Vec::with_capacity(LAYER_SLOT_SIZE as usize * MAX_SHADOW_LAYERS),
            lights: Vec::new(),
            passes: Vec::with_capacity(MAX_SHADOW_LAYERS),
            cache: LayerCache::new(),
            cull: ShadowCull::default(),
            active: false,
        }
    }

    /// Writes this frame's shadow uniforms and, with shadow maps on, the views of every
    /// casting light; makes the maps and the depth pipeline if the settings first need them.
    /// An error (a resolution beyond the device) leaves shadows off for the frame.
    fn prepare_shadows(
        &mut self,
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        scene: &Scene,
    ) -> Result<(), RenderError> {
        self.lights.clear();
        self.passes.clear();
        self.active = false;
        *self.uniforms = ShadowUniforms::off();
        let result = match (scene.settings.shadows.technique, Bounds::of_scene(scene)) {
            (ShadowTechnique::Map, Some(bounds)) => {
                self.prepare_maps(creator, queue, scene, &bounds)
            }
            _ => Ok(()),
        };
        if result.is_err() {
            self.lights.clear();
            self.passes.clear();
            self.active = false;
            *self.uniforms = ShadowUniforms::off();
        }
        queue.write_buffer(&self.uniform_buffer, 0, bytemuck::bytes_of(&*self.uniforms));
        result
    }

    fn prepare_maps(
        &mut self,
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        scene: &Scene,
        bounds: &Bounds,
    ) -> Result<(), RenderError> {
        let settings = &scene.settings.shadows;
        let mut next_layer = 0u32;
        for (active_index, (light_index, light)) in Light::active_indexed(&scene.lights).enumerate()
        {
            if !light.casts_shadows {
                continue;
            }
            let views = light_views(light, bounds);
            let Some(first) = views.first() else {
                continue;
            };
            self.uniforms.lights[active_index] = ShadowLightUniform {
                eye_far: first.eye.extend(first.far),
                first_layer: next_layer,
                casts: 1,
                projection: first.projection.id(),
                _pad: 0,
            };
            for (k, view) in views.iter().enumerate() {
                self.uniforms.layers[next_layer as usize + k] = view.view_projection;
            }
            self.lights.push(ShadowLightLayers {
                light: light_index,
                active_index,
                first_layer: next_layer,
                views,
            });
            next_layer += self.lights.last().map_or(0, |l| l.views.len() as u32);
        }
        self.ensure_maps(creator, settings.resolution, next_layer.max(1))?;
        self.depth.ensure(creator, settings.cull);
        self.bounds.ensure(creator);
        self.cull = settings.cull;

        // Every layer's uniforms are written (a few kilobytes), each at its layer's slot; only
        // the layers whose key changed are drawn.
        self.cache.gather_casters(scene);
        self.layer_bytes.clear();
        for light in &self.lights {
            for (k, view) in light.views.iter().enumerate() {
                let layer = light.first_layer + k as u32;
                self.layer_bytes
                    .extend_from_slice(bytemuck::bytes_of(&LayerUniforms::from(view)));
                self.layer_bytes
                    .resize((layer as usize + 1) * LAYER_SLOT_SIZE as usize, 0);
                let (casters, key) = self.cache.layer(view, settings.resolution, settings.cull);
                if !self.cache.holds(layer, key) {
                    self.passes.push(ShadowDepthPass {
                        light: light.light,
                        layer,
                        view: k,
                        casters,
                        offset: (u64::from(layer) * LAYER_SLOT_SIZE) as u32,
                        key,
                    });
                }
            }
        }
        if !self.passes.is_empty() {
            queue.write_buffer(&self.layer_buffer, 0, &self.layer_bytes);
        }
        self.uniforms.constant_bias = settings.constant_bias;
        self.uniforms.slope_bias = settings.slope_bias;
        self.uniforms.kernel = settings.kernel.id();
        self.uniforms.enabled = 1;
        self.uniforms.texel_size = 1.0 / settings.resolution as f32;
        self.uniforms.early_out = u32::from(self.bounds.computes());
        self.active = true;
        Ok(())
    }

    /// Makes the map array again only if its resolution or layer count changes.
    fn ensure_maps(
        &mut self,
        creator: &mut Creator<'_>,
        resolution: u32,
        layers: u32,
    ) -> Result<(), RenderError> {
        if self
            .maps
            .as_ref()
            .is_some_and(|m| m.resolution == resolution && m.layers == layers)
        {
            return Ok(());
        }
        // The old array goes first, so the two never hold memory together.
        self.maps = None;
        // The new array holds nothing yet: every layer is drawn.
        self.cache.forget();
        let maps = MapStorage::new(
            creator,
            &self.layout,
            &self.uniform_buffer,
            &self.sampler,
            &self.bounds,
            resolution,
            layers,
        )?;
        self.maps = Some(maps);
        Ok(())
    }

    /// The scene pass's group: the maps while they are on, else the 1×1 dummy.
    fn bind_group(&self) -> &wgpu::BindGroup {
        match (&self.maps, self.active) {
            (Some(maps), true) => &maps.bind_group,
            _ => &self.dummy.bind_group,
        }
    }

    /// This frame's depth passes: the layers whose contents change (none with shadows off).
    pub fn depth_passes(&self) -> &[ShadowDepthPass] {
        if self.active { &self.passes } else { &[] }
    }

    /// Depth passes recorded since start-up.
    pub fn passes_drawn(&self) -> u64 {
        self.cache.passes_drawn()
    }

    /// Every layer drawn again by the next frame, whether or not anything changed.
    pub fn redraw_all(&self) {
        self.cache.forget();
    }

    /// Begins `pass`'s depth pass, cleared to the far plane, with its pipeline and groups 0 and
    /// 2 set; the caller sets group 1 and draws the casting objects.
    fn begin_pass<'e, 's: 'e>(
        &'e self,
        encoder: &'e mut wgpu::CommandEncoder,
        pass: &ShadowDepthPass,
        geometry: &SceneGeometry,
        spans: &mut SpanRecorder<'s>,
    ) -> Option<wgpu::RenderPass<'e>> {
        let maps = self.maps.as_ref()?;
        let view = maps.layer_views.get(pass.layer as usize)?;
        let pipeline = self.depth.get(self.cull)?;
        // Asked for only once the pass will run: a pair taken must be written.
        let timestamp_writes = spans.pass("shadow");
        let mut render_pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("Renderer::shadow_pass"),
            color_attachments: &[],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        render_pass.set_pipeline(pipeline);
        geometry.bind_frame(&mut render_pass);
        render_pass.set_bind_group(2, &self.layer_bind_group, &[pass.offset]);
        Some(render_pass)
    }

    /// Records the frame's depth passes: each changed layer, cleared, with the casters that
    /// meet its frustum, timed as the span `shadow`; with the maps on and no layer to draw,
    /// the span is recorded as skipped.
    fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) {
        if self.active && self.passes.is_empty() {
            spans.skip("shadow", SKIPPED);
        }
        for pass in self.depth_passes() {
            let Some(mut render_pass) = self.begin_pass(encoder, pass, view.geometry, spans) else {
                continue;
            };
            let casters = view.geometry.draws(Objects::Casters);
            for (draw, mesh) in casters.filter(|(d, _)| pass.casters.contains(d.slot())) {
                view.geometry.bind_object(&mut render_pass, draw);
                draw_mesh(&mut render_pass, draw, mesh);
            }
            drop(render_pass);
            self.cache.mark_drawn(pass.layer, pass.key);
        }
        // The early-out's bounds of every layer drawn above, read by this frame's scene pass.
        // Untimed: a compute pass has no render-pass timestamps, and the shadow span counts
        // depth passes; its cost shows in the frame's wall and CPU time.
        if let Some(maps) = self.maps.as_ref().filter(|_| self.active)
            && let Some(group) = &maps.bounds_group
        {
            let layers = self.depth_passes().iter().map(|p| p.layer);
            self.bounds.encode(encoder, group, maps.resolution, layers);
        }
    }

    /// The maps as this frame reads them (each layer drawn by this frame or an earlier one with
    /// the same key) and the views of each casting light; `None` with shadows off.
    pub fn map_view(&self) -> Option<ShadowMapView<'_>> {
        let maps = self.maps.as_ref().filter(|_| self.active)?;
        Some(ShadowMapView {
            texture: &maps.texture,
            array_view: &maps.array_view,
            layer_views: &maps.layer_views,
            resolution: maps.resolution,
            lights: &self.lights,
        })
    }

    /// Depth pipelines built so far.
    pub fn depth_pipeline_count(&self) -> usize {
        self.depth.count()
    }
}

const PASSES: &[FeaturePass] = &[FeaturePass {
    name: "shadow",
    stage: Stage::Pre,
}];

impl Feature for Shadows {
    fn name(&self) -> &'static str {
        "shadow maps"
    }

    fn passes(&self) -> &'static [FeaturePass] {
        PASSES
    }

    fn modules(&self) -> &'static [Module] {
        &[Module::ShadowDepth, Module::ShadowBounds]
    }

    fn scene_layout(&self) -> Option<(SceneGroup, &wgpu::BindGroupLayout)> {
        Some((SceneGroup::Shadows, &self.layout))
    }

    fn neutral_group(&self) -> Option<wgpu::BindGroup> {
        Some(self.dummy.bind_group.clone())
    }

    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError> {
        self.prepare_shadows(&mut frame.creator, frame.queue, frame.scene)
    }

    fn scene_group(&self, _size: [u32; 2]) -> Option<&wgpu::BindGroup> {
        Some(self.bind_group())
    }

    /// The maps, for every view alike: the first view of a frame draws them.
    fn record_pre(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) -> bool {
        self.encode(encoder, view, spans);
        true
    }

    fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        module: Module,
        source: &ShaderSource,
    ) -> Result<(), String> {
        if module == Module::ShadowBounds {
            self.bounds.rebuild(creator, source);
        } else {
            self.depth.rebuild(creator, source);
        }
        // Drawn by the old shader: drawn again with the new one.
        self.cache.forget();
        Ok(())
    }
}
