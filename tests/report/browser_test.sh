#!/usr/bin/env bash
# The report in a real browser (ctest report_browser_*): runs `gaitkit run` on one case into a
# fresh temporary folder, then loads its report.html in headless Chromium from the file
# (browser_check.py: no console errors, every figure drawn with marks or left out with a
# reason, the numbers equal summary.json's) and keeps the screenshot.
#   browser_test.sh GAITKIT SOURCE_DIR SCREENSHOT_DIR CASE
# CASE: a bundled sample (dove_slow, dove_moderate, robot_walk: video in, every figure drawn),
# partial (the first 0.55 s of dove_slow's points: under one whole stride), foot_never_lands
# (dove_slow's points with the right leg sliding forward, never still), or broken (a page with a
# console error and a missing image, which the check must reject).
set -euo pipefail
gaitkit="$1" src="$2" shots="$3" case="$4"
work="$(mktemp -d "${TMPDIR:-/tmp}/gaitkit_browser_${case}_XXXXXX")"
trap 'rm -rf "$work"' EXIT
mkdir -p "$shots"
check=(python3 "$src/tests/report/browser_check.py" --screenshot "$shots/$case.png")
truth="$src/sample_videos/dove_slow/truth_markers.csv"
case "$case" in
  dove_slow|dove_moderate|robot_walk)
    subject="$src/pipelines/dove.yaml"
    [ "$case" = robot_walk ] && subject="$src/pipelines/robot.yaml"
    s="$src/sample_videos/$case"
    "$gaitkit" run --subject "$subject" --camera "$s/camera.yaml" --plane "$s/plane.yaml" \
      --video "$s/video.mp4" -o "$work/out" >"$work/run.txt"
    "${check[@]}" --report "$work/out/report.html" --summary "$work/out/summary.json" \
      --expect-all-figures
    ;;
  partial)
    # Frames 0-32 (0.55 s at 60 fps): each foot lands at most once, so no whole stride.
    awk -F, 'NR == 1 || $1 <= 32' "$truth" >"$work/partial.csv"
    "$gaitkit" run --subject "$src/pipelines/dove.yaml" --markers "$work/partial.csv" \
      -o "$work/out" >"$work/run.txt"
    "${check[@]}" --report "$work/out/report.html" --summary "$work/out/summary.json" \
      --expect-warnings
    grep -q 'class="left-out"' "$work/out/report.html"
    ;;
  foot_never_lands)
    # x_mm is column 8; the right leg's markers sliding forward at 400 mm/s keep its foot from
    # ever standing still (the gait stage's touchdown needs it under 50 mm/s).
    awk -F, 'BEGIN { OFS = "," } NR > 1 && $4 == "right" && $8 != "" { $8 += 400 * $2 } { print }' \
      "$truth" >"$work/lifted.csv"
    "$gaitkit" run --subject "$src/pipelines/dove.yaml" --markers "$work/lifted.csv" \
      -o "$work/out" >"$work/run.txt"
    "${check[@]}" --report "$work/out/report.html" --summary "$work/out/summary.json" \
      --expect-warnings
    grep -q 'never touched down' "$work/out/report.html"
    ;;
  broken)
    printf '%s\n' '<!DOCTYPE html><html><body><section id="warnings" data-warnings="0"></section>' \
      '<img src="missing.png"><script>console.error("broken")</script></body></html>' \
      >"$work/report.html"
    echo '{"quality": {"warnings": []}}' >"$work/summary.json"
    if "${check[@]}" --report "$work/report.html" --summary "$work/summary.json"; then
      echo "the check passed a page with a console error" >&2
      exit 1
    fi
    ;;
  *) echo "unknown case $case" >&2; exit 2 ;;
esac
