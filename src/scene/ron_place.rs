//! Where in a RON document a byte offset lies, as a field path (`objects[2].material`): ron's
//! errors give a line and column and, for an unknown field, only the struct's type name.
//!
//! A light scan of the brackets, field names and commas before the offset; strings, characters
//! and comments are skipped so that what they hold is not taken for structure.

/// One open bracket.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Frame {
    pub bracket: u8,
    /// The identifier right before a `(`: an enum variant, `Some` or a struct's name.
    pub before: Option<String>,
    /// The field whose value is being read (after `name:`), in a struct.
    pub field: Option<String>,
    /// Whether `name:` was seen in it.
    pub is_struct: bool,
    /// Commas so far: the element's index in a list or tuple.
    pub index: usize,
    /// Byte offset just after the bracket.
    pub open: usize,
}

/// The brackets open at `offset`, outermost first.
pub(super) fn frames_at(text: &str, offset: usize) -> Vec<Frame> {
    let bytes = text.as_bytes();
    let end = offset.min(bytes.len());
    let mut frames: Vec<Frame> = Vec::new();
    let mut last_ident: Option<String> = None;
    let mut i = 0;
    while i < end {
        let c = bytes[i];
        let next = bytes.get(i + 1).copied();
        match c {
            b'/' if next == Some(b'/') => {
                while i < end && bytes[i] != b'\n' {
                    i += 1;
                }
                continue;
            }
            b'/' if next == Some(b'*') => {
                i = skip_block_comment(bytes, i);
                continue;
            }
            b'"' => {
                i = skip_string(bytes, i + 1);
                last_ident = None;
                continue;
            }
            b'r' if matches!(next, Some(b'"' | b'#')) && raw_string_start(bytes, i) => {
                i = skip_raw_string(bytes, i + 1);
                last_ident = None;
                continue;
            }
            b'\'' => {
                i = skip_char(bytes, i + 1);
                last_ident = None;
                continue;
            }
            b'(' | b'[' | b'{' => {
                frames.push(Frame {
                    bracket: c,
                    before: if c == b'(' { last_ident.take() } else { None },
                    field: None,
                    is_struct: false,
                    index: 0,
                    open: i + 1,
                });
                last_ident = None;
            }
            b')' | b']' | b'}' => {
                frames.pop();
                last_ident = None;
            }
            b',' => {
                if let Some(top) = frames.last_mut() {
                    top.index += 1;
                    top.field = None;
                }
                last_ident = None;
            }
            b':' => {
                if let (Some(name), Some(top)) = (last_ident.take(), frames.last_mut()) {
                    top.field = Some(name);
                    top.is_struct = true;
                }
            }
            c if c.is_ascii_alphabetic() || c == b'_' => {
                let start = i;
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                // `r#name`: a raw identifier.
                let name = text[start..i].to_owned();
                if name == "r" && bytes.get(i) == Some(&b'#') {
                    i += 1;
                    continue;
                }
                last_ident = Some(name);
                continue;
            }
            c if c.is_ascii_whitespace() => {}
            _ => last_ident = None,
        }
        i += 1;
    }
    frames
}

/// The field path the frames describe: `objects[2].material`; lists add `[i]`, structs their
/// field, tuples and variants nothing.
pub(super) fn path_of(frames: &[Frame]) -> String {
    let mut path = String::new();
    for frame in frames {
        match frame.bracket {
            b'[' => path.push_str(&format!("[{}]", frame.index)),
            _ => {
                if let Some(field) = &frame.field {
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(field);
                }
            }
        }
    }
    path
}

/// The top-level items between `open` and its closing bracket, trimmed.
pub(super) fn items_from(text: &str, open: usize) -> Vec<String> {
    let bytes = text.as_bytes();
    let (mut depth, mut start, mut i) = (0usize, open, open);
    let mut items = Vec::new();
    while i < bytes.len() {
        match bytes[i] {
            b'"' => {
                i = skip_string(bytes, i + 1);
                continue;
            }
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' if depth == 0 => {
                items.push(text[start..i].trim().to_owned());
                break;
            }
            b')' | b']' | b'}' => depth -= 1,
            b',' if depth == 0 => {
                items.push(text[start..i].trim().to_owned());
                start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    items.retain(|item| !item.is_empty());
    items
}

/// The byte offset of ron's 1-based line and column (counted in characters).
pub(super) fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let line_start = if line <= 1 {
        0
    } else {
        text.match_indices('\n')
            .nth(line - 2)
            .map_or(text.len(), |(at, _)| at + 1)
    };
    text[line_start..]
        .char_indices()
        .nth(column.saturating_sub(1))
        .map_or(text.len(), |(at, _)| line_start + at)
}

fn skip_string(bytes: &[u8], mut i: usize) -> usize {
    while i < bytes.len() {
        match bytes[i] {
            b'\\' => i += 2,
            b'"' => return i + 1,
            _ => i += 1,
        }
    }
    bytes.len()
}

fn raw_string_start(bytes: &[u8], i: usize) -> bool {
    // `r"…"` or `r#…#"…"#…#`, not an identifier that starts with r.
    let prev_is_ident = i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
    let mut j = i + 1;
    while bytes.get(j) == Some(&b'#') {
        j += 1;
    }
    !prev_is_ident && bytes.get(j) == Some(&b'"')
}

fn skip_raw_string(bytes: &[u8], mut i: usize) -> usize {
    let mut hashes = 0;
    while bytes.get(i) == Some(&b'#') {
        hashes += 1;
        i += 1;
    }
    i += 1;
    while i < bytes.len() {
        if bytes[i] == b'"'
            && bytes[i + 1..]
                .iter()
                .take(hashes)
                .filter(|&&b| b == b'#')
                .count()
                == hashes
        {
            return i + 1 + hashes;
        }
        i += 1;
    }
    bytes.len()
}

fn skip_char(bytes: &[u8], mut i: usize) -> usize {
    if bytes.get(i) == Some(&b'\\') {
        i += 2;
    }
    while i < bytes.len() && bytes[i] != b'\'' {
        i += 1;
    }
    (i + 1).min(bytes.len())
}

fn skip_block_comment(bytes: &[u8], mut i: usize) -> usize {
    // RON's block comments nest.
    let mut depth = 0;
    while i + 1 < bytes.len() {
        if bytes[i] == b'/' && bytes[i + 1] == b'*' {
            depth += 1;
            i += 2;
        } else if bytes[i] == b'*' && bytes[i + 1] == b'/' {
            depth -= 1;
            i += 2;
            if depth == 0 {
                return i;
            }
        } else {
            i += 1;
        }
    }
    bytes.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path_before(text: &str, marker: &str) -> String {
        let at = text.find(marker).expect("marker");
        path_of(&frames_at(text, at))
    }

    #[test]
    fn paths_name_lists_and_fields() {
        let text = "(version: 3, objects: [(), (name: \"a, (b\"), (material: (ambient: (1, 2, 3), \
                    shinines: 2.0))])";
        assert_eq!(path_before(text, "shinines"), "objects[2].material");
        assert_eq!(path_before(text, "ambient"), "objects[2].material");
        assert_eq!(path_before(text, "2, 3"), "objects[2].material.ambient");
        assert_eq!(path_before(text, "version"), "");
    }

    #[test]
    fn comments_strings_and_variants_are_not_structure() {
        let text = "( // a (comment, [\n /* nested /* ( */ , */ objects: [(mesh: sphere(32, 16))], \
                    settings: (model: r#\"a]\"#, output: aces))";
        let at = text.find("32").expect("32");
        let frames = frames_at(text, at);
        assert_eq!(path_of(&frames), "objects[0].mesh");
        let top = frames.last().expect("a frame");
        assert_eq!(top.before.as_deref(), Some("sphere"));
        assert_eq!(items_from(text, top.open), ["32", "16"]);
        assert_eq!(path_before(text, "aces"), "settings.output");
    }

    #[test]
    fn offsets_count_characters_on_their_line() {
        let text = "ab\n« c»\nd";
        assert_eq!(&text[offset_of(text, 2, 3)..], "c»\nd");
        assert_eq!(offset_of(text, 1, 1), 0);
        assert_eq!(offset_of(text, 9, 9), text.len());
    }
}
