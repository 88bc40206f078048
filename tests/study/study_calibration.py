"""Calibration inside the study workflow (issue 16): rows that give board views
(`board`, `calibration_images`, `plane_image`) instead of camera.yaml / plane.yaml.

The study: dove_slow's video and its DeepLabCut-style pixel points (written here from
truth_markers.csv) share one set of board views (dove_slow's rendered calibration views, a
subset to stay quick), one row's glob matches nothing (a manifest error), one row's "views"
are video frames without a board (the calibration itself fails at run time), and one row gives
its camera.yaml and plane.yaml. Checked: the shared views were calibrated once and both trials
use that camera.yaml and plane.yaml; their results equal a manual `gaitkit calibrate` +
`gaitkit run`; both bad rows report their errors while the rest run; touching a board view
reruns that calibration, its two trials and the study step, and nothing else.
"""
import csv
import glob
import json
import math
import os
import re
import shutil
import subprocess
import time

import study_common as sc

BOARD = "checkerboard:9x6:20"
VIEWS = 5          # of the sample's 12 rendered views (54 corners each): plenty for the 9
                   # intrinsics, one over calibrate's minimum of 4, and half the time of 12
FPS = 60
GLOB_LINE, GLOB_COLUMN = 4, 8     # "calib/nothing_*.jpg" in column 8 (calibration_images)
SHARED_LINES = [2, 3]
MARKERS = ["hip", "knee", "ankle", "foot"]


def write_dlc(truth_markers, path):
    """truth_markers.csv's pixels as a DeepLabCut CSV (bodyparts named like the subject's
    markers, likelihood 1 where visible, empty cells where not): points that need the
    camera and the plane to reach the walking plane."""
    frames = {}
    names = []
    with open(truth_markers, newline="") as f:
        for row in csv.DictReader(f):
            if row["marker"] not in names:
                names.append(row["marker"])
            cells = ([row["u_px"], row["v_px"], "1"] if row["visible"] == "1" else ["", "", ""])
            frames.setdefault(int(row["frame"]), {})[row["marker"]] = cells
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scorer"] + ["DLC_gaitkit_test"] * (3 * len(names)))
        w.writerow(["bodyparts"] + [n for n in names for _ in range(3)])
        w.writerow(["coords"] + ["x", "y", "likelihood"] * len(names))
        for frame in sorted(frames):
            w.writerow([frame] + [c for n in names for c in frames[frame][n]])


def make_study(source, gaitkit, root):
    sample = os.path.join(source, "sample_videos", "dove_slow")
    data = os.path.join(root, "data")
    os.makedirs(os.path.join(data, "calib"))
    os.makedirs(os.path.join(data, "no_board"))
    shutil.copy(os.path.join(source, "pipelines", "dove.yaml"), data)
    for f in ("video.mp4", "camera.yaml", "plane.yaml"):
        shutil.copy(os.path.join(sample, f), data)
    for i in range(VIEWS):
        shutil.copy(os.path.join(sample, "calibration", f"view_{i:02d}.jpg"),
                    os.path.join(data, "calib"))
    shutil.copy(os.path.join(sample, "plane_board.jpg"), os.path.join(data, "calib"))
    write_dlc(os.path.join(sample, "truth_markers.csv"), os.path.join(data, "points.csv"))
    # Four frames of the gait video, small (a board search in vain is slow on full frames):
    # images, but no board in them.
    frames = subprocess.run(["ffmpeg", "-v", "error", "-i", os.path.join(data, "video.mp4"),
                             "-vf", "select=not(mod(n\\,20)),scale=320:-2", "-vsync", "vfr",
                             "-frames:v", "4",
                             os.path.join(data, "no_board", "frame_%02d.jpg")],
                            capture_output=True, text=True)
    sc.check(frames.returncode == 0, f"ffmpeg could not extract frames: {frames.stderr}")
    header = ["trial", "subject", "video", "markers", "camera", "plane", "board",
              "calibration_images", "plane_image", "fps", "condition"]
    views = "data/calib/view_*.jpg"
    plane_image = "data/calib/plane_board.jpg"
    rows = [
        ["shared_video", "data/dove.yaml", "data/video.mp4", "", "", "", BOARD, views,
         plane_image, "", "video"],
        ["shared_points", "data/dove.yaml", "", "data/points.csv", "", "", BOARD, views,
         plane_image, str(FPS), "points"],
        ["bad_glob", "data/dove.yaml", "data/video.mp4", "", "", "", BOARD,
         "data/calib/nothing_*.jpg", plane_image, "", "video"],
        ["no_board", "data/dove.yaml", "data/video.mp4", "", "", "", BOARD, "data/no_board",
         plane_image, "", "video"],
        ["given_files", "data/dove.yaml", "", "data/points.csv", "data/camera.yaml",
         "data/plane.yaml", "", "", "", str(FPS), "points"],
    ]
    manifest = os.path.join(root, "study.csv")
    with open(manifest, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return manifest


def numbers(value, prefix=""):
    """Every number in a JSON value, by its key path (strings such as paths and times are
    left out: they name the folders, which differ)."""
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            out.update(numbers(v, f"{prefix}.{k}"))
        return out
    if isinstance(value, list):
        out = {}
        for i, v in enumerate(value):
            out.update(numbers(v, f"{prefix}[{i}]"))
        return out
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return {prefix: value}
    return {}


def check_same_results(workflow_trial, manual_trial, what):
    with open(os.path.join(workflow_trial, "summary.json")) as f:
        a = numbers(json.load(f))
    with open(os.path.join(manual_trial, "summary.json")) as f:
        b = numbers(json.load(f))
    sc.check(a.keys() == b.keys(), f"{what}: summary.json keys differ: "
                                   f"{sorted(set(a) ^ set(b))[:10]}")
    compared = 0
    for key in a:
        if "timing" in key or "stage_seconds" in key or "wall" in key:
            continue
        x, y = a[key], b[key]
        if isinstance(x, float) and math.isnan(x) and isinstance(y, float) and math.isnan(y):
            continue
        # The same program on the same files: equal to the last bit, up to the JSON printing.
        sc.check(x == y or math.isclose(x, y, rel_tol=1e-12, abs_tol=1e-15),
                 f"{what}: summary.json{key}: workflow {x} != manual {y}")
        compared += 1
    sc.check(compared >= 50, f"{what}: only {compared} numbers compared")
    return compared


def yaml_matrices(path):
    """Every matrix of an OpenCV FileStorage file (camera.yaml's camera matrix and distortion,
    plane.yaml's pose), by name; the timestamps and comments are left out."""
    with open(path) as f:
        text = f.read()
    out = {}
    for m in re.finditer(r"^(\w+): !!opencv-matrix.*?data:\s*\[([^\]]*)\]", text, re.S | re.M):
        out[m.group(1)] = [float(v) for v in m.group(2).replace("\n", " ").split(",")]
    return out


def stamps(out):
    """The files whose rewriting says a step ran: each trial's and calibration's status.json,
    and the study table."""
    files = glob.glob(os.path.join(out, "trials", "*", "status.json"))
    files += glob.glob(os.path.join(out, "calibration", "*", "status.json"))
    files.append(os.path.join(out, "study", "trials.csv"))
    return {os.path.relpath(f, out): os.stat(f).st_mtime_ns for f in files}


def run_calibration_study(gaitkit, source, root, extra, env=None):
    root = os.path.join(root, "calibration_study")
    os.makedirs(root)
    manifest = make_study(source, gaitkit, root)
    out = os.path.join(root, "out")
    run, seconds = sc.run_study(gaitkit, manifest, out, extra, env)
    log = run.stdout + run.stderr
    sc.check(run.returncode == 1, f"gaitkit study should exit 1 (two bad rows), got "
                                  f"{run.returncode}:\n{run.stderr[-3000:]}")
    sc.check(f"study.csv:{GLOB_LINE}: column {GLOB_COLUMN} (calibration_images): the glob "
             f"'data/calib/nothing_*.jpg' matches no files" in run.stderr,
             f"the glob row's error should name line {GLOB_LINE}, column {GLOB_COLUMN}:\n"
             f"{run.stderr[-3000:]}")

    # Calibrated once per distinct set of views: the shared views and the board-less frames.
    cameras = sorted(glob.glob(os.path.join(out, "calibration", "camera-*", "status.json")))
    sc.check(len(cameras) == 2, f"expected 2 camera calibrations, found {cameras}")
    sc.check(log.count("rule calibrate_camera:") == 2,
             f"calibrate_camera should run twice (once per set of views), ran "
             f"{log.count('rule calibrate_camera:')} times")
    statuses = {}
    for path in glob.glob(os.path.join(out, "calibration", "*", "status.json")):
        with open(path) as f:
            statuses[os.path.basename(os.path.dirname(path))] = json.load(f)
    shared = [s for s in statuses.values() if s["kind"] == "camera" and s["status"] == "ok"]
    sc.check(len(shared) == 1 and shared[0]["lines"] == SHARED_LINES,
             f"one shared camera calibration of rows {SHARED_LINES} should succeed: {statuses}")
    failed = [s for s in statuses.values() if s["kind"] == "camera" and s["status"] != "ok"]
    sc.check(len(failed) == 1 and failed[0]["lines"] == [5] and failed[0]["error"],
             f"the board-less views (line 5) should fail with an error: {statuses}")
    camera_file = shared[0]["camera"]
    sc.check(len(shared[0]["command"]) == 9 + VIEWS,
             f"the shared calibration did not get the {VIEWS} views: {shared[0]['command']}")

    trial_status = {}
    for trial in ("shared_video", "shared_points", "no_board", "given_files"):
        with open(os.path.join(out, "trials", trial, "status.json")) as f:
            trial_status[trial] = json.load(f)
    for trial in ("shared_video", "shared_points"):
        command = trial_status[trial]["command"]
        sc.check(trial_status[trial]["status"] == "ok", f"{trial}: {trial_status[trial]}")
        sc.check(command[command.index("--camera") + 1] == camera_file,
                 f"{trial} does not use the shared {camera_file}: {command}")
    plane_files = {trial_status[t]["command"][trial_status[t]["command"].index("--plane") + 1]
                   for t in ("shared_video", "shared_points")}
    sc.check(len(plane_files) == 1, f"the two trials use different plane.yaml: {plane_files}")
    plane_file = plane_files.pop()
    sc.check(trial_status["given_files"]["status"] == "ok", f"given_files: "
                                                           f"{trial_status['given_files']}")
    sc.check(trial_status["no_board"]["status"] == "failed"
             and "camera calibration" in trial_status["no_board"]["error"],
             f"no_board should fail with its calibration's error: {trial_status['no_board']}")

    with open(os.path.join(out, "study", "trials.csv"), newline="") as f:
        trials = {t["trial"]: t for t in csv.DictReader(f)}
    sc.check(sorted(trials) == sorted(trial_status),
             f"trials.csv should hold the four runnable rows: {sorted(trials)}")
    sc.check(trials["no_board"]["status"] != "ok" and "calibration" in trials["no_board"]["error"],
             f"trials.csv should show no_board's calibration error: {trials['no_board']}")
    with open(os.path.join(out, "study", "errors.csv"), newline="") as f:
        errors = list(csv.DictReader(f))
    sc.check(any(e["line"] == str(GLOB_LINE) and e["column"] == str(GLOB_COLUMN)
                 for e in errors), f"errors.csv lacks the glob row: {errors}")
    sc.check(any(e["trial"] == "no_board" for e in errors), f"errors.csv lacks no_board: {errors}")

    # The same as by hand: calibrate the sorted views and the plane, then run each trial.
    data = os.path.join(root, "data")
    manual = os.path.join(root, "manual")
    os.makedirs(manual)
    views = sorted(glob.glob(os.path.join(data, "calib", "view_*.jpg")))
    steps = [
        [gaitkit, "calibrate", "intrinsics", "--board", BOARD, "--images", *views, "-o",
         os.path.join(manual, "camera.yaml")],
        [gaitkit, "calibrate", "plane", "--camera", os.path.join(manual, "camera.yaml"),
         "--board", BOARD, "--image", os.path.join(data, "calib", "plane_board.jpg"), "-o",
         os.path.join(manual, "plane.yaml")],
        [gaitkit, "run", "--subject", os.path.join(data, "dove.yaml"), "--markers",
         os.path.join(data, "points.csv"), "--fps", str(FPS), "--camera",
         os.path.join(manual, "camera.yaml"), "--plane", os.path.join(manual, "plane.yaml"),
         "--treadmill", "none", "-o", os.path.join(manual, "points")],
    ]
    for step in steps:
        done = subprocess.run(step, capture_output=True, text=True)
        sc.check(done.returncode == 0, f"{' '.join(step[:3])} failed: {done.stderr}")
    # The calibrations to the last printed digit (the same program on the same files), then
    # the trial through them. The video trial takes the same two files (checked above); its
    # manual twin is left out to keep the test short.
    for ours, theirs in ((camera_file, "camera.yaml"), (plane_file, "plane.yaml")):
        a = yaml_matrices(os.path.join(out, ours))
        b = yaml_matrices(os.path.join(manual, theirs))
        sc.check(a == b and len(a) >= 2, f"the workflow's {ours} {a} != the manual {b}")
    compared = check_same_results(os.path.join(out, "trials", "shared_points"),
                                  os.path.join(manual, "points"), "shared_points")

    # Rerun: touch one board view. Snakemake 7 compares checksums only for inputs under
    # 100 kB (snakemake/io.py, is_checksum_eligible); the rendered views are larger, so their
    # modification time decides, as for a user's camera images.
    before = stamps(out)
    view = views[0]
    sc.check(os.path.getsize(view) >= 100000, f"{view} is under 100 kB: a touch would not count")
    time.sleep(1.1)
    os.utime(view)
    rerun, rerun_seconds = sc.run_study(gaitkit, manifest, out, extra, env)
    sc.check(rerun.returncode == 1, f"rerun exit {rerun.returncode}:\n{rerun.stderr[-3000:]}")
    after = stamps(out)
    changed = sorted(k for k in before if before[k] != after.get(k))
    shared_id = os.path.basename(os.path.dirname(camera_file))
    plane_id = os.path.basename(os.path.dirname(plane_file))
    expected = sorted([f"calibration/{shared_id}/status.json", f"calibration/{plane_id}/status.json",
                       "trials/shared_video/status.json", "trials/shared_points/status.json",
                       "study/trials.csv"])
    sc.check(changed == expected, f"touching a board view should redo {expected}, redid "
                                  f"{changed}")
    again, _ = sc.run_study(gaitkit, manifest, out, extra, env)
    sc.check(stamps(out) == after, "a run with nothing changed redid a step")
    return seconds, rerun_seconds, compared
