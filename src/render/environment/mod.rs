//! An environment prepared on the GPU for image-based lighting (issue 24): from an
//! [`EnvironmentImage`] (equirect, linear RGB),
//!
//! - the **irradiance cube**, convolved over the image's texels (cosine- and solid-angle-
//!   weighted; each block of texels stands in by its first moment, exact wherever the block is
//!   wholly above or below a normal's horizon), holding E (π under a uniform radiance of 1);
//! - the **prefiltered specular cube** for GGX, one α per mip (α = (mip / (mips − 1))²), importance
//!   sampled with PDF-based source-mip selection from a **source cube** with a full mip chain;
//! - the **lobe cube** for Phong and Blinn-Phong: mip m the environment's normalised cos^n
//!   average around each direction at n = [`lobe_exponent`]`(m)` (2048 / 4^m), summed over the
//!   equirect's texels within the lobe's reach (n ≥ 512) or over the irradiance's blocks of
//!   texels, each weighed at its radiance centroid (n ≤ 128);
//! - the **split-sum DFG table** (Karis 2013): (A, B) over (N·V, α), made once per
//!   [`EnvironmentMaps`], as it depends on no image.
//!
//! Render passes with fragment shaders only (WebGL2 has no compute): each pass draws a strip of
//! six faces, copied into the cube's layers. Intensity and rotation are not baked in: apply them
//! where the maps are read (scale, and turn the lookup direction by −rotation about +Y).
//!
//! - [`settings`]: what the maps are made at, their sizes and memory ([`MapSizes::needs`]);
//! - `uniforms`: each draw's parameters, written once per size;
//! - `pipelines`: the pipelines, layouts and sampler, made once;
//! - `textures`: the textures and bind groups of one size, made when it is first prepared;
//! - [`slices`]: the passes as steps over rows, cut into frames of a budget of samples;
//! - `record`: a slice's pass and copy, timed under [`ENVIRONMENT_SPAN`];
//! - [`readback`]: a face and mip read back as f32.

mod error;
mod pipelines;
pub mod readback;
mod record;
pub mod settings;
pub mod slices;
mod textures;
mod uniforms;

use std::hash::{Hash, Hasher};

pub use error::EnvironmentMapError;
pub use pipelines::{CUBE_FORMAT, DFG_FORMAT};
pub use settings::{
    DFG_TABLE_SAMPLES, DFG_TABLE_SIZE, EnvironmentMapSettings, LOBE_FIRST_BLOCKS, LOBE_MIPS,
    LOBE_SIZE, MapSizes, exponent_lobe_mip, lobe_exponent,
};

use pipelines::Pipelines;
use slices::{Cursor, Slice, SlicePlan};
use textures::SizedMaps;
use uniforms::{EnvPassUniforms, SLOT, UNIFORM_SIZE};

use crate::render::core::{Creator, ResourceCounts};
use crate::render::memory_budget::GpuMemoryBudget;
use crate::render::timing::SpanRecorder;
use crate::scene::EnvironmentImage;

/// The span the preparation's passes are timed under.
pub const ENVIRONMENT_SPAN: &str = "environment";

/// The (weighted) samples a frame of the window records of a preparation ([`slices`]): at
/// 512×256 on llvmpipe about 50–100 ms of GPU time a frame (docs/performance.md).
pub const WINDOW_SLICE_SAMPLES: u64 = 3_200_000;

/// What identifies a prepared environment: its size, its texels' hash and the settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Key {
    width: u32,
    height: u32,
    texels: u64,
    settings: EnvironmentMapSettings,
}

impl Key {
    fn of(image: &EnvironmentImage, settings: &EnvironmentMapSettings) -> Self {
        let mut hasher = std::collections::hash_map::DefaultHasher::new();
        bytemuck::cast_slice::<glam::Vec3, u8>(&image.texels).hash(&mut hasher);
        Self {
            width: image.width,
            height: image.height,
            texels: hasher.finish(),
            settings: *settings,
        }
    }
}

/// The DFG table's texture and what draws it, made in [`EnvironmentMaps::new`].
struct DfgTexture {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    group: wgpu::BindGroup,
    _uniforms: wgpu::Buffer,
}

/// How far a preparation in slices has come.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PreparationProgress {
    /// Samples recorded so far (with the last prepared frame's), of `total`.
    pub done: u64,
    pub total: u64,
    /// Frames still to record after that one, at the budget it is prepared at.
    pub frames_left: usize,
}

impl PreparationProgress {
    /// Whole per cent done, 0..=99 while preparing.
    pub fn percent(&self) -> u32 {
        ((self.done as f64 / self.total.max(1) as f64) * 100.0).floor() as u32
    }
}

/// A preparation under way: its slices, how far they are recorded, and where the frame
/// prepared last (not yet known to be recorded) would leave it.
struct Preparation {
    plan: SlicePlan,
    at: Cursor,
    taken: Option<Cursor>,
}

/// The maps the scene pass reads, while an environment is prepared.
pub struct EnvironmentMapViews<'a> {
    /// Cube, one mip: E(n), irradiance (not divided by π).
    pub irradiance: &'a wgpu::TextureView,
    /// Cube, [`MapSizes::specular_mips`] mips: mip m prefiltered at α = [`MapSizes::mip_alpha`].
    pub prefiltered: &'a wgpu::TextureView,
    /// Cube, [`LOBE_MIPS`] mips from [`LOBE_SIZE`]²: mip m the normalised cos^n average
    /// around R at n = [`lobe_exponent`]`(m)` (1 under a uniform radiance of 1).
    pub lobe: &'a wgpu::TextureView,
    /// 2D, [`DFG_TABLE_SIZE`]²: (A, B) at N·V along x, α down y, at texel centres.
    pub dfg: &'a wgpu::TextureView,
    /// Cube, [`MapSizes::source_mips`] mips: the image itself resampled (mip 0), then
    /// box-filtered: the background at no blur.
    pub source: &'a wgpu::TextureView,
    /// Trilinear, clamped.
    pub sampler: &'a wgpu::Sampler,
    pub sizes: MapSizes,
}

/// The textures themselves (to read back): the cubes have 6 layers.
pub struct EnvironmentMapTextures<'a> {
    pub irradiance: &'a wgpu::Texture,
    pub source: &'a wgpu::Texture,
    pub prefiltered: &'a wgpu::Texture,
    pub lobe: &'a wgpu::Texture,
    pub dfg: &'a wgpu::Texture,
}

/// An environment's maps on the GPU. Its pipelines are made once, its textures once per image
/// size and settings; [`EnvironmentMaps::prepare`] makes nothing for an environment already
/// prepared, and the passes are recorded only after an environment or its settings change.
pub struct EnvironmentMaps {
    device: wgpu::Device,
    queue: wgpu::Queue,
    pipelines: Pipelines,
    dfg: DfgTexture,
    /// The DFG table is drawn (it is the first step of the first preparation).
    dfg_done: bool,
    sized: Option<SizedMaps>,
    key: Option<Key>,
    /// What is left to record of the key's maps: none once they are whole.
    preparation: Option<Preparation>,
    counts: ResourceCounts,
}

impl EnvironmentMaps {
    /// The pipelines and the DFG table's texture (drawn with the first preparation).
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Result<Self, EnvironmentMapError> {
        let mut counts = ResourceCounts::default();
        let (pipelines, dfg) =
            crate::render::gpu_errors::catch(device, "the environment's pipelines", || {
                let mut creator = Creator::new(device, &mut counts);
                let pipelines = Pipelines::new(&mut creator);
                let dfg = dfg_texture(&mut creator, queue, &pipelines);
                (pipelines, dfg)
            })
            .map_err(EnvironmentMapError::Create)?;
        Ok(Self {
            device: device.clone(),
            queue: queue.clone(),
            pipelines,
            dfg,
            dfg_done: false,
            sized: None,
            key: None,
            preparation: None,
            counts,
        })
    }

    /// Makes ready to record `image`'s maps at `settings`: checks the sizes against the device
    /// and `budget`, makes the textures of a new size, uploads the image. Nothing (no object,
    /// no upload) for the environment and settings already prepared. `Ok(true)` when passes
    /// wait to be recorded ([`EnvironmentMaps::prepare_now`] records them all; a frame records
    /// them in slices, [`EnvironmentMaps::take_frame`]), from the first: a preparation under way
    /// for another environment starts again. It hashes the
    /// texels to tell an environment already prepared (about a millisecond for 512×256 in
    /// release, 2 MB): call it when the scene's environment may have changed, not per frame.
    pub fn prepare(
        &mut self,
        image: &EnvironmentImage,
        settings: &EnvironmentMapSettings,
        budget: &GpuMemoryBudget,
    ) -> Result<bool, EnvironmentMapError> {
        let key = Key::of(image, settings);
        if self.key == Some(key) {
            return Ok(self.pending());
        }
        // Whatever was under way was another environment's.
        self.preparation = None;
        let max = self.device.limits().max_texture_dimension_2d;
        if image.width > max {
            return Err(EnvironmentMapError::TooWide {
                width: image.width,
                height: image.height,
                max,
                half: max / 2,
            });
        }
        let sizes = MapSizes::of(image.width, image.height, settings).fitted(max);
        budget.check(&sizes.needs())?;
        if self.sized.as_ref().map(|s| s.sizes) != Some(sizes) {
            // The old size's textures go first: the two are never held together. Without
            // them nothing is prepared, whatever happens next.
            self.sized = None;
            self.key = None;
            let (queue, pipelines) = (&self.queue, &self.pipelines);
            let mut creator = Creator::new(&self.device, &mut self.counts);
            let sized = crate::render::gpu_errors::catch(
                creator.device,
                "the environment's textures",
                || SizedMaps::new(&mut creator, queue, pipelines, sizes),
            )
            .map_err(EnvironmentMapError::Create)?;
            self.sized = Some(sized);
        }
        if let Some(sized) = &self.sized {
            sized.upload(&self.queue, image);
        }
        self.key = Some(key);
        if let Some(sized) = &self.sized {
            self.preparation = Some(Preparation {
                plan: SlicePlan::new(&sized.sizes, !self.dfg_done),
                at: Cursor::default(),
                taken: None,
            });
        }
        Ok(true)
    }

    /// Whether passes wait to be recorded.
    pub fn pending(&self) -> bool {
        self.preparation.is_some()
    }

    /// The next frame's slices at `budget` samples (`None`: all that is left), handed out:
    /// [`EnvironmentMaps::commit_taken`] once that frame's pre-pass was recorded, or
    /// [`EnvironmentMaps::return_taken`] where it never was. Empty with nothing to prepare.
    pub(crate) fn take_frame(&mut self, budget: Option<u64>) -> Vec<Slice> {
        let Some(p) = self.preparation.as_mut() else {
            return Vec::new();
        };
        let (slices, end) = p.plan.frame(p.at, budget);
        p.taken = Some(end);
        slices
    }

    /// The frame that took slices recorded them: the preparation moves on (and is over when
    /// they were its last).
    pub(crate) fn commit_taken(&mut self) {
        let Some(p) = self.preparation.as_mut() else {
            return;
        };
        if let Some(end) = p.taken.take() {
            p.at = end;
        }
        self.dfg_done |= p.plan.dfg_done(p.at);
        if p.plan.is_done(p.at) {
            self.preparation = None;
        }
    }

    /// The frame that took slices never recorded them: the next one takes them again.
    pub(crate) fn return_taken(&mut self) {
        if let Some(p) = self.preparation.as_mut() {
            p.taken = None;
        }
    }

    /// Whether the maps are whole once the slices taken are recorded: what the scene pass of
    /// the frame that took them may read.
    pub(crate) fn whole_after_taken(&self) -> bool {
        self.sized.is_some()
            && self
                .preparation
                .as_ref()
                .is_none_or(|p| p.taken.is_some_and(|end| p.plan.is_done(end)))
    }

    /// How far the preparation under way is, counting the slices the last prepared frame
    /// took, at `budget` samples a frame; `None` when the maps are whole or nothing is
    /// prepared.
    pub fn progress(&self, budget: Option<u64>) -> Option<PreparationProgress> {
        let p = self.preparation.as_ref()?;
        let at = p.taken.unwrap_or(p.at);
        Some(PreparationProgress {
            done: p.plan.done(at),
            total: p.plan.total(),
            frames_left: p.plan.frames_left(at, budget),
        })
    }

    /// The most samples one row of the preparation under way takes: a frame records at least
    /// one row, so a budget below this is this.
    pub fn largest_row(&self) -> Option<u64> {
        Some(self.preparation.as_ref()?.plan.largest_row())
    }

    /// Records `slices` (taken by [`EnvironmentMaps::take_frame`]), each pass timed under
    /// [`ENVIRONMENT_SPAN`]; whether there were any.
    pub(crate) fn record_slices(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        spans: &mut SpanRecorder<'_>,
        slices: &[Slice],
    ) -> bool {
        let targets = record::Targets {
            pipelines: &self.pipelines,
            dfg: (&self.dfg.view, &self.dfg.group),
            maps: self.sized.as_ref(),
        };
        for slice in slices {
            record::record_slice(encoder, spans, &targets, slice);
        }
        if slices.is_empty() {
            spans.skip(ENVIRONMENT_SPAN, "environment unchanged");
        }
        !slices.is_empty()
    }

    /// [`EnvironmentMaps::prepare`], then records and submits what waits, all of it, in an
    /// encoder of its own (outside a frame: tests, the bench, a first preparation). Whether
    /// it submitted.
    pub fn prepare_now(
        &mut self,
        image: &EnvironmentImage,
        settings: &EnvironmentMapSettings,
        budget: &GpuMemoryBudget,
    ) -> Result<bool, EnvironmentMapError> {
        if !self.prepare(image, settings, budget)? {
            return Ok(false);
        }
        Ok(self.record_frame_now(None)?.is_some())
    }

    /// Records and submits the next frame's slices at `budget` samples (`None`: all that is
    /// left) in an encoder of its own, as a frame of the window would: the samples recorded,
    /// `None` when nothing waits. For tests of the slicing and the bench.
    pub fn record_frame_now(
        &mut self,
        budget: Option<u64>,
    ) -> Result<Option<u64>, EnvironmentMapError> {
        if !self.pending() {
            return Ok(None);
        }
        let device = self.device.clone();
        let slices = self.take_frame(budget);
        crate::render::gpu_errors::catch(&device, "the environment's maps", || {
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("EnvironmentMaps::encoder"),
            });
            self.record_slices(&mut encoder, &mut SpanRecorder::off(), &slices);
            self.queue.submit([encoder.finish()]);
        })
        .map_err(EnvironmentMapError::Create)?;
        self.commit_taken();
        Ok(Some(slices.iter().map(|s| s.cost).sum()))
    }

    /// The frames the preparation under way still takes at `budget` samples a frame.
    pub fn frames_left(&self, budget: Option<u64>) -> usize {
        self.preparation
            .as_ref()
            .map_or(0, |p| p.plan.frames_left(p.at, budget))
    }

    /// The maps, once an environment is prepared (and recorded).
    pub fn views(&self) -> Option<EnvironmentMapViews<'_>> {
        let sized = self.sized.as_ref()?;
        Some(EnvironmentMapViews {
            irradiance: &sized.irradiance_view,
            prefiltered: &sized.prefiltered_view,
            lobe: &sized.lobe_view,
            dfg: &self.dfg.view,
            source: &sized.source_view,
            sampler: &self.pipelines.sampler,
            sizes: sized.sizes,
        })
    }

    /// The textures, to read back.
    pub fn textures(&self) -> Option<EnvironmentMapTextures<'_>> {
        let sized = self.sized.as_ref()?;
        Some(EnvironmentMapTextures {
            irradiance: &sized.irradiance,
            source: &sized.source,
            prefiltered: &sized.prefiltered,
            lobe: &sized.lobe,
            dfg: &self.dfg.texture,
        })
    }

    /// The sizes of the environment prepared.
    pub fn sizes(&self) -> Option<MapSizes> {
        self.sized.as_ref().map(|s| s.sizes)
    }

    /// Every GPU object made so far (all through the counting creator).
    pub fn resource_counts(&self) -> ResourceCounts {
        self.counts
    }
}

fn dfg_texture(
    creator: &mut Creator<'_>,
    queue: &wgpu::Queue,
    pipelines: &Pipelines,
) -> DfgTexture {
    let texture = creator.texture(&wgpu::TextureDescriptor {
        label: Some("EnvironmentMaps::dfg"),
        size: wgpu::Extent3d {
            width: DFG_TABLE_SIZE,
            height: DFG_TABLE_SIZE,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: DFG_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT
            | wgpu::TextureUsages::TEXTURE_BINDING
            | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor {
        label: Some("EnvironmentMaps::dfg_view"),
        ..Default::default()
    });
    let uniforms = creator.buffer(&wgpu::BufferDescriptor {
        label: Some("EnvironmentMaps::dfg_uniforms"),
        size: SLOT,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let table = EnvPassUniforms {
        face_size: DFG_TABLE_SIZE,
        samples: DFG_TABLE_SAMPLES,
        ..Default::default()
    };
    queue.write_buffer(&uniforms, 0, bytemuck::bytes_of(&table));
    let group = creator.bind_group(&wgpu::BindGroupDescriptor {
        label: Some("EnvironmentMaps::dfg_group"),
        layout: &pipelines.uniform_layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                buffer: &uniforms,
                offset: 0,
                size: wgpu::BufferSize::new(UNIFORM_SIZE),
            }),
        }],
    });
    DfgTexture {
        texture,
        view,
        group,
        _uniforms: uniforms,
    }
}
