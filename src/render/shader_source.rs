//! Where the WGSL comes from: the strings embedded in the binary (the default, and always in
//! release builds unless `--shader-dir` is given), or a directory read at run time for live
//! editing. Also the checks a module passes before it reaches wgpu: naga parses and validates
//! it, and an error names the file, line and column it is in (a module is the generated
//! prelude and the pass's parts, [`shaders::pass_parts`], each followed by a newline).

use std::path::{Path, PathBuf};

use super::draw_constants::DrawPart;
use super::pipelines::PassKind;
use super::shaders::{self, ComposedModule};
pub use super::shaders::{COMMON_FILE, PRELUDE_NAME};
use crate::shading::ShadingModel;

/// The shader files the renderer compiles, embedded or read from a directory.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum ShaderSet {
    /// The sources compiled into the binary.
    #[default]
    Embedded,
    /// `DIR/common.wgsl`, `DIR/lobes/phong.wgsl`, …, read when asked for.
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

    /// A file's text, by its path under `shaders/` (`lobes/phong.wgsl`).
    pub fn read(&self, file: &str) -> Result<String, String> {
        match self {
            ShaderSet::Embedded => shaders::embedded(file)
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
    /// (`shaders/lobes/phong.wgsl`), else as it is.
    pub fn display_name(&self, file: &str) -> String {
        match self {
            ShaderSet::Embedded => format!("shaders/{file}"),
            ShaderSet::Dir(dir) => display_path(&dir.join(file)),
        }
    }

    /// The live modules' files whose text here differs from the embedded one: what a renderer
    /// built from the embedded sources must rebuild to match this set.
    pub fn files_differing_from_embedded(&self) -> Vec<String> {
        let live: Vec<&str> = all_passes()
            .into_iter()
            .flat_map(shaders::pass_parts)
            .collect();
        shaders::embedded_files()
            .into_iter()
            .filter(|f| live.contains(f))
            .filter(|f| self.read(f).ok().as_deref() != shaders::embedded(f))
            .map(str::to_owned)
            .collect()
    }

    /// The checked body of `kind`'s module (prelude and files; checked with the generic draw
    /// part appended, as it is compiled).
    pub fn module(&self, kind: PassKind) -> Result<String, String> {
        let mut texts = Vec::new();
        for file in shaders::pass_parts(kind) {
            texts.push((self.display_name(file), self.read(file)?));
        }
        let composed = ComposedModule::with_prelude(
            texts
                .iter()
                .map(|(name, text)| (name.clone(), text.as_str())),
        );
        let entry_file = shaders::pass_parts(kind)
            .last()
            .copied()
            .unwrap_or(COMMON_FILE);
        let body = composed.source.clone();
        let generic = composed.with_draw_part(kind, DrawPart::Generic);
        validate(&generic, &self.display_name(entry_file))?;
        Ok(body)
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

/// Every pass whose module can be rebuilt live (the wireframe overlay and the compositor are
/// built once, from the embedded sources).
pub fn all_passes() -> Vec<PassKind> {
    let mut kinds: Vec<PassKind> = ShadingModel::ALL.into_iter().map(PassKind::Lit).collect();
    kinds.push(PassKind::Unlit);
    kinds
}

/// How reports name a pass: the model's name, or `unlit`.
pub fn pass_name(kind: PassKind) -> &'static str {
    match kind {
        PassKind::Lit(model) => model.name(),
        PassKind::Unlit => "unlit",
        PassKind::Wireframe => "wireframe",
    }
}

/// The live passes whose module a change to `file` affects: every one that has it among its
/// parts (all of them for `common.wgsl`, the models with that lobe for `lobes/phong.wgsl`),
/// none for a file no live pass uses (`composite.wgsl`, `wireframe.wgsl`).
pub fn passes_using(file: &str) -> Vec<PassKind> {
    all_passes()
        .into_iter()
        .filter(|&k| shaders::pass_parts(k).contains(&file))
        .collect()
}

/// Parses and validates a composed module with naga, as wgpu would; an error names the part,
/// line and column (`shaders/lobes/phong.wgsl:5:5: expected ';', found 'let'`). `entry_file`
/// is the part that should hold the entry points, for the message when one is missing.
pub fn validate(composed: &ComposedModule, entry_file: &str) -> Result<(), String> {
    let at = |offset: usize, message: &str| {
        let (file, line, column) = composed.locate(offset);
        format!("{file}:{line}:{column}: {message}")
    };
    let module = naga::front::wgsl::parse_str(&composed.source).map_err(|e| {
        let offset = e.labels().next().map_or(0, |(span, _)| span_start(span));
        at(offset, e.message())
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
        at(offset, &message)
    })?;
    for entry in ["vs_main", "fs_main"] {
        if !module.entry_points.iter().any(|e| e.name == entry) {
            return Err(format!("{entry_file}: no entry point `{entry}`"));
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

    fn composed(common: &str, own: &str) -> ComposedModule {
        ComposedModule::new([
            ("shaders/common.wgsl".to_owned(), common),
            ("shaders/x.wgsl".to_owned(), own),
        ])
    }

    #[test]
    fn a_syntax_error_names_the_own_file_line_and_column() {
        let common = "const A: f32 = 1.0;\nconst B: f32 = 2.0;\n";
        let own = "fn f() -> f32 {\n    return A\n    let x = 1;\n}\n";
        let err = validate(&composed(common, own), "x.wgsl").expect_err("missing semicolon");
        assert!(err.starts_with("shaders/x.wgsl:3:5: "), "{err}");
    }

    #[test]
    fn an_error_in_common_names_common() {
        let err = validate(&composed("const A: f32 = ;\n", ""), "x").expect_err("bad");
        assert!(err.starts_with("shaders/common.wgsl:1:"), "{err}");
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
            passes_using("lobes/phong.wgsl"),
            vec![
                PassKind::Lit(ShadingModel::Phong),
                PassKind::Lit(ShadingModel::Gouraud),
                PassKind::Lit(ShadingModel::Flat)
            ]
        );
        assert_eq!(
            passes_using("evaluation/per_vertex.wgsl"),
            vec![
                PassKind::Lit(ShadingModel::Gouraud),
                PassKind::Lit(ShadingModel::GouraudBlinn)
            ]
        );
        assert!(passes_using("composite.wgsl").is_empty());
        assert!(
            ShaderSet::Embedded
                .files_differing_from_embedded()
                .is_empty()
        );
    }
}
