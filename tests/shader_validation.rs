//! Every WGSL module the renderer compiles parses and validates with naga: shader errors are
//! caught without a GPU.

use shadelab::render::shaders;

#[test]
fn every_shader_module_validates() {
    for (name, source) in shaders::all_modules() {
        let module = naga::front::wgsl::parse_str(&source)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::all(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(&source)));
        for entry in ["vs_main", "fs_main"] {
            assert!(
                module.entry_points.iter().any(|e| e.name == entry),
                "{name} has no {entry}"
            );
        }
    }
}

#[test]
fn every_file_in_shaders_is_compiled() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders");
    let compiled: Vec<&str> = shaders::all_modules().iter().map(|(n, _)| *n).collect();
    for entry in std::fs::read_dir(&dir).expect("shaders/ exists") {
        let name = entry
            .expect("dir entry")
            .file_name()
            .to_string_lossy()
            .into_owned();
        if name == "common.wgsl" || !name.ends_with(".wgsl") {
            continue;
        }
        assert!(
            compiled.contains(&name.as_str()),
            "shaders/{name} is not part of any module the renderer builds"
        );
    }
}
