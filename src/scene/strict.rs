//! What a scene file's parse error means, in the file's own terms: the field path of an unknown
//! field or value, the known name it is closest to ("did you mean `shininess`?"), and how a
//! mesh written tuple-style should have been written. The known names come from serde (ron's
//! error carries the struct's or enum's list), so nothing here lists fields by hand.

use ron::error::{Error as RonError, SpannedError};

use super::MeshKind;
use super::ron_place::{frames_at, items_from, offset_of, path_of};

/// The message for ron's `error` on `text`: the field path where one is known, then why.
pub(super) fn explain(text: &str, error: &SpannedError) -> String {
    let offset = offset_of(text, error.span.start.line, error.span.start.col);
    let frames = frames_at(text, offset);
    let path = path_of(&frames);
    match &error.code {
        RonError::NoSuchStructField {
            expected, found, ..
        } => {
            // The span may start at the name or just after it.
            let ends_with_found = frames
                .last()
                .is_some_and(|f| f.field.as_deref() == Some(found));
            let field = if ends_with_found {
                path
            } else {
                join(&path, found)
            };
            format!(
                "{field}: unknown field{} (the fields here: {})",
                suggestion(found, expected),
                list(expected)
            )
        }
        RonError::NoSuchEnumVariant {
            expected, found, ..
        } => format!(
            "{}unknown value `{found}`{} (expected {})",
            prefix(&path),
            suggestion(found, expected),
            list(expected)
        ),
        code => {
            if let Some(message) = tuple_style_mesh(text, &frames) {
                return format!("{}{message}", prefix(&path));
            }
            let message = code.to_string();
            // A custom message that already names its field ("shadows.kernel: …") keeps it.
            let named = message
                .split_once(": ")
                .is_some_and(|(head, _)| !head.contains(' ') && path.ends_with(head));
            if named || path.is_empty() {
                message
            } else {
                format!("{path}: {message}")
            }
        }
    }
}

/// `sphere(32, 16)`: a mesh written as a tuple, as `sphere(segments: 32, rings: 16)`.
fn tuple_style_mesh(text: &str, frames: &[super::ron_place::Frame]) -> Option<String> {
    let frame = frames.last()?;
    let variant = frame.before.as_deref()?;
    if frame.bracket != b'(' || frame.is_struct {
        return None;
    }
    let fields = mesh_fields(variant)?;
    let items = items_from(text, frame.open);
    let written: Vec<String> = fields
        .iter()
        .enumerate()
        .map(|(i, field)| match items.get(i) {
            Some(value) => format!("{field}: {value}"),
            None => format!("{field}: …"),
        })
        .collect();
    Some(format!(
        "`{variant}` takes named fields: write `{variant}({})`",
        written.join(", ")
    ))
}

/// The fields of the mesh variant `variant`, as serde knows them: asked for by parsing a
/// variant with a field that cannot exist.
fn mesh_fields(variant: &str) -> Option<&'static [&'static str]> {
    if !variant
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
    {
        return None;
    }
    match ron::from_str::<MeshKind>(&format!("{variant}(_no_such_field_: 0)")) {
        Err(SpannedError {
            code: RonError::NoSuchStructField { expected, .. },
            ..
        }) => Some(expected),
        _ => None,
    }
}

fn join(path: &str, field: &str) -> String {
    if path.is_empty() {
        field.to_owned()
    } else {
        format!("{path}.{field}")
    }
}

fn prefix(path: &str) -> String {
    if path.is_empty() {
        String::new()
    } else {
        format!("{path}: ")
    }
}

fn list(names: &[&str]) -> String {
    let quoted: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
    match quoted.as_slice() {
        [] => "none".into(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

/// Names that mean a field under another name, where spelling is no guide.
const SYNONYMS: [(&str, &str); 2] = [("colour_space", "output"), ("color_space", "output")];

/// "; did you mean `x`?" for the known name closest to `found`, if one is close.
fn suggestion(found: &str, expected: &[&str]) -> String {
    let wanted = found.to_lowercase();
    let synonym = SYNONYMS
        .iter()
        .find(|(alias, meant)| *alias == wanted && expected.contains(meant))
        .map(|(_, meant)| *meant);
    // Close: a third of the letters wrong at most, or a shortening (`rotate` for `rotation`).
    let letters = wanted.chars().count();
    let stem: String = wanted.chars().take(letters.saturating_sub(1)).collect();
    let close = expected
        .iter()
        .map(|name| (edit_distance(&wanted, &name.to_lowercase()), *name))
        .filter(|(d, name)| {
            *d <= (letters / 3).max(1) || (letters >= 4 && name.to_lowercase().starts_with(&stem))
        })
        .min_by_key(|(d, _)| *d)
        .map(|(_, name)| name);
    match synonym.or(close) {
        Some(name) => format!("; did you mean `{name}`?"),
        None => String::new(),
    }
}

/// Levenshtein distance: insertions, deletions and substitutions of characters.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let above = row[j + 1];
            row[j + 1] = (above + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != cb));
            diagonal = above;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distances() {
        assert_eq!(edit_distance("shinines", "shininess"), 1);
        assert_eq!(edit_distance("light", "lights"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
    }

    #[test]
    fn suggestions_only_when_close() {
        let fields = ["name", "ambient", "shininess", "emission"];
        assert_eq!(
            suggestion("shinines", &fields),
            "; did you mean `shininess`?"
        );
        assert_eq!(suggestion("Ambiant", &fields), "; did you mean `ambient`?");
        assert_eq!(suggestion("roughness", &fields), "");
        assert_eq!(suggestion("shine", &fields), "; did you mean `shininess`?");
        assert_eq!(suggestion("é", &fields), "");
        assert_eq!(
            suggestion("colour_space", &["model", "output"]),
            "; did you mean `output`?"
        );
    }

    #[test]
    fn mesh_fields_come_from_serde() {
        assert_eq!(mesh_fields("sphere"), Some(&["segments", "rings"][..]));
        assert_eq!(mesh_fields("obj"), Some(&["path", "smooth"][..]));
        assert_eq!(mesh_fields("blob"), None);
    }

    #[test]
    fn names_are_listed_readably() {
        assert_eq!(list(&["a"]), "`a`");
        assert_eq!(list(&["a", "b", "c"]), "`a`, `b` or `c`");
    }
}
