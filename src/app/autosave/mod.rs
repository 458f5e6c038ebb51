//! Autosave and crash recovery: the one place the scene persists between runs. The scene is
//! written (atomically) a few seconds after each change and on exit, beside a lock file that
//! exists while the app runs. At start, the autosaved scene is the last session's scene; a
//! lock file found then means that session did not exit cleanly, so the app offers its scene
//! instead of opening it (it may be what made the app crash).
//!
//! Nothing here is ever deleted while it may be the user's only copy. The directory holds:
//! - `autosave.ron`, `autosave.1.ron`, `autosave.2.ron`: the last three versions, newest first
//!   ([`rotation`]). Start-up takes the newest that reads.
//! - `session.lock`: exists while the app runs. It holds `unanswered` after an exit with the
//!   restore question still open, so the next start asks again.
//! - `autosave.unreadable-<time>.ron`: a version that could not be read at start, moved aside
//!   (never overwritten by the next autosave) and reported; the newest [`kept_aside::LIMIT`].
//! - `autosave.declined-<time>.ron`: an autosave the user chose not to restore, kept until the
//!   next clean exit in case that was a mistake.
//!
//! A write killed half way leaves a temporary `.autosave.ron.<pid>.tmp`; start-up removes
//! those, so crashes cannot pile them up.
//!
//! "The directory" is a [`Storage`]: the data directory's files on a desktop, the browser's
//! localStorage in a page (`platform::host::storage`), with the same names and rules.

#[cfg(test)]
mod in_storage_tests;
pub mod rotation;

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use super::kept_aside;
use crate::platform::storage::Storage;
use crate::platform::time::now as wall_clock;
use crate::scene::{Scene, SceneFileError, parse_scene, scene_to_ron};

/// How long a change waits before it is autosaved.
pub const DELAY: Duration = Duration::from_secs(3);

/// Name prefix of autosaves that could not be read ([`kept_aside`]).
pub const UNREADABLE: &str = "autosave.unreadable";
/// Name prefix of autosaves the user declined to restore.
pub const DECLINED: &str = "autosave.declined";
/// What the lock holds after an exit with the restore question unanswered.
const UNANSWERED: &str = "unanswered";

pub struct Autosave {
    storage: Box<dyn Storage>,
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
        .or_else(crate::platform::host::data_dir)
}

/// How the last session ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ending {
    /// It exited cleanly (or there was none).
    Clean,
    /// Its lock file is still there: it crashed or was killed.
    Crashed,
    /// It exited cleanly while the restore question was open.
    Unanswered,
}

/// An autosaved scene found at start.
#[derive(Clone, Debug, PartialEq)]
pub struct Autosaved {
    pub scene: Scene,
    /// The file it was read from.
    pub path: PathBuf,
    /// When the file was written, if the file system says.
    pub written: Option<SystemTime>,
    /// Whether it is the newest version; if not, the newer ones were missing or unreadable.
    pub newest: bool,
}

/// An autosave that could not be read at start.
#[derive(Clone, Debug, PartialEq)]
pub struct Unreadable {
    /// The error, naming the file and line:column.
    pub error: String,
    /// Where it was moved, or why it could not be.
    pub kept_as: Result<PathBuf, String>,
}

impl Unreadable {
    /// The sentence the window shows.
    pub fn describe(&self) -> String {
        let kept = match &self.kept_as {
            Ok(path) => format!("It is kept as {}.", path.display()),
            Err(e) => format!("It could not be moved aside ({e}) and stays where it was."),
        };
        format!(
            "The last session's autosave could not be read: {}. {kept}",
            self.error
        )
    }
}

/// What the last session left in the autosave directory.
#[derive(Clone, Debug, PartialEq)]
pub struct LastSession {
    pub ending: Ending,
    /// The newest autosaved scene that reads.
    pub found: Option<Autosaved>,
    /// The newer versions that did not, newest first.
    pub unreadable: Vec<Unreadable>,
}

impl LastSession {
    /// A first run: nothing was left.
    pub fn nothing() -> Self {
        Self {
            ending: Ending::Clean,
            found: None,
            unreadable: Vec::new(),
        }
    }

    /// The scene to open as it is: the newest autosave of a session that exited cleanly.
    /// Any other autosave found is offered instead (see [`LastSession::offer`]).
    pub fn reopens(&self) -> Option<&Scene> {
        self.found
            .as_ref()
            .filter(|found| found.newest && self.ending == Ending::Clean)
            .map(|found| &found.scene)
    }

    /// The autosave to offer rather than open: a crashed or unanswered session's, or an
    /// older version when the newest could not be read.
    pub fn offer(self) -> Option<Autosaved> {
        if self.reopens().is_some() {
            return None;
        }
        self.found
    }
}

impl Autosave {
    /// Starts a session in `dir`: returns the autosave and what the last session left.
    /// Unreadable versions are moved aside here, before anything can overwrite them.
    pub fn start(dir: PathBuf) -> (Self, LastSession) {
        Self::start_in(crate::platform::host::storage(), dir)
    }

    /// [`Autosave::start`] in a given storage (the browser's, or one in memory for tests).
    pub fn start_in(storage: Box<dyn Storage>, dir: PathBuf) -> (Self, LastSession) {
        storage.create_dir_all(&dir);
        // The lock holds a process id or a word: a few bytes, and never a FIFO to wait on.
        let ending = match storage.read(&lock_path(&dir), 4096) {
            Ok(text) if text.trim_ascii() == UNANSWERED.as_bytes() => Ending::Unanswered,
            Ok(_) => Ending::Crashed,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ending::Clean,
            // A lock that exists but cannot be read: assume the worst, and offer.
            Err(_) => Ending::Crashed,
        };
        let (found, unreadable) = read_newest(&*storage, &dir, wall_clock());
        remove_stale_temporaries(&*storage, &dir);
        let _ = storage.write(&lock_path(&dir), storage.owner().as_bytes());
        let last = LastSession {
            ending,
            found,
            unreadable,
        };
        // Unchanged, a reopened scene need not be written again.
        let saved = last.reopens().cloned();
        (
            Self {
                storage,
                dir,
                saved,
                dirty_since: None,
            },
            last,
        )
    }

    pub fn dir(&self) -> &Path {
        &self.dir
    }

    pub fn scene_path(&self) -> PathBuf {
        rotation::path(&self.dir, 0)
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

    /// Seconds until the changed scene is due to be saved, from egui time `now` (0 when
    /// overdue); `None` when nothing waits. An idle window draws no frames, so it asks for one
    /// then: without it an edit would wait for the next mouse move to be autosaved.
    pub fn due_in(&self, now: f64) -> Option<f64> {
        self.dirty_since
            .map(|since| (since + DELAY.as_secs_f64() - now).max(0.0))
    }

    /// Whether the last save wrote exactly `scene`.
    pub fn holds(&self, scene: &Scene) -> bool {
        self.saved.as_ref() == Some(scene)
    }

    /// Saves now (on exit, say), keeping the previous versions.
    pub fn save(&mut self, scene: &Scene) -> Option<String> {
        self.dirty_since = None;
        let result = scene_to_ron(scene)
            .map_err(|e| e.to_string())
            .and_then(|text| {
                rotation::write_in(&*self.storage, &self.dir, text.as_bytes())
                    .map_err(|e| e.to_string())
            });
        match result {
            Ok(()) => {
                self.saved = Some(scene.clone());
                None
            }
            Err(e) => Some(format!("autosave failed: {e}")),
        }
    }

    /// The user declined to restore the autosave at `path`: it is moved out of the rotation
    /// (which would overwrite it within three saves) and kept until the next clean exit.
    pub fn decline(&self, path: &Path) -> Result<PathBuf, String> {
        kept_aside::move_aside_in(&*self.storage, path, DECLINED, wall_clock())
            .map_err(|e| format!("cannot keep {} aside: {e}", path.display()))
    }

    /// A clean exit: save if anything changed, drop declined autosaves, and remove the lock
    /// so the next start opens the scene.
    pub fn finish(&mut self, scene: &Scene) {
        if self.saved.as_ref() != Some(scene) {
            let _ = self.save(scene);
        }
        kept_aside::remove_all_in(&*self.storage, &self.dir, DECLINED);
        let _ = self.storage.remove(&lock_path(&self.dir));
    }

    /// An exit with the restore question still open: nothing is written over the offered
    /// autosave, and the lock says so, so that the next start asks again.
    pub fn leave_unanswered(&mut self) {
        let _ = self
            .storage
            .write(&lock_path(&self.dir), UNANSWERED.as_bytes());
    }
}

/// The newest version that reads; the newer ones that do not are moved aside.
fn read_newest(
    storage: &dyn Storage,
    dir: &Path,
    now: SystemTime,
) -> (Option<Autosaved>, Vec<Unreadable>) {
    let mut unreadable = Vec::new();
    for (age, path) in rotation::paths(dir).enumerate() {
        if !storage.exists(&path) {
            continue;
        }
        let written = storage.modified(&path);
        match load(storage, &path) {
            Ok(scene) => {
                let found = Autosaved {
                    scene,
                    path,
                    written,
                    newest: age == 0,
                };
                return (Some(found), unreadable);
            }
            Err(error) => {
                let kept_as = kept_aside::move_aside_in(storage, &path, UNREADABLE, now)
                    .map_err(|e| e.to_string());
                unreadable.push(Unreadable {
                    error: error.to_string(),
                    kept_as,
                });
            }
        }
    }
    (None, unreadable)
}

/// A write killed half way leaves its temporary file (`.autosave.ron.<pid>.tmp`); the process
/// that wrote it is gone, so nothing else would ever remove it.
fn remove_stale_temporaries(storage: &dyn Storage, dir: &Path) {
    for path in storage.list(dir) {
        let name = path.file_name().unwrap_or_default().to_string_lossy();
        if name.starts_with(".autosave.ron.") && name.ends_with(".tmp") {
            let _ = storage.remove(&path);
        }
    }
}

/// Reads and checks an autosaved scene as `scene::read_scene_file` reads a file: within the
/// size cap, UTF-8, strictly parsed; every error names the file.
fn load(storage: &dyn Storage, path: &Path) -> Result<Scene, SceneFileError> {
    let read_error = |source| SceneFileError::Read {
        path: path.to_owned(),
        source,
    };
    let bytes = storage
        .read(path, crate::files::MAX_READ_BYTES)
        .map_err(read_error)?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|e| read_error(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))?;
    parse_scene(text, path)
}

fn lock_path(dir: &Path) -> PathBuf {
    dir.join("session.lock")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::load_scene_file;

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("shadelab-autosave-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    fn scene(shininess: f32) -> Scene {
        let mut scene = Scene::default();
        scene.objects[0].material.shininess = shininess;
        scene
    }

    #[test]
    fn saves_after_the_delay_and_recovers_after_a_crash() {
        let dir = temp_dir("crash");
        let (mut autosave, last) = Autosave::start(dir.clone());
        assert_eq!(
            last,
            LastSession::nothing(),
            "a fresh directory has nothing"
        );
        let scene = scene(99.0);
        assert_eq!(autosave.due_in(10.0), None, "nothing changed yet");
        assert!(autosave.tick(&scene, 10.0).is_none());
        assert!(!autosave.scene_path().exists(), "saved before the delay");
        assert_eq!(autosave.due_in(11.0), Some(DELAY.as_secs_f64() - 1.0));
        autosave.tick(&scene, 10.0 + DELAY.as_secs_f64());
        assert!(autosave.scene_path().exists(), "not saved after the delay");
        assert_eq!(autosave.due_in(20.0), None, "saved, nothing waits");
        // No clean finish: the next start finds the lock and offers the scene.
        drop(autosave);
        let (mut again, last) = Autosave::start(dir.clone());
        assert_eq!(last.ending, Ending::Crashed);
        assert_eq!(last.reopens(), None);
        assert_eq!(last.offer().map(|f| f.scene), Some(scene.clone()));
        again.finish(&scene);
        // A clean exit: the next start opens the scene instead of offering it.
        let (_, last) = Autosave::start(dir.clone());
        assert_eq!(last.reopens(), Some(&scene));
        assert_eq!(last.offer(), None);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_unreadable_newest_version_is_moved_aside_and_the_one_before_is_offered() {
        let dir = temp_dir("unreadable");
        let (mut autosave, _) = Autosave::start(dir.clone());
        autosave.save(&scene(5.0));
        autosave.save(&scene(6.0));
        autosave.finish(&scene(6.0));
        // A cut-short newest version, after a clean exit.
        let newest = rotation::path(&dir, 0);
        let bytes = std::fs::read(&newest).expect("newest");
        std::fs::write(&newest, &bytes[..bytes.len() / 2]).expect("truncate");
        let (_, last) = Autosave::start(dir.clone());
        assert_eq!(last.ending, Ending::Clean);
        assert_eq!(last.unreadable.len(), 1);
        let kept = last.unreadable[0].kept_as.clone().expect("moved aside");
        assert_eq!(
            std::fs::read(&kept).expect("kept"),
            &bytes[..bytes.len() / 2]
        );
        assert!(!newest.exists(), "still in the rotation, to be overwritten");
        assert_eq!(
            last.reopens(),
            None,
            "an older version is offered, not opened"
        );
        let offer = last.offer().expect("the version before");
        assert_eq!(offer.scene, scene(5.0));
        assert!(!offer.newest);
        assert_eq!(offer.path, rotation::path(&dir, 1));
        // The newest missing (a kill between the rotation's renames): the same offer, and
        // nothing to report.
        let (_, last) = Autosave::start(dir.clone());
        assert!(last.unreadable.is_empty());
        assert_eq!(last.reopens(), None);
        assert_eq!(
            last.offer().map(|f| (f.scene, f.newest)),
            Some((scene(5.0), false))
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn an_unanswered_question_is_asked_again_and_a_declined_autosave_lasts_until_a_clean_exit() {
        let dir = temp_dir("declined");
        let (mut autosave, _) = Autosave::start(dir.clone());
        autosave.save(&scene(7.0));
        drop(autosave); // a crash
        let (mut autosave, last) = Autosave::start(dir.clone());
        assert_eq!(last.ending, Ending::Crashed);
        autosave.leave_unanswered();
        let (autosave, last) = Autosave::start(dir.clone());
        assert_eq!(last.ending, Ending::Unanswered);
        let offer = last.offer().expect("asked again");
        assert_eq!(offer.scene, scene(7.0));
        let kept = autosave.decline(&offer.path).expect("kept aside");
        assert!(kept.starts_with(&dir) && !offer.path.exists());
        drop(autosave); // another crash: the declined scene is still there
        let (mut autosave, _) = Autosave::start(dir.clone());
        assert_eq!(load_scene_file(&kept).expect("kept"), scene(7.0));
        autosave.finish(&Scene::default());
        assert!(!kept.exists(), "a clean exit drops declined autosaves");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
