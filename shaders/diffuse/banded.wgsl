// Toon's bands: N·L (> 0) quantised into frame.toon_bands equal bands, the darkest 0 and the
// brightest 1; the edges lie at N·L = i / bands. `BANDED` in src/shading/diffuse.rs.

fn diffuse_factor(n_dot_l: f32) -> f32 {
    let b = f32(max(frame.toon_bands, 2u));
    return min(floor(n_dot_l * b), b - 1.0) / (b - 1.0);
}
