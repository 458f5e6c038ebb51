//! Where the WGSL comes from: the files embedded in the binary (the default, and always in
//! release builds unless `--shader-dir` is given), or a directory read at run time for live
//! editing; and composing a catalogue [`Module`] from them, checked by naga before it reaches
//! wgpu, so an error names the file, line and column it is in.

use std::path::{Path, PathBuf};

use super::catalogue::{self, COMMON, Module};
use super::composition::ComposedModule;
use super::prelude::{PRELUDE_NAME, prelude};
use super::{embedded, validate};
use crate::render::draw_constants::{DRAW_PART_NAME, DrawPart, draw_part};

/// The shader files the program compiles, embedded or read from a directory.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum ShaderSet {
    /// The sources compiled into the binary.
    #[default]
    Embedded,
    /// `DIR/common.wgsl`, `DIR/lobes/phong.wgsl`, …, read when asked for.
    Dir(PathBuf),
}

/// A module composed from a set's files.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShaderSource {
    pub module: Module,
    /// The prelude and the module's files: what a specialised pipeline appends its own draw
    /// part to.
    pub body: String,
    /// The body with the module's generic draw part, where it has one: what its pipelines
    /// compile.
    pub source: String,
}

impl ShaderSource {
    /// The body with `part` (of the module's scene pass) appended, for a specialised pipeline.
    pub fn with_draw_part(&self, part: DrawPart<'_>) -> String {
        match self.module.draw_part() {
            Some(kind) => join_draw_part(&self.body, &draw_part(kind, part)),
            None => self.body.clone(),
        }
    }
}

fn join_draw_part(body: &str, part: &str) -> String {
    let mut source = String::with_capacity(body.len() + part.len() + 1);
    source.push_str(body);
    source.push_str(part);
    source.push('\n');
    source
}

/// `module` composed from the embedded files, without naga's check (the embedded modules are
/// checked by `tests/files_and_code/shader_validation.rs`): what the renderer starts with.
pub fn embedded_source(module: Module) -> ShaderSource {
    let composed = compose_parts(&ShaderSet::Embedded, module, |f| {
        Ok(embedded::text(f).unwrap_or_default().to_owned())
    });
    // Reading embedded text cannot fail.
    composed.map_or_else(
        |_| ShaderSource {
            module,
            body: String::new(),
            source: String::new(),
        },
        |(_, source)| source,
    )
}

/// The prelude, `module`'s files (read by `read`) and its generic draw part, as one module
/// that knows where each part starts, and as the [`ShaderSource`] made of it.
fn compose_parts(
    set: &ShaderSet,
    module: Module,
    read: impl Fn(&str) -> Result<String, String>,
) -> Result<(ComposedModule, ShaderSource), String> {
    let mut texts = Vec::new();
    for file in module.parts() {
        texts.push((set.display_name(file), read(file)?));
    }
    let prelude = prelude();
    let mut composed = ComposedModule::new(
        std::iter::once((PRELUDE_NAME.to_owned(), prelude.as_str())).chain(
            texts
                .iter()
                .map(|(name, text)| (name.clone(), text.as_str())),
        ),
    );
    let body = composed.source.clone();
    if let Some(kind) = module.draw_part() {
        composed.push(
            DRAW_PART_NAME.to_owned(),
            &draw_part(kind, DrawPart::Generic),
        );
    }
    let source = ShaderSource {
        module,
        body,
        source: composed.source.clone(),
    };
    Ok((composed, source))
}

impl ShaderSet {
    /// The repository's `shaders/` when this is a debug build run where it was built (the
    /// directory still exists), else the embedded sources. `--shader-dir` overrides both.
    pub fn for_run(shader_dir: Option<PathBuf>) -> Self {
        if let Some(dir) = shader_dir {
            return ShaderSet::Dir(dir);
        }
        let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
        if cfg!(debug_assertions) && repo.join(COMMON).is_file() {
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
            ShaderSet::Embedded => embedded::text(file)
                .map(str::to_owned)
                .ok_or_else(|| format!("{file} is not one of the program's shaders")),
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

    /// The catalogue's files whose text here differs from the embedded one: what a program
    /// built from the embedded sources must rebuild to match this set.
    pub fn files_differing_from_embedded(&self) -> Vec<String> {
        catalogue::files()
            .into_iter()
            .filter(|f| self.read(f).ok().as_deref() != embedded::text(f))
            .map(str::to_owned)
            .collect()
    }

    /// `module` composed from this set's files and checked by naga as it is compiled (with its
    /// generic draw part); an error names the part, line and column.
    pub fn compose(&self, module: Module) -> Result<ShaderSource, String> {
        let (composed, source) = compose_parts(self, module, |f| self.read(f))?;
        validate::validate(
            &composed,
            module.entry_points(),
            &self.display_name(module.entry_file()),
        )?;
        Ok(source)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_embedded_module_composes_and_validates() {
        for module in Module::all() {
            let checked = ShaderSet::Embedded
                .compose(module)
                .unwrap_or_else(|e| panic!("{}: {e}", module.name()));
            assert_eq!(checked, embedded_source(module), "{}", module.name());
        }
        assert!(
            ShaderSet::Embedded
                .files_differing_from_embedded()
                .is_empty()
        );
    }

    #[test]
    fn no_shader_file_repeats_a_shared_constant() {
        // The prelude is the only place these are defined.
        for file in catalogue::files() {
            let text = embedded::text(file).unwrap_or_default();
            for name in [
                "MAX_LIGHTS",
                "PI",
                "TERM_",
                "LIGHT_",
                "OUTPUT_",
                "ROUGHNESS_M",
                "PCF_",
                "SHADOW_",
                "MAX_SHADOW_LAYERS",
            ] {
                assert!(
                    !text.contains(&format!("const {name}")),
                    "{file} defines {name} itself"
                );
            }
        }
    }
}
