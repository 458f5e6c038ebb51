//! Files in a browser: the page has no file system to choose a path in. To open, the
//! browser's own picker (an `<input type=file>`) hands over the chosen file's bytes, later,
//! through [`PendingFile`], which the app polls from its frames; to save, there is no
//! question to ask: the file is offered as a download under its name (`user_file`).

use std::cell::RefCell;
use std::path::PathBuf;
use std::rc::Rc;

use wasm_bindgen::JsCast as _;

use crate::platform::picked::PickedFile;

pub use crate::platform::dialog_request::DialogRequest;

/// Why no dialog can open here: none (the browser's picker always can).
pub fn unavailable() -> Option<String> {
    None
}

/// What a dialog gave.
#[derive(Debug, PartialEq, Eq)]
pub enum Picked {
    /// Save: the download's name.
    Path(PathBuf),
    /// Open: the picker's answer, to come.
    Later(PendingFile),
    Nothing,
}

type Answer = Option<Result<Option<PickedFile>, String>>;

/// The picker's answer, filled by its `change` or `cancel` event.
pub struct PendingFile(Rc<RefCell<Answer>>);

impl PendingFile {
    /// The picked file once the user chose (`Some(Ok(None))`: cancelled); `None` meanwhile.
    pub fn poll(&self) -> Answer {
        self.0.borrow_mut().take()
    }
}

impl std::fmt::Debug for PendingFile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("PendingFile")
    }
}

impl PartialEq for PendingFile {
    fn eq(&self, other: &Self) -> bool {
        Rc::ptr_eq(&self.0, &other.0)
    }
}

impl Eq for PendingFile {}

/// Opens the browser's picker for an open, or names the download for a save.
pub fn pick(request: DialogRequest<'_>) -> Picked {
    match request.save_as {
        Some(name) => Picked::Path(PathBuf::from(name)),
        None => Picked::Later(start_picker(&request.filter.1.join(",."))),
    }
}

fn start_picker(extension: &str) -> PendingFile {
    let answer: Rc<RefCell<Answer>> = Rc::new(RefCell::new(None));
    if let Err(why) = show_input(extension, &answer) {
        *answer.borrow_mut() = Some(Err(format!(
            "the browser's file picker did not open: {why}"
        )));
    }
    PendingFile(answer)
}

/// A hidden `<input type=file>`, clicked: the browser shows its picker (the click comes within
/// the user's own click on Open, which a browser requires).
fn show_input(extension: &str, answer: &Rc<RefCell<Answer>>) -> Result<(), String> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("the page has no document")?;
    let input: web_sys::HtmlInputElement = document
        .create_element("input")
        .map_err(|e| format!("{e:?}"))?
        .dyn_into()
        .map_err(|_| "no input element".to_owned())?;
    input.set_type("file");
    input.set_accept(&format!(".{extension}"));
    let _ = input.set_attribute("style", "display:none");
    if let Some(body) = document.body() {
        let _ = body.append_child(&input);
    }
    let (on_change, on_cancel) = (answer.clone(), answer.clone());
    let changed = input.clone();
    let change = wasm_bindgen::closure::Closure::once_into_js(move || {
        let file = changed.files().and_then(|files| files.get(0));
        changed.remove();
        match file {
            Some(file) => read_file(file, on_change),
            None => *on_change.borrow_mut() = Some(Ok(None)),
        }
    });
    let cancelled = input.clone();
    let cancel = wasm_bindgen::closure::Closure::once_into_js(move || {
        cancelled.remove();
        *on_cancel.borrow_mut() = Some(Ok(None));
    });
    input
        .add_event_listener_with_callback("change", change.unchecked_ref())
        .and_then(|()| input.add_event_listener_with_callback("cancel", cancel.unchecked_ref()))
        .map_err(|e| format!("{e:?}"))?;
    input.click();
    log::info!("shadelab: the browser's file picker is asked for a .{extension} file");
    Ok(())
}

/// Reads the picked file's bytes (a promise), refusing one over the read cap unread.
fn read_file(file: web_sys::File, answer: Rc<RefCell<Answer>>) {
    let name = file.name();
    let cap = crate::files::MAX_READ_BYTES;
    let size = file.size() as u64;
    if size > cap {
        let why = crate::files::too_large(size, cap);
        *answer.borrow_mut() = Some(Err(format!("cannot read {name}: {why}")));
        return;
    }
    wasm_bindgen_futures::spawn_local(async move {
        let read = wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await;
        *answer.borrow_mut() = Some(match read {
            Ok(buffer) => Ok(Some(PickedFile {
                name,
                bytes: js_sys::Uint8Array::new(&buffer).to_vec(),
            })),
            Err(e) => Err(format!("the browser could not read {name}: {e:?}")),
        });
    });
}
