//! Embeds every WGSL file under `shaders/` in one generated table, so the renderer's shaders are
//! all embedded the same way and a new file needs no `include_str!` line of its own. Which file
//! goes into which module is `src/render/shaders/catalogue.rs`'s business, not this script's.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR")?).join("shaders");
    // A directory: cargo rescans it, so an edited, added or removed file reruns this.
    println!("cargo:rerun-if-changed=shaders");
    let mut files = Vec::new();
    walk(&root, &mut files)?;
    files.sort();
    let mut table = String::from("&[\n");
    for path in files {
        let name = path
            .strip_prefix(&root)?
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect::<Vec<_>>()
            .join("/");
        writeln!(
            table,
            "    ({name:?}, include_str!({:?})),",
            path.display().to_string()
        )?;
    }
    table.push_str("]\n");
    let out = PathBuf::from(std::env::var("OUT_DIR")?).join("embedded_shaders.rs");
    std::fs::write(out, table)?;
    Ok(())
}

fn walk(dir: &Path, found: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            walk(&path, found)?;
        } else if path.extension().is_some_and(|e| e == "wgsl") {
            found.push(path);
        }
    }
    Ok(())
}
