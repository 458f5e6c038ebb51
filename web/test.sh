#!/usr/bin/env bash
# The browser test: builds the web app (web/build.sh) and the native binary (the reference
# render), serves web/dist on a free 127.0.0.1 port, and runs web/test/browser.mjs in headless
# Chromium, once with WebGL2 and once with WebGPU. Screenshots go to web/test-output (or
# $SHADELAB_WEB_OUT). SHADELAB_WEB_SKIP_BUILD=1 uses the existing builds;
# SHADELAB_NATIVE_BIN=PATH takes that native binary instead of building one (tests/web_page.rs
# passes cargo's); SHADELAB_WEB_BACKENDS=WebGL2 runs one backend.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
cd "$root"

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

native="${SHADELAB_NATIVE_BIN:-$root/target/release/shadelab}"
if [ -z "${SHADELAB_WEB_SKIP_BUILD:-}" ]; then
    bash "$here/build.sh"
    if [ -z "${SHADELAB_NATIVE_BIN:-}" ]; then
        cargo build --release --bin shadelab
    fi
fi
if [ ! -x /usr/bin/chromium ]; then
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium
fi
if [ ! -d "$here/node_modules/puppeteer-core" ] || [ ! -d "$here/node_modules/pngjs" ]; then
    # The test drives Debian's Chromium: no browser download.
    (cd "$here" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund)
fi

port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
python3 -m http.server --bind 127.0.0.1 --directory "$here/dist" "$port" >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true' EXIT
for _ in $(seq 50); do
    python3 -c "import urllib.request; urllib.request.urlopen('http://127.0.0.1:$port/')" 2>/dev/null && break
    sleep 0.1
done

export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-/tmp/xdg}"
node "$here/test/browser.mjs" "http://127.0.0.1:$port/" \
    "${SHADELAB_WEB_OUT:-$here/test-output}" "$native"
