//! A long `shadelab radiosity` run as a job runs it, stderr a pipe: it prints plain progress
//! lines (no carriage returns), and SIGTERM stops it with the solution so far written to
//! `--save-solution`, marked partial, and exit code 143 (128 + SIGTERM).

use std::io::{BufRead as _, BufReader};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use crate::common::fresh_output_dir;

/// The Cornell box with every patch subdivision ×4: some 14,600 patches, minutes to solve.
fn big_box(dir: &std::path::Path) -> PathBuf {
    let cornell = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenes/cornell-box.ron");
    let text = std::fs::read_to_string(cornell).expect("cornell-box.ron");
    let mut big = String::new();
    for line in text.lines() {
        let scaled = line
            .trim()
            .strip_prefix("patch_subdivision: ")
            .and_then(|rest| {
                let n: u32 = rest.trim_end_matches(',').parse().ok()?;
                Some(line.replace(rest, &format!("{},", n * 4)))
            });
        big.push_str(&scaled.unwrap_or_else(|| line.to_owned()));
        big.push('\n');
    }
    assert!(
        big.contains("patch_subdivision: 48,"),
        "the scene changed: {big}"
    );
    let path = dir.join("big-box.ron");
    std::fs::write(&path, big).expect("write the scene");
    path
}

#[test]
fn sigterm_saves_the_partial_solution_after_plain_progress_lines() {
    let dir = fresh_output_dir("radiosity-interrupt");
    let scene = big_box(&dir);
    let csv = dir.join("solution.csv");
    let png = dir.join("image.png");
    let mut child = Command::new(env!("CARGO_BIN_EXE_shadelab"))
        .args([
            "radiosity",
            "--method",
            "raycast",
            "--until",
            "0.00001",
            "--scene",
        ])
        .arg(&scene)
        .arg("--out")
        .arg(&png)
        .arg("--save-solution")
        .arg(&csv)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start shadelab");
    let started = Instant::now();
    let mut stderr = BufReader::new(child.stderr.take().expect("stderr"));
    let mut seen = String::new();
    // Progress within a few seconds of the first shot, as plain lines.
    let mut progress_lines = 0;
    while progress_lines < 2 {
        let mut line = String::new();
        let read = stderr.read_line(&mut line).expect("read stderr");
        assert!(read > 0, "stderr ended before any progress: {seen}");
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "no progress: {seen}"
        );
        seen.push_str(&line);
        if line.starts_with("radiosity: ") && line.contains("steps in") {
            progress_lines += 1;
        }
    }
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status();
    assert!(killed.is_ok_and(|s| s.success()), "kill -TERM");
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut stderr, &mut rest).expect("read stderr");
    seen.push_str(&rest);
    let status = child.wait().expect("wait");
    assert_eq!(status.code(), Some(143), "{seen}");
    assert!(
        !seen.contains('\r'),
        "a terminal's line in a pipe: {seen:?}"
    );
    assert!(seen.contains("stopped by SIGTERM"), "{seen}");
    assert!(seen.contains("marked partial"), "{seen}");
    assert!(!png.exists(), "an image of an unfinished solve");

    let text = std::fs::read_to_string(&csv).expect("the partial solution was written");
    let status_line = text
        .lines()
        .find(|l| l.starts_with("# status: "))
        .expect("a status line");
    assert!(
        status_line.starts_with("# status: partial: stopped by SIGTERM after "),
        "{status_line}"
    );
    let steps: u32 = text
        .lines()
        .find_map(|l| l.strip_prefix("# steps: "))
        .and_then(|s| s.parse().ok())
        .expect("# steps:");
    assert!(steps > 0, "{text:.400}");
    // The rows load as any complete solution's: one per vertex, 12 fields, r,g,b finite.
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let mut rows = 0;
    for record in reader.records() {
        let record = record.expect("a CSV record");
        assert_eq!(record.len(), 12);
        for field in 9..12 {
            let value: f32 = record[field].parse().expect("a number");
            assert!(value.is_finite() && value >= 0.0, "{record:?}");
        }
        rows += 1;
    }
    assert!(rows > 10_000, "{rows} rows");
}
