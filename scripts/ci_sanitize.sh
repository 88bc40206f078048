#!/usr/bin/env bash
# The sanitizer step of CI (.ci/run), two parts, every report fatal:
#   1. The whole suite built with GCC's AddressSanitizer and UndefinedBehaviorSanitizer
#      (GAITKIT_SANITIZE=1 bash scripts/run_tests.sh: -O1, -Werror, into build-sanitize/ or
#      $GAITKIT_BUILD_DIR) and run by ctest with leak checking; ASan, LSan and UBSan all halt
#      on their first report, so any report fails its test.
#   2. Every libFuzzer target for 30 s (scripts/fuzz.sh 0.5: clang, ASan + UBSan, into
#      build-fuzz/); a crash fails the step. GAITKIT_SANITIZE_FUZZ=0 skips this part.
#
# Measured on a quiet 2-core machine (2026-12-23): cold build 15.8 min (252 compiles and
# links), the tests 16.5-18 min; the fuzz part about 9 min with its clang build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
start=$(date +%s)
GAITKIT_SANITIZE=1 bash "$root/scripts/run_tests.sh"
middle=$(date +%s)
if [ "${GAITKIT_SANITIZE_FUZZ:-1}" = 1 ]; then
  # fuzz.sh sets its own ASAN_OPTIONS (allocator_may_return_null for the readers' limits).
  env -u ASAN_OPTIONS -u UBSAN_OPTIONS bash "$root/scripts/fuzz.sh" 0.5
fi
end=$(date +%s)
echo "ci_sanitize: sanitizer suite (build and tests) $((middle - start)) s," \
     "fuzzing $((end - middle)) s"
