//! The shaders: every WGSL file under `shaders/`, embedded the same way, and how modules are
//! made of them.
//!
//! - [`catalogue`]: every module and the files it is made of — the one place that names a file;
//! - [`prelude`]: the constants Rust and WGSL share, written from the Rust values;
//! - [`composition`]: a module put together from named parts, which can say where a byte is;
//! - [`set`]: the files embedded or read from a directory (live editing), and a module composed
//!   and checked from them ([`ShaderSet::compose`]);
//! - [`validate`]: naga's check, with errors at `file:line:column`;
//! - [`reload`]: what a live reload did.

pub mod catalogue;
pub mod composition;
mod embedded;
pub mod prelude;
pub mod reload;
pub mod set;
pub mod validate;

pub use catalogue::Module;
pub use composition::ComposedModule;
pub use prelude::{PRELUDE_NAME, prelude};
pub use reload::ShaderReload;
pub use set::{ShaderSet, ShaderSource, embedded_source};

/// Every module the program compiles, as (name, complete source): for validation.
pub fn all_modules() -> Vec<(&'static str, String)> {
    Module::all()
        .into_iter()
        .map(|m| (m.name(), embedded_source(m).source))
        .collect()
}

/// Every embedded shader file's path under `shaders/`.
pub fn embedded_files() -> Vec<&'static str> {
    embedded::files().collect()
}

/// The embedded text of a shader file, by its path under `shaders/`.
pub fn embedded(file: &str) -> Option<&'static str> {
    embedded::text(file)
}
