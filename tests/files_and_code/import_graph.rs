//! The crate's file-level import graph, read from the source tree, for the architecture tests:
//! file A has an arrow to file B when A names B's module (or an item in it) by a path. No
//! compiler: the paths are read from the text, which is enough for this crate's style.
//!
//! Read: `use` trees that start with `crate::`, `super::`, `self::` or (a private `use`) one of
//! the module's own parts, braces, `self`, `as` and globs included; and paths written in the
//! code that start with `crate::`, `super::`, `self::` or a name a `use` bound. A path is an
//! arrow to the file of its longest prefix that is a module (`mod.rs` for a folder, a `#[path]`
//! file for the module it is declared as), so naming an item counts as naming its module.
//!
//! Not arrows: comments, strings, `mod NAME;` lines, test code (`#[cfg(test)] mod … { … }`),
//! a `pub use` and the names it binds (a folder's `mod.rs` handing its parts' names on: its
//! face), and a path the code writes relative to the module (`part::Item`, how a `mod.rs`
//! names its own parts' types). So a part that takes a shared item from its folder's `mod.rs`
//! (`use super::…`) is no circle with the folder's face, while two parts that import each
//! other are, and so is a `mod.rs` whose own private `use part::…` closes a loop.
//!
//! A name a face hands on is followed to where it is defined: `use crate::render::frame::Feature`
//! is an arrow to `frame/feature.rs` (whose item it is), not to `frame/mod.rs`, so a loop
//! through a re-export is a circle too.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Files and the files each one imports, for the files under `dir` (relative to the
/// repository, e.g. `"src/app"`); paths are relative to the repository. Every file under
/// `dir` is a key; arrows to files outside it, and to itself, are left out.
pub fn import_graph(dir: &str) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
    let modules = modules();
    let handed_on = reexports(&modules);
    let mut graph = BTreeMap::new();
    for (module, file) in &modules {
        if !file.starts_with(dir) {
            continue;
        }
        let text = std::fs::read_to_string(Path::new(ROOT).join(file))
            .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let arrows: BTreeSet<PathBuf> = named_paths(&tokens(&code_only(&text)), module, &modules)
            .into_iter()
            .map(|path| defined_at(path, &handed_on, &modules))
            .filter_map(|path| file_of(&modules, &path))
            .filter(|target| target.starts_with(dir) && *target != file)
            .cloned()
            .collect();
        graph.insert(file.clone(), arrows);
    }
    assert!(!graph.is_empty(), "no Rust files under {dir}");
    graph
}

/// The circles of `graph`: each set of two or more files that import each other, directly or
/// through the others (its strongly connected components), sorted.
pub fn circles(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
    // Tarjan's algorithm; the graphs are small, so the recursion is shallow.
    struct Walk<'g> {
        graph: &'g BTreeMap<PathBuf, BTreeSet<PathBuf>>,
        index: BTreeMap<&'g PathBuf, (usize, usize)>,
        stack: Vec<&'g PathBuf>,
        found: Vec<Vec<PathBuf>>,
    }
    impl<'g> Walk<'g> {
        fn visit(&mut self, node: &'g PathBuf) -> usize {
            let first = self.index.len();
            self.index.insert(node, (first, first));
            self.stack.push(node);
            let mut low = first;
            for next in self.graph.get(node).into_iter().flatten() {
                match self.index.get(next) {
                    None => low = low.min(self.visit(next)),
                    Some(&(seen, _)) if self.stack.contains(&next) => low = low.min(seen),
                    Some(_) => {}
                }
            }
            self.index.insert(node, (first, low));
            if low == first {
                let at = self.stack.iter().position(|n| *n == node).unwrap_or(0);
                let component: Vec<PathBuf> = self.stack.drain(at..).cloned().collect();
                if component.len() > 1 {
                    let mut component = component;
                    component.sort();
                    self.found.push(component);
                }
            }
            low
        }
    }
    let mut walk = Walk {
        graph,
        index: BTreeMap::new(),
        stack: Vec::new(),
        found: Vec::new(),
    };
    for node in graph.keys() {
        if !walk.index.contains_key(node) {
            walk.visit(node);
        }
    }
    walk.found.sort();
    walk.found
}

/// Each circle with the arrows that tie it, one line each, for an assertion's message.
pub fn describe(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>, circles: &[Vec<PathBuf>]) -> String {
    let mut lines = Vec::new();
    for circle in circles {
        lines.push(format!("circle of {} files:", circle.len()));
        for from in circle {
            for to in graph[from].iter().filter(|to| circle.contains(to)) {
                lines.push(format!("  {} -> {}", from.display(), to.display()));
            }
        }
    }
    lines.join("\n")
}

/// Every module of the crate and its file: `src/app/mod.rs` is `app`, `src/lib.rs` the root,
/// and a file a `#[path]` attribute names is the module declared with it.
fn modules() -> BTreeMap<Vec<String>, PathBuf> {
    let mut modules = BTreeMap::new();
    for file in rust_files(&Path::new(ROOT).join("src")) {
        let relative = file.strip_prefix(ROOT).unwrap_or(&file).to_path_buf();
        let mut module: Vec<String> = relative
            .strip_prefix("src")
            .unwrap_or(&relative)
            .with_extension("")
            .iter()
            .map(|s| s.to_string_lossy().into_owned())
            .collect();
        if matches!(
            module.last().map(String::as_str),
            Some("mod" | "lib" | "main")
        ) {
            module.pop();
        }
        modules.insert(module, relative);
    }
    // `#[path = "x_tests.rs"] mod tests;` makes x_tests.rs the module `…::x::tests`.
    let declared: Vec<(Vec<String>, PathBuf)> = modules
        .iter()
        .flat_map(|(module, file)| path_attributes(module, file))
        .collect();
    for (module, file) in declared {
        modules.retain(|_, f| *f != file);
        modules.insert(module, file);
    }
    modules
}

fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).expect("a readable folder") {
        let path = entry.expect("a folder entry").path();
        if path.is_dir() {
            found.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
    found
}

/// The modules `file` (module `module`) declares with `#[path = "…"] mod NAME;`, and their files.
fn path_attributes(module: &[String], file: &Path) -> Vec<(Vec<String>, PathBuf)> {
    let text = std::fs::read_to_string(Path::new(ROOT).join(file)).unwrap_or_default();
    let mut found = Vec::new();
    let mut lines = text.lines().map(str::trim);
    while let Some(line) = lines.next() {
        let Some(target) = line
            .strip_prefix("#[path = \"")
            .and_then(|rest| rest.strip_suffix("\"]"))
        else {
            continue;
        };
        let name = lines.next().and_then(|next| {
            let next = next.strip_prefix("pub ").unwrap_or(next);
            next.strip_prefix("mod ")?
                .strip_suffix(';')
                .map(str::to_owned)
        });
        if let (Some(name), Some(folder)) = (name, file.parent()) {
            let mut declared = module.to_vec();
            declared.push(name);
            found.push((declared, folder.join(target)));
        }
    }
    found
}

/// Every name a module hands on with `pub use` (or `pub(crate) use`): `[module…, name]` and
/// the absolute path it stands for. Globs are left out.
fn reexports(modules: &BTreeMap<Vec<String>, PathBuf>) -> BTreeMap<Vec<String>, Vec<String>> {
    let mut handed_on = BTreeMap::new();
    for (module, file) in modules {
        let Ok(text) = std::fs::read_to_string(Path::new(ROOT).join(file)) else {
            continue;
        };
        let tokens = tokens(&code_only(&text));
        let mut i = 0;
        while i < tokens.len() {
            let public = i > 0 && (tokens[i - 1] == "pub" || tokens[i - 1] == ")");
            if tokens[i] != "use" || !public {
                i += 1;
                continue;
            }
            let mut trees = Vec::new();
            i = use_tree(&tokens, i + 1, Vec::new(), &mut trees);
            for (path, alias) in trees {
                let Some(alias) = alias else { continue };
                // `pub use part::Item` names the module's own part; `crate::`, `super::` as
                // anywhere.
                let target = absolute(&path, module, &BTreeMap::new()).unwrap_or_else(|| {
                    let mut child = module.clone();
                    child.extend(path.iter().cloned());
                    child
                });
                let mut name = module.clone();
                name.push(alias);
                if name != target {
                    handed_on.insert(name, target);
                }
            }
        }
    }
    handed_on
}

/// `path` with every handed-on name replaced by where it is defined (a few hops at most).
fn defined_at(
    mut path: Vec<String>,
    handed_on: &BTreeMap<Vec<String>, Vec<String>>,
    modules: &BTreeMap<Vec<String>, PathBuf>,
) -> Vec<String> {
    for _ in 0..8 {
        // The module the path is in, then the name after it.
        let Some(n) = (1..path.len())
            .rev()
            .find(|&n| modules.contains_key(&path[..n]))
        else {
            break;
        };
        let Some(target) = handed_on.get(&path[..=n]) else {
            break;
        };
        let mut followed = target.clone();
        followed.extend(path[n + 1..].iter().cloned());
        path = followed;
    }
    path
}

/// The file of the longest prefix of `path` that is a module.
fn file_of<'m>(
    modules: &'m BTreeMap<Vec<String>, PathBuf>,
    path: &[String],
) -> Option<&'m PathBuf> {
    (1..=path.len()).rev().find_map(|n| modules.get(&path[..n]))
}

/// `text` with comments, string literals and character literals blanked (their characters
/// become spaces), so that what is left is code: paths and braces.
fn code_only(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let blank = |out: &mut String, from: &[char]| {
        out.extend(from.iter().map(|c| if *c == '\n' { '\n' } else { ' ' }));
    };
    while i < chars.len() {
        let rest = &chars[i..];
        let end = if rest.starts_with(&['/', '/']) {
            rest.iter().position(|c| *c == '\n').unwrap_or(rest.len())
        } else if rest.starts_with(&['/', '*']) {
            block_comment_len(rest)
        } else if let Some(len) = string_len(rest, i > 0 && is_ident(chars[i - 1])) {
            len
        } else if rest[0] == '\'' {
            char_literal_len(rest)
        } else {
            out.push(rest[0]);
            i += 1;
            continue;
        };
        blank(&mut out, &rest[..end]);
        i += end.max(1);
    }
    out
}

fn block_comment_len(rest: &[char]) -> usize {
    let (mut depth, mut i) = (0, 0);
    while i < rest.len() {
        if rest[i..].starts_with(&['/', '*']) {
            depth += 1;
            i += 2;
        } else if rest[i..].starts_with(&['*', '/']) {
            depth -= 1;
            i += 2;
            if depth == 0 {
                return i;
            }
        } else {
            i += 1;
        }
    }
    rest.len()
}

/// The length of the string literal at the start of `rest` (`"…"`, `b"…"`, `r#"…"#`), if one
/// starts there; `after_ident`: the character before is part of a name (`br` in `abr"` is not
/// a prefix).
fn string_len(rest: &[char], after_ident: bool) -> Option<usize> {
    let mut i = 0;
    if !after_ident && rest.first() == Some(&'b') {
        i += 1;
    }
    let raw = !after_ident && rest.get(i) == Some(&'r');
    if raw {
        i += 1;
        let hashes = rest[i..].iter().take_while(|c| **c == '#').count();
        i += hashes;
        if rest.get(i) != Some(&'"') {
            return None;
        }
        let close: Vec<char> = std::iter::once('"')
            .chain(std::iter::repeat_n('#', hashes))
            .collect();
        let body = i + 1;
        let end = (body..rest.len())
            .find(|&j| rest[j..].starts_with(&close))
            .map_or(rest.len(), |j| j + close.len());
        return Some(end);
    }
    if rest.get(i) != Some(&'"') || (i == 0 && after_ident) {
        return None;
    }
    let mut j = i + 1;
    while j < rest.len() {
        match rest[j] {
            '\\' => j += 2,
            '"' => return Some(j + 1),
            _ => j += 1,
        }
    }
    Some(rest.len())
}

/// A character literal's length (`'a'`, `'\n'`, `'\u{1F600}'`), or 1 for a lifetime's quote.
fn char_literal_len(rest: &[char]) -> usize {
    if rest.get(1) == Some(&'\\') {
        // The escaped character (maybe a quote) is at 2; the closing quote after it.
        return (3..rest.len())
            .find(|&j| rest[j] == '\'')
            .map_or(rest.len(), |j| j + 1);
    }
    if rest.get(2) == Some(&'\'') { 3 } else { 1 }
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Code as tokens: names, `::`, and single punctuation characters.
fn tokens(code: &str) -> Vec<String> {
    let chars: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if is_ident(c) {
            let start = i;
            while i < chars.len() && is_ident(chars[i]) {
                i += 1;
            }
            out.push(chars[start..i].iter().collect());
        } else if chars[i..].starts_with(&[':', ':']) {
            out.push("::".to_owned());
            i += 2;
        } else {
            if !c.is_whitespace() {
                out.push(c.to_string());
            }
            i += 1;
        }
    }
    out
}

/// Every module path the code of a file of module `module` names, made absolute.
fn named_paths(
    tokens: &[String],
    module: &[String],
    modules: &BTreeMap<Vec<String>, PathBuf>,
) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    // Names a `use` bound, with the paths they stand for.
    let mut aliases: BTreeMap<String, Vec<String>> = BTreeMap::new();
    // Inline modules open around the current token, with the brace depth each opened at.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0;
    let mut i = 0;
    while i < tokens.len() {
        let here = || -> Vec<String> {
            let names = inline.iter().map(|(name, _)| name.clone());
            module.iter().cloned().chain(names).collect()
        };
        match tokens[i].as_str() {
            "{" => depth += 1,
            "}" => {
                depth -= 1;
                if inline.last().is_some_and(|(_, at)| *at == depth) {
                    inline.pop();
                }
            }
            // Test code is not part of the file's structure: `#[cfg(test)] mod … { … }` is
            // skipped whole.
            "#" if tokens[i..].starts_with(&CFG_TEST.map(str::to_owned)) => {
                let item = i + CFG_TEST.len();
                if tokens.get(item).is_some_and(|t| t == "mod")
                    && tokens.get(item + 2).is_some_and(|t| t == "{")
                {
                    i = matching_brace(tokens, item + 2) + 1;
                    continue;
                }
            }
            "mod" if tokens.get(i + 2).is_some_and(|t| t == "{") => {
                inline.push((tokens[i + 1].clone(), depth));
            }
            "use" => {
                let public = i > 0 && (tokens[i - 1] == "pub" || tokens[i - 1] == ")");
                let mut trees = Vec::new();
                i = use_tree(tokens, i + 1, Vec::new(), &mut trees);
                // `pub use` hands names on: the folder's face, no arrow.
                if public {
                    continue;
                }
                let here = here();
                for (path, alias) in trees {
                    let absolute = absolute(&path, &here, &aliases).or_else(|| {
                        // A private `use part::…`: the module's own code uses its part.
                        let mut child = here.clone();
                        child.extend(path.iter().cloned());
                        let part = child.get(..=here.len())?;
                        modules.contains_key(part).then_some(child)
                    });
                    if let Some(absolute) = absolute {
                        if let Some(alias) = alias {
                            aliases.insert(alias, absolute.clone());
                        }
                        found.push(absolute);
                    }
                }
                continue;
            }
            name if tokens.get(i + 1).is_some_and(|t| t == "::")
                && (i == 0 || tokens[i - 1] != "::") =>
            {
                let mut path = vec![name.to_owned()];
                let mut j = i + 1;
                while tokens.get(j).is_some_and(|t| t == "::")
                    && tokens.get(j + 1).is_some_and(|t| t.chars().all(is_ident))
                {
                    path.push(tokens[j + 1].clone());
                    j += 2;
                }
                if let Some(absolute) = absolute(&path, &here(), &aliases) {
                    found.push(absolute);
                }
                i = j;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    found
}

/// `#[cfg(test)]` as tokens.
const CFG_TEST: [&str; 7] = ["#", "[", "cfg", "(", "test", ")", "]"];

/// The index of the `}` that closes the `{` at `open`.
fn matching_brace(tokens: &[String], open: usize) -> usize {
    let mut depth = 0;
    for (i, token) in tokens.iter().enumerate().skip(open) {
        match token.as_str() {
            "{" => depth += 1,
            "}" => {
                depth -= 1;
                if depth == 0 {
                    return i;
                }
            }
            _ => {}
        }
    }
    tokens.len()
}

/// Reads a use tree from `tokens[i]` on, below `prefix`; pushes each leaf's path and the name
/// it binds (`None` for a glob). Returns the index after the tree (after `;` at the top).
fn use_tree(
    tokens: &[String],
    mut i: usize,
    mut prefix: Vec<String>,
    out: &mut Vec<(Vec<String>, Option<String>)>,
) -> usize {
    loop {
        match tokens.get(i).map(String::as_str) {
            Some("::") => i += 1,
            Some("{") => {
                i += 1;
                while tokens.get(i).is_some_and(|t| t != "}") {
                    i = use_tree(tokens, i, prefix.clone(), out);
                    if tokens.get(i).is_some_and(|t| t == ",") {
                        i += 1;
                    }
                }
                i += 1;
                break;
            }
            Some("*") => {
                out.push((prefix.clone(), None));
                i += 1;
                break;
            }
            // `{self, …}`: the module itself, bound to its own name.
            Some("self") if !prefix.is_empty() => {
                out.push((prefix.clone(), prefix.last().cloned()));
                i += 1;
                break;
            }
            Some(name) if name.chars().all(is_ident) && name != "as" => {
                prefix.push(name.to_owned());
                i += 1;
                if tokens.get(i).is_some_and(|t| t == "::") {
                    continue;
                }
                let alias = if tokens.get(i).is_some_and(|t| t == "as") {
                    i += 2;
                    tokens.get(i - 1).cloned()
                } else {
                    prefix.last().cloned()
                };
                out.push((prefix.clone(), alias));
                break;
            }
            _ => break,
        }
    }
    if tokens.get(i).is_some_and(|t| t == ";") {
        i += 1;
    }
    i
}

/// `path` made absolute from module `here`: `crate::`, `super::` (any number), `self::`, or a
/// name a `use` bound. `None` for anything else (another crate, a local item, a path relative
/// to the module).
fn absolute(
    path: &[String],
    here: &[String],
    aliases: &BTreeMap<String, Vec<String>>,
) -> Option<Vec<String>> {
    let first = path.first()?;
    let (mut base, rest): (Vec<String>, &[String]) = match first.as_str() {
        "crate" => (Vec::new(), &path[1..]),
        "self" => (here.to_vec(), &path[1..]),
        "super" => {
            let ups = path.iter().take_while(|s| *s == "super").count();
            let keep = here.len().checked_sub(ups)?;
            (here[..keep].to_vec(), &path[ups..])
        }
        name => (aliases.get(name)?.clone(), &path[1..]),
    };
    base.extend(rest.iter().cloned());
    (!base.is_empty()).then_some(base)
}
