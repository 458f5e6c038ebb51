//! The desktop's file dialog, through rfd. rfd answers `None` both when the user cancels and
//! when no dialog could open (no xdg desktop portal, no zenity); it only logs the failure. So
//! the command line installs [`RecordingLogger`], which keeps rfd's last error, and
//! [`ask`] reads it to tell the two apart.

use std::path::PathBuf;
use std::sync::Mutex;

use super::{FilePurpose, with_extension};

/// rfd's latest error, taken by the next [`ask`].
static LAST_FAILURE: Mutex<Option<String>> = Mutex::new(None);

/// What the desktop's dialog gave.
#[derive(Debug, PartialEq, Eq)]
pub enum NativeAnswer {
    Chosen(PathBuf),
    /// A browser's picker: the file's bytes come later, polled from the frames.
    Later(crate::platform::dialog::PendingFile),
    Cancelled,
    /// No dialog could open; why, in rfd's words or ours.
    Failed(String),
}

/// Passes every record to `inner` and keeps rfd's errors for [`ask`].
pub struct RecordingLogger {
    inner: Box<dyn log::Log>,
}

impl RecordingLogger {
    pub fn new(inner: Box<dyn log::Log>) -> Self {
        Self { inner }
    }
}

impl log::Log for RecordingLogger {
    fn enabled(&self, metadata: &log::Metadata<'_>) -> bool {
        is_rfd_error(metadata) || self.inner.enabled(metadata)
    }

    fn log(&self, record: &log::Record<'_>) {
        if is_rfd_error(record.metadata())
            && let Ok(mut last) = LAST_FAILURE.lock()
        {
            *last = Some(record.args().to_string());
        }
        if self.inner.enabled(record.metadata()) {
            self.inner.log(record);
        }
    }

    fn flush(&self) {
        self.inner.flush();
    }
}

fn is_rfd_error(metadata: &log::Metadata<'_>) -> bool {
    metadata.level() == log::Level::Error && metadata.target().starts_with("rfd")
}

fn take_failure() -> Option<String> {
    LAST_FAILURE.lock().ok().and_then(|mut last| last.take())
}

/// Why no desktop dialog can open here, known before trying: on Linux rfd needs an xdg
/// desktop portal (on the D-Bus session bus) or the `zenity` program.
pub fn known_unavailable() -> Option<String> {
    if let Some(reason) = crate::platform::dialog::unavailable() {
        return Some(reason);
    }
    if !cfg!(all(unix, not(target_os = "macos"))) {
        return None;
    }
    let bus = std::env::var_os("DBUS_SESSION_BUS_ADDRESS").is_some()
        || std::env::var_os("XDG_RUNTIME_DIR")
            .is_some_and(|dir| PathBuf::from(dir).join("bus").exists());
    let zenity = std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join("zenity").is_file()));
    (!bus && !zenity)
        .then(|| "there is no D-Bus session for an xdg desktop portal, and no zenity".to_owned())
}

/// Opens the desktop's dialog for `purpose`, starting in `folder`.
pub fn ask(purpose: FilePurpose, folder: PathBuf) -> NativeAnswer {
    if let Some(reason) = known_unavailable() {
        return NativeAnswer::Failed(reason);
    }
    let _ = take_failure();
    let (filter, save_as) = match purpose {
        FilePurpose::OpenScene => (("shadelab scene", purpose.extensions()), None),
        FilePurpose::OpenObj => (("Wavefront OBJ", purpose.extensions()), None),
        FilePurpose::OpenEnvironment => (("Equirectangular HDR image", purpose.extensions()), None),
        _ => (
            (purpose.extension(), purpose.extensions()),
            Some(purpose.suggested_name()),
        ),
    };
    let picked = crate::platform::dialog::pick(crate::platform::dialog::DialogRequest {
        title: purpose.title(),
        filter,
        save_as,
        folder,
    });
    use crate::platform::dialog::Picked;
    match (picked, take_failure()) {
        (Picked::Path(path), _) => NativeAnswer::Chosen(with_extension(path, purpose)),
        (Picked::Later(pending), _) => NativeAnswer::Later(pending),
        (Picked::Nothing, Some(error)) => NativeAnswer::Failed(error),
        (Picked::Nothing, None) => NativeAnswer::Cancelled,
    }
}
