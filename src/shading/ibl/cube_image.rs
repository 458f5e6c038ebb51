//! Cube maps and the DFG table as the GPU samples them, on the CPU: the maps read back from the
//! GPU (`render::environment::readback`), sampled here as WebGPU samples a `texture_cube` and a
//! `texture_2d` with a linear, clamped sampler. Written from the specifications (WebGPU takes
//! Vulkan's cube-map table: face order +X −X +Y −Y +Z −Z, (u, v) with v down), sharing no code
//! with the shaders; [`super::split_sum`] reads the maps through it.

use glam::{Vec2, Vec3};

/// Why a cube or a table cannot be built from the texels given.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CubeImageError {
    #[error(
        "a cube needs at least one mip and a face side of at least 1 (got side {side}, {mips} mips)"
    )]
    Empty { side: u32, mips: usize },
    #[error(
        "mip {mip} face {face} holds {got} texels, expected {expected} ({side}² at that mip): \
         read each face of each mip whole"
    )]
    FaceSize {
        mip: usize,
        face: usize,
        got: usize,
        expected: usize,
        side: u32,
    },
    #[error("the DFG table holds {got} entries, expected {expected} ({size}²)")]
    TableSize {
        got: usize,
        expected: usize,
        size: usize,
    },
}

/// The face `d` (not zero) falls on and its (u, v) ∈ [0, 1]² there, by the cube-map table:
///
/// | face | major axis | u from | v from |
/// |---|---|---|---|
/// | 0 +X | x | −z | −y |
/// | 1 −X | −x | +z | −y |
/// | 2 +Y | y | +x | +z |
/// | 3 −Y | −y | +x | −z |
/// | 4 +Z | z | +x | −y |
/// | 5 −Z | −z | −x | −y |
///
/// u = (s/|m| + 1)/2, v = (t/|m| + 1)/2. Ties (an edge or a corner) go to z, then y, then x,
/// as D3D10 and Mesa's samplers break them; any face is right there up to rounding.
pub fn cube_face_uv(d: Vec3) -> (usize, Vec2) {
    let a = d.abs();
    let (face, s, t, m) = if a.z >= a.x && a.z >= a.y {
        if d.z >= 0.0 {
            (4, d.x, -d.y, a.z)
        } else {
            (5, -d.x, -d.y, a.z)
        }
    } else if a.y >= a.x {
        if d.y >= 0.0 {
            (2, d.x, d.z, a.y)
        } else {
            (3, d.x, -d.z, a.y)
        }
    } else if d.x >= 0.0 {
        (0, -d.z, -d.y, a.x)
    } else {
        (1, d.z, -d.y, a.x)
    };
    (face, Vec2::new((s / m + 1.0) * 0.5, (t / m + 1.0) * 0.5))
}

/// The (unnormalised) direction through (u, v) of `face`: [`cube_face_uv`]'s inverse. (u, v)
/// outside [0, 1] reach past the face's edge, into its neighbour.
pub fn cube_face_direction(face: usize, uv: Vec2) -> Vec3 {
    let (a, b) = (2.0 * uv.x - 1.0, 2.0 * uv.y - 1.0);
    match face {
        0 => Vec3::new(1.0, -b, -a),
        1 => Vec3::new(-1.0, -b, a),
        2 => Vec3::new(a, 1.0, b),
        3 => Vec3::new(a, -1.0, -b),
        4 => Vec3::new(a, -b, 1.0),
        _ => Vec3::new(-a, -b, -1.0),
    }
}

/// One mip: six faces of `side`², each row by row.
#[derive(Clone, Debug, PartialEq)]
struct Mip {
    side: u32,
    faces: [Vec<Vec3>; 6],
}

impl Mip {
    fn texel(&self, face: usize, x: u32, y: u32) -> Vec3 {
        self.faces[face][(y * self.side + x) as usize]
    }

    /// Texel (x, y) of `face`, where x or y may be one past an edge: a texel past one edge is
    /// the neighbouring face's texel there (the direction of its centre, extrapolated, falls
    /// inside that texel); a texel past two (a corner) is the mean of the quad's three others,
    /// `others`, as the Vulkan specification's seamless filtering has it.
    fn tap(&self, face: usize, x: i64, y: i64) -> Option<Vec3> {
        let s = i64::from(self.side);
        let inside = |c: i64| (0..s).contains(&c);
        match (inside(x), inside(y)) {
            (true, true) => Some(self.texel(face, x as u32, y as u32)),
            (false, false) => None,
            _ => {
                let centre = Vec2::new(x as f32 + 0.5, y as f32 + 0.5) / s as f32;
                let (other, uv) = cube_face_uv(cube_face_direction(face, centre));
                let at = |c: f32| ((c * s as f32).floor() as i64).clamp(0, s - 1) as u32;
                Some(self.texel(other, at(uv.x), at(uv.y)))
            }
        }
    }

    /// Bilinear between the four texel centres around `d`, across face edges.
    fn sample(&self, d: Vec3) -> Vec3 {
        let (face, uv) = cube_face_uv(d);
        let s = self.side as f32;
        let (x, y) = (uv.x * s - 0.5, uv.y * s - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let quad = [(x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1)];
        let taps = quad.map(|(i, j)| self.tap(face, i, j));
        let known: Vec<Vec3> = taps.iter().flatten().copied().collect();
        let corner = known.iter().sum::<Vec3>() / known.len().max(1) as f32;
        let [t00, t10, t01, t11] = taps.map(|t| t.unwrap_or(corner));
        t00.lerp(t10, fx).lerp(t01.lerp(t11, fx), fy)
    }
}

/// A cube map with its mips, linear RGB: what one of the environment's cubes holds.
#[derive(Clone, Debug, PartialEq)]
pub struct CubeImage {
    mips: Vec<Mip>,
}

impl CubeImage {
    /// The renderer's source cube for `image` on the CPU: mip 0 the equirect sampled
    /// bilinearly at each texel's direction (`fs_to_cube`), each further mip the mean of the
    /// four texels under it (`fs_downsample`), down to 1².
    pub fn source_of(image: &crate::scene::EnvironmentImage, side: u32) -> Self {
        let side = side.max(1);
        let mut mips = vec![Mip {
            side,
            faces: std::array::from_fn(|face| {
                (0..side * side)
                    .map(|i| {
                        let uv = Vec2::new(
                            ((i % side) as f32 + 0.5) / side as f32,
                            ((i / side) as f32 + 0.5) / side as f32,
                        );
                        let d = cube_face_direction(face, uv).normalize();
                        super::equirect::sample(image, d, 0.0)
                    })
                    .collect()
            }),
        }];
        while let Some(last) = mips.last().filter(|m| m.side > 1) {
            let s = last.side / 2;
            let faces = std::array::from_fn(|face| {
                let parent = &last.faces[face];
                let at = |x: u32, y: u32| parent[(y * last.side + x) as usize];
                (0..s * s)
                    .map(|i| {
                        let (x, y) = (2 * (i % s), 2 * (i / s));
                        (at(x, y) + at(x + 1, y) + at(x, y + 1) + at(x + 1, y + 1)) * 0.25
                    })
                    .collect()
            });
            mips.push(Mip { side: s, faces });
        }
        Self { mips }
    }

    /// A cube of mip-0 side `side` from `mips[m][face]` (face order +X −X +Y −Y +Z −Z), each
    /// face `max(side >> m, 1)`² texels row by row (v down).
    pub fn new(side: u32, mips: Vec<[Vec<Vec3>; 6]>) -> Result<Self, CubeImageError> {
        if side == 0 || mips.is_empty() {
            return Err(CubeImageError::Empty {
                side,
                mips: mips.len(),
            });
        }
        let mips = mips
            .into_iter()
            .enumerate()
            .map(|(m, faces)| {
                let s = (side >> m).max(1);
                let expected = (s * s) as usize;
                if let Some((face, f)) = faces.iter().enumerate().find(|(_, f)| f.len() != expected)
                {
                    return Err(CubeImageError::FaceSize {
                        mip: m,
                        face,
                        got: f.len(),
                        expected,
                        side: s,
                    });
                }
                Ok(Mip { side: s, faces })
            })
            .collect::<Result<_, _>>()?;
        Ok(Self { mips })
    }

    /// A cube whose texel (x, y) of `face` at mip m is `texel(m, face, x, y)`.
    pub fn from_fn(side: u32, mips: u32, texel: impl Fn(u32, usize, u32, u32) -> Vec3) -> Self {
        let mips = (0..mips.max(1))
            .map(|m| {
                let s = (side.max(1) >> m).max(1);
                Mip {
                    side: s,
                    faces: std::array::from_fn(|face| {
                        (0..s * s).map(|i| texel(m, face, i % s, i / s)).collect()
                    }),
                }
            })
            .collect();
        Self { mips }
    }

    pub fn mip_count(&self) -> u32 {
        self.mips.len() as u32
    }

    /// The face side at mip 0.
    pub fn side(&self) -> u32 {
        self.mips[0].side
    }

    /// The value towards `d` at level `mip` as `textureSampleLevel` with a linear sampler
    /// gives it: the level clamped to the cube's mips, bilinear between the four texel centres
    /// around `d` within the two mips around it, then linear between those mips.
    ///
    /// Across a face's edge it filters as seamless cube sampling does (Vulkan's, which WebGPU
    /// requires): a tap past the edge reads the neighbouring face. Clamping at the edge instead
    /// would differ within half a texel of every edge, where a sphere's reflections do pass.
    pub fn sample(&self, d: Vec3, mip: f32) -> Vec3 {
        let last = (self.mips.len() - 1) as f32;
        let level = if mip.is_nan() {
            0.0
        } else {
            mip.clamp(0.0, last)
        };
        let below = level.floor();
        let f = level - below;
        let low = self.mips[below as usize].sample(d);
        if f <= 0.0 {
            return low;
        }
        low.lerp(self.mips[below as usize + 1].sample(d), f)
    }
}

/// The split-sum DFG table as the GPU samples it: (A, B) at texel centres, N·V along x and α
/// down y, bilinear with clamp-to-edge.
#[derive(Clone, Debug, PartialEq)]
pub struct Dfg {
    size: usize,
    /// Row-major, `entries[j·size + i]`.
    entries: Vec<Vec2>,
}

impl Dfg {
    pub fn new(size: usize, entries: Vec<Vec2>) -> Result<Self, CubeImageError> {
        if size == 0 || entries.len() != size * size {
            return Err(CubeImageError::TableSize {
                got: entries.len(),
                expected: size * size,
                size,
            });
        }
        Ok(Self { size, entries })
    }

    /// The CPU's own table (`shading::ibl::dfg`), laid out as the GPU's.
    pub fn from_table(table: &super::DfgTable) -> Self {
        Self {
            size: table.size,
            entries: table.entries.iter().map(|&e| Vec2::from(e)).collect(),
        }
    }

    pub fn size(&self) -> usize {
        self.size
    }

    /// (A, B) at texture coordinates (u, v) = (N·V, α), as `textureSampleLevel` gives them.
    pub fn sample(&self, uv: Vec2) -> Vec2 {
        let s = self.size as f32;
        let last = self.size - 1;
        let x = (uv.x * s - 0.5).clamp(0.0, last as f32);
        let y = (uv.y * s - 0.5).clamp(0.0, last as f32);
        let (x0, y0) = (x.floor() as usize, y.floor() as usize);
        let (x1, y1) = ((x0 + 1).min(last), (y0 + 1).min(last));
        let (fx, fy) = (x - x0 as f32, y - y0 as f32);
        let at = |i: usize, j: usize| self.entries[j * self.size + i];
        at(x0, y0)
            .lerp(at(x1, y0), fx)
            .lerp(at(x0, y1).lerp(at(x1, y1), fx), fy)
    }
}

#[cfg(test)]
#[path = "cube_image_tests.rs"]
mod tests;
