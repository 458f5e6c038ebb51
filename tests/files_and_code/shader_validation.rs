//! Every WGSL module the renderer compiles parses and validates with naga: shader errors are
//! caught without a GPU.

use shadelab::render::shaders::{self, Module, ShaderSet};

#[test]
fn every_shader_module_validates() {
    // The same check live editing runs before a module reaches wgpu (file:line:column).
    for module in Module::all() {
        if let Err(e) = ShaderSet::Embedded.compose(module) {
            panic!("{}: {e}", module.name());
        }
    }
    // And naga's own report, which shows the line, should the check above miss something.
    for (name, source) in shaders::all_modules() {
        let module = naga::front::wgsl::parse_str(&source)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&source)));
    }
}

/// Every `.wgsl` under `dir`, as its path relative to `root` with `/` separators.
fn wgsl_files(root: &std::path::Path, dir: &std::path::Path, found: &mut Vec<String>) {
    for entry in std::fs::read_dir(dir).expect("shaders/ is readable") {
        let path = entry.expect("dir entry").path();
        if path.is_dir() {
            wgsl_files(root, &path, found);
        } else if path.extension().is_some_and(|e| e == "wgsl") {
            let relative = path.strip_prefix(root).expect("under shaders/");
            let parts: Vec<_> = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            found.push(parts.join("/"));
        }
    }
}

#[test]
fn every_file_in_shaders_is_compiled() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let mut files = Vec::new();
    wgsl_files(&dir, &dir, &mut files);
    assert!(files.len() >= 15, "{files:?}");
    let embedded = shaders::embedded_files();
    let used = shaders::catalogue::files();
    for name in files {
        assert!(
            embedded.contains(&name.as_str()),
            "shaders/{name} is not embedded"
        );
        assert!(
            used.contains(&name.as_str()),
            "shaders/{name} is not part of any module in src/render/shaders/catalogue.rs"
        );
    }
}
