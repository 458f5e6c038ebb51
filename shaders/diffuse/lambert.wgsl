// Lambert's cosine law: the diffuse factor is N·L itself. `LAMBERT` in src/shading/diffuse.rs.

fn diffuse_factor(n_dot_l: f32) -> f32 {
    return n_dot_l;
}
