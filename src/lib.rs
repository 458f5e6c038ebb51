//! shadelab: a lighting explorer.
//!
//! Data flows one way: [`scene`] holds plain data that the UI edits; [`render`] reads a scene
//! and draws it on the GPU; [`shading`] holds the same equations on the CPU, as the reference
//! the GPU is tested against; [`radiosity`] solves global illumination on the CPU (its GPU
//! hemicube is in `render`); [`measure`] times the renderer and hands back values. [`app`] is
//! the window; [`cli`] checks what the user typed and starts the window (with the app's own
//! options) or drives the renderer headlessly. Nothing imports `cli`, and `render` imports
//! neither `app` nor `cli`.

pub mod app;
// The command line is the desktop's; a browser starts the window from `web` instead.
#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
pub mod files;
pub mod measure;
pub mod platform;
pub mod radiosity;
pub mod render;
pub mod scene;
pub mod shading;
#[cfg(target_arch = "wasm32")]
pub mod web;
