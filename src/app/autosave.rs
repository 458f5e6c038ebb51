//! Autosave and crash recovery. The scene is written (atomically) a few seconds after each
//! change and on exit, beside a lock file that exists while the app runs. A lock file found at
//! start means the last session did not exit cleanly: the app offers its autosaved scene.

use std::path::{Path, PathBuf};
use std::time::Duration;

use crate::scene::{Scene, load_scene_file, save_scene_file};

/// How long a change waits before it is autosaved.
pub const DELAY: Duration = Duration::from_secs(3);

pub struct Autosave {
    dir: PathBuf,
    /// The scene as last written, to tell whether there is anything new.
    saved: Option<Scene>,
    /// When the first unsaved change was seen (egui time, seconds).
    dirty_since: Option<f64>,
}

/// Where the autosave lives: `SHADELAB_DATA_DIR`, else the platform's data directory.
pub fn default_dir() -> Option<PathBuf> {
    std::env::var_os("SHADELAB_DATA_DIR")
        .map(PathBuf::from)
        .or_else(|| eframe::storage_dir("shadelab"))
}

impl Autosave {
    /// Starts a session in `dir`: returns the autosave and, if the last session crashed, the
    /// scene it left behind.
    pub fn start(dir: PathBuf) -> (Self, Option<Scene>) {
        let _ = std::fs::create_dir_all(&dir);
        let crashed = lock_path(&dir).exists();
        let recovered = if crashed {
            load_scene_file(&scene_path(&dir)).ok()
        } else {
            None
        };
        let _ = std::fs::write(lock_path(&dir), std::process::id().to_string());
        (
            Self {
                dir,
                saved: None,
                dirty_since: None,
            },
            recovered,
        )
    }

    pub fn scene_path(&self) -> PathBuf {
        scene_path(&self.dir)
    }

    /// Call every frame: saves once the scene has differed from the saved one for [`DELAY`].
    /// Returns an error message if a save failed.
    pub fn tick(&mut self, scene: &Scene, now: f64) -> Option<String> {
        if self.saved.as_ref() == Some(scene) {
            self.dirty_since = None;
            return None;
        }
        let since = *self.dirty_since.get_or_insert(now);
        if now - since < DELAY.as_secs_f64() {
            return None;
        }
        self.save(scene)
    }

    /// Saves now (on exit, say).
    pub fn save(&mut self, scene: &Scene) -> Option<String> {
        self.dirty_since = None;
        match save_scene_file(&self.scene_path(), scene) {
            Ok(()) => {
                self.saved = Some(scene.clone());
                None
            }
            Err(e) => Some(format!("autosave failed: {e}")),
        }
    }

    /// A clean exit: save, and remove the lock so the next start offers nothing.
    pub fn finish(&mut self, scene: &Scene) {
        let _ = self.save(scene);
        let _ = std::fs::remove_file(lock_path(&self.dir));
    }
}

fn scene_path(dir: &Path) -> PathBuf {
    dir.join("autosave.ron")
}

fn lock_path(dir: &Path) -> PathBuf {
    dir.join("session.lock")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("shadelab-autosave-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn saves_after_the_delay_and_recovers_after_a_crash() {
        let dir = temp_dir("crash");
        let (mut autosave, recovered) = Autosave::start(dir.clone());
        assert!(
            recovered.is_none(),
            "a fresh directory has nothing to recover"
        );
        let mut scene = Scene::default();
        scene.objects[0].material.shininess = 99.0;
        assert!(autosave.tick(&scene, 10.0).is_none());
        assert!(!autosave.scene_path().exists(), "saved before the delay");
        autosave.tick(&scene, 10.0 + DELAY.as_secs_f64());
        assert!(autosave.scene_path().exists(), "not saved after the delay");
        // No clean finish: the next start finds the lock and offers the scene.
        drop(autosave);
        let (mut again, recovered) = Autosave::start(dir.clone());
        assert_eq!(recovered, Some(scene.clone()));
        again.finish(&scene);
        let (_, recovered) = Autosave::start(dir.clone());
        assert!(recovered.is_none(), "a clean exit must not offer recovery");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
