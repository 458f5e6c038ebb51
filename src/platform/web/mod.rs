//! A browser's implementations of the platform interfaces (see `platform`).

pub mod dialog;
pub mod download;
pub mod gpu;
pub mod host;
pub mod storage;
pub mod tasks;
pub mod user_file;
