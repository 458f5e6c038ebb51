//! The view's two images and their composite: A (the scene's model) and B (a second draw mode,
//! a CPU image such as the traced reference, or nothing), each in its own target, shown as A
//! alone, side by side with a divider, or as a difference heat map. The window's viewport draws
//! the composite into egui's pass; screenshots and tests draw the same composite (the same
//! [`ViewTargets::draw`]) into an offscreen image and read it back.

use glam::Vec3;

use super::composite::Compositor;
use super::core::{Creator, ResourceCounts};
use crate::render::composite::CompositeMode;
use crate::render::core::target::Msaa;
use crate::render::core::target::RenderTarget;
use crate::render::draw_mode::DrawMode;
use crate::render::error::RenderError;
use crate::render::frame::FramePlan;
use crate::render::pending_read::PendingImage;
use crate::render::readback::read_texture_rgba;
use crate::render::renderer::Renderer;
use crate::render::timing::MeasurementId;
use crate::scene::Scene;

/// What B shows this frame.
#[derive(Clone, Copy)]
pub enum SideB<'a> {
    /// Nothing: a single view. B is neither drawn nor shown.
    Nothing,
    /// A draw mode of the same prepared frame (a second model, a radiosity view).
    Mode(DrawMode),
    /// A CPU image in place of a pass (the traced reference). While there is none, or it is of
    /// another size than the targets (traced for an older view), B is cleared to `background`.
    Image {
        image: Option<CpuImage<'a>>,
        background: Vec3,
    },
}

/// A CPU image for B, with the generation that tells a new image from one already uploaded.
#[derive(Clone, Copy)]
pub struct CpuImage<'a> {
    pub image: &'a image::RgbaImage,
    /// Changes whenever the image does: the image of the generation B already holds is not
    /// uploaded again.
    pub generation: u64,
}

/// A and B (one size, one MSAA) with the compositor's bind groups for them.
struct Targets {
    a: RenderTarget,
    b: RenderTarget,
    /// A alone (bound twice): B may hold anything in a single view.
    single: wgpu::BindGroup,
    pair: wgpu::BindGroup,
    /// The composite read back for screenshots and tests, made on the first read-back.
    output: Option<(wgpu::Texture, wgpu::TextureView)>,
}

/// A and B, and the compositor that shows them, for one destination format (the window's
/// surface, or [`super::COLOR_FORMAT`] for an image). The targets and bind groups are made only
/// when the size or MSAA changes; a frame creates nothing.
pub struct ViewTargets {
    compositor: Compositor,
    destination: wgpu::TextureFormat,
    targets: Option<Targets>,
    mode: CompositeMode,
    /// The generation of the CPU image B holds, if it holds one.
    uploaded: Option<u64>,
    targets_created: u64,
    created: ResourceCounts,
}

impl ViewTargets {
    /// The compositor for `destination`; no targets until [`ViewTargets::ensure`].
    pub fn new(device: &wgpu::Device, destination: wgpu::TextureFormat) -> Self {
        let mut created = ResourceCounts::default();
        let compositor = Compositor::new(&mut Creator::new(device, &mut created), destination);
        Self {
            compositor,
            destination,
            targets: None,
            mode: CompositeMode::Single,
            uploaded: None,
            targets_created: 0,
            created,
        }
    }

    /// Makes A and B for `size` and `msaa` unless they are already that. A size the device
    /// refuses is an error, and leaves no targets (nothing is drawn until a size fits).
    pub fn ensure(
        &mut self,
        device: &wgpu::Device,
        size: [u32; 2],
        msaa: Msaa,
    ) -> Result<(), RenderError> {
        let fits = self
            .targets
            .as_ref()
            .is_some_and(|t| [t.a.width, t.a.height] == size && t.a.msaa == msaa);
        if fits {
            return Ok(());
        }
        self.targets = None;
        // A new B holds no CPU image.
        self.uploaded = None;
        let [width, height] = size;
        let (a, b) = super::gpu_errors::catch(device, "the view's render targets", || {
            let a = RenderTarget::new(device, width, height, msaa)?;
            let b = RenderTarget::new(device, width, height, msaa)?;
            Ok::<_, RenderError>((a, b))
        })
        .map_err(RenderError::Create)??;
        let mut creator = Creator::new(device, &mut self.created);
        creator.counts.textures += a.texture_count() + b.texture_count();
        let single = self.compositor.bind(&mut creator, &a);
        let pair = self.compositor.bind_pair(&mut creator, &a, &b);
        self.targets = Some(Targets {
            a,
            b,
            single,
            pair,
            output: None,
        });
        self.targets_created += 1;
        Ok(())
    }

    /// Image A (the scene's model), once [`ViewTargets::ensure`] has made it.
    pub fn a(&self) -> Option<&RenderTarget> {
        self.targets.as_ref().map(|t| &t.a)
    }

    /// Image B.
    pub fn b(&self) -> Option<&RenderTarget> {
        self.targets.as_ref().map(|t| &t.b)
    }

    /// Prepares `renderer`'s frame for A in `a` and B as `b` at the targets' size and MSAA
    /// ([`Renderer::prepare`] with their [`FramePlan`]): what [`ViewTargets::record`] records.
    pub fn prepare(
        &self,
        renderer: &mut Renderer,
        scene: &Scene,
        a: DrawMode,
        b: &SideB<'_>,
    ) -> Result<(), RenderError> {
        let targets = self.targets.as_ref().ok_or_else(no_targets)?;
        // A single view's plan repeats A (no allocation per frame).
        let modes = match b {
            SideB::Mode(mode) => [a, *mode],
            _ => [a, a],
        };
        renderer.prepare(scene, &FramePlan::of(&targets.a, &modes))
    }

    /// Records A with `a`, measured ([`Renderer::encode_measured`]), and B as `b` says, from
    /// the frame [`ViewTargets::prepare`] prepared. Without targets it records nothing.
    /// Returns A's measurement, if it got one.
    pub fn record(
        &mut self,
        renderer: &mut Renderer,
        encoder: &mut wgpu::CommandEncoder,
        a: DrawMode,
        b: SideB<'_>,
    ) -> Option<MeasurementId> {
        let targets = self.targets.as_ref()?;
        let id = renderer.encode_measured(encoder, a, &targets.a);
        match b {
            SideB::Nothing => {}
            SideB::Mode(mode) => {
                renderer.encode_mode(encoder, mode, &targets.b);
                // The pass overwrites the uploaded image.
                self.uploaded = None;
            }
            SideB::Image { image, background } => {
                let size = (targets.b.width, targets.b.height);
                match image.filter(|i| i.image.dimensions() == size) {
                    // Uploaded once per image, into the existing texture.
                    Some(i) if self.uploaded != Some(i.generation) => {
                        targets.b.write_rgba(renderer.queue(), i.image);
                        self.uploaded = Some(i.generation);
                    }
                    Some(_) => {}
                    None => {
                        targets.b.clear(encoder, background);
                        self.uploaded = None;
                    }
                }
            }
        }
        id
    }

    /// Sets what [`ViewTargets::draw`] shows (a small uniform write: call before the pass).
    pub fn set_mode(&mut self, queue: &wgpu::Queue, mode: CompositeMode) {
        self.mode = mode;
        self.compositor.set_mode(queue, mode);
    }

    /// Draws the composite over `pass`'s viewport (egui's pass in the window); nothing
    /// without targets. The pass's colour attachment must be of the destination format.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        let Some(targets) = &self.targets else {
            return;
        };
        let bind_group = if self.mode == CompositeMode::Single {
            &targets.single
        } else {
            &targets.pair
        };
        self.compositor.draw(pass, bind_group);
    }

    /// Draws the composite ([`ViewTargets::draw`]) into an offscreen image of the targets'
    /// size and reads it back (waits for the GPU): for screenshots and tests. Submit the
    /// encoder that recorded A and B first. The output texture is made on the first call and
    /// kept until the targets change.
    pub fn read_composite(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<image::RgbaImage, RenderError> {
        use wgpu::TextureFormat as F;
        let bgra = match self.destination {
            F::Rgba8Unorm | F::Rgba8UnormSrgb => false,
            F::Bgra8Unorm | F::Bgra8UnormSrgb => true,
            other => {
                return Err(RenderError::Readback(format!(
                    "a composite in {other:?} cannot be read back as RGBA"
                )));
            }
        };
        let Some(targets) = &mut self.targets else {
            return Err(no_targets());
        };
        let (width, height) = (targets.a.width, targets.a.height);
        if targets.output.is_none() {
            let mut creator = Creator::new(device, &mut self.created);
            let texture = creator.texture(&wgpu::TextureDescriptor {
                label: Some("ViewTargets::output"),
                size: wgpu::Extent3d {
                    width,
                    height,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: self.destination,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                view_formats: &[],
            });
            let view = texture.create_view(&Default::default());
            targets.output = Some((texture, view));
        }
        let Some((texture, view)) = self.targets.as_ref().and_then(|t| t.output.as_ref()) else {
            return Err(no_targets());
        };
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("ViewTargets::read_composite"),
        });
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("ViewTargets::composite_pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            self.draw(&mut pass);
        }
        queue.submit([encoder.finish()]);
        let mut image = read_texture_rgba(device, queue, texture, width, height)?;
        if bgra {
            for pixel in image.pixels_mut() {
                pixel.0.swap(0, 2);
            }
        }
        Ok(image)
    }

    /// Mean and largest per-pixel difference of A and B (reads both back: not every frame).
    pub fn difference(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<DifferenceStats, RenderError> {
        let targets = self.targets.as_ref().ok_or_else(no_targets)?;
        let a = targets.a.read_rgba(device, queue)?;
        let b = targets.b.read_rgba(device, queue)?;
        Ok(difference_stats(&a, &b))
    }

    /// [`ViewTargets::difference`] polled instead of waited for (the window's readout): both
    /// images' read-backs started now.
    pub fn start_difference(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<PendingDifference, RenderError> {
        let targets = self.targets.as_ref().ok_or_else(no_targets)?;
        Ok(PendingDifference {
            a: PendingImage::of_target(device, queue, &targets.a),
            b: PendingImage::of_target(device, queue, &targets.b),
            a_arrived: None,
        })
    }

    /// Pairs of A and B made so far: changes only when the size or MSAA does.
    pub fn targets_created(&self) -> u64 {
        self.targets_created
    }

    /// Every GPU object made so far: the compositor's at start-up, then the targets, their
    /// bind groups and the read-back output, only when the size or MSAA changes.
    pub fn resources_created(&self) -> ResourceCounts {
        self.created
    }
}

/// The difference of A and B on its way back from the GPU.
pub struct PendingDifference {
    a: PendingImage,
    b: PendingImage,
    a_arrived: Option<image::RgbaImage>,
}

impl PendingDifference {
    /// The statistics once both images have arrived (`None`: poll again next frame).
    pub fn poll(&mut self, device: &wgpu::Device) -> Option<Result<DifferenceStats, RenderError>> {
        if self.a_arrived.is_none() {
            match self.a.poll(device)? {
                Ok(a) => self.a_arrived = Some(a),
                Err(e) => return Some(Err(e)),
            }
        }
        let b = self.b.poll(device)?;
        let a = self.a_arrived.as_ref()?;
        Some(b.map(|b| difference_stats(a, &b)))
    }
}

fn no_targets() -> RenderError {
    RenderError::Readback("the view has no targets yet (ViewTargets::ensure makes them)".into())
}

impl ViewTargets {
    /// Live shader editing: the compositor's pipeline again, if `files` touch composite.wgsl's
    /// module.
    pub fn reload_shaders(
        &mut self,
        device: &wgpu::Device,
        set: &crate::render::shaders::ShaderSet,
        files: &[String],
    ) -> crate::render::shaders::ShaderReload {
        let mut creator = Creator::new(device, &mut self.created);
        self.compositor.reload(&mut creator, set, files)
    }
}

/// How far apart two images are, per pixel the largest channel difference, in 0..255.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DifferenceStats {
    pub mean: f32,
    pub max: u8,
}

pub fn difference_stats(a: &image::RgbaImage, b: &image::RgbaImage) -> DifferenceStats {
    let (mut sum, mut max, mut n) = (0u64, 0u8, 0u64);
    for (p, q) in a.pixels().zip(b.pixels()) {
        let d = (0..3).map(|c| p[c].abs_diff(q[c])).max().unwrap_or(0);
        sum += u64::from(d);
        max = max.max(d);
        n += 1;
    }
    DifferenceStats {
        mean: if n == 0 { 0.0 } else { sum as f32 / n as f32 },
        max,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn difference_stats_by_hand() {
        let a = image::RgbaImage::from_pixel(2, 1, image::Rgba([10, 20, 30, 255]));
        let mut b = a.clone();
        b.put_pixel(1, 0, image::Rgba([10, 60, 30, 255]));
        let s = difference_stats(&a, &b);
        assert_eq!(s.max, 40);
        assert!((s.mean - 20.0).abs() < 1e-6);
    }
}
