//! Where outputs go and what inputs are read, through the built binary where it can be: each
//! kind of output (render's PNG, radiosity's solution CSV, bench's JSON, a scene saved by the
//! library) over a symlink (the target changes, the link stays a link), over a FIFO and a
//! directory (refused with exit 2, nothing replaced) and to a path that does not exist yet
//! (created); a scene that is a FIFO or `/dev/zero`, and autosaves that are, refused at once.
//! No test relies on permissions: they may run as root.
#![cfg(unix)]

#[path = "common/mod.rs"]
mod common;

use std::os::unix::fs::{FileTypeExt as _, symlink};
use std::path::{Path, PathBuf};
use std::process::Output;
use std::time::{Duration, Instant};

use common::{assert_refused, fresh_output_dir, run_shadelab};

fn asset(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenes")
        .join(name)
}

fn utf8(path: &Path) -> &str {
    path.to_str().expect("utf-8 path")
}

fn mkfifo(path: &Path) {
    let made = std::process::Command::new("mkfifo").arg(path).status();
    assert!(made.is_ok_and(|s| s.success()), "mkfifo {}", path.display());
}

fn succeeded(output: &Output, what: &str) {
    assert!(
        output.status.success(),
        "{what}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn is_symlink(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink())
}

/// One kind of output: the command that writes it to a given path, and what its bytes
/// start with.
struct OutputKind {
    name: &'static str,
    extension: &'static str,
    magic: &'static [u8],
    args: fn(&Path) -> Vec<String>,
}

fn render_args(out: &Path) -> Vec<String> {
    ["render", "--size", "16x12", "--out", utf8(out)]
        .map(String::from)
        .to_vec()
}

fn radiosity_args(out: &Path) -> Vec<String> {
    let png = PathBuf::from(format!("{}-image.png", out.display()));
    let scene = asset("cornell-box.ron");
    [
        "radiosity",
        "--scene",
        utf8(&scene),
        "--steps",
        "2",
        "--method",
        "raycast",
        "--size",
        "16x16",
        "--out",
        utf8(&png),
        "--save-solution",
        utf8(out),
    ]
    .map(String::from)
    .to_vec()
}

fn bench_args(out: &Path) -> Vec<String> {
    let scene = asset("gouraud-vs-phong.ron");
    [
        "bench",
        "--scene",
        utf8(&scene),
        "--size",
        "16x16",
        "--frames",
        "1",
        "--warmup",
        "0",
        "--specialise",
        "generic",
        "--out",
        utf8(out),
    ]
    .map(String::from)
    .to_vec()
}

const OUTPUTS: [OutputKind; 3] = [
    OutputKind {
        name: "render",
        extension: "png",
        magic: b"\x89PNG",
        args: render_args,
    },
    OutputKind {
        name: "radiosity",
        extension: "csv",
        magic: b"# shadelab radiosity solution",
        args: radiosity_args,
    },
    OutputKind {
        name: "bench",
        extension: "json",
        magic: b"{",
        args: bench_args,
    },
];

fn run(args: &[String]) -> Output {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    run_shadelab(&args)
}

#[test]
fn each_output_follows_a_symlink_and_creates_a_missing_file() {
    for kind in &OUTPUTS {
        let dir = fresh_output_dir(&format!("output-paths-link-{}", kind.name));
        let target = dir.join(format!("target.{}", kind.extension));
        std::fs::write(&target, b"old bytes").expect("target");
        let link = dir.join(format!("link.{}", kind.extension));
        symlink("target.".to_owned() + kind.extension, &link).expect("symlink");
        succeeded(&run(&(kind.args)(&link)), kind.name);
        assert!(is_symlink(&link), "{}: the link was replaced", kind.name);
        let bytes = std::fs::read(&target).expect("target");
        assert!(
            bytes.starts_with(kind.magic),
            "{}: target unchanged",
            kind.name
        );

        let fresh = dir.join(format!("new.{}", kind.extension));
        succeeded(&run(&(kind.args)(&fresh)), kind.name);
        let bytes = std::fs::read(&fresh).expect("created");
        assert!(bytes.starts_with(kind.magic), "{}: not created", kind.name);
        let file_type = std::fs::symlink_metadata(&fresh).expect("new").file_type();
        assert!(file_type.is_file(), "{}", kind.name);
    }
}

#[test]
fn each_output_refuses_a_fifo_a_directory_and_a_link_to_a_device_at_once() {
    for kind in &OUTPUTS {
        let dir = fresh_output_dir(&format!("output-paths-refused-{}", kind.name));
        let fifo = dir.join(format!("fifo.{}", kind.extension));
        mkfifo(&fifo);
        let folder = dir.join(format!("folder.{}", kind.extension));
        std::fs::create_dir(&folder).expect("folder");
        let device = dir.join(format!("null.{}", kind.extension));
        symlink("/dev/null", &device).expect("symlink");
        let dangling = dir.join(format!("dangling.{}", kind.extension));
        symlink("/no/such/folder/x", &dangling).expect("symlink");
        let cases = [
            (&fifo, "a FIFO (named pipe)"),
            (&folder, "a directory"),
            (
                &device,
                "a symlink to /dev/null, which is a character device",
            ),
            (&dangling, "whose folder does not exist"),
        ];
        for (path, what) in cases {
            let start = Instant::now();
            let output = run(&(kind.args)(path));
            let case = format!("{} to {what}", kind.name);
            assert_refused(&output, &case, &[what]);
            // Refused before any GPU work or solve: well under the time a run takes.
            assert!(start.elapsed() < Duration::from_secs(5), "{case}");
        }
        assert!(
            std::fs::symlink_metadata(&fifo)
                .expect("fifo")
                .file_type()
                .is_fifo()
        );
        assert!(folder.is_dir() && std::fs::read_dir(&folder).expect("dir").next().is_none());
        assert!(is_symlink(&device));
    }
}

#[test]
fn bench_out_must_name_its_format() {
    let dir = fresh_output_dir("output-paths-bench-extension");
    let scene = asset("gouraud-vs-phong.ron");
    for (flag, out, expected) in [
        ("--json", "/dev/full", "must end in .json"),
        ("--json", "results.csv", "--json writes JSON"),
        ("--csv", "results.json", "--csv writes CSV"),
        ("--quick", "results.txt", "must end in .json or .csv"),
    ] {
        let out = dir.join(out);
        let output = run_shadelab(&["bench", "--scene", utf8(&scene), flag, "--out", utf8(&out)]);
        assert_refused(&output, flag, &[expected]);
    }
    // /dev/full is still a device (as root, a rename would have made it a file).
    let full = std::fs::metadata("/dev/full").expect("/dev/full");
    assert!(full.file_type().is_char_device());
}

#[test]
fn a_scene_saved_by_the_library_follows_the_same_rule() {
    use shadelab::scene::{Scene, load_scene_file, save_scene_file};
    let dir = fresh_output_dir("output-paths-scene-save");
    let scene = Scene::default();
    let target = dir.join("real.ron");
    std::fs::write(&target, b"old").expect("target");
    let link = dir.join("link.ron");
    symlink(&target, &link).expect("symlink");
    save_scene_file(&link, &scene).expect("through the link");
    assert!(is_symlink(&link));
    assert_eq!(load_scene_file(&target).expect("reads back"), scene);
    let fresh = dir.join("new.ron");
    save_scene_file(&fresh, &scene).expect("created");
    assert_eq!(load_scene_file(&fresh).expect("reads back"), scene);
    let fifo = dir.join("fifo.ron");
    mkfifo(&fifo);
    let folder = dir.join("folder.ron");
    std::fs::create_dir(&folder).expect("folder");
    for (path, what) in [(&fifo, "a FIFO"), (&folder, "a directory")] {
        let err = save_scene_file(path, &scene).expect_err(what).to_string();
        assert!(err.contains(what) && err.contains("regular files"), "{err}");
    }
    assert!(
        std::fs::symlink_metadata(&fifo)
            .expect("fifo")
            .file_type()
            .is_fifo()
    );
    assert!(folder.is_dir());
}

#[test]
fn a_scene_that_is_a_fifo_or_dev_zero_is_refused_at_once() {
    let dir = fresh_output_dir("output-paths-scene-read");
    let fifo = dir.join("scene.ron");
    mkfifo(&fifo);
    let out = dir.join("out.png");
    for (scene, what) in [(utf8(&fifo), "a FIFO"), ("/dev/zero", "a character device")] {
        let start = Instant::now();
        let output = run_shadelab(&["render", "--scene", scene, "--out", utf8(&out)]);
        assert_refused(&output, scene, &[scene, what, "reads only regular files"]);
        assert!(start.elapsed() < Duration::from_secs(5), "{scene}");
    }
    assert!(!out.exists());
}

/// Runs `f` on a thread and fails the test, rather than hanging it, if it blocks.
fn within<T: Send + 'static>(seconds: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = std::sync::mpsc::channel();
    std::thread::spawn(move || send.send(f()));
    receive
        .recv_timeout(Duration::from_secs(seconds))
        .expect("blocked: still running")
}

#[test]
fn an_autosave_that_is_a_fifo_or_a_link_to_dev_zero_is_kept_aside_without_blocking() {
    use shadelab::app::autosave::{Autosave, UNREADABLE};
    for (name, make) in [
        ("fifo", (|p: &Path| mkfifo(p)) as fn(&Path)),
        ("zero", |p: &Path| symlink("/dev/zero", p).expect("symlink")),
    ] {
        let dir = fresh_output_dir(&format!("output-paths-autosave-{name}"));
        make(&dir.join("autosave.ron"));
        // The lock as a FIFO too: reading or writing it must not block either.
        mkfifo(&dir.join("session.lock"));
        let start_dir = dir.clone();
        let last = within(5, move || Autosave::start(start_dir).1);
        assert!(last.found.is_none(), "{name}");
        assert_eq!(last.unreadable.len(), 1, "{name}");
        let said = last.unreadable[0].describe();
        assert!(said.contains("reads only regular files"), "{name}: {said}");
        let kept = last.unreadable[0].kept_as.as_ref().expect("kept aside");
        assert!(
            kept.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with(UNREADABLE))
        );
        assert!(
            std::fs::symlink_metadata(dir.join("autosave.ron")).is_err(),
            "{name}"
        );
    }
}

#[test]
fn window_state_that_is_a_fifo_is_set_aside_before_eframe_reads_it() {
    use shadelab::app::ui_state;
    let dir = fresh_output_dir("output-paths-window-state");
    mkfifo(&dir.join(ui_state::FILE));
    let checked = dir.clone();
    let note = within(5, move || {
        ui_state::set_aside_before_eframe(&checked);
        ui_state::check_file(&checked)
    });
    let note = note.expect("reported");
    assert!(note.contains("FIFO") && note.contains("kept as"), "{note}");
    assert!(std::fs::symlink_metadata(dir.join(ui_state::FILE)).is_err());
}
