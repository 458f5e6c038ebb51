//! The split view offscreen: two shading models (or draw modes) of one frame, each rendered into its own
//! target, then composited side by side or as a difference heat map. The window does this in
//! its paint callback; these split targets are the same composite for screenshots and tests.

use super::{
    CompositeMode, Compositor, DrawMode, Msaa, RenderError, RenderTarget, Renderer,
    read_texture_rgba,
};
use crate::scene::Scene;

/// Targets for A, B and the composited result, made once for a size.
pub struct SplitTargets {
    pub a: RenderTarget,
    pub b: RenderTarget,
    output: RenderTarget,
    compositor: Compositor,
    bind_group: wgpu::BindGroup,
}

impl SplitTargets {
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        msaa: Msaa,
    ) -> Result<Self, RenderError> {
        let a = RenderTarget::new(device, width, height, msaa)?;
        let b = RenderTarget::new(device, width, height, msaa)?;
        let output = RenderTarget::new(device, width, height, Msaa::Off)?;
        let compositor = Compositor::new(device, super::COLOR_FORMAT);
        let bind_group = compositor.bind_pair(device, &a, &b);
        Ok(Self {
            a,
            b,
            output,
            compositor,
            bind_group,
        })
    }

    /// Renders `scene` with models (or draw modes) `a` and `b`, composites them with `mode`,
    /// and reads the result back.
    pub fn render(
        &self,
        renderer: &mut Renderer,
        scene: &Scene,
        a: impl Into<DrawMode>,
        b: impl Into<DrawMode>,
        mode: CompositeMode,
    ) -> Result<image::RgbaImage, RenderError> {
        let device = renderer.device().clone();
        let queue = renderer.queue().clone();
        let (a, b) = (a.into(), b.into());
        renderer.prepare(scene, &super::FramePlan::of(&self.a, &[a, b]))?;
        self.compositor.set_mode(&queue, mode);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("SplitTargets::render"),
        });
        renderer.encode_mode(&mut encoder, a, &self.a);
        renderer.encode_mode(&mut encoder, b, &self.b);
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("SplitTargets::composite_pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &self.output.color_view,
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
            self.compositor.draw(&mut pass, &self.bind_group);
        }
        queue.submit([encoder.finish()]);
        read_texture_rgba(
            &device,
            &queue,
            &self.output.color,
            self.output.width,
            self.output.height,
        )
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
