#!/usr/bin/env bash
# The report's size and load time for a 10 s, 60 fps trial (the issue: under 5 MB, open in
# under 2 s). Renders a 10 s dove walk (small frames: only its points are used), runs
# `gaitkit run` on its true points, then loads report.html in headless Chromium three times and
# prints the page's bytes and the navigation's load-event time (ms) each time. The three
# overlay stills of a video run add about 0.1 MB (dove_slow: 107 kB of base64 JPEG).
#   bench/report_page_bench.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
gaitkit="${1:-$root/build}/src/cli/gaitkit"
work="$(mktemp -d "${TMPDIR:-/tmp}/gaitkit_report_bench_XXXXXX")"
trap 'rm -rf "$work"' EXIT
cat >"$work/scene.yaml" <<SCENE
name: dove_10s
subject: {file: $root/pipelines/dove.yaml, style: bird}
gait: {preset: slow, strides: 23, direction: right, start_x_mm: -2200,
       posture: {hip_height_mm: 100, clearance_mm: 14}}
camera: {width_px: 320, height_px: 180, fps: 60, fx: 290, fy: 290, cx: 160, cy: 90,
         distortion: [0, 0, 0, 0, 0], position_mm: [0, 95, 2600], look_at_mm: [0, 75, 0],
         roll_deg: 0}
imaging: {seed: 11, noise_sd: 2.0, exposure_ms: 4, blur_subframes: 1, supersample: 1}
calibration: {board: "checkerboard:9x6:20", views: 4, plane_board_corner0_mm: [-85, 150]}
SCENE
"$gaitkit" synth --scene "$work/scene.yaml" -o "$work/synth" >/dev/null
"$gaitkit" run --subject "$root/pipelines/dove.yaml" --markers "$work/synth/truth_markers.csv" \
  -o "$work/out" >/dev/null
for i in 1 2 3; do
  python3 "$root/tests/report/browser_check.py" --report "$work/out/report.html" \
    --summary "$work/out/summary.json" --screenshot "$work/shot.png" |
    python3 -c "import json, sys; r = json.loads(sys.stdin.readline()); print(f'run $i: {r[\"bytes\"] / 1e6:.2f} MB, load {r[\"load_ms\"]:.0f} ms, {r[\"drawn\"]}/{r[\"figures\"]} figures')"
done
