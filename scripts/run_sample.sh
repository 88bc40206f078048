#!/usr/bin/env bash
# The main job on a fresh Debian machine: install what is missing, build in Release, run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install_deps.sh"
# A fresh build skips the tests and benches; a build folder already configured keeps its
# options (turning its tests off left the test binaries stale for the next ctest).
if [ -f "${GAITKIT_BUILD_DIR:-$root/build}/CMakeCache.txt" ]; then
  bash "$root/scripts/build.sh"
else
  bash "$root/scripts/build.sh" -DGAITKIT_BUILD_TESTS=OFF -DGAITKIT_BUILD_BENCH=OFF
fi
# The main job: the whole pipeline on a bundled sample video with its own calibration (track,
# fit, gait, energy); it prints the trial's Table 1 row and writes every output into out/.
sample="$root/sample_videos/dove_slow"
"${GAITKIT_BUILD_DIR:-$root/build}/src/cli/gaitkit" run --subject "$root/pipelines/dove.yaml" \
  --camera "$sample/camera.yaml" --plane "$sample/plane.yaml" --video "$sample/video.mp4" \
  -o "${GAITKIT_OUT_DIR:-$root/out}/dove_slow" --force
# The trial report, written by the run beside its files: open it in a browser.
echo "report: ${GAITKIT_OUT_DIR:-$root/out}/dove_slow/report.html"
