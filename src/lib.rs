//! shadelab: a lighting explorer.
//!
//! Data flows one way: [`scene`] holds plain data that the UI edits; [`render`] reads a scene
//! and draws it on the GPU; [`shading`] holds the same equations on the CPU, as the reference
//! the GPU is tested against. [`cli`] drives the renderer headlessly.

pub mod app;
pub mod cli;
pub mod files;
pub mod measure;
pub mod render;
pub mod scene;
pub mod shading;
