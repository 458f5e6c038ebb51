//! A CPU ray caster that evaluates the reference equations for any pixel: what the GPU image
//! must show, and what the pixel inspector explains. With a [`Tracer`] it also traces hard
//! shadows and ambient occlusion ([`super::trace`]), and renders whole images with them.
//!
//! The scene's environment (`settings.environment`) lights every model by Monte Carlo
//! ([`super::ibl::monte_carlo`]) at the model's own sites: seen from everywhere by
//! [`ReferenceRenderer::pixel`] (as the GPU's image-based lighting, AO darkening it as the GPU
//! does), its rays traced against the scene on the traced paths (`pixel_with` a [`Tracer`],
//! the images). A ray that misses shows the environment where it is the background.

use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::mpsc;

use glam::{Mat4, Vec2, Vec3, Vec4Swizzles};
use image::{Rgba, RgbaImage};

use super::ibl::EnvironmentReference;
use super::ibl::monte_carlo::DEFAULT_SAMPLES;
use super::output::shown_value;
use super::reference_environment::{NoiseSum, ReferenceError, SceneEnvironment};
use super::trace::{Bvh, BvhBuild, BvhTriangle, TraceOptions, Tracer};
use super::{
    EnvironmentTerm, Occlusion, ShadingContext, ShadingModel, SurfaceVertex, TermView, Triangle,
};
use crate::platform::runner::Budget;
use crate::scene::{Material, Ray, Scene};

/// One object's triangles in world space, indexed as the mesh is: a vertex is held once, not
/// once per triangle that uses it (a third of the memory).
struct WorldMesh {
    vertices: Vec<SurfaceVertex>,
    indices: Vec<u32>,
    material: Material,
    receives_shadows: bool,
}

impl WorldMesh {
    fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    fn triangle(&self, index: usize) -> Triangle {
        let at = |k: usize| self.vertices[self.indices[3 * index + k] as usize];
        [at(0), at(1), at(2)]
    }
}

/// What the reference says about one pixel.
#[derive(Clone, Debug)]
pub struct PixelReference {
    /// The encoded output value in 0..1, as the 8-bit target should hold it.
    pub colour: Vec3,
    pub object: usize,
    pub triangle: Triangle,
    /// Barycentric weights of the hit point (perspective-correct).
    pub bary: Vec3,
    pub point: Vec3,
    /// Distance in pixels from the pixel centre to the nearest edge of the hit triangle. Near
    /// an edge the rasteriser may pick the neighbouring triangle, so exact tests skip such pixels.
    pub edge_distance_px: f32,
    /// One σ of the environment's light in the pixel's colour, linear and before exposure
    /// (per channel; 0 without an environment): the Monte Carlo estimate's noise.
    pub environment_sigma: Vec3,
}

/// Ray-casts a scene through the same camera the renderer uses. Light markers are not included
/// (neither drawn nor casting shadows).
pub struct ReferenceRenderer<'a> {
    scene: &'a Scene,
    prepared: Prepared,
}

/// What [`ReferenceRenderer::new`] makes of a scene (world meshes, BVH, camera), without the
/// scene it borrows: kept between the slices of a trace, which rebuild the renderer around it
/// for each slice ([`ReferenceRenderer::into_prepared`], [`ReferenceRenderer::with_prepared`]).
pub struct Prepared {
    meshes: Vec<WorldMesh>,
    /// Every mesh's triangles, for camera, shadow and AO rays alike.
    bvh: Bvh,
    view_projection: Mat4,
    inverse_view_projection: Mat4,
    width: u32,
    height: u32,
    /// The scene's environment (`Ok(None)`: none chosen), or why it cannot be read.
    environment: Result<Option<SceneEnvironment>, ReferenceError>,
    /// Environment samples per site where the environment is not traced ([`ReferenceRenderer::pixel`]).
    untraced_samples: u32,
}

/// A [`Prepared`] on its way, for work in slices of a frame: the world meshes made, the BVH
/// built in parts ([`Preparing::advance`]); the same BVH as [`ReferenceRenderer::new`]'s.
pub struct Preparing {
    prepared: Prepared,
    build: BvhBuild,
}

impl Preparing {
    pub fn new(scene: &Scene, width: u32, height: u32) -> Self {
        let meshes = scene
            .objects
            .iter()
            .map(|object| {
                let model = object.transform.matrix();
                let normal_matrix = object.transform.normal_matrix();
                let world = |v: crate::scene::MeshVertex| SurfaceVertex {
                    position: model.transform_point3(v.position),
                    normal: (normal_matrix * v.normal).normalize_or_zero(),
                };
                // A mirror turns the triangles clockwise; reversed, they face the camera rays
                // the renderer's (reversed) triangles face.
                let mut mesh = object.mesh.generate();
                if object.transform.mirrors() {
                    for triangle in mesh.indices.chunks_exact_mut(3) {
                        triangle.swap(1, 2);
                    }
                }
                WorldMesh {
                    vertices: mesh.vertices.iter().copied().map(world).collect(),
                    indices: mesh.indices,
                    material: object.material.clone(),
                    receives_shadows: object.receives_shadows,
                }
            })
            .collect::<Vec<_>>();
        let build = BvhBuild::new(
            meshes
                .iter()
                .zip(&scene.objects)
                .enumerate()
                .flat_map(|(object, (mesh, scene_object))| {
                    (0..mesh.triangle_count())
                        .map(|index| (index, mesh.triangle(index)))
                        .map(move |(index, t)| BvhTriangle {
                            corners: t.map(|v| v.position),
                            object: object as u32,
                            index: index as u32,
                            casts_shadows: scene_object.casts_shadows,
                        })
                })
                .collect(),
        );
        let view_projection = scene
            .camera
            .view_projection(width as f32 / height.max(1) as f32);
        Self {
            prepared: Prepared {
                meshes,
                bvh: Bvh::default(),
                view_projection,
                inverse_view_projection: view_projection.inverse(),
                width,
                height,
                environment: SceneEnvironment::resolve(&scene.settings.environment),
                untraced_samples: DEFAULT_SAMPLES,
            },
            build,
        }
    }

    /// Builds the BVH while `budget` has units left; whether it is complete.
    pub fn advance(&mut self, budget: &mut Budget) -> bool {
        self.build.advance(budget)
    }

    /// The prepared scene, its BVH built to the end first.
    pub fn finish(self) -> Prepared {
        Prepared {
            bvh: self.build.finish(),
            ..self.prepared
        }
    }
}

/// An image traced a pixel at a time, in row order, over as many slices as it takes
/// ([`ReferenceRenderer::trace_part`]).
pub struct PartialTrace {
    image: RgbaImage,
    /// The next pixel, counted along the rows.
    next: u64,
    noise: NoiseSum,
}

impl PartialTrace {
    /// The share traced, 0..=1.
    pub fn progress(&self) -> f32 {
        let total = u64::from(self.image.width()) * u64::from(self.image.height());
        if total == 0 {
            1.0
        } else {
            self.next as f32 / total as f32
        }
    }

    /// The image, once [`ReferenceRenderer::trace_part`] has said it is complete.
    pub fn into_image(self) -> RgbaImage {
        self.image
    }

    /// The environment's noise over the pixels traced so far ([`NoiseSum::median`]; 0 without
    /// an environment, `None` before a covered pixel).
    pub fn environment_noise(&self) -> Option<f32> {
        self.noise.median()
    }
}

impl<'a> ReferenceRenderer<'a> {
    /// Gives up the scene's borrow, keeping what was made of it.
    pub fn into_prepared(self) -> Prepared {
        self.prepared
    }

    /// The renderer again, from what [`ReferenceRenderer::into_prepared`] kept of `scene`
    /// (which must be the scene it was made of).
    pub fn with_prepared(scene: &'a Scene, prepared: Prepared) -> Self {
        Self { scene, prepared }
    }

    /// An empty image of this renderer's size, to trace with [`ReferenceRenderer::trace_part`].
    pub fn partial_trace(&self) -> PartialTrace {
        PartialTrace {
            image: RgbaImage::new(self.prepared.width, self.prepared.height),
            next: 0,
            noise: NoiseSum::default(),
        }
    }

    /// Traces `trace`'s next pixels while `budget` has units left (a unit a pixel), as
    /// [`ReferenceRenderer::render_image`] traces them; whether the image is complete.
    pub fn trace_part(
        &self,
        model: ShadingModel,
        options: TraceOptions,
        trace: &mut PartialTrace,
        budget: &mut Budget,
    ) -> bool {
        let tracer = self.tracer(options);
        let width = u64::from(self.prepared.width);
        let total = width * u64::from(self.prepared.height);
        // A unit per pixel, and one per environment sample besides: a pixel lit by the
        // environment costs thousands of rays, and a browser frame must stay short.
        let cost = 1 + self
            .environment()
            .map_or(0, |_| u64::from(options.environment_samples));
        while trace.next < total && budget.left() {
            let (x, y) = ((trace.next % width) as u32, (trace.next / width) as u32);
            let pixel = self.traced_pixel(model, x, y, &tracer, &mut trace.noise);
            trace.image.put_pixel(x, y, pixel);
            trace.next += 1;
            budget.spend(cost);
        }
        trace.next >= total
    }

    /// The reference of `scene` seen `width`×`height` pixels. An environment that cannot be
    /// read leaves the scene unlit by it: [`ReferenceRenderer::environment_error`] says why
    /// (or use [`ReferenceRenderer::try_new`]).
    pub fn new(scene: &'a Scene, width: u32, height: u32) -> Self {
        Self::with_prepared(scene, Preparing::new(scene, width, height).finish())
    }

    /// [`ReferenceRenderer::new`], or the error when the scene's environment cannot be read.
    pub fn try_new(scene: &'a Scene, width: u32, height: u32) -> Result<Self, ReferenceError> {
        let reference = Self::new(scene, width, height);
        match reference.environment_error() {
            Some(e) => Err(e.clone()),
            None => Ok(reference),
        }
    }

    /// Why the scene's environment does not light the reference, when it cannot be read.
    pub fn environment_error(&self) -> Option<&ReferenceError> {
        self.prepared.environment.as_ref().err()
    }

    /// Whether an environment lights the reference.
    pub fn has_environment(&self) -> bool {
        self.environment().is_some()
    }

    /// The environment the reference lights with, when there is one.
    fn environment(&self) -> Option<&SceneEnvironment> {
        self.prepared
            .environment
            .as_ref()
            .ok()
            .and_then(Option::as_ref)
    }

    /// Sets the environment samples per site where the environment is not traced
    /// ([`ReferenceRenderer::pixel`]; default [`DEFAULT_SAMPLES`]; the traced paths take
    /// [`TraceOptions::environment_samples`]).
    pub fn set_untraced_samples(&mut self, samples: u32) {
        self.prepared.untraced_samples = samples;
    }

    /// What pixel (x, y) shows where its ray misses every object: the environment where it
    /// is the background (exposed, tone mapped and encoded as a lit pixel), else the colour.
    pub fn background(&self, x: u32, y: u32) -> Rgba<u8> {
        let settings = &self.scene.settings;
        let direction = self.ray(x, y).direction.normalize_or_zero();
        match self.environment().and_then(|e| e.background(direction)) {
            Some(radiance) => {
                // The normals, shadow and AO views show no light: the background as in Full.
                let term = match settings.term {
                    TermView::Normals | TermView::Shadow | TermView::Ao => TermView::Full,
                    term => term,
                };
                to_rgba8(shown_value(radiance, term, settings))
            }
            None => to_rgba8(settings.background),
        }
    }

    /// Pixel (x, y) traced in 8 bits, its environment σ added to `noise` where it is covered.
    fn traced_pixel(
        &self,
        model: ShadingModel,
        x: u32,
        y: u32,
        tracer: &Tracer,
        noise: &mut NoiseSum,
    ) -> Rgba<u8> {
        match self.pixel_with(model, x, y, Some(tracer)) {
            Some(p) => {
                let scale = super::tone::exposure_scale(self.scene.settings.tone.exposure_ev);
                noise.add(p.environment_sigma, scale);
                to_rgba8(p.colour)
            }
            None => self.background(x, y),
        }
    }

    fn ray(&self, x: u32, y: u32) -> Ray {
        Ray::through_pixel(
            self.prepared.inverse_view_projection,
            x as f32 + 0.5,
            y as f32 + 0.5,
            self.prepared.width,
            self.prepared.height,
        )
    }

    /// The reference for pixel (x, y), with y down as in images; `None` where the ray misses.
    /// Nothing is occluded: no shadows, no AO, the environment seen from everywhere.
    pub fn pixel(&self, model: ShadingModel, x: u32, y: u32) -> Option<PixelReference> {
        self.pixel_with(model, x, y, None)
    }

    /// [`ReferenceRenderer::pixel`] with shadows and AO from `occlusion` (e.g. [`Self::tracer`],
    /// which traces the environment's rays too), evaluated where the model evaluates its
    /// equation.
    pub fn pixel_with(
        &self,
        model: ShadingModel,
        x: u32,
        y: u32,
        occlusion: Option<&dyn Occlusion>,
    ) -> Option<PixelReference> {
        let ray = self.ray(x, y);
        let hit = self.prepared.bvh.closest_hit(&ray)?;
        let (t, object, bary) = (hit.t, hit.object, hit.bary);
        let mesh = &self.prepared.meshes[object];
        let triangle = mesh.triangle(hit.index);
        let estimator = self.environment_estimator(occlusion);
        let ctx = ShadingContext {
            environment: estimator.as_ref().map(|e| e as &dyn EnvironmentTerm),
            ..self.context_for(object, occlusion)
        };
        let evaluated =
            super::evaluation::evaluate(model.spec(), &triangle, bary, &mesh.material, &ctx);
        // Independent sites: the blend's variance is Σ w²σ².
        let variance: Vec3 = evaluated
            .sites
            .iter()
            .map(|s| (s.weight * s.environment_sigma).powf(2.0))
            .sum();
        Some(PixelReference {
            environment_sigma: variance.powf(0.5),
            colour: shown_value(evaluated.colour, ctx.term, &self.scene.settings),
            object,
            triangle,
            bary,
            point: ray.at(t),
            edge_distance_px: self.edge_distance_px(&triangle, x, y),
        })
    }

    /// The environment's estimator for a pixel shaded with `occlusion` (its rays traced where
    /// `occlusion` is a tracer, else seen from everywhere), `None` without an environment: put
    /// in [`ShadingContext::environment`], it gives the terms [`Self::pixel_with`] shows.
    pub fn environment_estimator<'o>(
        &'o self,
        occlusion: Option<&'o dyn Occlusion>,
    ) -> Option<EnvironmentReference<'o>> {
        self.environment()
            .map(|e| e.estimator(occlusion, self.prepared.untraced_samples))
    }

    /// The context every object is shaded with when nothing is occluded.
    pub fn context(&self) -> ShadingContext<'a> {
        ShadingContext::new(
            &self.scene.lights,
            self.scene.camera.position,
            &self.scene.settings,
        )
    }

    /// The context object number `object` is shaded with, shadows and AO from `occlusion`
    /// (shadows only where the object receives them).
    pub fn context_for<'o>(
        &self,
        object: usize,
        occlusion: Option<&'o dyn Occlusion>,
    ) -> ShadingContext<'o>
    where
        'a: 'o,
    {
        ShadingContext {
            occlusion,
            receives_shadows: self
                .prepared
                .meshes
                .get(object)
                .is_none_or(|m| m.receives_shadows),
            ..self.context()
        }
    }

    /// A tracer of shadows and AO through this scene's triangles, with the scene's AO radius.
    pub fn tracer(&self, options: TraceOptions) -> Tracer<'_> {
        Tracer::new(
            &self.prepared.bvh,
            options,
            self.scene.settings.ambient_occlusion.radius,
        )
    }

    /// The whole image as the reference sees it, shadows and AO traced as `options` says:
    /// each pixel's encoded colour in 8 bits, the background where the ray misses. Light
    /// markers are not drawn. Rows are shared among the machine's cores; `progress` is called
    /// on this thread with the share done (0..=1) as rows finish.
    pub fn render_image(
        &self,
        model: ShadingModel,
        options: TraceOptions,
        progress: &dyn Fn(f32),
    ) -> RgbaImage {
        let never = AtomicBool::new(false);
        let image = self.render_image_until(model, options, progress, &never);
        image.unwrap_or_else(|| RgbaImage::new(self.prepared.width, self.prepared.height))
    }

    /// [`ReferenceRenderer::render_image`] that stops (`None`) once `cancelled` is set: each
    /// worker looks before every row, so a stale image stops within a row (the window's
    /// traced view cancels a trace when the view changes).
    pub fn render_image_until(
        &self,
        model: ShadingModel,
        options: TraceOptions,
        progress: &dyn Fn(f32),
        cancelled: &AtomicBool,
    ) -> Option<RgbaImage> {
        self.render_traced_until(model, options, progress, cancelled)
            .map(|(image, _)| image)
    }

    /// [`ReferenceRenderer::render_image_until`] with the environment's noise over the image
    /// ([`NoiseSum::median`]; `None` without an environment or where nothing is covered).
    pub fn render_traced_until(
        &self,
        model: ShadingModel,
        options: TraceOptions,
        progress: &dyn Fn(f32),
        cancelled: &AtomicBool,
    ) -> Option<(RgbaImage, Option<f32>)> {
        let threads = crate::platform::tasks::worker_threads();
        self.render_image_on(model, options, progress, cancelled, threads)
    }

    /// [`ReferenceRenderer::render_image_until`] on `threads` workers; 0: on this thread (a
    /// browser has no threads), every row traced before `progress` hears of any.
    fn render_image_on(
        &self,
        model: ShadingModel,
        options: TraceOptions,
        progress: &dyn Fn(f32),
        cancelled: &AtomicBool,
        threads: usize,
    ) -> Option<(RgbaImage, Option<f32>)> {
        let tracer = self.tracer(options);
        let next_row = AtomicU32::new(0);
        type Row = (u32, Vec<Rgba<u8>>, NoiseSum);
        let (sender, receiver) = mpsc::channel::<Row>();
        let mut image = RgbaImage::new(self.prepared.width, self.prepared.height);
        let mut noise = NoiseSum::default();
        let trace_rows = |sender: mpsc::Sender<Row>| {
            loop {
                let y = next_row.fetch_add(1, Ordering::Relaxed);
                if y >= self.prepared.height || cancelled.load(Ordering::Relaxed) {
                    break;
                }
                let mut row_noise = NoiseSum::default();
                let row = (0..self.prepared.width)
                    .map(|x| self.traced_pixel(model, x, y, &tracer, &mut row_noise))
                    .collect();
                if sender.send((y, row, row_noise)).is_err() {
                    break;
                }
            }
        };
        std::thread::scope(|scope| {
            if threads == 0 {
                trace_rows(sender.clone());
            }
            for _ in 0..threads {
                let sender = sender.clone();
                let trace_rows = &trace_rows;
                scope.spawn(move || trace_rows(sender));
            }
            drop(sender);
            for (done, (y, row, row_noise)) in receiver.iter().enumerate() {
                for (x, pixel) in row.into_iter().enumerate() {
                    image.put_pixel(x as u32, y, pixel);
                }
                noise.merge(row_noise);
                progress((done + 1) as f32 / self.prepared.height.max(1) as f32);
            }
        });
        let noise = self.environment().and(noise.median());
        (!cancelled.load(Ordering::Relaxed)).then_some((image, noise))
    }

    /// Where a world point lands in pixel coordinates (y down).
    pub fn to_pixel(&self, world: Vec3) -> Option<Vec2> {
        let clip = self.prepared.view_projection * world.extend(1.0);
        if clip.w <= 0.0 {
            return None;
        }
        let ndc = clip.xy() / clip.w;
        Some(Vec2::new(
            (ndc.x + 1.0) * 0.5 * self.prepared.width as f32,
            (1.0 - ndc.y) * 0.5 * self.prepared.height as f32,
        ))
    }

    fn edge_distance_px(&self, triangle: &Triangle, x: u32, y: u32) -> f32 {
        let centre = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
        let Some(corners) = triangle
            .iter()
            .map(|v| self.to_pixel(v.position))
            .collect::<Option<Vec<_>>>()
        else {
            return 0.0;
        };
        (0..3)
            .map(|i| distance_to_segment(centre, corners[i], corners[(i + 1) % 3]))
            .fold(f32::INFINITY, f32::min)
    }
}

/// A 0..1 colour in 8 bits, as the 8-bit render target stores it.
fn to_rgba8(colour: Vec3) -> Rgba<u8> {
    let c = (colour.clamp(Vec3::ZERO, Vec3::ONE) * 255.0).round();
    Rgba([c.x as u8, c.y as u8, c.z as u8, 255])
}

fn distance_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
    (a + ab * t - p).length()
}

#[cfg(test)]
#[path = "reference_tests.rs"]
mod tests;
