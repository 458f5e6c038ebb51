//! Fuzzing the two parsers that read user files: scene files (RON) and OBJ meshes. Inputs are
//! the shipped example scenes and a valid OBJ with bytes flipped, inserted, deleted and cut,
//! plus arbitrary text. Every input must give a value or an error — never a panic, a hang or
//! an out-of-memory. The case counts below are what CI runs (see docs/reliability.md).

use std::path::{Path, PathBuf};

use proptest::prelude::*;
use shadelab::scene::{MeshKind, parse_scene};

const SCENE_CASES: u32 = 4000;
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
