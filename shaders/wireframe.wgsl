// The wireframe overlay: triangle edges in one colour on top of the shaded picture, so a person
// sees where the vertices are (the only places Gouraud lights). Two ways, chosen at start-up:
// line polygon mode where the adapter has it (vs_main + fs_main on the indexed mesh), else
// triangles whose interior is discarded by distance to the edges (vs_edges + fs_edges on the
// per-face mesh, where vertex i of a triangle is corner i % 3).

const WIRE_COLOUR: vec3<f32> = vec3<f32>(0.35, 1.0, 0.55);

@vertex
fn vs_main(in: VertexInput) -> @builtin(position) vec4<f32> {
    return to_clip(to_world(in.position));
}

@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return vec4<f32>(WIRE_COLOUR, 1.0);
}

struct EdgeVaryings {
    @builtin(position) clip: vec4<f32>,
    @location(0) bary: vec3<f32>,
}

@vertex
fn vs_edges(in: VertexInput, @builtin(vertex_index) index: u32) -> EdgeVaryings {
    var bary = vec3<f32>(0.0);
    bary[index % 3u] = 1.0;
    return EdgeVaryings(to_clip(to_world(in.position)), bary);
}

@fragment
fn fs_edges(in: EdgeVaryings) -> @location(0) vec4<f32> {
    // About one pixel from an edge, whatever the triangle's size on screen.
    let width = fwidth(in.bary);
    let near_edge = in.bary < width;
    if !(near_edge.x || near_edge.y || near_edge.z) {
        discard;
    }
    return vec4<f32>(WIRE_COLOUR, 1.0);
}
