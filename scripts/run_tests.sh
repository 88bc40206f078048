#!/usr/bin/env bash
# The test suite on a fresh Debian machine: install what is missing, build everything in
# Release with warnings as errors, run every test through ctest.
# GAITKIT_SANITIZE=1 builds into build-sanitize/ with ASan and UBSan instead.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/install_deps.sh"
if [ "${GAITKIT_SANITIZE:-0}" = 1 ]; then
  export GAITKIT_BUILD_DIR="${GAITKIT_BUILD_DIR:-$root/build-sanitize}"
  # Every report fails its test: ASan and LSan abort by default, UBSan only prints unless told.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:halt_on_error=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  bash "$root/scripts/build.sh" -DGAITKIT_SANITIZE=ON -DGAITKIT_BUILD_TESTS=ON -DGAITKIT_BUILD_BENCH=OFF
else
  bash "$root/scripts/build.sh" -DGAITKIT_SANITIZE=OFF -DGAITKIT_BUILD_TESTS=ON
fi
cd "${GAITKIT_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "$(nproc)"
