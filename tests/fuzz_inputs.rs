//! Fuzzing the two parsers that read user files: scene files (RON) and OBJ meshes. Inputs are
//! the shipped example scenes and a valid OBJ with bytes flipped, inserted, deleted and cut,
//! plus arbitrary text; and the example scenes with hostile values put in (NaN, ±∞, huge and
//! tiny numbers in every float, negative scales) and unknown fields inserted. Every input must
//! give a value or an error — never a panic, a hang or an out-of-memory — and a scene that is
//! accepted holds only finite numbers. The case counts below are what CI runs (see
//! docs/reliability.md).

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use shadelab::scene::{MeshKind, parse_scene, scene_to_ron};

const SCENE_CASES: u32 = 4000;
const HOSTILE_CASES: u32 = 1500;

/// Numbers that are legal RON and wrong somewhere.
const HOSTILE: [&str; 12] = [
    "NaN", "inf", "-inf", "1e30", "-1e30", "1e20", "1e-30", "-1e-30", "0.0", "-0.0", "-1.0", "1e9",
];

/// Byte ranges of the float literals in `text` (digits with a `.` or an exponent).
fn float_literals(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = (bytes[i].is_ascii_digit() || bytes[i] == b'-')
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_'));
        if starts {
            let start = i;
            i += 1;
            while i < bytes.len() && (bytes[i].is_ascii_digit() || b".eE-+".contains(&bytes[i])) {
                i += 1;
            }
            let literal = &text[start..i];
            if literal.contains(['.', 'e', 'E']) && literal.parse::<f64>().is_ok() {
                found.push((start, i));
            }
        } else {
            i += 1;
        }
    }
    found
}

/// Byte offsets just inside every `(` that opens a struct (an identifier and `:` follow).
fn struct_openings(text: &str) -> Vec<usize> {
    text.match_indices('(')
        .map(|(at, _)| at + 1)
        .filter(|&at| {
            let rest = text[at..].trim_start();
            let name_len = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .unwrap_or(0);
            name_len > 0 && rest[name_len..].trim_start().starts_with(':')
        })
        .collect()
}

/// An accepted scene written back holds no NaN or infinity anywhere.
fn assert_finite(text: &str) -> Result<(), TestCaseError> {
    if let Ok(scene) = parse_scene(text, Path::new("fuzz.ron")) {
        let written = scene_to_ron(&scene).expect("serialises");
        prop_assert!(
            !written.contains("NaN") && !written.contains("inf"),
            "an accepted scene holds a non-finite number:\n{text}"
        );
        for object in &scene.objects {
            prop_assert!(object.transform.matrix().determinant().is_normal());
        }
    }
    Ok(())
}
const OBJ_CASES: u32 = 1500;

fn example_scenes() -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenes");
    let mut texts: Vec<String> = std::fs::read_dir(dir)
        .expect("assets/scenes")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "ron"))
        .map(|p| std::fs::read_to_string(p).expect("read scene"))
        .collect();
    texts.sort();
    texts
}

const VALID_OBJ: &str = "# a unit cube\n\
v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\n\
v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5\n\
vn 0 0 1\nvt 0 0\n\
f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 5 1 4 8\n";

/// One edit of a byte string.
#[derive(Clone, Debug)]
enum Mutation {
    Flip { at: usize, bits: u8 },
    Insert { at: usize, byte: u8 },
    Delete { at: usize, len: usize },
    Truncate { at: usize },
    Duplicate { from: usize, len: usize, to: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1u8..=255).prop_map(|(at, bits)| Mutation::Flip { at, bits }),
        (any::<usize>(), any::<u8>()).prop_map(|(at, byte)| Mutation::Insert { at, byte }),
        (any::<usize>(), 1usize..64).prop_map(|(at, len)| Mutation::Delete { at, len }),
        any::<usize>().prop_map(|at| Mutation::Truncate { at }),
        (any::<usize>(), 1usize..200, any::<usize>())
            .prop_map(|(from, len, to)| Mutation::Duplicate { from, len, to }),
    ]
}

fn apply(bytes: &mut Vec<u8>, mutations: &[Mutation]) {
    for m in mutations {
        if bytes.is_empty() {
            bytes.push(b'(');
        }
        let n = bytes.len();
        match *m {
            Mutation::Flip { at, bits } => bytes[at % n] ^= bits,
            Mutation::Insert { at, byte } => bytes.insert(at % (n + 1), byte),
            Mutation::Delete { at, len } => {
                let start = at % n;
                bytes.drain(start..(start + len).min(n));
            }
            Mutation::Truncate { at } => bytes.truncate(at % n),
            Mutation::Duplicate { from, len, to } => {
                let start = from % n;
                let piece: Vec<u8> = bytes[start..(start + len).min(n)].to_vec();
                let at = to % (n + 1);
                bytes.splice(at..at, piece);
            }
        }
    }
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/test-output/fuzz");
    std::fs::create_dir_all(&dir).expect("fuzz dir");
    dir.join(format!("{name}-{:?}.obj", std::thread::current().id()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: SCENE_CASES, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_example_scenes_never_panic(which in any::<usize>(), mutations in prop::collection::vec(mutation(), 1..6)) {
        let scenes = example_scenes();
        let mut bytes = scenes[which % scenes.len()].clone().into_bytes();
        apply(&mut bytes, &mutations);
        let text = String::from_utf8_lossy(&bytes);
        // A value or an error; a valid result must also have passed the range checks.
        if let Ok(scene) = parse_scene(&text, Path::new("fuzz.ron")) {
            for object in &scene.objects {
                let checked = object.mesh.check().is_ok() || matches!(object.mesh, MeshKind::Obj { .. });
                prop_assert!(checked, "an accepted scene has a bad mesh: {:?}", object.mesh);
            }
        }
    }

    #[test]
    fn arbitrary_text_is_not_a_scene_and_does_not_panic(text in ".{0,400}") {
        let _ = parse_scene(&text, Path::new("fuzz.ron"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: HOSTILE_CASES, failure_persistence: None, ..ProptestConfig::default() })]

    /// Up to four floats of an example replaced by hostile numbers: refused or finite.
    #[test]
    fn hostile_numbers_in_any_float_are_refused(which in any::<usize>(), picks in prop::collection::vec((any::<usize>(), 0..HOSTILE.len()), 1..5)) {
        let scenes = example_scenes();
        let mut text = scenes[which % scenes.len()].clone();
        for (at, value) in picks {
            let floats = float_literals(&text);
            let (start, end) = floats[at % floats.len()];
            text.replace_range(start..end, HOSTILE[value]);
        }
        assert_finite(&text)?;
    }

    /// Every object of an example given a scale of any signs and sizes, written as a file:
    /// mirrors load, sizes that cannot be drawn are refused, nothing panics.
    #[test]
    fn any_scale_loads_or_is_refused(which in any::<usize>(), axes in prop::array::uniform3((any::<bool>(), 0..6usize))) {
        let scenes = example_scenes();
        let mut scene = parse_scene(&scenes[which % scenes.len()], Path::new("example.ron")).expect("an example loads");
        let sizes = [1.0, 2.5, 1e-3, 1e-5, 1e6, 1e7];
        let scale = glam::Vec3::from_array(axes.map(|(negative, k)| if negative { -sizes[k] } else { sizes[k] }));
        for object in &mut scene.objects {
            object.transform.scale = scale;
        }
        let text = scene_to_ron(&scene).expect("serialises");
        let drawable = scale.abs().min_element() >= 1e-4 && scale.abs().max_element() <= 1e6;
        match parse_scene(&text, Path::new("fuzz.ron")) {
            Ok(back) => {
                prop_assert!(drawable, "scale {scale} accepted");
                prop_assert_eq!(back.objects.iter().map(|o| o.transform.scale).collect::<Vec<_>>(), vec![scale; scene.objects.len()]);
            }
            Err(error) => prop_assert!(!drawable && error.to_string().contains(".transform.scale: "), "{error}"),
        }
    }

    /// A field that does not exist, put into any struct of an example, is refused by name.
    #[test]
    fn unknown_fields_anywhere_are_refused(which in any::<usize>(), at in any::<usize>(), name in "[a-z_]{1,12}") {
        let scenes = example_scenes();
        // Without comments, whose `(name:` is no struct (the examples have no `//` in strings).
        let mut text: String = scenes[which % scenes.len()]
            .lines()
            .map(|line| line.split("//").next().unwrap_or(""))
            .collect::<Vec<_>>()
            .join("\n");
        let openings = struct_openings(&text);
        let field = format!("zz_{name}");
        text.insert_str(openings[at % openings.len()], &format!("{field}: 1, "));
        let error = parse_scene(&text, Path::new("fuzz.ron")).expect_err("an unknown field").to_string();
        prop_assert!(error.contains(&format!(".{field}: unknown field")) || error.contains(&format!(" {field}: unknown field")), "{error}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: OBJ_CASES, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_obj_files_never_panic(mutations in prop::collection::vec(mutation(), 1..6), smooth in any::<bool>()) {
        let mut bytes = VALID_OBJ.as_bytes().to_vec();
        apply(&mut bytes, &mutations);
        let path = scratch("mutated");
        std::fs::write(&path, &bytes).expect("write OBJ");
        let result = MeshKind::Obj { path: path.clone(), smooth }.try_generate();
        if let Ok(mesh) = result {
            prop_assert!(mesh.indices.len() % 3 == 0);
            prop_assert!(mesh.indices.iter().all(|&i| (i as usize) < mesh.vertices.len()));
            prop_assert!(mesh.vertices.iter().all(|v| v.position.is_finite() && v.normal.is_finite()));
        }
    }

    #[test]
    fn random_bytes_are_not_an_obj(bytes in prop::collection::vec(any::<u8>(), 0..2000)) {
        let path = scratch("random");
        std::fs::write(&path, &bytes).expect("write");
        let _ = MeshKind::Obj { path, smooth: true }.try_generate();
    }
}
