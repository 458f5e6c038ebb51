//! The DFG table against direct numerical integration of the app's own Cook–Torrance lobe
//! (`shading::lobes::MICROFACET`, evaluated at each light direction) by a deterministic
//! Gauss–Legendre quadrature over the hemisphere: no sampling, no shared code.

use std::f64::consts::PI;

use glam::Vec3;

use super::*;
use crate::scene::Material;
use crate::shading::ShadingContext;
use crate::shading::lobes::{LobeInput, MICROFACET};

/// 4-point Gauss–Legendre nodes and weights on [−1, 1].
const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// Composite 4-point Gauss–Legendre nodes and weights on [a, b] in `panels` panels.
fn nodes(a: f64, b: f64, panels: usize) -> Vec<(f64, f64)> {
    let width = (b - a) / panels as f64;
    (0..panels)
        .flat_map(|p| {
            let mid = a + (p as f64 + 0.5) * width;
            GL4.iter()
                .map(move |&(x, w)| (mid + 0.5 * width * x, 0.5 * width * w))
        })
        .collect()
}

/// `∫ lobe(v, l) dω_l` over the hemisphere, the lobe being MICROFACET's value (which holds
/// N·L) with Ks = `f0`. The integral is taken over the half vector h (dω_l = 4·(V·H)·dω_h),
/// with θ_h = atan(α·tan(uπ/2)) so that the quadrature's nodes crowd where D is.
fn integrate(n_dot_v: f32, alpha: f32, f0: f32) -> f64 {
    integrate_with(n_dot_v, alpha, f0, 96)
}

fn integrate_with(n_dot_v: f32, alpha: f32, f0: f32, panels: usize) -> f64 {
    let material = Material {
        specular: Vec3::splat(f0),
        ..Material::default()
    };
    let ctx = ShadingContext {
        roughness: Some(alpha),
        ..ShadingContext::default()
    };
    let n = Vec3::Z;
    let v = Vec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), 0.0, n_dot_v);
    let a = f64::from(alpha);
    let mut sum = 0.0;
    for (u, wu) in nodes(0.0, 1.0, panels) {
        let t = (u * PI / 2.0).tan();
        let theta = (a * t).atan();
        let dtheta_du = a * (PI / 2.0) * (1.0 + t * t) / (1.0 + a * a * t * t);
        // v lies in the XZ plane: the integrand is even in φ.
        for (phi, wp) in nodes(0.0, PI, panels) {
            let h = Vec3::new(
                (theta.sin() * phi.cos()) as f32,
                (theta.sin() * phi.sin()) as f32,
                theta.cos() as f32,
            );
            let v_dot_h = v.dot(h);
            if v_dot_h <= 0.0 {
                continue;
            }
            let l = (2.0 * v_dot_h * h - v).normalize();
            if l.z <= 0.0 {
                continue;
            }
            let lobe = (MICROFACET.eval)(&LobeInput {
                n,
                l,
                v,
                material: &material,
                ctx: &ctx,
            });
            let jacobian = 4.0 * f64::from(v_dot_h) * theta.sin() * dtheta_du;
            sum += 2.0 * wu * wp * f64::from(lobe.x) * jacobian;
        }
    }
    sum
}

#[test]
fn the_table_equals_a_quadrature_of_the_lobe_within_half_a_percent() {
    let table = DfgTable::compute(DFG_SIZE, DFG_SAMPLES);
    let mut worst: (f64, String) = (0.0, String::new());
    // α from 0.047 to 0.98 (row 0, α = 0.016, is below the app's smallest α, 0.02).
    for j in [1, 3, 7, 12, 18, 25, 31] {
        for i in [0, 2, 5, 10, 16, 24, 31] {
            let (n_dot_v, alpha) = DfgTable::coordinates(DFG_SIZE, i, j);
            let bias = integrate(n_dot_v, alpha, 0.0);
            let scale = integrate(n_dot_v, alpha, 1.0) - bias;
            let [a, b] = table.entry(i, j);
            for (name, got, want) in [("A", a, scale), ("B", b, bias)] {
                // Relative to the entry, or to the whole albedo A + B where the entry is a
                // small part of it (B at normal incidence is a few thousandths).
                let error = (f64::from(got) - want).abs() / want.abs().max(0.1 * (scale + bias));
                if error > worst.0 {
                    worst = (
                        error,
                        format!("{name} at N·V {n_dot_v}, α {alpha}: {got} against {want}"),
                    );
                }
            }
        }
    }
    assert!(
        worst.0 < 5e-3,
        "worst {:.3} %: {}",
        worst.0 * 100.0,
        worst.1
    );
    eprintln!("DFG: worst {:.3} %: {}", worst.0 * 100.0, worst.1);
}

#[test]
fn at_normal_incidence_on_a_smooth_surface_the_albedo_is_one() {
    // A mirror-like lobe at N·V = 1: G ≈ 1 and the lobe integrates to F: A + B ≈ 1, B ≈ 0.
    let [a, b] = dfg_importance_sampled(1.0, 0.02, 4096);
    assert!((a + b - 1.0).abs() < 0.01, "{a} + {b}");
    assert!(b < 1e-3, "{b}");
}
