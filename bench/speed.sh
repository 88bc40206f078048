#!/usr/bin/env bash
# The speed bench of issue 14: whole-process times, in one run, against ffmpeg decoding the
# same file, on two files:
#   realistic  10 s of 1280x720 at 60 fps (bench/scenes/dove_10s.yaml, rendered here) re-encoded
#              with sensor noise by x264 at CRF 18 (~20 Mbit/s, like a real camera's file)
#   dove_slow  the bundled sample (79 frames, ~0.75 Mbit/s)
# For each: decode-only (`ffmpeg -i F -f null -`), `gaitkit track`, `gaitkit run` with the
# overlay at its default size (and at full size, --overlay-scale 1), best of $RUNS;
# ratio = decode time / step time (the goals: run >= 0.7, track >= 0.9). The run's own stage times come from its last line. Then
# the fit's time per 1000 frames per leg with the per-frame angle sd (bench/fit_bench, when
# built with -DGAITKIT_BUILD_BENCH=ON; goal <= 0.1 s).
#
#   bash bench/speed.sh                     # uses build/src/cli/gaitkit
#   GAITKIT=/path/to/old/gaitkit bash bench/speed.sh   # the same bench for another build
#   KEEP=/some/dir bash bench/speed.sh      # keep (and reuse) the rendered clip there
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
gaitkit="${GAITKIT:-$root/build/src/cli/gaitkit}"
runs="${RUNS:-3}"
[ -x "$gaitkit" ] || { echo "speed.sh: no gaitkit at $gaitkit (build first)" >&2; exit 2; }
command -v ffmpeg >/dev/null || { echo "speed.sh: ffmpeg is needed (scripts/install_deps.sh)" >&2; exit 2; }
if [ -n "${KEEP:-}" ]; then work="$KEEP"; mkdir -p "$work"; else
  work="$(mktemp -d "${TMPDIR:-/tmp}/gaitkit_speed_XXXXXX")"; trap 'rm -rf "$work"' EXIT; fi
subject="$root/pipelines/dove.yaml"

# best_of VAR COMMAND...: the fastest wall time of $runs runs, in VAR; its CPU time (user +
# system, all threads and child processes) in VAR_cpu, which says what a loaded machine's
# wall time cannot; its output in $work/best.out.
best_of() {
  local var=$1; shift
  local best=1e9 best_cpu=0 line wall cpu
  for _ in $(seq "$runs"); do
    line=$( { TIMEFORMAT='%R %U %S'; time "$@" >"$work/last.out" 2>"$work/last.err"; } 2>&1 ) ||
      { cat "$work/last.err" >&2; return 1; }
    wall=$(awk '{print $1}' <<<"$line"); cpu=$(awk '{print $2 + $3}' <<<"$line")
    if awk -v a="$wall" -v b="$best" 'BEGIN{exit !(a < b)}'; then
      best=$wall best_cpu=$cpu
      cp "$work/last.out" "$work/best.out"
    fi
  done
  printf -v "$var" '%s' "$best"
  printf -v "${var}_cpu" '%s' "$best_cpu"
}

# The realistic clip: rendered once (deterministic for the scene's seed), then re-encoded.
real="$work/realistic"
if [[ " ${FILES:-realistic} " == *" realistic "* && ! -f "$real/video.mp4" ]]; then
  echo "rendering bench/scenes/dove_10s.yaml (600 frames; a few minutes on 2 cores) ..." >&2
  "$gaitkit" synth --scene "$root/bench/scenes/dove_10s.yaml" -o "$work/render" --force >/dev/null
  mkdir -p "$real"
  # Calibrated from the rendered board views, as a user would.
  "$gaitkit" calibrate intrinsics --board checkerboard:9x6:20 \
    --images "$work/render"/calibration/*.jpg -o "$real/camera.yaml" >/dev/null
  "$gaitkit" calibrate plane --camera "$real/camera.yaml" --board checkerboard:9x6:20 \
    --image "$work/render/plane_board.jpg" -o "$real/plane.yaml" >/dev/null
  # Sensor noise varying frame to frame (allf=t), then x264 at CRF 18: about 25 Mbit/s.
  ffmpeg -v error -y -i "$work/render/video.mp4" -vf "noise=alls=7:allf=t" \
    -c:v libx264 -preset veryfast -crf 18 -pix_fmt yuv420p "$real/video.mp4"
fi

bench_file() {
  local name=$1 dir=$2
  local video="$dir/video.mp4" camera="$dir/camera.yaml" plane="$dir/plane.yaml"
  local frames bitrate
  frames=$(ffprobe -v error -select_streams v -count_packets -show_entries stream=nb_read_packets -of csv=p=0 "$video")
  bitrate=$(ffprobe -v error -select_streams v -show_entries stream=bit_rate -of csv=p=0 "$video")
  echo
  echo "== $name: $video ($frames frames, $(awk -v b="$bitrate" 'BEGIN{printf "%.1f", b/1e6}') Mbit/s) =="
  local decode track run run_half decode_cpu track_cpu run_cpu run_half_cpu
  best_of decode ffmpeg -v error -i "$video" -f null -
  best_of track "$gaitkit" track --subject "$subject" --camera "$camera" --plane "$plane" \
    --video "$video" -o "$work/out_track" --force
  best_of run "$gaitkit" run --subject "$subject" --camera "$camera" --plane "$plane" \
    --video "$video" -o "$work/out_run" --force
  local stages; stages=$(grep -o '([a-z].* s)$' "$work/best.out" || true)
  # The other overlay size: full size when the default is `auto` (halved until <= 960 px
  # wide), else (an older build, full size by default) half size.
  local half_stages="" other_scale=""
  if "$gaitkit" run --help 2>/dev/null | grep -q -- "--overlay-scale.*auto"; then
    other_scale=1
  elif "$gaitkit" run --help 2>/dev/null | grep -q -- --overlay-scale; then
    other_scale=0.5
  fi
  if [ -n "$other_scale" ]; then
    best_of run_half "$gaitkit" run --subject "$subject" --camera "$camera" --plane "$plane" \
      --video "$video" -o "$work/out_half" --force --overlay-scale "$other_scale"
    half_stages=$(grep -o '([a-z].* s)$' "$work/best.out" || true)
  fi
  printf '%-34s %8s %8s %8s %8s\n' "step (best of $runs)" "wall s" "fps" "ratio" "cpu s"
  row() { awk -v n="$1" -v t="$2" -v c="$3" -v d="$decode" -v f="$frames" \
    'BEGIN{printf "%-34s %8.2f %8.0f %8.2f %8.2f\n", n, t, f/t, d/t, c}'; }
  row "ffmpeg decode only" "$decode" "$decode_cpu"
  row "gaitkit track" "$track" "$track_cpu"
  row "gaitkit run (overlay, default)" "$run" "$run_cpu"
  [ -n "${run_half:-}" ] && row "gaitkit run (--overlay-scale $other_scale)" "$run_half" "$run_half_cpu"
  echo "run stages: $stages"
  # The fit stage of this real run (not fit_bench's clean leg): its legs are fitted side by
  # side, so the stage is the slowest leg's time; the goal is <= 0.1 s per 1000 frames per leg.
  local fit_s; fit_s=$(grep -o 'fit [0-9.e+-]* s' <<<"$stages" | awk '{print $2}')
  [ -n "$fit_s" ] && awk -v t="$fit_s" -v f="$frames" \
    'BEGIN{printf "run fit stage: %.3f s per 1000 frames (the slowest leg; goal <= 0.1)\n", t*1000/f}'
  [ -n "$half_stages" ] && echo "run stages at --overlay-scale $other_scale: $half_stages"
  return 0
}

for f in ${FILES:-realistic dove_slow}; do
  case $f in
    realistic) bench_file realistic "$real" ;;
    *) bench_file "$f" "$root/sample_videos/$f" ;;
  esac
done

fit_bench="$(dirname "$(dirname "$(dirname "$gaitkit")")")/bench/fit_bench"
echo
if [ -x "$fit_bench" ]; then
  echo "== fit: one leg, 1000 frames (bench/fit_bench) =="
  "$fit_bench" --benchmark_format=console 2>/dev/null | grep -E "BM_FitOneLeg" || true
else
  echo "(no $fit_bench: configure with -DGAITKIT_BUILD_BENCH=ON for the fit's time)"
fi
