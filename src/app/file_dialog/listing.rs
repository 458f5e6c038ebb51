//! What the in-app dialog shows of the file system: the folder a typed path is in, that
//! folder's sub-folders and files of the wanted kind, and the completion of a typed name.

use std::path::{Path, PathBuf};

/// At most this many entries are listed: a huge folder stays quick to draw.
pub const MAX_ENTRIES: usize = 200;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    pub name: String,
    pub is_dir: bool,
}

/// A folder's entries that start with a typed prefix.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Listing {
    pub folder: PathBuf,
    pub prefix: String,
    pub entries: Vec<Entry>,
    /// More matched than [`MAX_ENTRIES`].
    pub truncated: bool,
    /// Why the folder could not be read.
    pub problem: Option<String>,
}

/// Splits what was typed into the folder it names and the start of a name in it: "a/b/sc"
/// is ("a/b", "sc"), "a/b/" is ("a/b", ""), "sc" is (".", "sc").
pub fn split(typed: &str) -> (PathBuf, String) {
    match typed.rfind('/') {
        Some(0) => (PathBuf::from("/"), typed[1..].to_owned()),
        Some(i) => (PathBuf::from(&typed[..i]), typed[i + 1..].to_owned()),
        None => (PathBuf::from("."), typed.to_owned()),
    }
}

/// The entries of the folder `typed` is in whose names start with its last part: folders
/// first, then files ending in one of `.extensions`, each sorted by name. Hidden ones only when
/// the prefix starts with a dot.
pub fn list(typed: &str, extensions: &[&str]) -> Listing {
    let (folder, prefix) = split(typed);
    let mut listing = Listing {
        folder: folder.clone(),
        prefix: prefix.clone(),
        entries: Vec::new(),
        truncated: false,
        problem: None,
    };
    let read = match std::fs::read_dir(&folder) {
        Ok(read) => read,
        Err(e) => {
            listing.problem = Some(format!("cannot list {}: {e}", folder.display()));
            return listing;
        }
    };
    let suffixes: Vec<String> = extensions.iter().map(|e| format!(".{e}")).collect();
    let mut entries: Vec<Entry> = read
        .filter_map(Result::ok)
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let is_dir = e.path().is_dir();
            let wanted = is_dir || suffixes.iter().any(|s| name.ends_with(s.as_str()));
            let shown = prefix.starts_with('.') || !name.starts_with('.');
            (wanted && shown && name.starts_with(&prefix)).then_some(Entry { name, is_dir })
        })
        .collect();
    entries.sort_by(|a, b| b.is_dir.cmp(&a.is_dir).then_with(|| a.name.cmp(&b.name)));
    listing.truncated = entries.len() > MAX_ENTRIES;
    entries.truncate(MAX_ENTRIES);
    listing.entries = entries;
    listing
}

/// `typed` completed as far as the listing's entries agree, as a shell's Tab does: one
/// folder gets its "/", one file its whole name. `None` when nothing more can be added.
pub fn complete(typed: &str, listing: &Listing) -> Option<String> {
    let first = listing.entries.first()?;
    let mut common = first.name.clone();
    for entry in &listing.entries[1..] {
        let shared = common
            .char_indices()
            .zip(entry.name.chars())
            .find(|((_, a), b)| a != b)
            .map_or(common.len().min(entry.name.len()), |((i, _), _)| i);
        common.truncate(shared);
    }
    let head = &typed[..typed.len() - listing.prefix.len()];
    let mut completed = format!("{head}{common}");
    if listing.entries.len() == 1 && first.is_dir {
        completed.push('/');
    }
    (completed != typed).then_some(completed)
}

/// The path an entry of the folder `typed` names stands for, as the field should show it
/// (folders end in "/"). `listing` is `typed`'s.
pub fn entry_path(typed: &str, listing: &Listing, entry: &Entry) -> String {
    let head = &typed[..typed.len() - listing.prefix.len()];
    let slash = if entry.is_dir { "/" } else { "" };
    format!("{head}{}{slash}", entry.name)
}

/// What the field starts with: the folder (with its "/"), and the suggested name when saving.
pub fn initial_text(folder: &Path, suggested: &str) -> String {
    let folder = folder.display().to_string();
    let slash = if folder.ends_with('/') { "" } else { "/" };
    format!("{folder}{slash}{suggested}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder_with(files: &[&str]) -> PathBuf {
        let dir = std::env::temp_dir().join(format!(
            "shadelab-listing-{}-{}",
            std::process::id(),
            files.len()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("scenes")).expect("dir");
        for file in files {
            std::fs::write(dir.join(file), "").expect("file");
        }
        dir
    }

    #[test]
    fn tab_completes_as_far_as_the_entries_agree_and_a_folder_gets_its_slash() {
        let dir = folder_with(&["three-lights.ron", "thesis.ron", "notes.txt", ".hidden.ron"]);
        let base = dir.display().to_string();
        let typed = format!("{base}/th");
        let listing = list(&typed, &["ron"]);
        let names: Vec<&str> = listing.entries.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(names, ["thesis.ron", "three-lights.ron"]);
        assert_eq!(complete(&typed, &listing), None, "th is all they share");
        let typed = format!("{base}/the");
        assert_eq!(
            complete(&typed, &list(&typed, &["ron"])),
            Some(format!("{base}/thesis.ron"))
        );
        let typed = format!("{base}/sc");
        assert_eq!(
            complete(&typed, &list(&typed, &["ron"])),
            Some(format!("{base}/scenes/"))
        );
        // Folders first; other kinds of file and hidden files are not listed.
        let all = list(&format!("{base}/"), &["ron"]);
        let names: Vec<&str> = all.entries.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(names, ["scenes", "thesis.ron", "three-lights.ron"]);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_folder_that_cannot_be_read_says_which() {
        let listing = list("/no/such/folder/x", &["ron"]);
        let problem = listing.problem.expect("a problem");
        assert!(
            problem.starts_with("cannot list /no/such/folder:"),
            "{problem}"
        );
    }
}
