//! Specialised pipelines: built for a draw's [`DrawConstants`] the first time they occur, on a
//! thread of their own, and kept in a bounded cache. Until one is ready the generic pipeline
//! draws, so a new light set never stalls a frame. In a frame's prepare the renderer takes what
//! the builder finished ([`SpecialisedPipelines::install`]) and asks for what the frame will
//! draw and is missing ([`SpecialisedPipelines::request`]); recording only looks pipelines up.
//! Dropping the renderer stops the builder and waits for the build in hand: a thread still
//! inside the driver when the process exits can crash it (llvmpipe did, at a test's exit).

use std::collections::{HashMap, HashSet};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, mpsc};
use std::thread::JoinHandle;
use std::time::Duration;

use crate::platform::time::Instant;

use super::core::bind_groups::SceneLayouts;
use super::core::pipeline_style::{PipelineStyle, descriptor, scene_targets};
use super::core::scene_target::SceneFormat;
use super::core::target::Msaa;
use super::core::{Creator, PassKind, ResourceCounts};
use super::draw_constants::{DrawConstants, DrawPart, Specialisation, override_values};
use super::pipeline_warmup::Warmup;
use super::shaders::ShaderSource;

/// Specialised pipelines kept at most: every model for a few light sets. The least recently
/// drawn one goes first.
pub const CAPACITY: usize = 48;
/// Override modules the builder keeps (one per pass and body).
const MODULE_CAPACITY: usize = 16;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
struct Key {
    pass: PassKind,
    msaa: Msaa,
    method: Specialisation,
    constants: DrawConstants,
}

struct Request {
    key: Key,
    generation: u64,
    source: String,
    label: String,
}

struct Built {
    key: Key,
    generation: u64,
    pipeline: Result<wgpu::RenderPipeline, String>,
    shader_modules: u64,
    build_ms: f64,
}

struct Entry {
    pipeline: wgpu::RenderPipeline,
    /// The frame that last drew with it (asked for it in its prepare).
    last_used: u64,
}

/// What the cache has done, for reports and tests.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpecialisedStats {
    /// Pipelines in the cache now.
    pub ready: usize,
    /// Asked for and not back yet.
    pub building: usize,
    pub built: u64,
    pub evicted: u64,
    pub failed: u64,
    /// The longest build so far, on the builder thread (shader module, pipeline and its first
    /// draw).
    pub slowest_build_ms: f64,
}

pub(crate) struct SpecialisedPipelines {
    ready: HashMap<Key, Entry>,
    /// Keys asked for whose pipeline has not come back: asked once each.
    asked: HashSet<Key>,
    /// Keys whose build failed: never asked again (the generic pipeline draws them).
    failed: HashSet<Key>,
    /// `None` only while dropping, so the builder sees the channel close.
    requests: Option<mpsc::Sender<Request>>,
    /// Set when dropping: the builder takes no further request from its queue.
    stop: Arc<AtomicBool>,
    /// The builder thread, joined when dropping; `None` where no thread could start.
    builder: Option<JoinHandle<()>>,
    /// In a mutex only so the renderer is `Sync` (egui keeps it in shared resources); reached
    /// through `&mut self` alone, so it is never locked.
    built: Mutex<mpsc::Receiver<Built>>,
    /// Bumped when a module body changes (live shader editing): older builds are dropped.
    generation: u64,
    frame: u64,
    stats: SpecialisedStats,
}

impl SpecialisedPipelines {
    /// `layout`: the scene pipelines' layout; `neutral`: the features' groups that change
    /// nothing (shadows off, A = 1), by group number, for the warm-up draws.
    pub fn new(
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        (layouts, layout): (&SceneLayouts, &wgpu::PipelineLayout),
        neutral: Vec<(u32, wgpu::BindGroup)>,
        format: SceneFormat,
    ) -> Self {
        let (requests, incoming) = mpsc::channel::<Request>();
        let (done, built) = mpsc::channel::<Built>();
        let warmup = Warmup::new(creator, layouts, neutral, format);
        let stop = Arc::new(AtomicBool::new(false));
        let builder = Builder {
            device: creator.device.clone(),
            queue: queue.clone(),
            layout: layout.clone(),
            format,
            warmup,
            stop: stop.clone(),
        };
        let spawned = std::thread::Builder::new()
            .name("shadelab-pipeline-builder".into())
            .spawn(move || builder.run(&incoming, &done));
        let builder = match spawned {
            Ok(handle) => Some(handle),
            Err(e) => {
                // Without the thread nothing is ever built: the generic pipelines draw everything.
                log::warn!("no pipeline builder thread ({e}); drawing with generic pipelines");
                None
            }
        };
        Self {
            ready: HashMap::new(),
            asked: HashSet::new(),
            failed: HashSet::new(),
            requests: Some(requests),
            stop,
            builder,
            built: Mutex::new(built),
            generation: 0,
            frame: 0,
            stats: SpecialisedStats::default(),
        }
    }

    /// The key of a draw of `pass` with `constants`, or `None` for the generic pipelines.
    fn key(
        method: Specialisation,
        pass: PassKind,
        msaa: Msaa,
        constants: &DrawConstants,
    ) -> Option<Key> {
        (method != Specialisation::Generic).then(|| Key {
            pass,
            msaa,
            method,
            constants: constants.for_pass(pass),
        })
    }

    /// In a frame's prepare, for each pass it will draw: marks the pipeline for these
    /// constants used, or asks for it (once) when it is neither ready nor failed. `source` is
    /// the pass's module source it is made from.
    pub fn request(
        &mut self,
        method: Specialisation,
        pass: PassKind,
        msaa: Msaa,
        constants: &DrawConstants,
        source: &ShaderSource,
    ) {
        let Some(key) = Self::key(method, pass, msaa, constants) else {
            return;
        };
        if let Some(entry) = self.ready.get_mut(&key) {
            entry.last_used = self.frame;
            return;
        }
        if self.failed.contains(&key) || !self.asked.insert(key) {
            return;
        }
        let part = match method {
            Specialisation::Overrides => DrawPart::Overrides,
            _ => DrawPart::Constants(&key.constants),
        };
        let request = Request {
            key,
            generation: self.generation,
            source: source.with_draw_part(part),
            label: format!(
                "Specialised::{}::{msaa:?}::{}::{}",
                pass.name(),
                method.name(),
                key.constants.describe()
            ),
        };
        let sent = self.requests.as_ref().map(|r| r.send(request).is_ok());
        if sent != Some(true) {
            self.asked.remove(&key);
        }
    }

    /// The specialised pipeline for this draw if it is ready, else `None` (the caller draws
    /// with the generic one). A lookup only: what a frame draws was requested in its prepare.
    pub fn get(
        &self,
        method: Specialisation,
        pass: PassKind,
        msaa: Msaa,
        constants: &DrawConstants,
    ) -> Option<&wgpu::RenderPipeline> {
        let key = Self::key(method, pass, msaa, constants)?;
        self.ready.get(&key).map(|entry| &entry.pipeline)
    }

    /// Takes the pipelines the builder has finished, without waiting, and counts them into
    /// `created`. Call once per frame, before drawing.
    pub fn install(&mut self, created: &mut ResourceCounts) {
        self.frame += 1;
        loop {
            let next = match self.built.get_mut() {
                Ok(built) => built.try_recv().ok(),
                Err(_) => None,
            };
            let Some(built) = next else { break };
            self.take(built, created);
        }
    }

    /// Waits until every pipeline asked for is built (at most `timeout`), then installs them.
    /// For benchmarks and tests, which must not measure the generic pipeline by accident.
    pub fn wait(&mut self, created: &mut ResourceCounts, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        while self.building() > 0 {
            let left = deadline.saturating_duration_since(Instant::now());
            let next = match self.built.get_mut() {
                Ok(built) => built.recv_timeout(left).ok(),
                Err(_) => None,
            };
            match next {
                Some(built) => self.take(built, created),
                None => return false,
            }
        }
        true
    }

    fn take(&mut self, built: Built, created: &mut ResourceCounts) {
        self.asked.remove(&built.key);
        created.shader_modules += built.shader_modules;
        let pipeline = match built.pipeline {
            Ok(pipeline) => {
                created.pipelines += 1;
                pipeline
            }
            Err(message) => {
                log::warn!("specialised pipeline failed, drawing with the generic one: {message}");
                self.stats.failed += 1;
                self.failed.insert(built.key);
                return;
            }
        };
        if built.generation != self.generation {
            return;
        }
        self.stats.built += 1;
        self.stats.slowest_build_ms = self.stats.slowest_build_ms.max(built.build_ms);
        if self.ready.len() >= CAPACITY
            && let Some(oldest) = self
                .ready
                .iter()
                .min_by_key(|(_, e)| e.last_used)
                .map(|(k, _)| *k)
        {
            self.ready.remove(&oldest);
            self.stats.evicted += 1;
        }
        self.ready.insert(
            built.key,
            Entry {
                pipeline,
                last_used: self.frame,
            },
        );
    }

    /// Drops every specialised pipeline and any build in flight: a module body changed.
    pub fn clear(&mut self) {
        self.generation += 1;
        self.ready.clear();
        self.failed.clear();
        self.asked.clear();
    }

    fn building(&self) -> usize {
        self.asked.len()
    }

    pub fn stats(&self) -> SpecialisedStats {
        SpecialisedStats {
            ready: self.ready.len(),
            building: self.building(),
            ..self.stats
        }
    }
}

impl Drop for SpecialisedPipelines {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        self.requests = None;
        if let Some(builder) = self.builder.take()
            && builder.join().is_err()
        {
            log::warn!("the pipeline builder thread panicked");
        }
    }
}

/// What the builder thread owns.
struct Builder {
    device: wgpu::Device,
    queue: wgpu::Queue,
    layout: wgpu::PipelineLayout,
    format: SceneFormat,
    warmup: Warmup,
    stop: Arc<AtomicBool>,
}

impl Builder {
    /// One request at a time, each inside its own error scope so a failure comes back as a
    /// message, and each pipeline drawn once before it is handed over. Override modules are
    /// made once per source and reused.
    fn run(&self, incoming: &mpsc::Receiver<Request>, done: &mpsc::Sender<Built>) {
        let mut modules: HashMap<String, wgpu::ShaderModule> = HashMap::new();
        while let Ok(request) = incoming.recv() {
            if self.stop.load(Ordering::Relaxed) {
                return;
            }
            let start = Instant::now();
            let (pipeline, shader_modules) = self.build(&request, &mut modules);
            if let Ok(pipeline) = &pipeline {
                self.warmup
                    .draw(&self.device, &self.queue, pipeline, request.key.msaa);
            }
            let built = Built {
                key: request.key,
                generation: request.generation,
                pipeline,
                shader_modules,
                build_ms: start.elapsed().as_secs_f64() * 1000.0,
            };
            if done.send(built).is_err() {
                return;
            }
        }
    }

    fn build(
        &self,
        request: &Request,
        modules: &mut HashMap<String, wgpu::ShaderModule>,
    ) -> (Result<wgpu::RenderPipeline, String>, u64) {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut shader_modules = 0;
        let reuse = request.key.method == Specialisation::Overrides;
        let module = match modules.get(&request.source) {
            Some(module) if reuse => module.clone(),
            _ => {
                shader_modules += 1;
                let module = self
                    .device
                    .create_shader_module(wgpu::ShaderModuleDescriptor {
                        label: Some(&request.label),
                        source: wgpu::ShaderSource::Wgsl(request.source.as_str().into()),
                    });
                if reuse {
                    if modules.len() >= MODULE_CAPACITY {
                        modules.clear();
                    }
                    modules.insert(request.source.clone(), module.clone());
                }
                module
            }
        };
        let values = match request.key.method {
            Specialisation::Overrides => override_values(request.key.pass, &request.key.constants),
            _ => Vec::new(),
        };
        let constants: Vec<(&str, f64)> = values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        let targets = scene_targets(self.format);
        let desc = descriptor(
            &self.layout,
            &module,
            &request.label,
            &PipelineStyle::SURFACE,
            request.key.msaa,
            &constants,
            &targets,
        );
        let pipeline = self.device.create_render_pipeline(&desc);
        let pipeline = match crate::platform::gpu::scope_error(scope) {
            None => Ok(pipeline),
            Some(error) => Err(format!("{}: {error}", request.label)),
        };
        (pipeline, shader_modules)
    }
}
