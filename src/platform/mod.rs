//! What differs between the desktop and a browser, behind small interfaces. Each interface has
//! a native implementation (`native/`) and a web one (`web/`, for `wasm32`), with the same
//! functions; this file picks one, and no other file of the app's logic asks which target it
//! is built for.
//!
//! - [`time`]: clocks that work in a browser (std's panic there).
//! - [`tasks`]: how many worker threads the CPU work may use (none in a browser).
//! - [`runner`]: long CPU work (the radiosity solver, the traced reference) on a thread, or in
//!   slices of a frame where there are no threads: one seam, the same for both targets.
//! - [`gpu`]: a GPU error scope's or a read-back's answer without blocking (a browser's comes
//!   later, so the window's read-backs are polled: `render::PendingImage`).
//! - [`dialog`]: the desktop's file dialog (a browser has none).
//! - [`host`]: what the program runs in, and the features it lacks there, in a sentence each.
//! - [`storage`]: where the autosave lives (a data directory, or a browser's localStorage),
//!   with both backends; `host::storage` picks this platform's.
//! - [`user_file`]: the user's own files: natively a path written atomically, in a browser a
//!   download (and files picked in the page, for OBJ meshes).
//! - [`picked`]: files picked in a page, kept by name (the web's `user_file` reads OBJ meshes
//!   from them).
//! - `download` (web only): bytes offered as a browser download.

mod dialog_request;
pub mod picked;
pub mod runner;
pub mod storage;
pub mod time;

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(not(target_arch = "wasm32"))]
pub use native::{dialog, gpu, host, tasks, user_file};

#[cfg(target_arch = "wasm32")]
mod web;
#[cfg(target_arch = "wasm32")]
pub use web::{dialog, download, gpu, host, tasks, user_file};
