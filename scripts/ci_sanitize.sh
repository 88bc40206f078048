#!/usr/bin/env bash
# The sanitizer step: tests built with GCC's AddressSanitizer and UndefinedBehaviorSanitizer
# (-DGAITKIT_SANITIZE=ON, into build-sanitize/ or $GAITKIT_BUILD_DIR), run with leak checking,
# every report fatal (halt_on_error / abort_on_error), so any report fails the step.
#
#   bash scripts/ci_sanitize.sh          CI's subset: the unit tests of the layers below the
#                                        readers (util, geometry, dynamics: the Savitzky-Golay
#                                        smoother of issue 17 among them), built and run alone
#   GAITKIT_SANITIZE_ALL=1 bash scripts/ci_sanitize.sh
#                                        the whole suite (GAITKIT_SANITIZE=1 run_tests.sh),
#                                        then every fuzz target for 30 s (scripts/fuzz.sh 0.5)
#
# Why a subset in CI: the whole library and suite under ASan at -O3 is ~230 translation units,
# several minutes of CPU each for the Eigen/Ceres/OpenCV ones; it has not been shown to build
# and pass inside CI's 90 minutes on 2 cores (see the README's "Sanitizers and fuzzing"). The
# subset below was built and run clean; add a test binary here only once it has been too.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
start=$(date +%s)
if [ "${GAITKIT_SANITIZE_ALL:-0}" = 1 ]; then
  GAITKIT_SANITIZE=1 bash "$root/scripts/run_tests.sh"
  middle=$(date +%s)
  bash "$root/scripts/fuzz.sh" 0.5
  end=$(date +%s)
  echo "ci_sanitize: sanitizer suite $((middle - start)) s, fuzzing $((end - middle)) s"
  exit 0
fi

tests=(util_test geometry_test dynamics_test)
bash "$root/scripts/install_deps.sh"
build_dir="${GAITKIT_BUILD_DIR:-$root/build-sanitize}"
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$root")}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAITKIT_WERROR=ON \
  -DGAITKIT_SANITIZE=ON -DGAITKIT_BUILD_TESTS=ON -DGAITKIT_BUILD_BENCH=OFF "${launcher[@]}" \
  >/dev/null
cmake --build "$build_dir" --target "${tests[@]}"
built=$(date +%s)
for t in "${tests[@]}"; do
  echo "ci_sanitize: $t under ASan + UBSan"
  (cd "$build_dir/tests" && "./$t" --gtest_brief=1)
done
end=$(date +%s)
echo "ci_sanitize: build $((built - start)) s, tests $((end - built)) s (${tests[*]})"
