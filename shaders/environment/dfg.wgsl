// The split-sum DFG table (Karis 2013) on the GPU: texel (i, j) holds (A, B) at
// N·V = (i + ½)/size, α = (j + ½)/size, for the app's Cook–Torrance (GGX D, Smith–Schlick G
// with k = α/2, Schlick's F), by GGX importance sampling on a Hammersley set. The CPU table
// (shading/ibl/dfg.rs) is its reference; the sample counts follow the same rule, more
// towards grazing, where the estimate converges slowly.

fn smith_g1(x: f32, k: f32) -> f32 {
    return x / (x * (1.0 - k) + k);
}

@fragment
fn fs_dfg(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let size = f32(job.face_size);
    let n_dot_v = clamp((floor(position.x) + 0.5) / size, 1e-4, 1.0);
    let alpha = (floor(position.y) + 0.5) / size;
    let factor = clamp(pow(0.25 / max(n_dot_v, 1e-4), 2.0), 1.0, 256.0);
    let count = u32(f32(job.samples) * factor);
    let v = vec3<f32>(sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
    let k = alpha / 2.0;
    // Summed in chunks, so that a million f32 terms keep their digits.
    var scale = 0.0;
    var bias = 0.0;
    var chunk = vec2<f32>(0.0);
    for (var s = 0u; s < count; s++) {
        if (s & 4095u) == 0u {
            scale += chunk.x;
            bias += chunk.y;
            chunk = vec2<f32>(0.0);
        }
        let h = ggx_half_vector((f32(s) + 0.5) / f32(count), radical_inverse(s), alpha);
        let v_dot_h = dot(v, h);
        let l = 2.0 * v_dot_h * h - v;
        if l.z <= 0.0 || v_dot_h <= 0.0 {
            continue;
        }
        let g = smith_g1(l.z, k) * smith_g1(n_dot_v, k);
        let w = g * v_dot_h / (h.z * n_dot_v);
        // (1 − V·H)⁵ by products: pow of a rounding-negative base would be NaN.
        let x = max(1.0 - v_dot_h, 0.0);
        let fc = x * x * x * x * x;
        chunk += vec2<f32>((1.0 - fc) * w, fc * w);
    }
    scale += chunk.x;
    bias += chunk.y;
    let n = f32(count);
    return vec4<f32>(scale / n, bias / n, 0.0, 0.0);
}
