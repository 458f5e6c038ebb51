//! Asking for a file to open or save: the desktop's dialog, or shadelab's in-app one (the file
//! dialog window) where the desktop's cannot open (the status bar says why, once; the dialog
//! says it each time). In a browser the picker hands over the file's bytes a few frames later
//! ([`FileRequests::pending`]), and a save is a download (`platform::user_file`).

use std::path::{Path, PathBuf};

use super::ShadelabApp;
use crate::app::file_dialog::in_app::InAppDialog;
use crate::app::file_dialog::native::{self, NativeAnswer};
use crate::app::file_dialog::{DialogKind, FilePurpose, start_folder};
use crate::app::open_windows::WindowId;
use crate::app::panels::environment;

#[derive(Default)]
pub(super) struct FileRequests {
    pub kind: DialogKind,
    /// Why the desktop's dialog failed, once it has: the in-app one is used from then on.
    pub native_failed: Option<String>,
    /// A browser's picker still open, and what its file is for.
    pub pending: Option<(FilePurpose, crate::platform::dialog::PendingFile)>,
}

impl ShadelabApp {
    /// Asks where to open or save, for `purpose`; the answer is acted on when it comes.
    pub(super) fn ask_file(&mut self, purpose: FilePurpose) {
        let folder = start_folder(self.state.current_file.as_deref());
        let files = &mut self.files;
        let reason = match (files.kind, &files.native_failed) {
            (DialogKind::InApp, _) => None,
            (DialogKind::Native, Some(reason)) => Some(reason.clone()),
            (DialogKind::Native, None) => match native::ask(purpose, folder.clone()) {
                NativeAnswer::Chosen(path) => return self.take_file(purpose, path),
                NativeAnswer::Later(pending) => {
                    files.pending = Some((purpose, pending));
                    return;
                }
                NativeAnswer::Cancelled => return,
                NativeAnswer::Failed(reason) => {
                    self.messages.warn(format!(
                        "The desktop's file dialog could not open ({reason}): using shadelab's own."
                    ));
                    files.native_failed = Some(reason.clone());
                    Some(reason)
                }
            },
        };
        self.windows.file_dialog.dialog = Some(InAppDialog::new(purpose, folder, reason));
        self.state.windows.open(WindowId::FileDialog);
    }

    /// Call every frame: takes the file a browser's picker handed over, once it has. While
    /// one is awaited, frames keep coming (the picker's answer wakes nothing by itself).
    pub(super) fn take_picked_file(&mut self, ctx: &egui::Context) {
        let Some((purpose, pending)) = &self.files.pending else {
            return;
        };
        let purpose = *purpose;
        let Some(answer) = pending.poll() else {
            ctx.request_repaint_after_secs(0.1);
            return;
        };
        self.files.pending = None;
        match answer {
            Ok(Some(file)) => self.take_bytes(purpose, file),
            Ok(None) => {}
            Err(message) => self.messages.error(message),
        }
    }

    /// Does with a picked file's bytes what its path would have been used for: a scene is
    /// checked as a file is; an OBJ is kept by its name, which the new object's mesh names.
    fn take_bytes(&mut self, purpose: FilePurpose, file: crate::platform::picked::PickedFile) {
        match purpose {
            FilePurpose::OpenScene => self.open_bytes(Path::new(&file.name), &file.bytes),
            FilePurpose::OpenObj => {
                let path = PathBuf::from(&file.name);
                let note = crate::platform::user_file::keep_picked(&file.name, file.bytes);
                crate::app::panels::outliner::add_obj(&mut self.state, &mut self.messages, path);
                if let Some(note) = note {
                    self.messages.warn(note);
                }
            }
            FilePurpose::OpenEnvironment => {
                let path = PathBuf::from(&file.name);
                if environment::use_bytes(&mut self.state, &mut self.messages, &path, &file.bytes)
                    && let Some(note) =
                        crate::platform::user_file::keep_picked(&file.name, file.bytes)
                {
                    self.messages.warn(note);
                }
            }
            // A save never waits for a picker.
            _ => {}
        }
    }

    /// Does with `path` what it was asked for.
    pub(super) fn take_file(&mut self, purpose: FilePurpose, path: PathBuf) {
        match purpose {
            FilePurpose::OpenScene => self.open(&path),
            FilePurpose::OpenObj => {
                crate::app::panels::outliner::add_obj(&mut self.state, &mut self.messages, path)
            }
            FilePurpose::OpenEnvironment => {
                environment::use_file(&mut self.state, &mut self.messages, path)
            }
            FilePurpose::SaveScene => self.save_to(&path),
            FilePurpose::SaveImage { size: [w, h] } => self.save_image_to(&path, w, h),
            FilePurpose::SaveMeasurements { json } => {
                self.windows
                    .measure
                    .export_to(&path, json, &mut self.messages)
            }
        }
    }
}
