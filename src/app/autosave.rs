//! Autosave and crash recovery: the one place the scene persists between runs. The scene is
//! written (atomically) a few seconds after each change and on exit, beside a lock file that
//! exists while the app runs. At start, the autosaved scene is the last session's scene; a
//! lock file found then means that session did not exit cleanly, so the app offers its scene
//! instead of opening it (it may be what made the app crash).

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

/// What the last session left in the autosave directory.
#[derive(Clone, Debug, PartialEq)]
pub enum LastSession {
    /// Nothing (a first run), or a scene file that no longer loads.
    Nothing,
    /// It exited cleanly with this scene.
    Closed(Scene),
    /// It did not exit cleanly; this is its last autosaved scene.
    Crashed(Scene),
}

impl Autosave {
    /// Starts a session in `dir`: returns the autosave and what the last session left.
    pub fn start(dir: PathBuf) -> (Self, LastSession) {
        let _ = std::fs::create_dir_all(&dir);
        let crashed = lock_path(&dir).exists();
        let scene = load_scene_file(&scene_path(&dir)).ok();
        let _ = std::fs::write(lock_path(&dir), std::process::id().to_string());
        let last = match scene {
            None => LastSession::Nothing,
            Some(scene) if crashed => LastSession::Crashed(scene),
            Some(scene) => LastSession::Closed(scene),
        };
        let saved = match &last {
            // Unchanged, it need not be written again.
            LastSession::Closed(scene) => Some(scene.clone()),
            _ => None,
        };
        (
            Self {
                dir,
                saved,
                dirty_since: None,
            },
            last,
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
        let (mut autosave, last) = Autosave::start(dir.clone());
        assert_eq!(
            last,
            LastSession::Nothing,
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
        let (mut again, last) = Autosave::start(dir.clone());
        assert_eq!(last, LastSession::Crashed(scene.clone()));
        again.finish(&scene);
        // A clean exit: the next start opens the scene instead of offering it.
        let (_, last) = Autosave::start(dir.clone());
        assert_eq!(last, LastSession::Closed(scene));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
