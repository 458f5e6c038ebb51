//! Files the user picked in a browser page, kept in memory by name: a page gets a picked
//! file's bytes, never a path, so an OBJ mesh added from one is found again by its name
//! (`platform::web::user_file` holds the page's store; this type is tested natively).

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// A file the browser's picker handed over.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PickedFile {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// Picked files by name; a file picked again under the same name replaces the first.
#[derive(Default)]
pub struct PickedFiles {
    files: HashMap<String, Arc<[u8]>>,
}

impl PickedFiles {
    pub fn keep(&mut self, name: &str, bytes: Vec<u8>) {
        self.files.insert(name.to_owned(), bytes.into());
    }

    /// The file a path names: by the whole path as written, else by its last component (a
    /// scene saved elsewhere may say `meshes/bunny.obj` for the `bunny.obj` picked here).
    pub fn find(&self, path: &Path) -> Result<Arc<[u8]>, std::io::Error> {
        let whole = path.to_string_lossy();
        let name = path.file_name().map(|n| n.to_string_lossy());
        self.files
            .get(whole.as_ref())
            .or_else(|| name.as_ref().and_then(|n| self.files.get(n.as_ref())))
            .cloned()
            .ok_or_else(|| {
                // Not `NotFound`: the sentence is the message (a "no such file" would not say
                // what to do about it).
                std::io::Error::other(format!(
                    "it is not among the files picked in this page (a browser page reads only \
                     the files you pick): add {} with Add object › OBJ file…, then open the \
                     scene again",
                    name.as_deref().unwrap_or(whole.as_ref())
                ))
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_picked_file_is_found_by_its_path_or_name_and_a_missing_one_says_what_to_do() {
        let mut files = PickedFiles::default();
        files.keep("bunny.obj", b"v 0 0 0".to_vec());
        assert_eq!(
            &*files.find(Path::new("bunny.obj")).expect("by name"),
            b"v 0 0 0"
        );
        assert_eq!(
            &*files
                .find(Path::new("meshes/bunny.obj"))
                .expect("by last component"),
            b"v 0 0 0"
        );
        let err = files
            .find(Path::new("meshes/teapot.obj"))
            .expect_err("not picked");
        let text = err.to_string();
        assert!(
            text.contains("not among the files picked") && text.contains("add teapot.obj"),
            "{text}"
        );
        files.keep("bunny.obj", b"v 1 1 1".to_vec());
        assert_eq!(
            &*files.find(Path::new("bunny.obj")).expect("replaced"),
            b"v 1 1 1"
        );
    }
}
