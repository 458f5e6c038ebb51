//! One draw's parameters as the shaders read them (`EnvPass` in shaders/environment/shared.wgsl),
//! and where each draw's slot is in the uniform buffer. Every slot depends only on the sizes,
//! so the buffer is written once, when it is made.

use bytemuck::{Pod, Zeroable};

use super::settings::{LOBE_GRID, MapSizes};

/// Dynamic uniform offsets must be multiples of 256 bytes on every adapter.
pub(super) const SLOT: u64 = 256;

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Pod, Zeroable)]
pub(super) struct EnvPassUniforms {
    pub face: u32,
    pub face_size: u32,
    pub source_width: u32,
    pub source_height: u32,
    pub block: u32,
    pub samples: u32,
    pub source_size: u32,
    pub source_mips: u32,
    pub alpha: f32,
    pub exponent: f32,
    pub _pad1: u32,
    pub _pad2: u32,
}

pub(super) const UNIFORM_SIZE: u64 = std::mem::size_of::<EnvPassUniforms>() as u64;
const _: () = assert!(UNIFORM_SIZE == 48 && UNIFORM_SIZE <= SLOT);

/// Which slot each draw reads: the moments, the irradiance faces, the source cube's mip 0,
/// its downsampled mips, the prefiltered mips, the lobe mips.
#[derive(Clone, Copy, Debug)]
pub(super) struct Slots {
    sizes: MapSizes,
}

impl Slots {
    pub fn new(sizes: MapSizes) -> Self {
        Self { sizes }
    }

    pub fn moments(&self) -> u32 {
        0
    }

    pub fn irradiance(&self, face: u32) -> u32 {
        1 + face
    }

    pub fn source_face(&self, face: u32) -> u32 {
        7 + face
    }

    /// Source mip `mip` ≥ 1, from mip − 1.
    pub fn downsample(&self, mip: u32, face: u32) -> u32 {
        13 + (mip - 1) * 6 + face
    }

    pub fn prefilter(&self, mip: u32, face: u32) -> u32 {
        13 + (self.sizes.source_mips - 1) * 6 + mip * 6 + face
    }

    pub fn lobe(&self, mip: u32, face: u32) -> u32 {
        self.prefilter(self.sizes.specular_mips, 0) + mip * 6 + face
    }

    pub fn count(&self) -> u32 {
        self.lobe(self.sizes.lobe_mips, 0)
    }

    /// The buffer's bytes: every slot's uniforms at its 256-byte offset.
    pub fn contents(&self) -> Vec<u8> {
        let s = self.sizes;
        let mut bytes = vec![0u8; (u64::from(self.count()) * SLOT) as usize];
        let mut put = |slot: u32, u: EnvPassUniforms| {
            let at = (u64::from(slot) * SLOT) as usize;
            bytes[at..at + UNIFORM_SIZE as usize].copy_from_slice(bytemuck::bytes_of(&u));
        };
        let equirect = EnvPassUniforms {
            source_width: s.width,
            source_height: s.height,
            block: s.block,
            ..Default::default()
        };
        put(self.moments(), equirect);
        for face in 0..6 {
            put(
                self.irradiance(face),
                EnvPassUniforms {
                    face,
                    face_size: s.irradiance,
                    source_width: s.blocks[0],
                    source_height: s.blocks[1],
                    ..Default::default()
                },
            );
            put(
                self.source_face(face),
                EnvPassUniforms {
                    face,
                    face_size: s.specular,
                    ..equirect
                },
            );
            for mip in 1..s.source_mips {
                put(
                    self.downsample(mip, face),
                    EnvPassUniforms {
                        face,
                        face_size: s.specular >> mip,
                        ..Default::default()
                    },
                );
            }
            for mip in 0..s.specular_mips {
                put(
                    self.prefilter(mip, face),
                    EnvPassUniforms {
                        face,
                        face_size: s.specular >> mip,
                        samples: s.specular_samples,
                        source_size: s.specular,
                        source_mips: s.source_mips,
                        alpha: s.mip_alpha(mip),
                        ..Default::default()
                    },
                );
            }
            for mip in 0..s.lobe_mips {
                // Over the source cube (mip 0), the equirect's texels or its blocks (the moments).
                let block = if mip < super::settings::LOBE_FIRST_BLOCKS {
                    0
                } else {
                    s.block
                };
                put(
                    self.lobe(mip, face),
                    EnvPassUniforms {
                        face,
                        face_size: s.lobe >> mip,
                        source_width: s.width,
                        source_height: s.height,
                        block,
                        // Mip 0's grid over the source cube.
                        samples: LOBE_GRID,
                        source_size: s.specular,
                        source_mips: s.source_mips,
                        exponent: super::settings::lobe_exponent(mip),
                        ..Default::default()
                    },
                );
            }
        }
        bytes
    }
}
