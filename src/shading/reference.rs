//! A CPU ray caster that evaluates the reference equations for any pixel: what the GPU image
//! must show, and (later) what the pixel inspector explains.

use glam::{Mat4, Vec2, Vec3, Vec4Swizzles};

use super::{ShadingContext, ShadingModel, SurfaceVertex, Triangle, encode_output};
use crate::scene::{Material, Ray, Scene};

/// One object's triangles in world space.
struct WorldMesh {
    triangles: Vec<Triangle>,
    material: Material,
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
}

/// Ray-casts a scene through the same camera the renderer uses. Light markers are not included.
pub struct ReferenceRenderer<'a> {
    scene: &'a Scene,
    meshes: Vec<WorldMesh>,
    view_projection: Mat4,
    inverse_view_projection: Mat4,
    width: u32,
    height: u32,
}

impl<'a> ReferenceRenderer<'a> {
    pub fn new(scene: &'a Scene, width: u32, height: u32) -> Self {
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
                WorldMesh {
                    triangles: object
                        .mesh
                        .generate()
                        .triangles()
                        .map(|t| t.map(world))
                        .collect(),
                    material: object.material.clone(),
                }
            })
            .collect();
        let view_projection = scene
            .camera
            .view_projection(width as f32 / height.max(1) as f32);
        Self {
            scene,
            meshes,
            view_projection,
            inverse_view_projection: view_projection.inverse(),
            width,
            height,
        }
    }

    /// The reference for pixel (x, y), with y down as in images; `None` where the ray misses.
    pub fn pixel(&self, model: ShadingModel, x: u32, y: u32) -> Option<PixelReference> {
        let ray = Ray::through_pixel(
            self.inverse_view_projection,
            x as f32 + 0.5,
            y as f32 + 0.5,
            self.width,
            self.height,
        );

        let mut best: Option<(f32, usize, Triangle, Vec3)> = None;
        for (object, mesh) in self.meshes.iter().enumerate() {
            for triangle in &mesh.triangles {
                let [a, b, c] = triangle.map(|v| v.position);
                if let Some((t, bary)) = ray.hit_triangle(a, b, c)
                    && best.as_ref().is_none_or(|b| t < b.0)
                {
                    best = Some((t, object, *triangle, bary));
                }
            }
        }
        let (t, object, triangle, bary) = best?;
        let mesh = &self.meshes[object];
        let ctx = self.context();
        let colour = model.shade(&triangle, bary, &mesh.material, &ctx);
        Some(PixelReference {
            colour: encode_output(colour, ctx.term.encoding(self.scene.settings.output)),
            object,
            triangle,
            bary,
            point: ray.at(t),
            edge_distance_px: self.edge_distance_px(&triangle, x, y),
        })
    }

    pub fn context(&self) -> ShadingContext<'a> {
        ShadingContext::new(
            &self.scene.lights,
            self.scene.camera.position,
            &self.scene.settings,
        )
    }

    /// Where a world point lands in pixel coordinates (y down).
    pub fn to_pixel(&self, world: Vec3) -> Option<Vec2> {
        let clip = self.view_projection * world.extend(1.0);
        if clip.w <= 0.0 {
            return None;
        }
        let ndc = clip.xy() / clip.w;
        Some(Vec2::new(
            (ndc.x + 1.0) * 0.5 * self.width as f32,
            (1.0 - ndc.y) * 0.5 * self.height as f32,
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

fn distance_to_segment(p: Vec2, a: Vec2, b: Vec2) -> f32 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared().max(1e-12)).clamp(0.0, 1.0);
    (a + ab * t - p).length()
}
