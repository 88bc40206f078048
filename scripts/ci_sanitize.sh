#!/usr/bin/env bash
# CI's sanitizer steps, after scripts/run_tests.sh: the test suite built with ASan and UBSan
# (build-sanitize/), then each libFuzzer target for 30 s (build-fuzz/). Any sanitizer report
# fails the test that raised it (halt_on_error), and any fuzz crash fails the script.
# Time on the 2-core CI machine: see the README's "Sanitizers and fuzzing" section.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
start=$(date +%s)
GAITKIT_SANITIZE=1 bash "$root/scripts/run_tests.sh"
middle=$(date +%s)
bash "$root/scripts/fuzz.sh" 0.5
end=$(date +%s)
echo "ci_sanitize: sanitizer suite $((middle - start)) s, fuzzing $((end - middle)) s"
