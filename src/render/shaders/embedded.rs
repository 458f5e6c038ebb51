//! The text of every file under `shaders/`, compiled into the binary by one generated table
//! (`build.rs`), so every shader file is embedded the same way.

/// `(path under shaders/, text)` of every `.wgsl` file, sorted by path.
const FILES: &[(&str, &str)] = include!(concat!(env!("OUT_DIR"), "/embedded_shaders.rs"));

/// The embedded text of `file` (a path under `shaders/`, such as `lobes/phong.wgsl`).
pub fn text(file: &str) -> Option<&'static str> {
    FILES
        .iter()
        .find(|(name, _)| *name == file)
        .map(|(_, text)| *text)
}

/// Every embedded file's path under `shaders/`.
pub fn files() -> impl Iterator<Item = &'static str> {
    FILES.iter().map(|(name, _)| *name)
}
