//! The example scenes of `assets/scenes/`, built into the binary so File ▸ Examples works
//! wherever it runs. An example opens as an untitled scene: Save asks where, and the example
//! itself never changes.

use std::path::Path;

use crate::scene::{Scene, parse_scene};

/// (file name, what it shows, its text), in the menu's order.
pub const EXAMPLES: &[(&str, &str, &str)] = &[
    (
        "thesis.ron",
        "The default: a pearl cube under a white lamp.",
        include_str!("../../assets/scenes/thesis.ron"),
    ),
    (
        "three-lights.ron",
        "One light of each kind: point, directional and spot.",
        include_str!("../../assets/scenes/three-lights.ron"),
    ),
    (
        "gouraud-vs-phong.ron",
        "A coarse and a fine sphere: Gouraud's weakness on coarse meshes.",
        include_str!("../../assets/scenes/gouraud-vs-phong.ron"),
    ),
    (
        "shadows.ron",
        "A teapot and a cube on a floor: shadow maps for each light kind, and SSAO.",
        include_str!("../../assets/scenes/shadows.ron"),
    ),
    (
        "cornell-box.ron",
        "The Cornell box: radiosity's colour bleeding, from its published geometry.",
        include_str!("../../assets/scenes/cornell-box.ron"),
    ),
    (
        "gallery.ron",
        "All 24 teapots.c materials on spheres.",
        include_str!("../../assets/scenes/gallery.ron"),
    ),
    (
        "environment-spheres.ron",
        "Spheres of roughness 0.1 to 1.0 (Cook–Torrance) lit by the studio HDRI.",
        include_str!("../../assets/scenes/environment-spheres.ron"),
    ),
    (
        "environment-lobby.ron",
        "The pearl cube, a gold teapot and a chrome sphere in the lobby HDRI, no lamp.",
        include_str!("../../assets/scenes/environment-lobby.ron"),
    ),
];

/// The example called `name`, parsed; an error names it.
pub fn load(name: &str) -> Result<Scene, String> {
    let (_, _, text) = EXAMPLES
        .iter()
        .find(|(n, _, _)| *n == name)
        .ok_or_else(|| format!("no example scene called {name}"))?;
    let path = Path::new("assets/scenes").join(name);
    parse_scene(text, &path).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_example_loads_and_every_scene_file_is_an_example() {
        for (name, _, _) in EXAMPLES {
            load(name).unwrap_or_else(|e| panic!("{e}"));
        }
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
        let mut files: Vec<String> = std::fs::read_dir(dir)
            .expect("assets/scenes")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".ron"))
            .collect();
        files.sort();
        let mut listed: Vec<String> = EXAMPLES.iter().map(|(n, _, _)| n.to_string()).collect();
        listed.sort();
        assert_eq!(files, listed, "assets/scenes/ and the Examples menu differ");
    }
}
