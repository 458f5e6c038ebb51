//! How the app starts: the options the command line (or a test) fills in. The app owns these
//! types, so it needs nothing from `cli`; what the user typed is checked and turned into them
//! there.

use std::path::{Path, PathBuf};

use crate::app::disk_version::DiskVersion;
use crate::app::file_dialog::DialogKind;
use crate::render::ShaderSet;
use crate::render::shaders::catalogue::COMMON as COMMON_FILE;
use crate::scene::{Scene, SceneFileError, read_scene_file};

/// How the explorer starts.
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// Ignore saved state: the user's choices and the last session's scene.
    pub reset: bool,
    /// Start with this scene (already loaded and checked).
    pub scene: Option<Scene>,
    /// The file `scene` was read from, and what it held then: the app starts with it as the
    /// current file, unmodified, as File › Open leaves it. `None`: `scene` is untitled.
    pub scene_file: Option<(PathBuf, DiskVersion)>,
    /// Save a screenshot after this many frames, then close.
    pub screenshot_after: Option<(u64, PathBuf)>,
    /// Where to autosave; `None` turns autosave and crash recovery off (tests).
    pub data_dir: Option<PathBuf>,
    /// Where the WGSL comes from; a directory is watched and reloaded live.
    pub shaders: ShaderSet,
    /// The desktop's file dialogs (falling back to the in-app one), or always the in-app one.
    pub file_dialogs: DialogKind,
    /// The GPU memory a frame may take, in bytes; `None`: the adapter's default
    /// ([`crate::render::GpuMemoryBudget::for_adapter`]).
    pub gpu_memory: Option<u64>,
}

impl AppOptions {
    /// Starts with the scene file at `path` (`--scene FILE`), opened as File › Open opens it.
    pub fn open_scene_file(&mut self, path: &Path) -> Result<(), SceneFileError> {
        let (scene, bytes) = read_scene_file(path)?;
        self.scene = Some(scene);
        // Absolute, so that Recent and Save still find it from another working directory.
        let path = std::path::absolute(path).unwrap_or_else(|_| path.to_owned());
        self.scene_file = Some((path, DiskVersion::of(&bytes)));
        Ok(())
    }
}

/// The window around the explorer.
#[derive(Clone, Debug)]
pub struct WindowOptions {
    /// Present frames in step with the display; off, frames are presented as fast as they
    /// render (uncapped frame times). Fixed for the window's life.
    pub vsync: bool,
    pub app: AppOptions,
}

/// A shader directory that cannot be what the renderer builds from.
#[derive(Debug, thiserror::Error)]
#[error(
    "{} has no {COMMON_FILE} (copy the repository's shaders/ there)",
    dir.display()
)]
pub struct ShaderDirError {
    pub dir: PathBuf,
}

/// `dir`, checked, else the repository's shaders/ in a debug build (see
/// [`ShaderSet::for_run`]).
pub fn shader_set(dir: Option<PathBuf>) -> Result<ShaderSet, ShaderDirError> {
    if let Some(dir) = &dir
        && !dir.join(COMMON_FILE).is_file()
    {
        return Err(ShaderDirError { dir: dir.clone() });
    }
    Ok(ShaderSet::for_run(dir))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shader_dir_without_common_wgsl_is_refused_by_name() {
        let dir = std::env::temp_dir().join(format!("shadelab-no-shaders-{}", std::process::id()));
        let err = shader_set(Some(dir.clone())).expect_err("no common.wgsl there");
        assert_eq!(err.dir, dir);
        assert!(err.to_string().contains(COMMON_FILE), "{err}");
        assert!(shader_set(None).is_ok());
    }
}
