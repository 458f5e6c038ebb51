//! The GPU's DFG table against the CPU's (shading/ibl/dfg.rs, which dfg_tests.rs checks against
//! a quadrature of the lobe), entry by entry.

use shadelab::render::environment::EnvironmentMapSettings;
use shadelab::render::environment::readback::read_half_texels;
use shadelab::scene::environment::ProceduralSky;
use shadelab::shading::ibl::dfg::DFG_SAMPLES;
use shadelab::shading::ibl::{DFG_SIZE, DfgTable};

use crate::common::gpu;
use crate::cube::prepared;

#[test]
fn the_gpu_dfg_table_equals_the_cpu_table_within_half_a_percent() {
    let maps = prepared(
        &ProceduralSky::default().image(16),
        &EnvironmentMapSettings::default(),
    );
    let g = gpu();
    let texture = maps.textures().expect("prepared").dfg;
    let values = read_half_texels(&g.device, &g.queue, texture, 0, 0, 2).expect("read back");
    let table = DfgTable::compute(DFG_SIZE, DFG_SAMPLES);
    let mut worst = (0.0f32, String::new());
    for j in 0..DFG_SIZE {
        for i in 0..DFG_SIZE {
            let [a, b] = table.entry(i, j);
            let k = 2 * (j * DFG_SIZE + i);
            let (got_a, got_b) = (values[k], values[k + 1]);
            for (name, got, want) in [("A", got_a, a), ("B", got_b, b)] {
                // As dfg_tests.rs: relative to the entry, or to a tenth of the albedo where
                // the entry is a small part of it.
                let error = (got - want).abs() / want.abs().max(0.1 * (a + b));
                if error > worst.0 {
                    let (n_dot_v, alpha) = DfgTable::coordinates(DFG_SIZE, i, j);
                    worst = (
                        error,
                        format!("{name} at N·V {n_dot_v}, α {alpha}: {got} against {want}"),
                    );
                }
            }
        }
    }
    eprintln!("GPU DFG: worst {:.3} %: {}", worst.0 * 100.0, worst.1);
    assert!(
        worst.0 < 5e-3,
        "worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
}
