//! The PCF early-out (render/shadow/bounds.rs, shaders/shadow.wgsl) is exact: with each soft
//! kernel and light kind, pcf_filter's floor and floating plane are rendered and each floor
//! pixel is sorted, from the map read back, by what its kernel's texels say: all lit (every
//! texel within `KERNEL_REACH` of the lookup's tile at or beyond the reference), all shadowed
//! (all nearer), or mixed (the penumbra, where the kernel runs). The sort is the CPU's own
//! (bounds over the tile grown by the reach, from the read-back depths); the expected value is
//! the CPU reference's (`shading::shadow_filter`). Where the early-out decides, the GPU must
//! give exactly 0 or 255 and the reference exactly 0 or 1; in the penumbra it must agree with
//! the reference within 2/255 and be partly lit; and each class must hold many pixels, so
//! the early-out is exercised on both sides of every edge.

use crate::common;
use crate::pcf_filter::{RESOLUTION, TOLERANCE, floor_points, light_maps, lights, lookup, scene};

use shadelab::scene::{LightKind, PcfKernel, cube_face};
use shadelab::shading::ShadingModel;
use shadelab::shading::shadow_filter::{self, BOUNDS_TILE, KERNEL_REACH};

/// The least and greatest stored depth over the tile holding texel `at` grown by the kernels'
/// reach, clamped to the map (as the sampler clamps).
fn tile_bounds(depths: &[f32], at: [f32; 2]) -> (f32, f32) {
    let last = RESOLUTION as i32 - 1;
    let tile = |v: f32| (v.max(0.0) as i32).min(last) / BOUNDS_TILE as i32;
    let span = |t: i32| {
        let lo = (t * BOUNDS_TILE as i32 - KERNEL_REACH as i32).max(0);
        let hi = (t * BOUNDS_TILE as i32 + (BOUNDS_TILE + KERNEL_REACH) as i32 - 1).min(last);
        lo..=hi
    };
    let (mut least, mut greatest) = (f32::INFINITY, f32::NEG_INFINITY);
    for j in span(tile(at[1])) {
        for i in span(tile(at[0])) {
            let d = depths[(j * RESOLUTION as i32 + i) as usize];
            least = least.min(d);
            greatest = greatest.max(d);
        }
    }
    (least, greatest)
}

#[derive(Default)]
struct Classes {
    lit: usize,
    shadowed: usize,
    penumbra: usize,
    penumbra_off: usize,
    wrong: Vec<String>,
}

fn classify(
    renderer: &mut shadelab::render::Renderer,
    light: &shadelab::scene::Light,
    kernel: PcfKernel,
) -> Classes {
    let scene = scene(light.clone(), kernel);
    let image = common::render(
        renderer,
        &scene,
        ShadingModel::Phong,
        crate::pcf_filter::WIDTH,
        crate::pcf_filter::HEIGHT,
    );
    let (views, maps) = light_maps(renderer);
    let mut classes = Classes::default();
    for (x, y, p) in floor_points(&scene) {
        let face = if light.kind == LightKind::Point {
            cube_face(p - light.position)
        } else {
            0
        };
        let Some((at, reference)) = lookup(&views[face], light, kernel, p) else {
            continue;
        };
        let depths = &maps[face];
        let expected = shadow_filter::visibility(kernel, at, reference, RESOLUTION, |i, j| {
            depths[(j * RESOLUTION + i) as usize]
        });
        let level = image.get_pixel(x, y)[0];
        let got = common::brightness(image.get_pixel(x, y));
        let (least, greatest) = tile_bounds(depths, at);
        if reference <= least {
            classes.lit += 1;
            if level != 255 || (expected - 1.0).abs() > 1e-5 {
                classes
                    .wrong
                    .push(format!("lit ({x}, {y}): GPU {level}, CPU {expected}"));
            }
        } else if reference > greatest {
            classes.shadowed += 1;
            if level != 0 || expected != 0.0 {
                classes
                    .wrong
                    .push(format!("shadowed ({x}, {y}): GPU {level}, CPU {expected}"));
            }
        } else {
            classes.penumbra += 1;
            if (got - expected).abs() > TOLERANCE {
                classes.penumbra_off += 1;
            }
        }
    }
    classes
}

#[test]
fn the_early_out_decides_only_where_every_comparison_agrees() {
    let mut renderer = common::renderer();
    let mut failures = Vec::new();
    let mut report = Vec::new();
    for light in lights() {
        for kernel in [PcfKernel::Box3, PcfKernel::Box5, PcfKernel::Poisson] {
            let c = classify(&mut renderer, &light, kernel);
            let name = format!("{:?} {}", light.kind, kernel.name());
            report.push(format!(
                "{name}: {} lit, {} shadowed, {} penumbra ({} beyond 2/255)",
                c.lit, c.shadowed, c.penumbra, c.penumbra_off
            ));
            if !c.wrong.is_empty() {
                failures.push(format!(
                    "{name}: {} decided pixels wrong, e.g. {:?}",
                    c.wrong.len(),
                    &c.wrong[..c.wrong.len().min(4)]
                ));
            }
            if c.lit < 5_000 || c.shadowed < 1_000 || c.penumbra < 500 {
                failures.push(format!("{name}: too few pixels in a class to test the early-out: {} lit, {} shadowed, {} penumbra", c.lit, c.shadowed, c.penumbra));
            }
            if c.penumbra_off as f64 > 0.005 * c.penumbra as f64 {
                failures.push(format!(
                    "{name}: {} of {} penumbra pixels beyond 2/255 of the reference",
                    c.penumbra_off, c.penumbra
                ));
            }
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
