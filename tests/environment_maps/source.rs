//! The source cube the sampled lobes read (`SpecularMethod::Sampled`), against the CPU's
//! rebuild of it that the pixel inspector samples (`CubeImage::source_of`): every texel of
//! every mip, so that the inspector's sampled numbers are the GPU's.

use shadelab::render::environment::EnvironmentMapSettings;
use shadelab::scene::environment::ShippedEnvironment;
use shadelab::shading::ibl::CubeImage;

use crate::cube::{prepared, read_cube, texel_direction};

#[test]
fn the_source_cube_is_the_inspectors_rebuild_at_every_mip() {
    let image = ShippedEnvironment::Studio.load().expect("studio").image;
    let maps = prepared(&image, &EnvironmentMapSettings::default());
    let sizes = maps.sizes().expect("prepared");
    let texture = maps.textures().expect("prepared").source;
    let cpu = CubeImage::source_of(&image, sizes.specular);
    assert_eq!(cpu.mip_count(), sizes.source_mips);
    let mut worst = (0.0f32, String::new());
    for mip in 0..sizes.source_mips {
        let gpu = read_cube(texture, mip);
        for (face, f) in gpu.faces.iter().enumerate() {
            for y in 0..f.side {
                for x in 0..f.side {
                    // At a texel's centre the bilinear lookup is that texel alone.
                    let want = cpu.sample(texel_direction(face, x, y, f.side), mip as f32);
                    let got = f.texels[(y * f.side + x) as usize];
                    // Half-float storage at each mip (2⁻¹¹ relative), compounding down the
                    // chain, and a floor for the studio's near-black texels.
                    let allowed = want.max_element() * 4e-3 * (1.0 + mip as f32) + 1e-4;
                    let error = (got - want).abs().max_element() / allowed;
                    if error > worst.0 {
                        worst = (
                            error,
                            format!("mip {mip} face {face} ({x}, {y}): {got} against {want}"),
                        );
                    }
                }
            }
        }
    }
    eprintln!(
        "source cube: worst {:.3} of the bound, {}",
        worst.0, worst.1
    );
    assert!(worst.0 <= 1.0, "{:.3} of the bound: {}", worst.0, worst.1);
}
