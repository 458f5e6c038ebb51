//! `shadelab radiosity` end to end on the Cornell box, as a person runs it: colour bleeds from
//! the red wall onto the floor, the ceiling (which the lamp cannot see) is lit, and neither
//! happens with `--steps 0`. The regions are found from the scene's camera, not from pixels.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::common::{fresh_output_dir as out_dir, run_shadelab as shadelab};
use glam::Vec3;

const SIZE: u32 = 96;

fn cornell() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/cornell-box.ron")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn utf8(path: &Path) -> &str {
    path.to_str().expect("utf-8 path")
}

/// Renders the Cornell box at SIZE×SIZE with `extra` arguments.
fn render(dir: &Path, name: &str, extra: &[&str]) -> image::RgbaImage {
    let out = dir.join(name);
    let size = format!("{SIZE}x{SIZE}");
    let scene = cornell();
    let mut args = vec![
        "radiosity",
        "--scene",
        utf8(&scene),
        "--size",
        &size,
        "--out",
        utf8(&out),
    ];
    args.extend_from_slice(extra);
    let result = shadelab(&args);
    assert!(
        result.status.success(),
        "radiosity {extra:?} failed: {}",
        stderr(&result)
    );
    image::open(&out).expect("decodable PNG").to_rgba8()
}

/// Where a world point lands in the image: the box's camera at (2.78, 2.73, −8) looks along
/// +Z with a 39.3° vertical field of view, so +X (the red wall) is on the image's left.
fn pixel(world: Vec3) -> (u32, u32) {
    let eye = Vec3::new(2.78, 2.73, -8.0);
    let d = world - eye;
    let half = (39.3f32.to_radians() / 2.0).tan();
    let x = -d.x / d.z / half; // aspect 1
    let y = d.y / d.z / half;
    let px = ((x + 1.0) / 2.0 * SIZE as f32) as u32;
    let py = ((1.0 - y) / 2.0 * SIZE as f32) as u32;
    (px, py)
}

/// The mean colour (0..1) of the 5×5 pixels around where `world` lands.
fn colour_at(image: &image::RgbaImage, world: Vec3) -> Vec3 {
    let (cx, cy) = pixel(world);
    let mut sum = Vec3::ZERO;
    for y in cy - 2..=cy + 2 {
        for x in cx - 2..=cx + 2 {
            let p = image.get_pixel(x, y);
            sum += Vec3::new(p[0].into(), p[1].into(), p[2].into()) / 255.0;
        }
    }
    sum / 25.0
}

/// The floor 0.44 from the red wall (x = 5.54) and as far from the green one (x = 0), at a
/// depth where neither block hides it from the camera; and the ceiling's front left, away from
/// the lamp.
fn regions() -> (Vec3, Vec3, Vec3) {
    (
        Vec3::new(5.1, 0.0, 2.0),
        Vec3::new(0.46, 0.0, 2.0),
        Vec3::new(1.5, 5.488, 1.5),
    )
}

#[test]
fn the_solution_bleeds_red_onto_the_floor_and_lights_the_ceiling() {
    let dir = out_dir("radiosity_bleeding");
    let (near_red, near_green, ceiling) = regions();
    // Bleeding needs the walls to have shot: a few hundred steps (a few dozen light the
    // ceiling but leave the floor's colour almost as the lamp made it).
    let image = render(&dir, "box.png", &["--method", "hemicube", "--until", "0.1"]);
    let (red_side, green_side) = (colour_at(&image, near_red), colour_at(&image, near_green));
    let share = |c: Vec3, channel: usize| c[channel] / (c.x + c.y + c.z).max(1e-6);
    assert!(
        share(red_side, 0) > share(green_side, 0) + 0.02,
        "floor near the red wall {red_side} is not redder than near the green wall {green_side}"
    );
    assert!(
        share(green_side, 1) > share(red_side, 1) + 0.02,
        "floor near the green wall {green_side} is not greener than near the red wall {red_side}"
    );
    let lit = colour_at(&image, ceiling);
    assert!(
        lit.max_element() > 0.1,
        "the ceiling, lit only by bounced light, is dark: {lit}"
    );
}

#[test]
fn zero_steps_is_direct_lighting_only_with_no_bleeding_and_a_dark_ceiling() {
    let dir = out_dir("radiosity_direct");
    let (near_red, near_green, ceiling) = regions();
    let image = render(&dir, "direct.png", &["--steps", "0"]);
    let (red_side, green_side) = (colour_at(&image, near_red), colour_at(&image, near_green));
    // The spot light under the lamp lights both points alike.
    assert!(
        red_side.max_element() > 0.05,
        "the floor is lit directly: {red_side}"
    );
    for channel in 0..3 {
        let share = |c: Vec3| c[channel] / (c.x + c.y + c.z);
        assert!(
            (share(red_side) - share(green_side)).abs() < 0.005,
            "direct light bleeds no colour: {red_side} vs {green_side}"
        );
    }
    let dark = colour_at(&image, ceiling);
    assert!(
        dark.max_element() < 0.02,
        "the ceiling is lit with no bounce: {dark}"
    );
}

/// Issue 23: the direct view (the spot standing in for the lamp) is nowhere brighter than
/// direct + indirect, pixel by pixel, beyond a level of rounding.
#[test]
fn direct_is_nowhere_brighter_than_direct_plus_indirect() {
    let dir = out_dir("radiosity_direct_vs_sum");
    let solve = ["--method", "hemicube", "--until", "0.1"];
    let view = |v: &'static str| [&solve[..], &["--view", v]].concat();
    let direct = render(&dir, "direct.png", &view("direct"));
    let sum = render(&dir, "sum.png", &view("direct-plus-indirect"));
    let mut brighter = Vec::new();
    for (x, y, d) in direct.enumerate_pixels() {
        let s = sum.get_pixel(x, y);
        if (0..3).any(|c| d[c] > s[c].saturating_add(1)) {
            brighter.push(((x, y), d.0, s.0));
        }
    }
    assert!(
        brighter.is_empty(),
        "{} pixels of direct are brighter than direct + indirect, e.g. {:?}",
        brighter.len(),
        &brighter[..brighter.len().min(5)]
    );
    // Both views show the box lit, not a blank image.
    let (floor, _, ceiling) = regions();
    assert!(colour_at(&direct, floor).max_element() > 0.05);
    assert!(colour_at(&sum, ceiling).max_element() > colour_at(&direct, ceiling).max_element());
}

#[test]
fn save_solution_writes_a_row_per_vertex() {
    let dir = out_dir("radiosity_csv");
    let csv = dir.join("box.csv");
    render(
        &dir,
        "box.png",
        &[
            "--method",
            "raycast",
            "--steps",
            "20",
            "--save-solution",
            utf8(&csv),
        ],
    );
    let text = std::fs::read_to_string(&csv).expect("the CSV is written");
    let scene = shadelab::scene::load_scene_file(&cornell()).expect("the Cornell box loads");
    let mesh = shadelab::radiosity::PatchMesh::from_scene(&scene).expect("patches");
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    assert_eq!(
        header,
        [
            "object",
            "object_name",
            "vertex",
            "x",
            "y",
            "z",
            "nx",
            "ny",
            "nz",
            "r",
            "g",
            "b"
        ]
    );
    let mut seen = vec![false; mesh.vertices.len()];
    let mut lit = 0;
    for line in lines {
        // The box's object names hold no comma, so no field is quoted.
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), header.len(), "{line}");
        let number = |i: usize| -> f32 {
            fields[i]
                .parse()
                .unwrap_or_else(|_| panic!("column {} of '{line}' is not a number", header[i]))
        };
        let vertex: usize = fields[2].parse().expect("a vertex index");
        let object: usize = fields[0].parse().expect("an object index");
        assert_eq!(fields[1], scene.objects[object].name, "{line}");
        let position = Vec3::new(number(3), number(4), number(5));
        assert!(
            position.distance(mesh.vertices[vertex]) < 1e-4,
            "{line}: not vertex {vertex}'s position {}",
            mesh.vertices[vertex]
        );
        let normal = Vec3::new(number(6), number(7), number(8));
        assert!((normal.length() - 1.0).abs() < 1e-3, "{line}");
        let b = Vec3::new(number(9), number(10), number(11));
        assert!(b.is_finite() && b.min_element() >= 0.0, "{line}");
        lit += usize::from(b.max_element() > 0.0);
        assert!(!seen[vertex], "vertex {vertex} twice");
        seen[vertex] = true;
    }
    assert!(
        seen.iter().all(|&s| s),
        "a row for every one of the {} vertices",
        seen.len()
    );
    // After the lamp's shots most of the box holds light.
    assert!(lit > seen.len() / 2, "only {lit} vertices lit");
}

/// Each bad argument or unsolvable scene: exit code 2, one line naming what is wrong, no file.
#[test]
fn bad_input_is_named_in_one_line_and_writes_nothing() {
    let dir = out_dir("radiosity_bad");
    let box_text = std::fs::read_to_string(cornell()).expect("the Cornell box");
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("write scene");
        path
    };
    let no_lamp = write(
        "dark.ron",
        &box_text.replace(", emission: (17.0, 12.0, 4.0)", ""),
    );
    let too_bright = write(
        "mirror.ron",
        &box_text.replace(
            "diffuse: (0.63, 0.065, 0.05)",
            "diffuse: (1.0, 0.065, 0.05)",
        ),
    );
    let broken = write("broken.ron", "(\n  version: 3,\n  objects: [ (name: ]\n)");
    let out = dir.join("never.png");
    let csv = dir.join("never.csv");
    let box_path = cornell();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (vec!["--scene", utf8(&broken)], vec!["broken.ron:3:"]),
        (
            vec!["--scene", utf8(&no_lamp)],
            vec!["dark.ron", "nothing in the scene emits light"],
        ),
        (
            vec!["--scene", utf8(&too_bright)],
            vec!["mirror.ron", "left wall (red)", "below 1"],
        ),
        (
            vec!["--scene", utf8(&box_path), "--steps", "5", "--until", "0.1"],
            vec!["--steps", "--until", "not both"],
        ),
        (
            vec!["--scene", utf8(&box_path), "--until", "1.5"],
            vec!["'1.5'", "between 0 and 1"],
        ),
        (
            vec!["--scene", utf8(&box_path), "--method", "photons"],
            vec!["'photons'", "hemicube or raycast"],
        ),
        (
            vec!["--scene", "/no/such/box.ron"],
            vec!["/no/such/box.ron"],
        ),
    ];
    for (args, expected) in cases {
        let mut all = vec![
            "radiosity",
            "--out",
            utf8(&out),
            "--save-solution",
            utf8(&csv),
        ];
        all.extend_from_slice(&args);
        let result = shadelab(&all);
        crate::common::assert_refused(&result, &format!("{args:?}"), &expected);
        assert!(
            !out.exists() && !csv.exists(),
            "{args:?} left a file behind"
        );
    }
}
