#!/usr/bin/env bash
# The sanitizer step of CI (.ci/run), two parts, every report fatal:
#   1. Unit tests built with GCC's AddressSanitizer and UndefinedBehaviorSanitizer
#      (-DGAITKIT_SANITIZE=ON, Release -O3, -Werror, into build-sanitize/ or $GAITKIT_BUILD_DIR)
#      and run with leak checking (halt_on_error / abort_on_error, so any report fails).
#   2. Every libFuzzer target for 30 s (scripts/fuzz.sh 0.5: clang, ASan + UBSan, into
#      build-fuzz/); a crash fails the step. GAITKIT_SANITIZE_FUZZ=0 skips this part.
#
#   bash scripts/ci_sanitize.sh          CI: the unit-test subset below, then the fuzz runs
#   GAITKIT_SANITIZE_ALL=1 bash scripts/ci_sanitize.sh
#                                        the whole suite (GAITKIT_SANITIZE=1 run_tests.sh)
#                                        instead of the subset, then the fuzz runs
#
# Why a subset: the whole library and suite under ASan at -O3 is ~190 GCC compiles, many of
# them Eigen/Ceres/OpenCV translation units of 30-60 s of CPU each under ASan; with the plain
# suite and the fuzz runs it has not been shown to build and pass inside CI's 90 minutes on 2
# cores (see the README's "Sanitizers and fuzzing"). Each binary below was built and run clean
# (no report, no leak); add one here only once it has been too.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
start=$(date +%s)
fuzz() {
  if [ "${GAITKIT_SANITIZE_FUZZ:-1}" = 1 ]; then
    # fuzz.sh sets its own ASAN_OPTIONS (allocator_may_return_null for the readers' limits).
    env -u ASAN_OPTIONS -u UBSAN_OPTIONS bash "$root/scripts/fuzz.sh" 0.5
  fi
}
if [ "${GAITKIT_SANITIZE_ALL:-0}" = 1 ]; then
  GAITKIT_SANITIZE=1 bash "$root/scripts/run_tests.sh"
  middle=$(date +%s)
  fuzz
  end=$(date +%s)
  echo "ci_sanitize: sanitizer suite $((middle - start)) s, fuzzing $((end - middle)) s"
  exit 0
fi

tests=(util_test geometry_test dynamics_test camera_test video_test)
bash "$root/scripts/install_deps.sh"
build_dir="${GAITKIT_BUILD_DIR:-$root/build-sanitize}"
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$root")}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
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
tested=$(date +%s)
fuzz
end=$(date +%s)
echo "ci_sanitize: build $((built - start)) s, tests $((tested - built)) s (${tests[*]})," \
     "fuzzing $((end - tested)) s"
