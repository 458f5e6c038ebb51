#!/usr/bin/env bash
# Builds the explorer for the browser into web/dist: index.html, the JS glue and the wasm, a
# folder any static host can serve. Installs what it needs the first time (as root, or with
# sudo): Debian's rustc-web toolchain (rustup's toolchains here have no wasm32 standard
# library, so std is built from Debian's sources with -Zbuild-std) and wasm-bindgen-cli at
# the version Cargo.lock pins. The first build takes 10+ minutes on 2 cores; later ones are
# incremental. SHADELAB_WEB_TARGET overrides the cargo target directory (default target-web).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
# Not clippy's driver (.ci/run lints the native build with it): it is rustup's compiler, which
# cannot build against Debian's wasm32 std, nor should it lint wasm-bindgen-cli's install.
unset RUSTC_WORKSPACE_WRAPPER CLIPPY_ARGS

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

if [ ! -x /usr/bin/cargo ] || [ ! -d /usr/lib/rustlib/src/rust/library ]; then
    echo "web/build.sh: installing Debian's rustc-web toolchain (once)" >&2
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
        rustc-web cargo-web rust-web-src rust-web-llvm lld-22
fi

# wasm-bindgen's CLI must match the wasm-bindgen crate exactly.
bindgen_version="$(grep -A1 '^name = "wasm-bindgen"$' Cargo.lock | sed -n 's/^version = "\(.*\)"/\1/p')"
if ! wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $bindgen_version"; then
    echo "web/build.sh: installing wasm-bindgen-cli $bindgen_version (once, about 5 minutes)" >&2
    # Not --locked: its lockfile pins a webpki-roots that no longer builds.
    cargo install wasm-bindgen-cli --version "$bindgen_version"
fi

target="${SHADELAB_WEB_TARGET:-$root/target-web}"
# Debian's cargo by path: rustup's comes first on PATH and has no wasm32 std.
RUSTC_BOOTSTRAP=1 RUSTC=/usr/bin/rustc CARGO_TARGET_DIR="$target" \
    /usr/bin/cargo build --release --target wasm32-unknown-unknown \
    -Zbuild-std=std,panic_abort --bin shadelab

out="$root/web/dist"
mkdir -p "$out"
wasm-bindgen --target web --no-typescript --out-dir "$out" \
    "$target/wasm32-unknown-unknown/release/shadelab.wasm"
cp web/index.html "$out/"
echo "web/build.sh: built $out ($(du -sh "$out/shadelab_bg.wasm" | cut -f1) of wasm)" >&2
