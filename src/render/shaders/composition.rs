//! A module put together from named parts, which can say which part (and line and column) a
//! byte of it is in: how a naga error in a composed module names the file it is in.

/// A module put together from named parts.
#[derive(Clone, Debug)]
pub struct ComposedModule {
    pub source: String,
    /// Each part's display name and the byte offset where it starts in `source`.
    starts: Vec<(String, usize)>,
}

impl ComposedModule {
    /// The parts joined, each followed by a newline.
    pub fn new<'a>(parts: impl IntoIterator<Item = (String, &'a str)>) -> Self {
        let mut module = Self {
            source: String::new(),
            starts: Vec::new(),
        };
        for (name, text) in parts {
            module.push(name, text);
        }
        module
    }

    /// Appends one more part.
    pub fn push(&mut self, name: String, text: &str) {
        self.starts.push((name, self.source.len()));
        self.source.push_str(text);
        self.source.push('\n');
    }

    /// This module with one more part.
    pub fn with(mut self, name: String, text: &str) -> Self {
        self.push(name, text);
        self
    }

    /// `(part name, 1-based line, 1-based column)` of byte `offset`.
    pub fn locate(&self, offset: usize) -> (&str, u32, usize) {
        let offset = offset.min(self.source.len());
        let (name, start) = self
            .starts
            .iter()
            .rev()
            .find(|(_, start)| *start <= offset)
            .map_or(("", 0), |(name, start)| (name.as_str(), *start));
        let before = self.source.get(start..offset).unwrap_or("");
        let line = before.matches('\n').count() as u32 + 1;
        let line_start = before.rfind('\n').map_or(0, |p| p + 1);
        let column = before[line_start..].chars().count() + 1;
        (name, line, column)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_map_back_to_their_part() {
        let m = ComposedModule::new([("a".to_owned(), "x\ny"), ("b".to_owned(), "z\nw")]);
        // "x\ny\nz\nw\n": z is at byte 4, w at byte 6.
        assert_eq!(m.locate(0), ("a", 1, 1));
        assert_eq!(m.locate(2), ("a", 2, 1));
        assert_eq!(m.locate(4), ("b", 1, 1));
        assert_eq!(m.locate(6), ("b", 2, 1));
    }
}
