//! A first draw of each new specialised pipeline, on the builder thread, into a tiny target of
//! the formats the renderer draws into. llvmpipe compiles a pipeline's fragment code for the
//! draw state at the first draw that uses it: about 100 ms for a lit model with a few lights,
//! measured on Mesa 25 (docs/performance.md). Drawing once here moves that compile off the
//! frame. Everything it draws with is made once, at start-up.

use bytemuck::Zeroable;
use glam::Mat4;

use super::core::Creator;
use super::core::bind_groups::SceneLayouts;
use super::core::scene_target::{SceneFormat, SceneTarget};
use super::core::target::{Msaa, PassOps, RenderTarget};
use super::core::vertex::GpuVertex;
use super::frame::geometry::{frame_group, object_group};
use super::uniforms::{FrameUniforms, ObjectUniforms};

const SIDE: u32 = 8;

pub(crate) struct Warmup {
    /// One per MSAA setting: a view target (for its depth) and a scene target of the format
    /// the pipelines draw into. An 8×8 target is never refused, but if one were, its
    /// pipelines would compile at their first frame instead.
    targets: Vec<(RenderTarget, SceneTarget)>,
    frame: wgpu::BindGroup,
    object: wgpu::BindGroup,
    /// The features' groups that change nothing, by group number (shared, not made here).
    neutral: Vec<(u32, wgpu::BindGroup)>,
    vertices: wgpu::Buffer,
}

impl Warmup {
    pub fn new(
        creator: &mut Creator<'_>,
        layouts: &SceneLayouts,
        neutral: Vec<(u32, wgpu::BindGroup)>,
        format: SceneFormat,
    ) -> Self {
        let device = creator.device;
        let targets: Vec<(RenderTarget, SceneTarget)> = Msaa::ALL
            .into_iter()
            .filter_map(|msaa| {
                let view = RenderTarget::new(device, SIDE, SIDE, msaa).ok()?;
                let scene = SceneTarget::new(device, [SIDE, SIDE], msaa, format, false).ok()?;
                Some((view, scene))
            })
            .collect();
        creator.counts.textures += targets
            .iter()
            .map(|(v, s)| v.texture_count() + s.texture_count())
            .sum::<u64>();
        // Positions pass straight through to clip space: one triangle covers the target.
        let mut frame = FrameUniforms::zeroed();
        frame.view_proj = Mat4::IDENTITY;
        let mut object = ObjectUniforms::zeroed();
        object.model = Mat4::IDENTITY;
        object.normal_matrix = Mat4::IDENTITY;
        let mut object_bytes = bytemuck::bytes_of(&object).to_vec();
        object_bytes.resize(256, 0);
        let frame_buffer = creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("Warmup::frame_uniforms"),
            contents: bytemuck::bytes_of(&frame),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let object_buffer = creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("Warmup::object_uniforms"),
            contents: &object_bytes,
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let corner = |x: f32, y: f32| GpuVertex {
            position: [x, y, 0.5],
            normal: [0.0, 0.0, 1.0],
            face_center: [0.0, 0.0, 0.5],
        };
        let triangle = [corner(-1.0, -1.0), corner(3.0, -1.0), corner(-1.0, 3.0)];
        let vertices = creator.buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("Warmup::triangle"),
            contents: bytemuck::cast_slice(&triangle),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let frame = frame_group(
            creator,
            layouts,
            &frame_buffer,
            layouts.neutral_environment.binding(),
            "Warmup::frame_bind_group",
        );
        let object = object_group(
            creator,
            layouts,
            &object_buffer,
            "Warmup::object_bind_group",
        );
        Self {
            targets,
            frame,
            object,
            neutral,
            vertices,
        }
    }

    /// Draws one triangle with `pipeline` and waits for it.
    pub fn draw(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        pipeline: &wgpu::RenderPipeline,
        msaa: Msaa,
    ) {
        let Some((target, scene)) = self.targets.iter().find(|(t, _)| t.msaa == msaa) else {
            return;
        };
        // The encoder and its command buffer are transient, like every frame's.
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("Warmup::draw"),
        });
        {
            let ops = PassOps {
                colour: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                depth: wgpu::LoadOp::Clear(1.0),
                keep_depth: false,
                srgb: false,
            };
            let depth = &target.depth_view;
            let mut pass = scene.begin_pass(&mut encoder, "Warmup::pass", ops, depth, None);
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &self.frame, &[]);
            pass.set_bind_group(1, &self.object, &[0]);
            for (group, bind_group) in &self.neutral {
                pass.set_bind_group(*group, bind_group, &[]);
            }
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.draw(0..3, 0..1);
        }
        let index = queue.submit([encoder.finish()]);
        // A failed wait only means the compile may happen at the frame's first draw instead.
        let _ = device.poll(wgpu::PollType::Wait {
            submission_index: Some(index),
            timeout: None,
        });
    }
}
