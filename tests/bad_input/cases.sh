# The bad-input cases, one function each (sourced by run_bad_input.sh, which sets $dir (the
# case's own folder), $out (the -o folder that must stay empty), $dove, $robot, $sample,
# $markers (the sample's valid truth markers.csv) and $import (tests/data/import)). Each
# writes its broken input into $dir and calls: expect CODES KEYWORD... -- GAITKIT_ARGS...

fit_on() { expect "$1" "${@:3}" -- fit --subject "$dove" --markers "$2" -o "$out"; }

# --- markers.csv: values (issue 17 items 1, 2, 5) -------------------------------------------
case_markers_1e300() {  # item 1: crashed with SIGSEGV in Clip::Observed
  edit_markers 'NR > 1 && $10 == 1 { $8 = "1e300"; $9 = "1e300" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:" "x_mm" "within"
}
case_markers_constant_1e200() {
  edit_markers 'NR > 1 { $8 = "1e200"; $9 = "1e200" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:2" "x_mm" "plane coordinate"
}
case_markers_all_1e20() {  # item 5: gave link lengths of 0.00 mm
  edit_markers 'NR > 1 { $6 = "1e20"; $7 = "1e20"; $8 = "1e20"; $9 = "1e20" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:2" "u_px" "pixel coordinate"
}
case_markers_pixel_1e300() {
  edit_markers 'NR == 20 { $6 = "1e300" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:20" "u_px"
}
case_markers_frame_2e9() {  # item 2: allocated 15.7 GB
  { cat "$markers"; echo "2000000000,1.0,hip_L,left,hip,1,1,1,1,1,1.000"; } >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:634" "frame" "10000000"
}
case_markers_frame_negative() {
  edit_markers 'NR == 2 { $1 = "-1" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:2" "frame" "whole number"
}
case_markers_frame_fraction() {
  edit_markers 'NR == 10 { $1 = "1.5" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:10" "frame"
}
case_markers_only_frame_40() {  # item 6: said "frame 0 has no rows"
  edit_markers 'NR == 1 || $1 == 40 { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:2" "frame 40" "expected 0"
}
case_markers_frame_gap() {
  edit_markers '$1 != 30 { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:" "frame" "gaps"
}
case_markers_frames_out_of_order() {
  { head -n 1 "$markers"; tail -n +2 "$markers" | sort -t, -k1,1nr; } >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:2" "frame"
}
case_markers_equal_times() {  # item 6: no file or line named
  edit_markers 'NR > 1 { $2 = "0.000000" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:10" "time_s"
}
case_markers_time_jump_at_40() {  # item 6: was reported as "(frame 1)"
  edit_markers 'NR > 1 && $1 >= 40 { $2 = sprintf("%.6f", $2 + 0.5) } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:" "frame 40" "evenly spaced"
}
case_markers_time_within_frame_differs() {
  edit_markers 'NR == 3 { $2 = "0.001" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:3" "time_s"
}
case_markers_confidence_nan() {  # item 5: accepted
  edit_markers 'NR > 1 && $10 == 1 && !done { $11 = "nan"; done = 1 } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:" "confidence"
}
case_markers_confidence_1e308() {  # item 5: accepted
  edit_markers 'NR > 1 && $10 == 1 && !done { $11 = "1e308"; done = 1 } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:" "confidence" "[0, 1]"
}
case_markers_confidence_negative() {
  edit_markers 'NR == 5 { $11 = "-0.5" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:5" "confidence"
}
case_markers_hex_pixel() {  # item 5: u_px written as 0x1F was accepted
  edit_markers 'NR == 7 { $6 = "0x1F" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:7" "u_px" "0x1F"
}
case_markers_duplicate_conflicting() {  # item 5: results shifted without a warning
  { cat "$markers"; } | awk -F, -v OFS=, '{ print } NR == 12 { $8 = $8 + 5; print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:13" "again with different values" "line 12"
}
case_markers_inf() {
  edit_markers 'NR == 9 && $10 == 1 { $8 = "inf" } NR == 9 && $10 == 0 { $10 = 1; $8 = "inf" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:9" "x_mm"
}
case_markers_visible_2() {
  edit_markers 'NR == 4 { $10 = "2" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:4" "visible" "0 or 1"
}
case_markers_wrong_header() {
  edit_markers 'NR == 1 { $6 = "u" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:1" "header"
}
case_markers_short_row() {
  edit_markers 'NR == 6 { NF = 9 } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:6" "columns"
}
case_markers_empty_file() {
  : >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv" "empty"
}
case_markers_header_only() {
  head -n 1 "$markers" >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv" "no data rows"
}
case_markers_unterminated_quote() {
  edit_markers 'NR == 8 { $3 = "\"hip_L" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv:8" "quote"
}
case_markers_nothing_visible() {  # "a trial in which no marker is found at all is an error"
  edit_markers 'NR > 1 { $10 = 0 } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "no marker is visible"
}
case_markers_unknown_marker() {
  edit_markers 'NR > 1 && $3 == "hip_L" { $3 = "wing_L" } { print }' >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "wing_L" "subject"
}
case_markers_missing_file() {
  fit_on 1 "$dir/none.csv" "none.csv" "not found"
}
case_markers_binary() {
  head -c 4096 "$sample/plane_board.jpg" >"$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv"
}
case_markers_huge_file() {  # a reader's memory bound: 257 MiB of CSV is refused unread
  truncate -s 257M "$dir/m.csv"
  fit_on 1 "$dir/m.csv" "m.csv" "MiB"
}

# --- subject files (items 5, 2) -------------------------------------------------------------
subject_fit() { expect "$1" "${@:3}" -- fit --subject "$2" --markers "$markers" -o "$out"; }
case_subject_duplicate_mass_g() {  # item 5: the first value was used
  sed 's/^mass_g: .*/&\nmass_g: 9000/' "$dove" >"$dir/s.yaml"
  grep -c '^mass_g' "$dir/s.yaml" | grep -q 2 || echo "case setup: no mass_g line" >&2
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "mass_g" "twice"
}
case_subject_deleted_segment_line() {  # item 5: the link was renamed and its mass dropped
  grep -v 'name: tibiotarsus' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml" "segments" "knee"
}
case_subject_min_phase_1e300() {  # item 5: overflowed an integer cast
  sed 's/^  min_phase_s: .*/  min_phase_s: 1e300/' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "min_phase_s"
}
case_subject_cost_coefficient_1e300() {  # item 5: printed a metabolic power of 1e300
  sed 's/^  cost_coefficient_j_per_n: .*/  cost_coefficient_j_per_n: 1e300/' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "cost_coefficient_j_per_n"
}
case_subject_stride_fall_fraction_2() {  # a plausibility limit outside its range
  sed 's/^  stride_fall_hip_fraction: .*/  stride_fall_hip_fraction: 2/' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "stride_fall_hip_fraction" "from 0 to 1"
}
case_subject_mass_negative() {
  sed 's/^mass_g: .*/mass_g: -300/' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "mass_g"
}
case_subject_mass_nan() {
  sed 's/^mass_g: .*/mass_g: .nan/' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "mass_g" "non-finite"
}
case_subject_number_1e300() {
  sed 's/^mass_g: .*/mass_g: 1e300/' "$dove" >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "mass_g"
}
case_subject_unknown_key() {
  printf '\nwingspan_mm: 600\n' | cat "$dove" - >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "unknown key" "wingspan_mm"
}
case_subject_not_yaml() {
  printf 'species: [dove\nmass_g: 300\n' >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml:" "not valid YAML"
}
case_subject_huge_list_unknown_key() {  # item 2: 50 MB took 54 s and 5 GB before its error
  { cat "$dove"; echo "junk:"; yes "  - 12345678" | head -n 1000000; } >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml" "MiB"
}
case_subject_deep_nesting() {
  { printf 'species: '; printf '[%.0s' $(seq 1 100); printf ']%.0s' $(seq 1 100); echo; } >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml"
}
case_subject_missing() {
  subject_fit 1 "$dir/none.yaml" "none.yaml" "not found"
}
case_subject_empty() {
  : >"$dir/s.yaml"
  subject_fit 1 "$dir/s.yaml" "s.yaml"
}

# --- usage (exit 2) -------------------------------------------------------------------------
case_usage_run_fps_negative() {  # item 5: run --fps -5 exited 0
  expect 2 "--fps" -- run --subject "$dove" --markers "$markers" --fps -5 -o "$out"
}
case_usage_fit_fps_zero() {
  expect "1 2" "fps" -- fit --subject "$dove" --markers "$markers" --fps 0 -o "$out"
}
case_usage_unknown_subcommand() { expect 2 "subcommand" -- walk --subject "$dove"; }
case_usage_no_subcommand() { expect 2 "" --; }
case_usage_fit_missing_out() { expect 2 "--out" -- fit --subject "$dove" --markers "$markers"; }
case_usage_unknown_option() {
  expect 2 "--speed" -- fit --subject "$dove" --markers "$markers" --speed 3 -o "$out"
}
case_usage_step_overflow() {  # integer overflow in an option
  expect 2 "--step" -- calibrate intrinsics --board checkerboard:9x6:20 --video "$sample/video.mp4" \
    --step 99999999999 -o "$out/camera.yaml"
}
case_usage_dpi_not_integer() {
  expect "1 2" "--dpi" "50..2400" -- calibrate board --board checkerboard:9x6:20 --print "$out/b.png" --dpi 1e300
}
case_usage_run_video_and_markers() {
  expect 2 "video" -- run --subject "$dove" --camera "$sample/camera.yaml" --plane "$sample/plane.yaml" \
    --video "$sample/video.mp4" --markers "$markers" -o "$out"
}

# --- boards (item 2) --------------------------------------------------------------------------
case_board_huge_print() {  # item 2: ran 41 s, then bad_alloc, exit 3
  expect 1 "100000x99999" "200" -- calibrate board --board checkerboard:100000x99999:25 --print "$out/b.pdf"
}
case_board_square_1e300() {
  expect 1 "10000 mm" -- calibrate board --board checkerboard:9x6:1e300 --print "$out/b.pdf"
}
case_board_unknown_type() {
  expect 1 "hexboard" -- calibrate board --board hexboard:9x6:25 --print "$out/b.pdf"
}
case_board_file_duplicate_key() {
  printf 'type: checkerboard\ncols: 9\nrows: 6\nsquare_mm: 25\nsquare_mm: 30\n' >"$dir/b.yaml"
  expect 1 "b.yaml:5" "square_mm" "twice" -- calibrate board --board "$dir/b.yaml" --print "$out/b.pdf"
}

# --- camera.yaml and plane.yaml (item 6) ------------------------------------------------------
plane_calib() {  # calibrate plane reads the camera file first
  expect "$1" "${@:3}" -- calibrate plane --camera "$2" --board checkerboard:9x6:20 \
    --image "$sample/plane_board.jpg" -o "$out/plane.yaml"
}
run_with() {  # CODE CAMERA PLANE KEYWORD...: run on the sample's markers via a pixel file
  expect "$1" "${@:4}" -- run --subject "$dove" --camera "$2" --plane "$3" \
    --markers "$import/dlc_single.csv" --fps 60 -o "$out"
}
case_camera_rows_disagree_with_data() {  # item 6: showed OpenCV's assertion text
  awk '/camera_matrix/ { m = 1 } m && /rows:/ { sub(/3/, "4"); m = 0 } { print }' \
    "$sample/camera.yaml" >"$dir/camera.yaml"
  plane_calib 1 "$dir/camera.yaml" "camera.yaml" "camera_matrix" "rows x cols"
}
case_camera_nan_fx() {
  awk '/camera_matrix/ { m = 1 } m && /data:/ { sub(/\[ *[^,]*,/, "[ .nan,"); m = 0 } { print }' \
    "$sample/camera.yaml" >"$dir/camera.yaml"
  plane_calib 1 "$dir/camera.yaml" "camera.yaml" "camera_matrix" "finite"
}
case_camera_missing_matrix() {
  sed 's/^camera_matrix:/old_camera_matrix:/' "$sample/camera.yaml" >"$dir/camera.yaml"
  plane_calib 1 "$dir/camera.yaml" "camera.yaml" "camera_matrix"
}
case_camera_not_filestorage() {
  printf 'this is not yaml: [\n' >"$dir/camera.yaml"
  plane_calib 1 "$dir/camera.yaml" "camera.yaml"
}
case_camera_width_text() {
  sed 's/^image_width: .*/image_width: wide/' "$sample/camera.yaml" >"$dir/camera.yaml"
  plane_calib 1 "$dir/camera.yaml" "camera.yaml" "image_width" "integer"
}
case_plane_nan_rotation() {  # item 6: "pixel (640,360) does not see the walking plane"
  awk '/^rvec/ { m = 1 } m && /data:/ { sub(/\[ *[^,]*,/, "[ .nan,"); m = 0 } { print }' \
    "$sample/plane.yaml" >"$dir/plane.yaml"
  run_with 1 "$sample/camera.yaml" "$dir/plane.yaml" "plane.yaml" "rvec" "finite"
}
case_plane_rows_disagree_with_data() {
  awk '/^tvec/ { m = 1 } m && /rows:/ { sub(/3/, "2"); m = 0 } { print }' \
    "$sample/plane.yaml" >"$dir/plane.yaml"
  run_with 1 "$sample/camera.yaml" "$dir/plane.yaml" "plane.yaml" "tvec"
}
case_plane_parser_hang() {  # fuzz_plane_yaml: OpenCV 4.6's YAML parser loops for ever on it
  printf '%%YAML:1.0\n---\n  a: 1\n --\n  -\n' >"$dir/plane.yaml"
  run_with 1 "$sample/camera.yaml" "$dir/plane.yaml" "plane.yaml" "did not finish"
}
case_plane_missing_rvec() {
  sed 's/^rvec:/old_rvec:/' "$sample/plane.yaml" >"$dir/plane.yaml"
  run_with 1 "$sample/camera.yaml" "$dir/plane.yaml" "plane.yaml" "rvec"
}

# --- DeepLabCut, DLTdv and the mapping ---------------------------------------------------------
dlc_fit() {
  expect "$1" "${@:3}" -- fit --subject "$dove" --markers "$2" --camera "$sample/camera.yaml" \
    --plane "$sample/plane.yaml" --fps 60 -o "$out"
}
case_dlc_likelihood_nan() {  # item 5: confidence nan accepted
  awk -F, -v OFS=, 'NR == 5 { $4 = "nan" } { print }' "$import/dlc_single.csv" >"$dir/d.csv"
  dlc_fit 1 "$dir/d.csv" "d.csv:5" "likelihood"
}
case_dlc_likelihood_1e308() {
  awk -F, -v OFS=, 'NR == 5 { $4 = "1e308" } { print }' "$import/dlc_single.csv" >"$dir/d.csv"
  dlc_fit 1 "$dir/d.csv" "d.csv:5" "likelihood" "[0, 1]"
}
case_dlc_frame_beyond_limit() {
  awk -F, -v OFS=, 'NR == 5 { $1 = "img99999999.png" } { print }' "$import/dlc_single.csv" >"$dir/d.csv"
  dlc_fit 1 "$dir/d.csv" "d.csv:5" "frame" "10000000"
}
case_dlc_x_1e300() {
  awk -F, -v OFS=, 'NR == 6 { $2 = "1e300" } { print }' "$import/dlc_single.csv" >"$dir/d.csv"
  dlc_fit 1 "$dir/d.csv" "d.csv:6" "hip_L x" "pixel"
}
case_dlc_duplicate_frame() {
  awk '{ print } NR == 5 { print }' "$import/dlc_single.csv" >"$dir/d.csv"
  dlc_fit 1 "$dir/d.csv" "d.csv:6" "again"
}
case_dlc_hex_value() {
  awk -F, -v OFS=, 'NR == 6 { $3 = "0x1F" } { print }' "$import/dlc_single.csv" >"$dir/d.csv"
  dlc_fit 1 "$dir/d.csv" "d.csv:6" "0x1F"
}
case_dltdv_x_1e300() {
  awk -F, -v OFS=, 'NR == 3 { $1 = "1e300" } { print }' "$import/dltdv_xypts.csv" >"$dir/x.csv"
  expect 1 "x.csv:3" "pt1_cam1_X" -- fit --subject "$dove" --markers "$dir/x.csv" \
    --mapping "$import/mapping_dltdv.yaml" --camera "$sample/camera.yaml" --plane "$sample/plane.yaml" -o "$out"
}
case_dltdv_bad_header() {
  sed '1s/pt1_cam1_X/pt1_camX_X/' "$import/dltdv_xypts.csv" >"$dir/x.csv"
  expect 1 "x.csv" -- fit --subject "$dove" --markers "$dir/x.csv" \
    --mapping "$import/mapping_dltdv.yaml" --camera "$sample/camera.yaml" --plane "$sample/plane.yaml" -o "$out"
}
case_mapping_duplicate_key() {
  { cat "$import/mapping_dltdv.yaml"; echo "fps: 30"; } >"$dir/map.yaml"
  expect 1 "map.yaml:" "fps" "twice" -- fit --subject "$dove" --markers "$import/dltdv_xypts.csv" \
    --mapping "$dir/map.yaml" --camera "$sample/camera.yaml" --plane "$sample/plane.yaml" -o "$out"
}

# --- videos (items 5, 6) ---------------------------------------------------------------------
case_video_not_a_video() {  # item 6: 7-10 lines of FFmpeg and GStreamer noise came first
  printf 'not a video\n' >"$dir/video.mp4"
  expect 1 "video.mp4" -- track --subject "$dove" --camera "$sample/camera.yaml" \
    --plane "$sample/plane.yaml" --video "$dir/video.mp4" -o "$out"
}
case_video_truncated_header() {
  head -c 2000 "$sample/video.mp4" >"$dir/video.mp4"
  expect 1 "video.mp4" -- track --subject "$dove" --camera "$sample/camera.yaml" \
    --plane "$sample/plane.yaml" --video "$dir/video.mp4" -o "$out"
}
case_video_colour_matches_background() {  # issue 12: a rule covering every colour of the frame
  sed 's/joint: knee,  size_mm: 6, color: {hue: 30,  hue_tol: 6, sat_min: 120, val_min: 120}/joint: knee,  size_mm: 6, color: {hue: 90,  hue_tol: 90, sat_min: 0, val_min: 0}/' \
    "$dove" >"$dir/s.yaml"
  expect 1 "knee_L" "matches the background" "s.yaml" -- track --subject "$dir/s.yaml" \
    --camera "$sample/camera.yaml" --plane "$sample/plane.yaml" --video "$sample/video.mp4" -o "$out"
}
case_video_wrong_subject() {  # item 5: robot.yaml on the dove video: 0 % tracked, exit 0
  expect 1 "no marker" "robot.yaml" -- track --subject "$robot" --camera "$sample/camera.yaml" \
    --plane "$sample/plane.yaml" --video "$sample/video.mp4" -o "$out"
}

# --- scene files ----------------------------------------------------------------------------
case_scene_duplicate_key() {
  sed "s#file: ../../pipelines/#file: $src/pipelines/#; s/^  fps: 60/  fps: 60\n  fps: 30/" \
    "$sample/scene.yaml" >"$dir/scene.yaml"
  expect 1 "scene.yaml:" "fps" "twice" -- synth --scene "$dir/scene.yaml" -o "$out"
}
case_scene_fps_1e300() {
  sed "s#file: ../../pipelines/#file: $src/pipelines/#; s/^  fps: 60/  fps: 1e300/" \
    "$sample/scene.yaml" >"$dir/scene.yaml"
  expect 1 "scene.yaml:" "fps" -- synth --scene "$dir/scene.yaml" -o "$out"
}
case_scene_missing_subject() {
  sed "s#file: ../../pipelines/dove.yaml#file: nowhere.yaml#" "$sample/scene.yaml" >"$dir/scene.yaml"
  expect 1 "nowhere.yaml" "not found" -- synth --scene "$dir/scene.yaml" -o "$out"
}
