#!/usr/bin/env bash
# Fuzzes every text reader with libFuzzer under ASan and UBSan (tests/fuzz/):
#   bash scripts/fuzz.sh MINUTES [TARGET...]
# runs each target (all of them by default) for MINUTES minutes (a decimal is fine: 0.5 is
# CI's 30 s), one after another, on one core, from the seeds in tests/fuzz/corpus/<target>.
# Builds with clang into build-fuzz/ (or $GAITKIT_FUZZ_BUILD_DIR). New inputs that reach new
# code go to build-fuzz/corpus/<target> (the checked-in seeds stay as they are); a crash
# leaves build-fuzz/crashes/<target>/crash-* and makes the script exit 1 after the others ran.
# Put each crash into tests/fuzz/regressions/<target>/ so fuzz_replay_test replays it.
# Only the targets asked for are built, and each links only its readers' sources
# (tests/fuzz/CMakeLists.txt), not the fit/gait/dynamics layers: a cold build of all 14 is
# ~60 compiles. Run it under nice (e.g. nice -n 10) on a shared machine.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
minutes="${1:?usage: scripts/fuzz.sh MINUTES [TARGET...]}"
shift
build_dir="${GAITKIT_FUZZ_BUILD_DIR:-$root/build-fuzz}"
bash "$root/scripts/install_deps.sh"
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$root")}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  mapfile -t targets < <(sed -n '/^set(GAITKIT_FUZZ_TARGETS/,/^)/p' "$root/tests/fuzz/CMakeLists.txt" |
                         sed '1d;$d' | tr -d ' ')
fi
# Optimised (-O2) with debug lines for the reports.
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
  -DGAITKIT_FUZZ=ON -DGAITKIT_SANITIZE=ON -DGAITKIT_WERROR=OFF \
  -DGAITKIT_BUILD_TESTS=OFF -DGAITKIT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build_dir" --target "${targets[@]/#/fuzz_}"
seconds="$(awk -v m="$minutes" 'BEGIN { s = int(m * 60); print (s < 1 ? 1 : s) }')"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
failed=()
for target in "${targets[@]}"; do
  work="$build_dir/corpus/$target" crashes="$build_dir/crashes/$target"
  mkdir -p "$work" "$crashes"
  echo "fuzz: $target for ${seconds} s"
  # -rss_limit_mb: the readers' own memory bounds keep well below it; 2 GB is a bug.
  # -timeout: one input taking 10 s is a hang.
  if ! "$build_dir/tests/fuzz/fuzz_$target" "$work" "$root/tests/fuzz/corpus/$target" \
      -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
      -artifact_prefix="$crashes/" -print_final_stats=1 2>"$build_dir/fuzz_$target.log"; then
    echo "fuzz: $target FAILED; see $build_dir/fuzz_$target.log and $crashes/" >&2
    tail -n 40 "$build_dir/fuzz_$target.log" >&2
    failed+=("$target")
  else
    echo "fuzz: $target $(grep -E "stat::(number_of_executed_units|new_units_added|peak_rss_mb)" \
      "$build_dir/fuzz_$target.log" | tr -s ' \n' ' ')"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: crashes in ${failed[*]}" >&2
  exit 1
fi
