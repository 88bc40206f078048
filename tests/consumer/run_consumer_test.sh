#!/usr/bin/env bash
# ctest install_consumer: `cmake --install` the build into a temporary prefix, build the
# consumer project (tests/consumer) against it with find_package(gaitkit), and run it on
# dove_slow's exact markers. The stride length must match the sample's truth (182 mm) within
# 2 mm: exact markers leave only the footprint estimate (median stance position of a foot
# that the renderer holds still) and the fit's sub-millimetre residual, so 1 % is generous
# for a correct chain and far below what a wrong one (a missing stage, a unit slip) gives.
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/gaitkit_consumer_XXXXXX")"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -f "$work/prefix/lib/cmake/gaitkit/gaitkitConfig.cmake"
test -f "$work/prefix/include/gaitkit/pipeline/trial_fit.h"
test -x "$work/prefix/bin/gaitkit"
test -f "$work/prefix/share/gaitkit/pipelines/Snakefile"
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$source/tests/consumer" -B "$work/build" "${generator[@]}" "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
out="$("$work/build/stride_length" "$work/prefix/share/gaitkit/pipelines/dove.yaml" \
  "$source/sample_videos/dove_slow/truth_markers.csv")"
echo "$out"
stride="$(echo "$out" | awk '/^stride_length_mm/ {print $2}')"
awk -v s="$stride" 'BEGIN { d = s - 182.0; if (d < 0) d = -d; exit !(d <= 2.0) }' || {
  echo "stride length $stride mm is not 182 ± 2 mm (dove_slow truth)"; exit 1; }
