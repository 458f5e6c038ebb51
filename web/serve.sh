#!/usr/bin/env bash
# Builds the web app (web/build.sh) and serves it on 127.0.0.1 until Ctrl+C.
# PORT overrides the port (default 8080).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
bash "$here/build.sh"
port="${PORT:-8080}"
echo "shadelab: open http://127.0.0.1:$port/ in a browser (WebGPU: Chrome/Edge 113+, Safari 26+, Firefox 141+ on Windows; others fall back to WebGL2)"
cd "$here/dist"
exec python3 -m http.server --bind 127.0.0.1 "$port"
