//! The real window on a real windowing stack: shadelab runs under a virtual X server (Xvfb),
//! saves a screenshot of its own window after 30 frames and exits; the picture must show the
//! lit cube and the lamp in the viewport. And an idle window (the frame-time plot hidden,
//! nothing moving) draws no frames, counted by the window itself (`SHADELAB_FRAME_REPORT`).
//!
//! Needs `Xvfb` (`apt-get install -y xvfb`); `.ci/run` installs it. Without it this test fails
//! and says so. It runs the binary cargo built with the tests: the release build under
//! `cargo test --release` (README's and CI's command); `SHADELAB_WINDOW_BIN` picks another.

use std::ffi::OsStr;
use std::io::{BufRead, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// `shadelab::app::frame_report::ENV`: the window counts and times its frames, prints, exits.
const FRAME_REPORT: &str = "SHADELAB_FRAME_REPORT";

struct KillOnDrop(Child);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn start_xvfb() -> (KillOnDrop, String) {
    // Xvfb picks a free display itself and writes its number to `-displayfd` once it accepts
    // connections: no display another program holds, and no guessing how long start-up takes
    // on a loaded machine (a fixed wait once lost the race there).
    let mut xvfb = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1600x1000x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| {
            panic!("this test needs Xvfb ({e}); install it with `sudo apt-get install -y xvfb`")
        });
    let mut number = String::new();
    let stdout = xvfb.stdout.take().expect("Xvfb's stdout");
    std::io::BufReader::new(stdout)
        .read_line(&mut number)
        .expect("Xvfb's display number");
    let number = number.trim();
    assert!(
        !number.is_empty() && number.chars().all(|c| c.is_ascii_digit()),
        "Xvfb did not start (it wrote {number:?} for its display)"
    );
    (KillOnDrop(xvfb), format!(":{number}"))
}

/// Runs the release binary on `display` with `args` and `envs` until it exits (120 s at most);
/// returns its stdout. It must exit successfully.
fn run_app(display: &str, dir: &Path, args: &[&OsStr], envs: &[(&str, &OsStr)]) -> String {
    let runtime = dir.join("xdg-runtime");
    std::fs::create_dir_all(&runtime).expect("runtime dir");
    let binary = std::env::var("SHADELAB_WINDOW_BIN")
        .unwrap_or_else(|_| env!("CARGO_BIN_EXE_shadelab").to_owned());
    let mut app = KillOnDrop(
        Command::new(&binary)
            .args(args)
            .env("DISPLAY", display)
            .env("XDG_RUNTIME_DIR", &runtime)
            .env("SHADELAB_DATA_DIR", dir.join("data"))
            .env_remove("WAYLAND_DISPLAY")
            .env_remove(FRAME_REPORT)
            .envs(envs.iter().copied())
            .stdout(Stdio::piped())
            .spawn()
            .expect("start shadelab"),
    );
    // Read stdout on a thread, so a full pipe never blocks the app.
    let mut stdout = app.0.stdout.take().expect("piped stdout");
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        let _ = stdout.read_to_string(&mut text);
        text
    });
    let deadline = Instant::now() + Duration::from_secs(120);
    let status = loop {
        if let Some(status) = app.0.try_wait().expect("wait for shadelab") {
            break status;
        }
        assert!(
            Instant::now() < deadline,
            "shadelab did not exit within 120 s"
        );
        std::thread::sleep(Duration::from_millis(100));
    };
    assert!(status.success(), "shadelab exited with {status}");
    reader.join().expect("stdout reader")
}

#[test]
fn window_shows_the_lit_cube_and_the_lamp() {
    let (_xvfb, display) = start_xvfb();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/test-output/window");
    std::fs::create_dir_all(&dir).expect("output dir");
    let shot = dir.join("window.png");
    let _ = std::fs::remove_file(&shot);
    run_app(
        &display,
        &dir,
        &[
            "--reset".as_ref(),
            "--screenshot-after".as_ref(),
            "30".as_ref(),
            shot.as_os_str(),
        ],
        &[],
    );

    let image = image::open(&shot)
        .expect("the screenshot is a PNG")
        .to_rgba8();
    let (w, h) = image.dimensions();
    assert!(w >= 640 && h >= 400, "window is only {w}×{h}");
    // The viewport: right of the side panel, between the top bar and the plot.
    let (x0, x1, y0, y1) = (w * 3 / 10, w, h / 20, h * 3 / 4);
    let (mut cube, mut lamp, mut total) = (0, 0, 0);
    for y in y0..y1 {
        for x in x0..x1 {
            let [r, g, b, _] = image.get_pixel(x, y).0;
            total += 1;
            // Pearl: lit pinkish faces, red above green and blue.
            if r > 120 && r > g && r > b && r < 250 {
                cube += 1;
            }
            if r > 245 && g > 245 && b > 245 {
                lamp += 1;
            }
        }
    }
    assert!(
        cube > total / 50,
        "no lit cube in the viewport ({cube} of {total} pixels); see {}",
        shot.display()
    );
    assert!(
        lamp > 100,
        "no lamp marker in the viewport ({lamp} white pixels); see {}",
        shot.display()
    );
}

/// Frames the window draws in 3 s with the frame-time plot shown (`true`) or hidden, nothing
/// else moving: the user's choice of plot comes from a saved `app.ron`, as after a restart.
fn frames_in_three_seconds(display: &str, name: &str, show_plot: bool) -> u64 {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("target/test-output/{name}"));
    let data = dir.join("data");
    let _ = std::fs::remove_dir_all(&data);
    std::fs::create_dir_all(&data).expect("data dir");
    // eframe's storage: a map of key to RON text; the app's choices are under "shadelab".
    std::fs::write(
        data.join("app.ron"),
        format!("{{\"shadelab\": \"(show_plot: {show_plot})\"}}"),
    )
    .expect("write app.ron");
    let stdout = run_app(display, &dir, &[], &[(FRAME_REPORT, "3".as_ref())]);
    let line = stdout
        .lines()
        .find(|l| l.starts_with("frame report:"))
        .unwrap_or_else(|| panic!("no frame report in shadelab's output: {stdout:?}"));
    line.split_whitespace()
        .nth(2)
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no frame count in {line:?}"))
}

#[test]
fn an_idle_window_repaints_nothing_and_the_plot_keeps_it_drawing() {
    let (_xvfb, display) = start_xvfb();
    let idle = frames_in_three_seconds(&display, "window-idle", false);
    // The report's own wake-ups (at the end of its warm-up) are the only frames expected.
    assert!(
        idle <= 3,
        "an idle window with the plot hidden drew {idle} frames in 3 s"
    );
    // The same count sees a repainting window: the plot asks for every frame.
    let plotting = frames_in_three_seconds(&display, "window-plot", true);
    assert!(
        plotting >= 15,
        "with the plot shown the window drew only {plotting} frames in 3 s"
    );
}
