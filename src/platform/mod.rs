//! What differs between the desktop and a browser, behind small interfaces. Each interface has
//! a native implementation (`native/`) and a web one (`web/`, for `wasm32`), with the same
//! functions; this file picks one, and no other file of the app's logic asks which target it
//! is built for.
//!
//! - [`time`]: clocks that work in a browser (std's panic there).
//! - [`tasks`]: how many worker threads the CPU work may use (none in a browser).
//! - [`gpu`]: a GPU error scope's or a read-back's answer without blocking (a browser's comes
//!   later, so the window's read-backs are polled: `render::PendingImage`).
//! - [`dialog`]: the desktop's file dialog (a browser has none).
//! - [`host`]: what the program runs in, and the features it lacks there, in a sentence each.
//! - `download` (web only, for now): bytes offered as a browser download.

pub mod time;

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(not(target_arch = "wasm32"))]
pub use native::{dialog, gpu, host, tasks};

#[cfg(target_arch = "wasm32")]
mod web;
#[cfg(target_arch = "wasm32")]
pub use web::{dialog, download, gpu, host, tasks};
