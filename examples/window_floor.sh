#!/usr/bin/env bash
# examples/window_floor.sh [SECONDS] [ROUNDS]
# The window at its floor (issue 11, item 5): runs the bare-window floor
# (examples/window_floor.rs) and the app (shadelab --reset) in turn, ROUNDS times each (default
# 3), on one Xvfb display of 1600x1000, each timing its frames for SECONDS (default 10) after a
# 2 s warm-up (SHADELAB_FRAME_REPORT), and prints each run's report, then for each program the
# median over its runs of their median and p95 frame intervals, and the ratios app / floor:
# of those, and the median of each round's own ratio (app's median over the floor's just
# before it), which a slow drift of the machine's speed across rounds does not move. Turns alternate so that a change in the
# machine's load hits both alike; the load average is printed before and after: measure when
# it is low. Before each run the machine's CPU use over 2 s is printed ("busy"); with
# QUIET=PERCENT each run first waits (up to 5 minutes) until it is below PERCENT, so that other
# programs' work stays out of the numbers. Needs: Xvfb, a Vulkan driver (llvmpipe will do).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-10}
rounds=${2:-3}
command -v Xvfb >/dev/null || { echo "window_floor.sh: Xvfb missing (apt-get install -y xvfb)" >&2; exit 2; }

cargo build --release --quiet --bin shadelab --example window_floor
target=${CARGO_TARGET_DIR:-target}/release
scratch=$(mktemp -d)
display=:$(( 500 + RANDOM % 400 ))
Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp </dev/null >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill "$xvfb_pid" 2>/dev/null; rm -rf "$scratch"' EXIT
sleep 1
export DISPLAY=$display XDG_RUNTIME_DIR=$scratch SHADELAB_FRAME_REPORT=$seconds
unset WAYLAND_DISPLAY

# Percent of all CPU time used by anything over the next 2 s, from /proc/stat.
busy() {
  local a b
  a=($(head -1 /proc/stat)); sleep 2; b=($(head -1 /proc/stat))
  local total=0 i
  for i in 1 2 3 4 5 6 7 8; do total=$((total + b[i] - a[i])); done
  local idle=$((b[4] - a[4] + b[5] - a[5]))
  echo $((100 * (total - idle) / (total > 0 ? total : 1)))
}

# Waits for a quiet machine when QUIET is set; says how busy it was.
quiet() {
  local b deadline=$((SECONDS + 300))
  b=$(busy)
  while [ -n "${QUIET:-}" ] && [ "$b" -ge "$QUIET" ] && [ "$SECONDS" -lt "$deadline" ]; do
    b=$(busy)
  done
  echo "  busy before: $b %" >&2
}

# One run: its report line, echoed, and "MEDIAN P95" on stdout.
run() {
  quiet
  local line
  line=$("$@" </dev/null 2>/dev/null | grep '^frame report:' || true)
  [ -n "$line" ] || { echo "window_floor.sh: no frame report from $1" >&2; exit 1; }
  echo "  $line" >&2
  sed -E 's/.*median ([0-9.]+) ms, p95 ([0-9.]+) ms.*/\1 \2/' <<<"$line"
}

echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
floor_med=() floor_p95=() app_med=() app_p95=() ratios=()
for round in $(seq "$rounds"); do
  echo "round $round: floor" >&2
  read -r m p < <(run "$target/examples/window_floor")
  floor_med+=("$m") floor_p95+=("$p")
  echo "round $round: app" >&2
  rm -rf "$scratch/data"
  read -r m p < <(SHADELAB_DATA_DIR=$scratch/data run "$target/shadelab" --reset)
  app_med+=("$m") app_p95+=("$p")
  ratios+=("$(awk -v a="$m" -v f="${floor_med[-1]}" 'BEGIN { printf "%.3f", a / f }')")
done
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
# The median of its arguments (the lower middle one of an even count).
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
fm=$(median "${floor_med[@]}") fp=$(median "${floor_p95[@]}")
am=$(median "${app_med[@]}") ap=$(median "${app_p95[@]}")
echo "floor: median $fm ms, p95 $fp ms (runs' medians: ${floor_med[*]})"
echo "app:   median $am ms, p95 $ap ms (runs' medians: ${app_med[*]})"
awk -v am="$am" -v fm="$fm" -v ap="$ap" -v fp="$fp" \
  'BEGIN { printf "ratio app / floor: median %.3f, p95 %.3f\n", am / fm, ap / fp }'
echo "rounds' ratios of medians: ${ratios[*]}; their median $(median "${ratios[@]}")"
