// The PCF early-out's bounds (src/render/shadow/bounds.rs): for each SHADOW_TILE² tile of one
// map layer, the least and greatest stored depth over the tile grown by SHADOW_REACH texels on
// every side (clamped to the map, as the comparison sampler clamps). Every soft kernel reads
// only texels within SHADOW_REACH of its lookup's texel, so shadow.wgsl knows from one load
// whether all of a kernel's comparisons pass (V = 1) or all fail (V = 0). Run for a layer
// only when its depth pass runs.

struct BoundsLayer {
    layer: u32,
    _pad0: u32,
    _pad1: u32,
    _pad2: u32,
}

@group(0) @binding(0) var depth_maps: texture_depth_2d_array;
@group(0) @binding(1) var bounds: texture_storage_2d_array<rg32float, write>;
@group(0) @binding(2) var<uniform> target_layer: BoundsLayer;

@compute @workgroup_size(8, 8)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let tiles = textureDimensions(bounds);
    if id.x >= tiles.x || id.y >= tiles.y {
        return;
    }
    let last = vec2<i32>(textureDimensions(depth_maps)) - vec2<i32>(1);
    let lo = max(vec2<i32>(id.xy) * i32(SHADOW_TILE) - vec2<i32>(i32(SHADOW_REACH)), vec2<i32>(0));
    let hi = min(vec2<i32>(id.xy) * i32(SHADOW_TILE) + vec2<i32>(i32(SHADOW_TILE + SHADOW_REACH) - 1), last);
    var least = 1.0e30;
    var greatest = -1.0e30;
    for (var y = lo.y; y <= hi.y; y++) {
        for (var x = lo.x; x <= hi.x; x++) {
            let d = textureLoad(depth_maps, vec2<i32>(x, y), target_layer.layer, 0);
            least = min(least, d);
            greatest = max(greatest, d);
        }
    }
    textureStore(bounds, id.xy, target_layer.layer, vec4<f32>(least, greatest, 0.0, 0.0));
}
