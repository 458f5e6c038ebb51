//! The material library holds teapots.c's 24 materials with the exponent stored, not the fraction.
// Literals are written exactly as teapots.c prints them, even past f32 precision.
#![allow(clippy::excessive_precision)]

use glam::Vec3;
use shadelab::scene::MaterialLibrary;

fn check(name: &str, ambient: [f32; 3], diffuse: [f32; 3], specular: [f32; 3], shininess: f32) {
    let library = MaterialLibrary::builtin();
    let m = library
        .get(name)
        .unwrap_or_else(|| panic!("{name} missing"));
    assert_eq!(m.ambient, Vec3::from(ambient), "{name} ambient");
    assert_eq!(m.diffuse, Vec3::from(diffuse), "{name} diffuse");
    assert_eq!(m.specular, Vec3::from(specular), "{name} specular");
    assert!(
        (m.shininess - shininess).abs() < 1e-4,
        "{name} shininess {} != {shininess}",
        m.shininess
    );
}

#[test]
fn library_has_all_24_teapots_materials() {
    let library = MaterialLibrary::builtin();
    assert_eq!(library.all().len(), 24);
    let names = library.names();
    for expected in [
        "emerald",
        "jade",
        "obsidian",
        "pearl",
        "ruby",
        "turquoise",
        "brass",
        "bronze",
        "chrome",
        "copper",
        "gold",
        "silver",
        "black-plastic",
        "cyan-plastic",
        "green-plastic",
        "red-plastic",
        "white-plastic",
        "yellow-plastic",
        "black-rubber",
        "cyan-rubber",
        "green-rubber",
        "red-rubber",
        "white-rubber",
        "yellow-rubber",
    ] {
        assert!(names.iter().any(|n| n == expected), "{expected} missing");
    }
}

#[test]
fn five_entries_match_teapots_c() {
    // shine × 128: 0.6 → 76.8, 0.088 → 11.264, 0.21794872 → 27.897436, 0.25 → 32, 0.078125 → 10.
    check(
        "emerald",
        [0.0215, 0.1745, 0.0215],
        [0.07568, 0.61424, 0.07568],
        [0.633, 0.727811, 0.633],
        76.8,
    );
    check(
        "pearl",
        [0.25, 0.20725, 0.20725],
        [1.0, 0.829, 0.829],
        [0.296648; 3],
        11.264,
    );
    check(
        "brass",
        [0.329412, 0.223529, 0.027451],
        [0.780392, 0.568627, 0.113725],
        [0.992157, 0.941176, 0.807843],
        27.897436,
    );
    check(
        "cyan-plastic",
        [0.0, 0.1, 0.06],
        [0.0, 0.50980392, 0.50980392],
        [0.50196078; 3],
        32.0,
    );
    check("black-rubber", [0.02; 3], [0.01; 3], [0.4; 3], 10.0);
}

#[test]
fn lookup_accepts_table_spelling() {
    let library = MaterialLibrary::builtin();
    assert!(library.get("Black Rubber").is_some());
    assert!(library.get("black_rubber").is_some());
    assert!(library.get("unobtainium").is_none());
}
