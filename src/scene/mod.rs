//! Scene data: plain values that the UI edits and the renderer reads. No GPU types live here.

mod camera;
mod file;
mod light;
mod material;
pub mod mesh;
mod object;
mod pick;
mod ray;
mod save;
mod settings;
mod world;

pub use camera::Camera;
pub use file::{SceneFileError, load_scene_file, parse_scene, read_scene_file};
pub use light::{Attenuation, Light, LightKind, MAX_LIGHTS};
pub use material::{Material, MaterialLibrary, MaterialLibraryError, kebab_case};
pub use mesh::{Mesh, MeshKind, MeshVertex};
pub use object::{Object, Transform};
pub use pick::pick_object;
pub use ray::Ray;
pub use save::{SaveSceneError, save_scene_file, scene_to_ron};
pub use settings::{
    BlinnFactor, OutputMode, ROUGHNESS_RANGE, RenderSettings, ShadingModel, TOON_BANDS, TermView,
};
pub use world::{SCENE_FILE_VERSION, Scene};
