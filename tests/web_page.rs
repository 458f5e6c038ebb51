//! The explorer as a web page, in a real browser: `web/test.sh` builds the wasm app
//! (`web/build.sh`), serves it on a local port and drives headless Chromium through it, once
//! on WebGL2 and once on WebGPU (web/test/browser.mjs says what each launch checks and with
//! which tolerances against `shadelab render`, the binary cargo built with this test).
//!
//! The first run installs what the web build needs, as root or with sudo (Debian's rustc-web
//! toolchain, wasm-bindgen-cli at Cargo.lock's version, Chromium, puppeteer-core): without
//! them, or without permission to install them, this test fails and the script's output says
//! which step failed. The first wasm build takes 10–20 minutes on 2 cores; later ones reuse
//! `target-web/`. The script's own output goes straight to the terminal, so that a long build
//! shows its progress.

use std::path::Path;
use std::process::Command;

#[test]
fn the_web_page_renders_and_matches_the_native_render_on_webgl2_and_webgpu() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let status = Command::new("bash")
        .arg(root.join("web/test.sh"))
        .current_dir(root)
        // The native reference render: the binary built with this test (test.sh would
        // otherwise run `cargo build`, which waits on this cargo's lock of target/).
        .env("SHADELAB_NATIVE_BIN", env!("CARGO_BIN_EXE_shadelab"))
        .status()
        .unwrap_or_else(|e| panic!("cannot run bash web/test.sh: {e}"));
    assert!(
        status.success(),
        "web/test.sh failed ({status}); its output above says which step and why. On a \
         machine without the web toolchain it installs Debian's rustc-web, cargo-web, \
         rust-web-src, rust-web-llvm, lld-22 and chromium with apt-get (as root or with sudo) \
         and wasm-bindgen-cli with cargo install"
    );
}
