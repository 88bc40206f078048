#!/usr/bin/env bash
# The bad-input corpus (issue 17): every case runs the gaitkit binary on one broken input and
# asserts
#   - the exit code: 1 for bad input, 2 for bad usage; never 0, 3 or a signal;
#   - the key words of the message (each must appear, case-insensitive);
#   - that no output is left: the -o folder does not exist or is empty;
#   - that the libraries' noise stays hidden: at most 3 lines on stderr.
# Each case gets its own mktemp -d folder. Usage: run_bad_input.sh GAITKIT_BINARY SOURCE_DIR
# [CASE...]. Exits 1 when a case fails, naming it and showing its output.
set -uo pipefail
gaitkit="${1:?usage: run_bad_input.sh GAITKIT_BINARY SOURCE_DIR [CASE...]}"
src="${2:?usage: run_bad_input.sh GAITKIT_BINARY SOURCE_DIR [CASE...]}"
shift 2
gaitkit="$(realpath "$gaitkit")" src="$(realpath "$src")"
only=("$@")
. "$src/tests/bad_input/cases.sh"

dove="$src/pipelines/dove.yaml"
robot="$src/pipelines/robot.yaml"
sample="$src/sample_videos/dove_slow"
markers="$sample/truth_markers.csv"
import="$src/tests/data/import"

passed=0 failed=0 failures=()
run_case() {  # NAME: calls case_NAME in a fresh folder
  local name="$1"
  dir="$(mktemp -d "${TMPDIR:-/tmp}/gaitkit_bad_input_XXXXXX")"
  out="$dir/out"
  expected_codes="" keywords=() args=()
  "case_$name"
  local stderr_file="$dir/stderr" stdout_file="$dir/stdout" code=0
  (cd "$dir" && timeout 120 "$gaitkit" "${args[@]}" >"$stdout_file" 2>"$stderr_file") || code=$?
  local problems=()
  case " $expected_codes " in
    *" $code "*) ;;
    *) problems+=("exit code $code, expected one of: $expected_codes") ;;
  esac
  if [ "$code" -eq 0 ] || [ "$code" -eq 3 ] || [ "$code" -ge 124 ]; then
    problems+=("exit code $code is success, an internal error, a timeout or a signal")
  fi
  for word in "${keywords[@]}"; do
    if ! grep -qiF -- "$word" "$stderr_file" "$stdout_file"; then
      problems+=("the message lacks '$word'")
    fi
  done
  if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
    problems+=("output left in -o: $(ls -A "$out" | tr '\n' ' ')")
  fi
  local lines
  lines=$(wc -l <"$stderr_file")
  if [ "$lines" -gt 3 ]; then problems+=("$lines lines on stderr (library noise?)"); fi
  if [ ${#problems[@]} -eq 0 ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    failures+=("$name")
    echo "FAIL $name: ${problems[*]}"
    echo "  command: gaitkit ${args[*]}"
    sed 's/^/  stderr: /' "$stderr_file" | head -n 12
  fi
  rm -rf "$dir"
}

# expect CODES KEYWORD... -- ARGS...
expect() {
  expected_codes="$1"
  shift
  keywords=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do keywords+=("$1"); shift; done
  shift
  args=("$@")
}

# edit_markers AWK: the sample's truth markers.csv through an awk program (FS = OFS = ",").
edit_markers() { awk -F, -v OFS=, "$1" "$markers"; }

mapfile -t all_cases < <(declare -F | awk '{print $3}' | sed -n 's/^case_//p')
cases=("${only[@]:-${all_cases[@]}}")
[ ${#only[@]} -eq 0 ] && cases=("${all_cases[@]}")
for name in "${cases[@]}"; do run_case "$name"; done
echo "bad input: $passed of $((passed + failed)) cases passed"
if [ "$failed" -gt 0 ]; then
  echo "failed: ${failures[*]}"
  exit 1
fi
