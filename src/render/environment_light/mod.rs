//! Light from the world (issue 24): the scene's environment lights every lit model and can be
//! its background. One feature:
//!
//! - `source`: the image the scene's [`EnvironmentSource`] names, read once per source;
//! - [`EnvironmentMaps`] (render/environment/): its irradiance cube, prefiltered chains and
//!   DFG table, made on the GPU in a pre-pass (span `environment`) only when the environment
//!   or its settings change;
//! - the lit models read the maps through group 0 (bindings 1–5, `environment_light.wgsl`): the
//!   renderer binds [`EnvironmentLight::binding`] into its frame group when
//!   [`EnvironmentLight::generation`] moves, and writes [`EnvironmentLight::uniform`] each frame;
//! - `sky`: the background, drawn in the scene pass where no object is.

mod sky;
mod source;

use std::sync::Arc;

use crate::render::core::Creator;
use crate::render::core::bind_groups::EnvironmentBinding;
use crate::render::core::scene_target::SceneFormat;
use crate::render::core::stage::Stage;
use crate::render::environment::slices::Slice;
use crate::render::environment::{
    ENVIRONMENT_SPAN, EnvironmentMapSettings, EnvironmentMaps, LOBE_MIPS, PreparationProgress,
    lobe_exponent,
};

use crate::render::error::RenderError;
use crate::render::frame::{Feature, FeaturePass, Prepare, View};
use crate::render::memory_budget::GpuMemoryBudget;
use crate::render::shaders::{Module, ShaderSource, embedded_source};
use crate::render::timing::SpanRecorder;
use crate::render::uniforms::EnvironmentUniform;
use crate::scene::environment::{IrradianceMethod, SpecularMethod};
use crate::scene::{EnvironmentImage, EnvironmentSettings, EnvironmentSource, Scene};
use crate::shading::ibl::Sh9;
use crate::shading::ibl::sampled_lobe::source_texel_solid_angle;
use crate::shading::ibl::sh9::BAND_FACTORS;

pub use sky::SkyUniforms;
pub use source::SKY_HEIGHT;

const PASSES: &[FeaturePass] = &[
    FeaturePass {
        name: ENVIRONMENT_SPAN,
        stage: Stage::Pre,
    },
    FeaturePass {
        name: "sky",
        stage: Stage::Scene,
    },
];

/// What the maps were last prepared from: the image and the map settings.
#[derive(Clone, PartialEq)]
struct Prepared {
    source: EnvironmentSource,
    settings: EnvironmentMapSettings,
}

pub(crate) struct EnvironmentLight {
    /// Made when a scene first names an environment (its pipelines are the preparation's).
    maps: Option<EnvironmentMaps>,
    sources: source::SourceCache,
    prepared: Option<Prepared>,
    /// Moves whenever the maps' views change (made, or remade at another size, or gone).
    generation: u64,
    uniform: EnvironmentUniform,
    sky: sky::Sky,
    sky_source: ShaderSource,
    /// Whether the prepared frame shows the environment behind the scene.
    sky_on: bool,
    /// The map settings every environment is prepared at.
    map_settings: EnvironmentMapSettings,
    /// What the prepared frame's pre-pass records: taken from the maps in prepare.
    slices: Vec<Slice>,
    /// Samples a frame records of a preparation; `None`: all of it in the first frame.
    slice_budget: Option<u64>,
    /// Whether the maps are bound for the lit pass and the background: only once whole.
    bound: bool,
    /// The prepared image's SH9 coefficients times their bands' factors (for `irradiance: sh9`).
    sh: [glam::Vec4; 9],
}

impl EnvironmentLight {
    pub fn new(creator: &mut Creator<'_>, format: SceneFormat) -> Self {
        Self {
            maps: None,
            sources: source::SourceCache::default(),
            prepared: None,
            generation: 0,
            uniform: EnvironmentUniform::default(),
            sky: sky::Sky::new(creator, format),
            sky_source: embedded_source(Module::Sky),
            sky_on: false,
            map_settings: EnvironmentMapSettings::default(),
            slices: Vec::new(),
            slice_budget: None,
            bound: false,
            sh: [glam::Vec4::ZERO; 9],
        }
    }

    /// Whether the prepared frame is lit by the maps: an environment's maps are whole (by the
    /// time its scene pass runs). While they are prepared the frame is lit as with no
    /// environment (the neutral black maps bound, no background): never by half-written maps.
    fn lit(&self) -> bool {
        self.bound
    }

    /// Samples each frame records of a preparation (`None`, the default: all of it in the
    /// first frame, as the command line and the tests want).
    pub fn set_slice_budget(&mut self, budget: Option<u64>) {
        self.slice_budget = budget;
    }

    /// How far the scene's environment is prepared; `None` when it is whole or there is none.
    pub fn progress(&self) -> Option<PreparationProgress> {
        self.prepared.as_ref()?;
        if self.bound {
            return None;
        }
        self.maps.as_ref()?.progress(self.slice_budget)
    }

    /// Moves when [`EnvironmentLight::binding`] changes: the frame group is made again then.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The maps for group 0, or `None` where the neutral ones are bound.
    pub fn binding(&self) -> Option<EnvironmentBinding<'_>> {
        if !self.bound {
            return None;
        }
        let views = self.maps.as_ref()?.views()?;
        Some(EnvironmentBinding {
            irradiance: views.irradiance,
            prefiltered: views.prefiltered,
            dfg: views.dfg,
            lobe: views.lobe,
            source: views.source,
            sampler: views.sampler,
        })
    }

    /// The prepared frame's environment uniforms (off where no maps are bound).
    pub fn uniform(&self) -> &EnvironmentUniform {
        &self.uniform
    }

    /// The maps (for tests and the inspector's read-back), once an environment is prepared
    /// whole.
    pub fn maps(&self) -> Option<&EnvironmentMaps> {
        if !self.bound {
            return None;
        }
        self.maps.as_ref()
    }

    /// GPU objects made by the maps (counted apart by [`EnvironmentMaps`]).
    pub fn map_resource_counts(&self) -> crate::render::core::ResourceCounts {
        self.maps
            .as_ref()
            .map(EnvironmentMaps::resource_counts)
            .unwrap_or_default()
    }

    /// Pipelines made so far: the sky's (the maps' own are counted with their objects).
    pub fn pipeline_count(&self) -> usize {
        self.sky.pipeline_count()
    }

    fn turn_off(&mut self, creator: &mut Creator<'_>) {
        self.prepared = None;
        self.slices.clear();
        self.bind(creator, false, false);
    }

    /// Binds the maps (`whole`) or the neutral ones; `restarted`: the maps' textures are
    /// being rewritten (or remade), so bound ones are bound again.
    fn bind(&mut self, creator: &mut Creator<'_>, whole: bool, restarted: bool) {
        if whole == self.bound && !(restarted && self.bound) {
            return;
        }
        self.bound = whole;
        self.generation += 1;
        let views = self.maps.as_ref().filter(|_| whole).and_then(|m| m.views());
        self.sky.bind(creator, views.as_ref());
    }

    /// Prepares `image`'s maps if they are not what was last prepared; whether a preparation
    /// (re)started.
    fn ensure_maps(
        &mut self,
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        source: &EnvironmentSource,
        image: &Arc<EnvironmentImage>,
        budget: &GpuMemoryBudget,
    ) -> Result<bool, RenderError> {
        let wanted = Prepared {
            source: source.clone(),
            settings: self.map_settings,
        };
        if self.prepared.as_ref() == Some(&wanted) {
            return Ok(false);
        }
        if self.maps.is_none() {
            let maps = EnvironmentMaps::new(creator.device, queue)
                .map_err(|e| RenderError::Environment(e.to_string()))?;
            self.maps = Some(maps);
        }
        let Some(maps) = self.maps.as_mut() else {
            return Ok(false);
        };
        // Bound maps are about to be rewritten (or dropped for another size): unbound first.
        let restarted = maps
            .prepare(image, &self.map_settings, budget)
            .map_err(|e| RenderError::Environment(e.to_string()))?;
        // Unturned, as the maps: the shader turns the normal instead.
        let sh9 = Sh9::project(image, 0.0);
        for (k, (out, c)) in self.sh.iter_mut().zip(sh9.coefficients).enumerate() {
            *out = (c * BAND_FACTORS[k]).extend(0.0);
        }
        self.prepared = Some(wanted);
        Ok(restarted)
    }

    fn write_uniform(&mut self, settings: &EnvironmentSettings) {
        let Some(sizes) = self.maps.as_ref().and_then(EnvironmentMaps::sizes) else {
            self.uniform = EnvironmentUniform::default();
            return;
        };
        let (sin, cos) = settings.rotation_deg.to_radians().sin_cos();
        self.uniform = EnvironmentUniform {
            turn: glam::Vec4::new(
                cos,
                sin,
                settings.intensity,
                (sizes.specular_mips - 1) as f32,
            ),
            lobe: glam::Vec4::new(
                (LOBE_MIPS - 1) as f32,
                lobe_exponent(0).log2(),
                (sizes.source_mips - 1) as f32,
                source_texel_solid_angle(sizes.specular).log2(),
            ),
            on: u32::from(self.lit()),
            sh9: u32::from(settings.irradiance == IrradianceMethod::Sh9),
            sampled: u32::from(settings.specular == SpecularMethod::Sampled),
            _pad: 0,
            sh: self.sh,
        };
    }

    fn write_sky(&mut self, frame: &mut Prepare<'_>) {
        let scene: &Scene = frame.scene;
        let settings = &scene.settings.environment;
        self.sky_on = self.lit() && settings.shows_background();
        if !self.sky_on {
            return;
        }
        self.sky
            .ensure(&mut frame.creator, frame.plan.msaa, &self.sky_source);
        let sizes = self.maps.as_ref().and_then(EnvironmentMaps::sizes);
        // The blur is a perceptual roughness: α = blur².
        let blur = settings.background_blur.clamp(0.0, 1.0);
        let mip = sizes.map_or(0.0, |s| s.alpha_mip(blur * blur));
        let view_proj = scene.camera.view_projection(frame.plan.aspect());
        self.sky.write(
            frame.queue,
            &SkyUniforms {
                inverse_view_proj: view_proj.inverse(),
                camera_position: scene.camera.position.extend(1.0),
                turn: glam::Vec4::new(
                    self.uniform.turn.x,
                    self.uniform.turn.y,
                    settings.intensity,
                    mip,
                ),
                sharp: glam::Vec4::new(
                    f32::from(u8::from(settings.background_blur <= 0.0)),
                    0.0,
                    0.0,
                    0.0,
                ),
            },
        );
    }
}

impl Feature for EnvironmentLight {
    fn name(&self) -> &'static str {
        "the environment"
    }

    fn passes(&self) -> &'static [FeaturePass] {
        PASSES
    }

    fn modules(&self) -> &'static [Module] {
        &[Module::Sky]
    }

    fn prepare(&mut self, frame: &mut Prepare<'_>) -> Result<(), RenderError> {
        // What the last prepared frame took: recorded, or handed on to this one.
        if let Some(maps) = self.maps.as_mut() {
            if frame.last_pre_recorded {
                maps.commit_taken();
            } else {
                maps.return_taken();
            }
        }
        self.slices.clear();
        let settings = &frame.scene.settings.environment;
        let resolved = self.sources.resolve(&settings.source);
        let result = match resolved {
            None => {
                self.turn_off(&mut frame.creator);
                Ok(())
            }
            Some(Err(message)) => {
                self.turn_off(&mut frame.creator);
                Err(RenderError::Environment(message))
            }
            Some(Ok(image)) => {
                let source = settings.source.clone();
                match self.ensure_maps(
                    &mut frame.creator,
                    frame.queue,
                    &source,
                    &image,
                    frame.budget,
                ) {
                    Ok(restarted) => {
                        let budget = self.slice_budget;
                        if let Some(maps) = self.maps.as_mut() {
                            self.slices = maps.take_frame(budget);
                            let whole = maps.whole_after_taken();
                            self.bind(&mut frame.creator, whole, restarted);
                        }
                        Ok(())
                    }
                    Err(error) => {
                        self.turn_off(&mut frame.creator);
                        Err(error)
                    }
                }
            }
        };
        let settings = frame.scene.settings.environment.clone();
        self.write_uniform(&settings);
        self.write_sky(frame);
        result
    }

    fn record_pre(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        _view: &View<'_>,
        spans: &mut SpanRecorder<'_>,
    ) -> bool {
        // Without an environment there is no such pass to speak of (not even as skipped): the
        // frame-time plot and status bar then name only what the scene has.
        if let (Some(maps), Some(_)) = (&self.maps, &self.prepared) {
            maps.record_slices(encoder, spans, &self.slices);
        }
        true
    }

    fn draw_in_scene(&self, pass: &mut wgpu::RenderPass<'_>, view: &View<'_>) {
        if self.sky_on {
            self.sky.draw(pass, view.target.msaa);
        }
    }

    fn rebuild(
        &mut self,
        creator: &mut Creator<'_>,
        _module: Module,
        source: &ShaderSource,
    ) -> Result<(), String> {
        self.sky_source = source.clone();
        self.sky.rebuild(creator, source);
        Ok(())
    }
}
