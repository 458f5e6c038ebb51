//! The real window on a real windowing stack: shadelab runs under a virtual X server (Xvfb),
//! saves a screenshot of its own window after 30 frames and exits; the picture must show the
//! lit cube and the lamp in the viewport.
//!
//! Needs `Xvfb` (`apt-get install -y xvfb`); `.ci/run` installs it. Without it this test fails
//! and says so. It runs the binary cargo built with the tests: the release build under
//! `cargo test --release` (README's and CI's command); `SHADELAB_WINDOW_BIN` picks another.

use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

struct KillOnDrop(Child);

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn start_xvfb() -> (KillOnDrop, String) {
    let display = format!(":{}", 200 + std::process::id() % 300);
    let xvfb = Command::new("Xvfb")
        .args([
            display.as_str(),
            "-screen",
            "0",
            "1600x1000x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap_or_else(|e| {
            panic!("this test needs Xvfb ({e}); install it with `sudo apt-get install -y xvfb`")
        });
    std::thread::sleep(Duration::from_millis(800));
    (KillOnDrop(xvfb), display)
}

#[test]
fn window_shows_the_lit_cube_and_the_lamp() {
    let (_xvfb, display) = start_xvfb();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/test-output/window");
    std::fs::create_dir_all(&dir).expect("output dir");
    let shot = dir.join("window.png");
    let _ = std::fs::remove_file(&shot);
    let runtime = dir.join("xdg-runtime");
    std::fs::create_dir_all(&runtime).expect("runtime dir");
    let binary = std::env::var("SHADELAB_WINDOW_BIN")
        .unwrap_or_else(|_| env!("CARGO_BIN_EXE_shadelab").to_owned());

    let mut app = KillOnDrop(
        Command::new(&binary)
            .args(["--reset", "--screenshot-after", "30"])
            .arg(&shot)
            .env("DISPLAY", &display)
            .env("XDG_RUNTIME_DIR", &runtime)
            .env("SHADELAB_DATA_DIR", dir.join("data"))
            .env_remove("WAYLAND_DISPLAY")
            .spawn()
            .expect("start shadelab"),
    );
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
