// One layer of a shadow-map depth array as a grey image, for the window's Shadow map view
// (src/render/shadow_preview.rs): stored depth is linear, 0 at the light's near plane and 1 at
// its far plane; the preview is nearest-texel when the map is larger than it.

struct Params {
    layer: u32,
    inverted: u32,
    _pad0: u32,
    _pad1: u32,
}

@group(0) @binding(0) var depth_maps: texture_depth_2d_array;
@group(0) @binding(1) var preview: texture_storage_2d<rgba8unorm, write>;
@group(0) @binding(2) var<uniform> params: Params;

@compute @workgroup_size(8, 8)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let out_size = textureDimensions(preview);
    if (id.x >= out_size.x || id.y >= out_size.y) {
        return;
    }
    // Nearest texel of the (possibly larger) map.
    let map_size = textureDimensions(depth_maps);
    let texel = min(id.xy * map_size / out_size, map_size - vec2<u32>(1u));
    let depth = clamp(textureLoad(depth_maps, texel, params.layer, 0), 0.0, 1.0);
    var grey = depth;
    if (params.inverted == 1u) {
        grey = 1.0 - depth;
    }
    textureStore(preview, id.xy, vec4<f32>(grey, grey, grey, 1.0));
}
