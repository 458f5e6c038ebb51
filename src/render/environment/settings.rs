//! What an environment's maps are made at, and the sizes and memory that follow from an
//! image of a given size.

use crate::render::memory_budget::Need;
use crate::shading::ibl::{prefiltered_alpha_mip, prefiltered_mip_alpha};

/// The DFG table's side: the CPU table's (`shading::ibl::DFG_SIZE`), texel for texel.
pub const DFG_TABLE_SIZE: u32 = crate::shading::ibl::DFG_SIZE as u32;
/// The DFG table's base sample count per texel (more towards grazing, as the CPU table).
pub const DFG_TABLE_SAMPLES: u32 = crate::shading::ibl::dfg::DFG_SAMPLES;

/// The lobe cube's face side at mip 0 (Phong and Blinn-Phong's environment, whatever the image's
/// size: its sharpest lobe, n = 2048, is about two 128² texels across, σ ≈ 1.3°).
pub const LOBE_SIZE: u32 = 128;
/// The lobe cube's mips, 128² down to 2²: mip m holds the environment convolved with
/// cos^n at n = [`lobe_exponent`]`(m)`.
pub const LOBE_MIPS: u32 = 7;

/// The cosine-power exponent of lobe mip `mip`: 2048 / 4^mip (2048, 512, 128, 32, 8, 2, 0.5).
/// A quarter of the exponent halves the lobe's width (σ ≈ 1/√n), as a mip halves the texels.
pub fn lobe_exponent(mip: u32) -> f32 {
    2048.0 / 4f32.powi(mip as i32)
}

/// The lobe mip whose exponent is `exponent` (fractional: blend the two around it), clamped to
/// the chain: log4(2048 / n).
pub fn exponent_lobe_mip(exponent: f32) -> f32 {
    ((2048.0 / exponent.max(1e-6)).log2() / 2.0).clamp(0.0, (LOBE_MIPS - 1) as f32)
}

/// Points per axis of lobe mip 0's grid over the source cube (n = 2048, out to ±4σ: a step of
/// 1.4 source texels at 128²): 64 reads a texel.
pub const LOBE_GRID: u32 = 8;

/// The first lobe mip summed over the irradiance's blocks of texels (their moments, at each
/// block's radiance centroid) rather than over the texels themselves: from n = 128 (σ ≈ 5°) a
/// lobe is wide against a block (2.8°), and has too many texels to visit (docs/environments.md).
pub const LOBE_FIRST_BLOCKS: u32 = 2;

/// The preparation's own settings (not the scene's: intensity and rotation are applied where
/// the maps are read, so changing them prepares nothing).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EnvironmentMapSettings {
    /// The irradiance cube's face side.
    pub irradiance_size: u32,
    /// Blocks across the equirect for the irradiance convolution (each block's first moment
    /// stands for its texels; `irradiance.wgsl`): more is closer to the sum over every texel
    /// and slower. Clamped to the image's width.
    pub moment_columns: u32,
    /// The source and prefiltered cubes' mip-0 side; `None`: a quarter of the image's width
    /// (its texels' angular size), rounded up to a power of two, within 16..=512.
    pub specular_size: Option<u32>,
    /// Mips of the prefiltered cube, at GGX α = (mip / (mips − 1))²: mip 0 the mirror, the
    /// last α = 1. Within 2..=the source's mip count.
    pub specular_mips: u32,
    /// GGX samples per prefiltered texel (at α = 0.4 on the lobby the mean error against a
    /// quadrature is 3.8 % with 128, 1.5 % with 512, 0.7 % with 2048; docs/environments.md).
    pub specular_samples: u32,
}

impl Default for EnvironmentMapSettings {
    fn default() -> Self {
        Self {
            irradiance_size: 32,
            moment_columns: 128,
            specular_size: None,
            specular_mips: 6,
            specular_samples: 512,
        }
    }
}

/// The sizes of everything made for one image size and settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MapSizes {
    /// The equirect's size.
    pub width: u32,
    pub height: u32,
    /// Equirect texels per irradiance block along each axis, and the blocks across and down.
    pub block: u32,
    pub blocks: [u32; 2],
    pub irradiance: u32,
    /// The source cube's mip-0 side (the prefiltered cube's too) and its full mip count.
    pub specular: u32,
    pub source_mips: u32,
    pub specular_mips: u32,
    pub specular_samples: u32,
    /// The lobe cube's mip-0 side ([`LOBE_SIZE`]) and its mips ([`LOBE_MIPS`]).
    pub lobe: u32,
    pub lobe_mips: u32,
}

/// Bytes per texel of the formats used.
const RGBA32F: u64 = 16;
const RGBA16F: u64 = 8;
const RG16F: u64 = 4;

impl MapSizes {
    pub fn of(width: u32, height: u32, settings: &EnvironmentMapSettings) -> Self {
        let block = width
            .div_ceil(settings.moment_columns.clamp(1, width.max(1)))
            .max(1);
        let specular = settings
            .specular_size
            .unwrap_or_else(|| (width / 4).max(1).next_power_of_two())
            .clamp(16, 512)
            .next_power_of_two();
        let source_mips = specular.ilog2() + 1;
        Self {
            width,
            height,
            block,
            blocks: [width.div_ceil(block), height.div_ceil(block)],
            irradiance: settings.irradiance_size.clamp(1, 256),
            specular,
            source_mips,
            specular_mips: settings.specular_mips.clamp(2, source_mips),
            specular_samples: settings.specular_samples.clamp(1, 4096),
            lobe: LOBE_SIZE,
            lobe_mips: LOBE_MIPS,
        }
    }

    /// The strip's mip-0 side: the source, prefiltered and lobe faces are drawn into it, a mip
    /// at a time (a viewport per face), so it is as large as the largest of them.
    pub fn strip_side(&self) -> u32 {
        self.specular.max(self.lobe)
    }

    /// The strip's mips: enough for the source chain and the lobe chain.
    pub fn strip_mips(&self) -> u32 {
        (self.strip_side().ilog2() + 1).max(self.lobe_mips)
    }

    /// These sizes within a device whose textures are at most `max` texels wide: the strips
    /// (six faces, three texels per block) must fit. The lobe cube's strip (6 × 128) fits every
    /// device (WebGL2 allows 2048), so it keeps its size.
    pub fn fitted(mut self, max: u32) -> Self {
        while 6 * self.specular > max && self.specular > 1 {
            self.specular /= 2;
        }
        self.source_mips = self.specular.ilog2() + 1;
        self.specular_mips = self.specular_mips.clamp(2, self.source_mips.max(2));
        while 6 * self.irradiance > max && self.irradiance > 1 {
            self.irradiance /= 2;
        }
        while 3 * self.blocks[0] > max {
            self.block *= 2;
            self.blocks = [
                self.width.div_ceil(self.block),
                self.height.div_ceil(self.block),
            ];
        }
        self
    }

    /// The GGX α of prefiltered mip `mip`: (mip / (mips − 1))² (`shading::ibl::prefiltered_mips`).
    pub fn mip_alpha(&self, mip: u32) -> f32 {
        prefiltered_mip_alpha(mip, self.specular_mips - 1)
    }

    /// The prefiltered mip whose α is `alpha` (fractional: blend the two around it).
    pub fn alpha_mip(&self, alpha: f32) -> f32 {
        prefiltered_alpha_mip(alpha, self.specular_mips - 1)
    }

    /// What the maps take on the GPU, part by part, each with the setting that lowers it.
    pub fn needs(&self) -> Vec<Need> {
        let cube = |side: u32, mips: u32| -> u64 {
            (0..mips)
                .map(|m| u64::from((side >> m).max(1)).pow(2))
                .sum::<u64>()
                * 6
        };
        let (w, h) = (u64::from(self.width), u64::from(self.height));
        let s = self.specular;
        let strip = self.strip_side();
        vec![
            Need {
                what: format!("the environment's {w}×{h} image (Rgba32Float)"),
                bytes: w * h * RGBA32F,
                remedy: "scale the environment image down",
            },
            Need {
                what: format!(
                    "its irradiance moments ({}×{} blocks) and {}² irradiance cube with its strip",
                    self.blocks[0], self.blocks[1], self.irradiance
                ),
                bytes: 3 * u64::from(self.blocks[0] * self.blocks[1]) * RGBA32F
                    + 2 * cube(self.irradiance, 1) * RGBA16F,
                remedy: "lower the irradiance size or its moment columns",
            },
            Need {
                what: format!(
                    "its {s}² source cube ({} mips), {}-mip prefiltered cube and their \
                     {strip}²-face strip",
                    self.source_mips, self.specular_mips
                ),
                bytes: (cube(s, self.source_mips)
                    + cube(s, self.specular_mips)
                    + cube(strip, self.strip_mips()))
                    * RGBA16F,
                remedy: "lower the specular size",
            },
            Need {
                what: format!(
                    "its {}² Phong/Blinn-Phong lobe cube ({} mips)",
                    self.lobe, self.lobe_mips
                ),
                bytes: cube(self.lobe, self.lobe_mips) * RGBA16F,
                remedy: "nothing: it is fixed",
            },
            Need {
                what: format!("the {DFG_TABLE_SIZE}² DFG table"),
                bytes: u64::from(DFG_TABLE_SIZE).pow(2) * RG16F,
                remedy: "nothing: it is fixed",
            },
        ]
    }

    /// All of [`MapSizes::needs`].
    pub fn bytes(&self) -> u64 {
        self.needs().iter().map(|n| n.bytes).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shipped_size_gets_a_texel_matched_cube_and_whole_blocks() {
        let sizes = MapSizes::of(512, 256, &EnvironmentMapSettings::default());
        assert_eq!((sizes.block, sizes.blocks), (4, [128, 64]));
        assert_eq!(
            (sizes.specular, sizes.source_mips, sizes.specular_mips),
            (128, 8, 6)
        );
        assert_eq!(sizes.mip_alpha(5), 1.0);
        assert!((sizes.mip_alpha(2) - 0.16).abs() < 1e-6);
        assert!((sizes.alpha_mip(0.36) - 3.0).abs() < 1e-5);
        // 2 MiB image, 128 KiB moments, 96 KiB irradiance, 2.6 MiB of specular cubes and
        // strip, 1 MiB of lobe cube, 4 KiB table.
        assert!(
            sizes.bytes() > 5 << 20 && sizes.bytes() < 7 << 20,
            "{}",
            sizes.bytes()
        );
        // The strip of a 128² source cube holds the lobe chain as it is.
        assert_eq!((sizes.strip_side(), sizes.strip_mips()), (128, 8));
        let small = MapSizes::of(128, 64, &EnvironmentMapSettings::default());
        assert_eq!(
            (small.specular, small.strip_side(), small.strip_mips()),
            (32, 128, 8)
        );
    }

    #[test]
    fn the_lobe_exponents_quarter_per_mip() {
        let exponents: Vec<f32> = (0..LOBE_MIPS).map(lobe_exponent).collect();
        assert_eq!(exponents, [2048.0, 512.0, 128.0, 32.0, 8.0, 2.0, 0.5]);
        for (mip, n) in exponents.iter().enumerate() {
            assert!((exponent_lobe_mip(*n) - mip as f32).abs() < 1e-5, "{n}");
        }
        assert_eq!(exponent_lobe_mip(64.0), 2.5);
        assert_eq!(
            (exponent_lobe_mip(1e5), exponent_lobe_mip(0.01)),
            (0.0, 6.0)
        );
        assert_eq!(LOBE_SIZE >> (LOBE_MIPS - 1), 2);
    }
}
