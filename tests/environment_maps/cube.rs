//! Cube maps read on the CPU: the direction of a texel and a direction's bilinear value, by
//! the cube-map table of the Vulkan / D3D / GL specifications (face order +X −X +Y −Y +Z −Z),
//! written here independently of the shaders. The α = 0 check (prefiltered.rs) holds only if
//! the shaders' faces are where the hardware samples them.

use glam::Vec3;
use shadelab::render::GpuMemoryBudget;
use shadelab::render::environment::readback::read_half_texels;
use shadelab::render::environment::{EnvironmentMapSettings, EnvironmentMaps};
use shadelab::scene::EnvironmentImage;

use crate::common::gpu;

/// One face and mip of a cube, RGB, row by row.
pub struct Face {
    pub side: u32,
    pub texels: Vec<Vec3>,
}

/// All six faces of one mip.
pub struct Cube {
    pub faces: Vec<Face>,
}

pub fn read_cube(texture: &wgpu::Texture, mip: u32) -> Cube {
    let g = gpu();
    let faces = (0..6)
        .map(|layer| {
            let values = read_half_texels(&g.device, &g.queue, texture, layer, mip, 4)
                .expect("read a cube face back");
            Face {
                side: (texture.width() >> mip).max(1),
                texels: values
                    .chunks_exact(4)
                    .map(|c| Vec3::new(c[0], c[1], c[2]))
                    .collect(),
            }
        })
        .collect();
    Cube { faces }
}

/// The direction through (u, v) ∈ [0, 1]² of `face` (v down).
pub fn face_direction(face: usize, u: f32, v: f32) -> Vec3 {
    let (a, b) = (2.0 * u - 1.0, 2.0 * v - 1.0);
    match face {
        0 => Vec3::new(1.0, -b, -a),
        1 => Vec3::new(-1.0, -b, a),
        2 => Vec3::new(a, 1.0, b),
        3 => Vec3::new(a, -1.0, -b),
        4 => Vec3::new(a, -b, 1.0),
        _ => Vec3::new(-a, -b, -1.0),
    }
    .normalize()
}

pub fn texel_direction(face: usize, x: u32, y: u32, side: u32) -> Vec3 {
    face_direction(
        face,
        (x as f32 + 0.5) / side as f32,
        (y as f32 + 0.5) / side as f32,
    )
}

/// (u, v) of `d` on `face` (its major axis).
fn face_uv(face: usize, d: Vec3) -> (f32, f32) {
    let (a, b, m) = match face {
        0 => (-d.z, -d.y, d.x),
        1 => (d.z, -d.y, -d.x),
        2 => (d.x, d.z, d.y),
        3 => (d.x, -d.z, -d.y),
        4 => (d.x, -d.y, d.z),
        _ => (-d.x, -d.y, -d.z),
    };
    ((a / m + 1.0) / 2.0, (b / m + 1.0) / 2.0)
}

impl Cube {
    /// Bilinear within each face whose axis is `d`'s largest (clamped at the face's edge), and
    /// averaged over the faces tied for it: on an edge or a corner the faces that meet there
    /// share it, as seamless cube filtering does.
    pub fn sample(&self, d: Vec3) -> Vec3 {
        let major = d.abs().max_element();
        let mut sum = Vec3::ZERO;
        let mut count = 0.0;
        for face in 0..6 {
            let axis = [d.x, -d.x, d.y, -d.y, d.z, -d.z][face];
            if axis < major * (1.0 - 1e-5) {
                continue;
            }
            let f = &self.faces[face];
            let (u, v) = face_uv(face, d);
            let s = f.side as f32;
            let x = (u * s - 0.5).clamp(0.0, s - 1.0);
            let y = (v * s - 0.5).clamp(0.0, s - 1.0);
            let (x0, y0) = (x.floor() as u32, y.floor() as u32);
            let (x1, y1) = ((x0 + 1).min(f.side - 1), (y0 + 1).min(f.side - 1));
            let (fx, fy) = (x - x0 as f32, y - y0 as f32);
            let at = |i: u32, j: u32| f.texels[(j * f.side + i) as usize];
            let top = at(x0, y0).lerp(at(x1, y0), fx);
            let bottom = at(x0, y1).lerp(at(x1, y1), fx);
            sum += top.lerp(bottom, fy);
            count += 1.0;
        }
        sum / count
    }
}

/// `image` prepared with `settings` on the test device, with its maps.
pub fn prepared(image: &EnvironmentImage, settings: &EnvironmentMapSettings) -> EnvironmentMaps {
    let g = gpu();
    let mut maps = EnvironmentMaps::new(&g.device, &g.queue).expect("environment pipelines");
    let budget = GpuMemoryBudget::for_adapter(&g.adapter.get_info());
    let started = std::time::Instant::now();
    assert!(maps.prepare_now(image, settings, &budget).expect("prepare"));
    g.device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("wait for the GPU");
    eprintln!(
        "prepared {}×{} in {:.2} s (wall, submit to idle)",
        image.width,
        image.height,
        started.elapsed().as_secs_f64()
    );
    maps
}

/// Channel-wise relative error of `got` against `want`, the channel's own value the scale.
pub fn relative(got: Vec3, want: Vec3) -> f32 {
    ((got - want).abs() / want.abs().max(Vec3::splat(1e-12))).max_element()
}

/// The solid-angle-weighted mean radiance of `image`: the mean over directions of every
/// lobe mip, and the scale an error is read against where the value itself is dark.
pub fn mean_radiance(image: &EnvironmentImage) -> Vec3 {
    let mut sum = glam::DVec3::ZERO;
    for y in 0..image.height {
        let omega = shadelab::shading::ibl::texel_solid_angle(image.width, image.height, y);
        for x in 0..image.width {
            sum += image.texel(x, y).as_dvec3() * omega;
        }
    }
    (sum / (4.0 * std::f64::consts::PI)).as_vec3()
}
