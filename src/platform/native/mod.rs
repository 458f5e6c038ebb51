//! The desktop's implementations of the platform interfaces (see `platform`).

pub mod dialog;
pub mod gpu;
pub mod host;
pub mod tasks;
pub mod user_file;
