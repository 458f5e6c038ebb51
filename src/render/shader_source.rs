//! Where the WGSL comes from: the strings embedded in the binary (the default, and always in
//! release builds unless `--shader-dir` is given), or a directory read at run time for live
//! editing. Also the checks a module passes before it reaches wgpu: naga parses and validates
//! it, and an error names the file, line and column it is in (a module is `common.wgsl`, a
//! newline, then the pass's own file, so a line past common's belongs to the pass's file).

use std::path::{Path, PathBuf};

use super::pipelines::PassKind;
use super::shaders;
use crate::shading::ShadingModel;

pub const COMMON_FILE: &str = "common.wgsl";
pub const UNLIT_FILE: &str = "unlit.wgsl";

/// The shader files the renderer compiles, embedded or read from a directory.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum ShaderSet {
    /// The sources compiled into the binary.
    #[default]
    Embedded,
    /// `DIR/common.wgsl`, `DIR/phong.wgsl`, …, read when asked for.
    Dir(PathBuf),
}

impl ShaderSet {
    /// The repository's `shaders/` when this is a debug build run where it was built (the
    /// directory still exists), else the embedded sources. `--shader-dir` overrides both.
    pub fn for_run(shader_dir: Option<PathBuf>) -> Self {
        if let Some(dir) = shader_dir {
            return ShaderSet::Dir(dir);
        }
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
        if cfg!(debug_assertions) && repo.join(COMMON_FILE).is_file() {
            ShaderSet::Dir(repo)
        } else {
            ShaderSet::Embedded
        }
    }

    pub fn dir(&self) -> Option<&Path> {
        match self {
            ShaderSet::Embedded => None,
            ShaderSet::Dir(dir) => Some(dir),
        }
    }

    /// A file's text: `common.wgsl` or a pass's own file.
    pub fn read(&self, file: &str) -> Result<String, String> {
        match self {
            ShaderSet::Embedded => embedded(file)
                .map(str::to_owned)
                .ok_or_else(|| format!("{file} is not one of the renderer's shaders")),
            ShaderSet::Dir(dir) => {
                let path = dir.join(file);
                std::fs::read_to_string(&path)
                    .map_err(|e| format!("{}: cannot read: {e}", display_path(&path)))
            }
        }
    }

    /// How an error names `file`: its path relative to the working directory where it can be
    /// (`shaders/phong.wgsl`), else as it is.
    pub fn display_name(&self, file: &str) -> String {
        match self {
            ShaderSet::Embedded => format!("shaders/{file}"),
            ShaderSet::Dir(dir) => display_path(&dir.join(file)),
        }
    }

    /// The files of the live modules whose text here differs from the embedded one (just
    /// `common.wgsl` when that does, as it means every module): what a renderer built from
    /// the embedded sources must rebuild to match this set.
    pub fn files_differing_from_embedded(&self) -> Vec<String> {
        let differs = |file: &str| self.read(file).ok() != ShaderSet::Embedded.read(file).ok();
        if differs(COMMON_FILE) {
            return vec![COMMON_FILE.to_owned()];
        }
        all_passes()
            .into_iter()
            .map(pass_file)
            .filter(|f| differs(f))
            .map(str::to_owned)
            .collect()
    }

    /// The complete, checked source of `kind`'s module.
    pub fn module(&self, kind: PassKind) -> Result<String, String> {
        let common = self.read(COMMON_FILE)?;
        let file = pass_file(kind);
        let own = self.read(file)?;
        validate(
            &common,
            &own,
            &self.display_name(COMMON_FILE),
            &self.display_name(file),
        )?;
        Ok(shaders::compose_with(&common, &own))
    }
}

fn display_path(path: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| path.strip_prefix(cwd).ok().map(Path::to_path_buf))
        .unwrap_or_else(|| path.to_path_buf())
        .display()
        .to_string()
}

fn embedded(file: &str) -> Option<&'static str> {
    match file {
        COMMON_FILE => Some(shaders::COMMON),
        UNLIT_FILE => Some(shaders::UNLIT),
        "composite.wgsl" => Some(shaders::COMPOSITE),
        "wireframe.wgsl" => Some(shaders::WIREFRAME),
        _ => ShadingModel::ALL
            .into_iter()
            .map(shaders::model_file)
            .find(|(name, _)| *name == file)
            .map(|(_, text)| text),
    }
}

/// Every pass whose module can be rebuilt live (the wireframe overlay and the compositor are
/// built once, from the embedded sources).
pub fn all_passes() -> Vec<PassKind> {
    let mut kinds: Vec<PassKind> = ShadingModel::ALL.into_iter().map(PassKind::Lit).collect();
    kinds.push(PassKind::Unlit);
    kinds
}

/// The pass's own file (its module also has `common.wgsl` in front).
pub fn pass_file(kind: PassKind) -> &'static str {
    match kind {
        PassKind::Lit(model) => shaders::model_file(model).0,
        PassKind::Unlit => UNLIT_FILE,
        // Built with its own pipeline settings at start-up; not reloaded live.
        PassKind::Wireframe => "wireframe.wgsl",
    }
}

/// The passes whose module a change to `file` affects: all of them for `common.wgsl`, none
/// for a file no live pass uses (`composite.wgsl`, `wireframe.wgsl`).
pub fn passes_using(file: &str) -> Vec<PassKind> {
    if file == COMMON_FILE {
        return all_passes();
    }
    all_passes()
        .into_iter()
        .filter(|&k| pass_file(k) == file)
        .collect()
}

/// Which file a line of a composed module (`common`, a newline, the pass's file) is in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SourceLine {
    Common(u32),
    Own(u32),
}

/// Maps a 1-based line of the composed module back to its file and line there.
pub fn map_line(common: &str, composed_line: u32) -> SourceLine {
    // `compose` puts a newline after common, so the pass's file starts on the line after
    // common's last newline plus one.
    let offset = common.matches('\n').count() as u32 + 1;
    if composed_line > offset {
        SourceLine::Own(composed_line - offset)
    } else {
        SourceLine::Common(composed_line)
    }
}

/// `file:line:column: message` for an error at byte `offset` of the composed source.
fn locate(
    composed: &str,
    common: &str,
    offset: usize,
    common_name: &str,
    own_name: &str,
    message: &str,
) -> String {
    let offset = offset.min(composed.len());
    let prefix = composed.get(..offset).unwrap_or(composed);
    let line = prefix.matches('\n').count() as u32 + 1;
    let line_start = prefix.rfind('\n').map_or(0, |p| p + 1);
    let column = prefix[line_start..].chars().count() + 1;
    match map_line(common, line) {
        SourceLine::Common(l) => format!("{common_name}:{l}:{column}: {message}"),
        SourceLine::Own(l) => format!("{own_name}:{l}:{column}: {message}"),
    }
}

/// Parses and validates `common` + `own` with naga, as wgpu would; an error names the file,
/// line and column (`shaders/phong.wgsl:12:5: expected ';', found 'let'`).
pub fn validate(common: &str, own: &str, common_name: &str, own_name: &str) -> Result<(), String> {
    let composed = shaders::compose_with(common, own);
    let module = naga::front::wgsl::parse_str(&composed).map_err(|e| {
        let offset = e.labels().next().map_or(0, |(span, _)| span_start(span));
        locate(
            &composed,
            common,
            offset,
            common_name,
            own_name,
            e.message(),
        )
    })?;
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::all(),
    )
    .validate(&module)
    .map_err(|e| {
        let mut message = e.as_inner().to_string();
        let mut source = std::error::Error::source(e.as_inner());
        while let Some(inner) = source {
            message.push_str(&format!(": {inner}"));
            source = inner.source();
        }
        let offset = e.spans().next().map_or(0, |(span, _)| span_start(*span));
        locate(&composed, common, offset, common_name, own_name, &message)
    })?;
    for entry in ["vs_main", "fs_main"] {
        if !module.entry_points.iter().any(|e| e.name == entry) {
            return Err(format!("{own_name}: no entry point `{entry}`"));
        }
    }
    Ok(())
}

fn span_start(span: naga::Span) -> usize {
    span.to_range().map_or(0, |r| r.start)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_past_common_belong_to_the_own_file() {
        let common = "a\nb\nc\n"; // composed: a, b, c, "", own line 1 …
        assert_eq!(map_line(common, 1), SourceLine::Common(1));
        assert_eq!(map_line(common, 3), SourceLine::Common(3));
        assert_eq!(map_line(common, 4), SourceLine::Common(4));
        assert_eq!(map_line(common, 5), SourceLine::Own(1));
        assert_eq!(map_line(common, 9), SourceLine::Own(5));
        // Without a trailing newline common's last line is followed directly by the own file.
        assert_eq!(map_line("a\nb", 2), SourceLine::Common(2));
        assert_eq!(map_line("a\nb", 3), SourceLine::Own(1));
    }

    #[test]
    fn a_syntax_error_names_the_own_file_line_and_column() {
        let common = "const A: f32 = 1.0;\nconst B: f32 = 2.0;\n";
        let own = "fn f() -> f32 {\n    return A\n    let x = 1;\n}\n";
        let err = validate(common, own, "shaders/common.wgsl", "shaders/x.wgsl")
            .expect_err("missing semicolon");
        assert!(err.starts_with("shaders/x.wgsl:3:5: "), "{err}");
    }

    #[test]
    fn an_error_in_common_names_common() {
        let err = validate("const A: f32 = ;\n", "", "c.wgsl", "x.wgsl").expect_err("bad");
        assert!(err.starts_with("c.wgsl:1:"), "{err}");
    }

    #[test]
    fn embedded_modules_validate() {
        for kind in all_passes() {
            ShaderSet::Embedded
                .module(kind)
                .expect("embedded shaders are valid");
        }
        assert_eq!(passes_using(COMMON_FILE).len(), all_passes().len());
        assert_eq!(
            passes_using("phong.wgsl"),
            vec![PassKind::Lit(ShadingModel::Phong)]
        );
        assert!(passes_using("composite.wgsl").is_empty());
    }
}
