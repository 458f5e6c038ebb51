//! Scene data: plain values that the UI edits and the renderer reads. No GPU types live here.

mod ambient_occlusion;
mod budget;
mod camera;
pub mod environment;
mod file;
mod file_check;
mod light;
mod light_view;
mod limits;
mod material;
pub mod mesh;
mod numbers;
mod object;
mod pick;
mod radiosity;
mod ray;
mod ron_place;
mod save;
mod settings;
mod shadows;
mod strict;
mod tone;
mod world;

pub use ambient_occlusion::{AO_BLUR, AO_SAMPLES, AoResolution, AoSettings, AoTarget, AoTechnique};

pub use budget::{BYTES_PER_VERTEX, MAX_SCENE_TRIANGLES, MAX_SCENE_VERTICES};
pub use camera::Camera;
pub use environment::{EnvironmentImage, EnvironmentSettings, EnvironmentSource};
pub use file::{SceneFileError, load_scene_file, parse_scene, read_scene_file, scene_from_bytes};
pub use light::{Attenuation, INTENSITY_RANGE, Light, LightKind, MAX_LIGHTS};
pub use light_view::{
    Bounds, CUBE_FACES, LIGHT_NEAR, LightView, MAX_SHADOW_LAYERS, MAX_SPOT_FOV, Projection,
    cube_face, layer_count, light_views,
};
pub use limits::{LIGHT_MARKER_SIZES, MAX_COORDINATE, MAX_DEPTH_RATIO, MAX_OBJECTS, SCALE_RANGE};
pub use material::{Material, MaterialLibrary, MaterialLibraryError, kebab_case};
pub use mesh::{Mesh, MeshKind, MeshSize, MeshVertex};
pub use object::{Object, Transform};
pub use pick::pick_object;
pub use radiosity::{
    FormFactorMethod, HEMICUBE_RESOLUTIONS, PATCH_SUBDIVISION, RAYCAST_SAMPLES, RadiositySettings,
    RadiosityView, StopCriterion,
};
pub use ray::{EDGE_SLACK, Ray};
pub use save::{SaveSceneError, save_scene_file, scene_to_ron};
pub use settings::{
    BlinnFactor, OutputMode, ROUGHNESS_RANGE, RenderSettings, ShadingModel, TOON_BANDS, TermView,
};
pub use shadows::{
    MAX_SHADOW_CASTERS, PcfKernel, SHADOW_RESOLUTIONS, ShadowCull, ShadowSettings, ShadowTechnique,
};
pub use tone::{EXPOSURE_RANGE, ToneOperator, ToneSettings, WHITE_POINT_RANGE};
pub use world::{SCENE_FILE_VERSION, Scene};
