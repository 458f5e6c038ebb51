//! The prepared frame's objects as the GPU draws them: the frame uniforms (group 0), one slot
//! of object uniforms per draw (group 1, at a dynamic offset), the draw list and the meshes'
//! buffers. Every pass that draws the scene's objects — the scene pass, the shadow maps' depth
//! passes, SSAO's pre-pass, the wireframe — draws them from here.

use crate::render::core::Creator;
use crate::render::core::bind_groups::{EnvironmentBinding, SceneGroup, SceneLayouts};
use crate::render::error::RenderError;
use crate::render::markers::{BOXES_PER_MARKER, marker_boxes};
use crate::render::mesh_cache::{GpuMesh, MeshCache};
use crate::render::uniforms::{EnvironmentUniform, FrameUniforms, ObjectUniforms};
use crate::scene::{Light, MAX_LIGHTS, MeshKind, Scene};

/// Objects one frame can draw (light markers come on top of these).
pub const MAX_OBJECTS: usize = 256;
const OBJECT_SLOTS: usize = MAX_OBJECTS + MAX_LIGHTS * BOXES_PER_MARKER;
/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
const OBJECT_SLOT_SIZE: u64 = 256;
const MARKER_MESH: MeshKind = MeshKind::Cube { subdivisions: 1 };

/// One draw of the prepared frame.
#[derive(Clone)]
pub(crate) struct Draw {
    pub mesh: MeshKind,
    slot: u32,
    /// A scene object, lit by the model (not a light marker).
    pub lit: bool,
    /// Drawn into the shadow maps (never a light marker).
    pub casts: bool,
    /// Its transform mirrors: drawn with its mesh's reversed triangles ([`draw_mesh`]).
    pub mirrored: bool,
}

/// Which of the frame's draws a pass wants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Objects {
    /// Everything: the scene's objects and the light markers.
    All,
    /// The scene's objects, which the models light.
    Lit,
    /// The objects that cast shadows.
    Casters,
}

impl Draw {
    /// Its object slot: for a scene object, its index in `scene.objects` (they come first, in
    /// order), which the shadow maps' culling names casters by.
    pub fn slot(&self) -> usize {
        self.slot as usize
    }
}

impl Objects {
    fn wants(self, draw: &Draw) -> bool {
        match self {
            Objects::All => true,
            Objects::Lit => draw.lit,
            Objects::Casters => draw.casts,
        }
    }
}

pub(crate) struct SceneGeometry {
    frame_buffer: wgpu::Buffer,
    frame_group: wgpu::BindGroup,
    object_buffer: wgpu::Buffer,
    object_group: wgpu::BindGroup,
    meshes: MeshCache,
    /// Reused every frame: the object slots' bytes and the draw list.
    object_bytes: Vec<u8>,
    draws: Vec<Draw>,
    kinds: Vec<MeshKind>,
    mirrored_kinds: Vec<MeshKind>,
}

impl SceneGeometry {
    pub fn new(creator: &mut Creator<'_>, layouts: &SceneLayouts) -> Self {
        let frame_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("SceneGeometry::frame_uniforms"),
            size: std::mem::size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let object_buffer = creator.buffer(&wgpu::BufferDescriptor {
            label: Some("SceneGeometry::object_uniforms"),
            size: OBJECT_SLOT_SIZE * OBJECT_SLOTS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_group = frame_group(
            creator,
            layouts,
            &frame_buffer,
            layouts.neutral_environment.binding(),
            "SceneGeometry::frame_group",
        );
        let object_group = object_group(
            creator,
            layouts,
            &object_buffer,
            "SceneGeometry::object_group",
        );
        Self {
            frame_buffer,
            frame_group,
            object_buffer,
            object_group,
            meshes: MeshCache::default(),
            object_bytes: Vec::with_capacity(OBJECT_SLOT_SIZE as usize * OBJECT_SLOTS),
            draws: Vec::with_capacity(OBJECT_SLOTS),
            kinds: Vec::with_capacity(OBJECT_SLOTS),
            mirrored_kinds: Vec::with_capacity(OBJECT_SLOTS),
        }
    }

    /// Writes the frame's uniforms and one object slot per draw, and makes sure every mesh it
    /// draws is on the GPU (a mesh the cache has not seen is uploaded now, once).
    pub fn prepare(
        &mut self,
        creator: &mut Creator<'_>,
        queue: &wgpu::Queue,
        scene: &Scene,
        aspect: f32,
    ) -> Result<(), RenderError> {
        if scene.objects.len() > MAX_OBJECTS {
            return Err(RenderError::TooManyObjects {
                count: scene.objects.len(),
                max: MAX_OBJECTS,
            });
        }
        self.draws.clear();
        self.object_bytes.clear();
        for object in &scene.objects {
            let mut uniforms = ObjectUniforms::new(&object.transform, &object.material);
            uniforms.receives_shadows = u32::from(object.receives_shadows);
            let mirrored = object.transform.mirrors();
            self.push(
                uniforms,
                object.mesh.clone(),
                true,
                object.casts_shadows,
                mirrored,
            );
        }
        if scene.settings.show_light_markers {
            for light in Light::active(&scene.lights) {
                for transform in marker_boxes(light, scene.settings.light_marker_size) {
                    let uniforms = ObjectUniforms::unlit(&transform, light.diffuse);
                    self.push(uniforms, MARKER_MESH, false, false, transform.mirrors());
                }
            }
        }
        self.kinds.clear();
        self.kinds.extend(self.draws.iter().map(|d| d.mesh.clone()));
        self.mirrored_kinds.clear();
        let mirrored = self.draws.iter().filter(|d| d.mirrored);
        self.mirrored_kinds.extend(mirrored.map(|d| d.mesh.clone()));
        self.meshes
            .ensure(creator, &self.kinds, &self.mirrored_kinds)?;
        queue.write_buffer(
            &self.frame_buffer,
            0,
            bytemuck::bytes_of(&FrameUniforms::new(scene, aspect)),
        );
        if !self.object_bytes.is_empty() {
            queue.write_buffer(&self.object_buffer, 0, &self.object_bytes);
        }
        Ok(())
    }

    fn push(
        &mut self,
        uniforms: ObjectUniforms,
        mesh: MeshKind,
        lit: bool,
        casts: bool,
        mirrored: bool,
    ) {
        let slot = self.draws.len() as u32;
        self.object_bytes
            .extend_from_slice(bytemuck::bytes_of(&uniforms));
        self.object_bytes
            .resize((slot as usize + 1) * OBJECT_SLOT_SIZE as usize, 0);
        self.draws.push(Draw {
            mesh,
            slot,
            lit,
            casts,
            mirrored,
        });
    }

    /// Writes the environment's part of the frame uniforms, after [`SceneGeometry::prepare`]
    /// wrote the rest with the environment off.
    pub fn write_environment(&self, queue: &wgpu::Queue, environment: &EnvironmentUniform) {
        queue.write_buffer(
            &self.frame_buffer,
            FrameUniforms::ENVIRONMENT_OFFSET,
            bytemuck::bytes_of(environment),
        );
    }

    /// Makes the frame group again over `environment`'s maps: when they change (an
    /// environment first prepared, or one of another size), never in a steady frame.
    pub fn bind_environment(
        &mut self,
        creator: &mut Creator<'_>,
        layouts: &SceneLayouts,
        environment: EnvironmentBinding<'_>,
    ) {
        self.frame_group = frame_group(
            creator,
            layouts,
            &self.frame_buffer,
            environment,
            "SceneGeometry::frame_group",
        );
    }

    /// Sets the frame uniforms' group ([`SceneGroup::Frame`]).
    pub fn bind_frame(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(SceneGroup::Frame.index(), &self.frame_group, &[]);
    }

    /// The draws `which` selects, each with its mesh's buffers (a mesh the device refused is
    /// left out).
    pub fn draws(&self, which: Objects) -> impl Iterator<Item = (&Draw, &GpuMesh)> + Clone {
        self.draws
            .iter()
            .filter(move |d| which.wants(d))
            .filter_map(|d| Some((d, self.meshes.get(&d.mesh)?)))
    }

    /// Sets the object uniforms' group ([`SceneGroup::Object`]) to `draw`'s slot.
    pub fn bind_object(&self, pass: &mut wgpu::RenderPass<'_>, draw: &Draw) {
        let offset = draw.slot * OBJECT_SLOT_SIZE as u32;
        pass.set_bind_group(SceneGroup::Object.index(), &self.object_group, &[offset]);
    }

    /// Draws the objects `which` selects with their smooth (indexed) meshes, with the frame
    /// and object groups set; the pass's pipeline and its other groups are the caller's.
    pub fn draw_indexed(&self, pass: &mut wgpu::RenderPass<'_>, which: Objects) {
        self.bind_frame(pass);
        for (draw, mesh) in self.draws(which) {
            self.bind_object(pass, draw);
            draw_mesh(pass, draw, mesh);
        }
    }

    /// GPU buffers created for meshes since start-up.
    pub fn mesh_buffers_created(&self) -> u64 {
        self.meshes.buffers_created
    }
}

/// The frame group ([`SceneGroup::Frame`]) over `buffer`, a [`FrameUniforms`], and
/// `environment`'s maps.
pub(crate) fn frame_group(
    creator: &mut Creator<'_>,
    layouts: &SceneLayouts,
    buffer: &wgpu::Buffer,
    environment: EnvironmentBinding<'_>,
    label: &str,
) -> wgpu::BindGroup {
    let view = |binding, view| wgpu::BindGroupEntry {
        binding,
        resource: wgpu::BindingResource::TextureView(view),
    };
    creator.bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout: &layouts.frame,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            },
            view(1, environment.irradiance),
            view(2, environment.prefiltered),
            view(3, environment.dfg),
            view(4, environment.lobe),
            wgpu::BindGroupEntry {
                binding: 5,
                resource: wgpu::BindingResource::Sampler(environment.sampler),
            },
            view(6, environment.source),
        ],
    })
}

/// The object group ([`SceneGroup::Object`]) over `buffer`: one [`ObjectUniforms`] at the
/// dynamic offset a draw sets.
pub(crate) fn object_group(
    creator: &mut Creator<'_>,
    layouts: &SceneLayouts,
    buffer: &wgpu::Buffer,
    label: &str,
) -> wgpu::BindGroup {
    creator.bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout: &layouts.object,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                buffer,
                offset: 0,
                size: wgpu::BufferSize::new(std::mem::size_of::<ObjectUniforms>() as u64),
            }),
        }],
    })
}

/// `draw`'s mesh as indexed triangles, reversed where the draw mirrors.
pub(crate) fn draw_mesh(pass: &mut wgpu::RenderPass<'_>, draw: &Draw, mesh: &GpuMesh) {
    let indices = match (&mesh.mirrored, draw.mirrored) {
        (Some(mirrored), true) => &mirrored.indices,
        _ => &mesh.indices,
    };
    pass.set_vertex_buffer(0, mesh.vertices.slice(..));
    pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
    pass.draw_indexed(0..mesh.index_count, 0, 0..1);
}

/// `draw`'s mesh with three vertices of its own per triangle (Flat, the wireframe's edges),
/// reversed where the draw mirrors.
pub(crate) fn draw_per_face(pass: &mut wgpu::RenderPass<'_>, draw: &Draw, mesh: &GpuMesh) {
    pass.set_vertex_buffer(0, mesh.per_face.slice(..));
    match (&mesh.mirrored, draw.mirrored) {
        (Some(mirrored), true) => {
            pass.set_index_buffer(mirrored.per_face.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..mesh.per_face_count, 0, 0..1);
        }
        _ => pass.draw(0..mesh.per_face_count, 0..1),
    }
}
