"""Shared by the study workflow tests: a study of the three bundled samples plus one broken
row, run through `gaitkit study`, and the checks on its outputs (DESIGN.md §4, issue 16).

Inputs are copied into a fresh temporary folder so that touching one of them (the rerun
check) never changes the source tree.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

SAMPLES = [  # trial id, sample folder, subject file, free columns
    ("dove_slow", "dove_slow", "dove.yaml", {"bird": "dove1", "condition": "slow"}),
    ("dove_moderate", "dove_moderate", "dove.yaml", {"bird": "dove1", "condition": "moderate"}),
    ("robot_walk", "robot_walk", "robot.yaml", {"bird": "robot1", "condition": "slow"}),
]
BROKEN_LINE = 5          # the broken row is the manifest's 5th line
BROKEN_COLUMN = 4        # its camera cell (column 4) names a file that does not exist
T975_DOF2 = 4.302652729911275  # Student's t, 97.5 %, 2 dof (tables; scipy.stats.t.ppf)


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def make_study(source, root):
    """Copies the samples' inputs under root/data and writes root/study.csv; returns its path."""
    data = os.path.join(root, "data")
    os.makedirs(data)
    for name in ("dove.yaml", "robot.yaml"):
        shutil.copy(os.path.join(source, "pipelines", name), data)
    rows = []
    for trial, folder, subject, free in SAMPLES:
        os.makedirs(os.path.join(data, folder))
        for f in ("video.mp4", "camera.yaml", "plane.yaml"):
            shutil.copy(os.path.join(source, "sample_videos", folder, f),
                        os.path.join(data, folder, f))
        rows.append([trial, f"data/{subject}", f"data/{folder}/video.mp4",
                     f"data/{folder}/camera.yaml", f"data/{folder}/plane.yaml", "none",
                     free["bird"], free["condition"]])
    # The broken row: its camera.yaml does not exist (column 4, line 5).
    rows.append(["broken", "data/dove.yaml", "data/dove_slow/video.mp4",
                 "data/nowhere/camera.yaml", "data/dove_slow/plane.yaml", "none", "dove2", "slow"])
    manifest = os.path.join(root, "study.csv")
    with open(manifest, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial", "subject", "video", "camera", "plane", "treadmill", "bird",
                    "condition"])
        w.writerows(rows)
    return manifest


def run_study(gaitkit, manifest, out, extra, env=None):
    start = time.monotonic()
    run = subprocess.run([gaitkit, "study", manifest, "-o", out, *extra],
                         capture_output=True, text=True, env=env)
    seconds = time.monotonic() - start
    return run, seconds


def summary_value(summary, column):
    """The summary.json value behind a trials.csv column (the same mapping the study step uses,
    written out again here from DESIGN.md's keys)."""
    def at(*keys):
        v = summary
        for k in keys:
            if not isinstance(v, dict) or k not in v:
                return None
            v = v[k]
        return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None
    if column.startswith("table1_"):
        return at("table1", column[len("table1_"):])
    if column in ("stride_length_mm", "stride_length_sd_mm", "step_length_mm",
                  "stride_frequency_hz", "stride_frequency_sd_hz", "velocity_mm_s",
                  "duty_factor", "duty_factor_sd", "double_support_fraction", "strides"):
        return at("gait", column)
    if column == "efficiency_percent":
        return at("energy", "efficiency")
    if column in ("mean_kinetic_energy_mj", "mechanical_power_mw", "contact_time_s",
                  "metabolic_power_w"):
        return at("energy", column)
    if column in ("tracked_fraction", "fit_rms_mm"):
        return at("quality", column)
    if column in ("frames", "fps"):
        return at(column)
    for leg, segments in summary.get("link_lengths_mm", {}).items():
        for segment in segments:
            if column == f"{leg}_{segment}_mm":
                return at("link_lengths_mm", leg, segment)
    for leg, joints in summary.get("angles_deg", {}).items():
        for joint in joints:
            for end in ("min", "max"):
                if column == f"{leg}_{joint}_{end}_deg":
                    return at("angles_deg", leg, joint, end)
    raise Failure(f"trials.csv column {column!r} has no summary.json key the test knows")


NON_NUMERIC = {"trial", "line", "status", "flagged", "bird", "condition", "subject", "source",
               "treadmill", "flags", "error"}


def check_outputs(out, run):
    """The issue's checks on one finished study; returns the parsed trials."""
    check(run.returncode == 1,
          f"gaitkit study should exit 1 (one bad row), got {run.returncode}:\n{run.stderr}")
    check(f"study.csv:{BROKEN_LINE}: column {BROKEN_COLUMN} (camera)" in run.stderr,
          f"the broken row's error should name line {BROKEN_LINE}, column {BROKEN_COLUMN}:\n"
          f"{run.stderr}")
    with open(os.path.join(out, "study", "trials.csv"), newline="") as f:
        trials = list(csv.DictReader(f))
    check([t["trial"] for t in trials] == [s[0] for s in SAMPLES],
          f"trials.csv should hold the three samples, got {[t['trial'] for t in trials]}")
    compared = 0
    for t in trials:
        check(t["status"] == "ok", f"{t['trial']}: status {t['status']}: {t['error']}")
        with open(os.path.join(out, "trials", t["trial"], "summary.json")) as f:
            summary = json.load(f)
        check(t["flags"] == "; ".join(summary["quality"]["warnings"]),
              f"{t['trial']}: flags {t['flags']!r} are not summary.json's warnings")
        for column, cell in t.items():
            if column in NON_NUMERIC:
                continue
            expected = summary_value(summary, column)
            if expected is None or (isinstance(expected, float) and math.isnan(expected)):
                check(cell == "", f"{t['trial']}.{column}: {cell!r}, summary.json has none")
                continue
            # 10 significant digits in the CSV: 1e-9 relative.
            check(cell != "" and math.isclose(float(cell), expected, rel_tol=1e-9, abs_tol=1e-12),
                  f"{t['trial']}.{column}: trials.csv {cell} != summary.json {expected}")
            compared += 1
    check(compared >= 3 * 30, f"only {compared} values compared")

    with open(os.path.join(out, "study", "errors.csv"), newline="") as f:
        errors = list(csv.DictReader(f))
    check(len(errors) == 1 and errors[0]["line"] == str(BROKEN_LINE)
          and errors[0]["column"] == str(BROKEN_COLUMN) and errors[0]["trial"] == "broken",
          f"errors.csv should list the broken row (line 5, column 4): {errors}")

    # summary.csv: mean, SD and the 95 % interval over the three trials, recomputed here.
    with open(os.path.join(out, "study", "summary.csv"), newline="") as f:
        summary_rows = list(csv.DictReader(f))
    values = [float(t["table1_step_length_mm"]) for t in trials]
    mean = sum(values) / 3
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / 2)
    row = [r for r in summary_rows
           if r["group_by"] == "all" and r["quantity"] == "table1_step_length_mm"]
    check(len(row) == 1 and row[0]["n"] == "3", f"summary.csv: no 'all' row of n=3: {row}")
    # Both files round to 10 significant digits: 1e-8 relative covers the two roundings.
    check(math.isclose(float(row[0]["mean"]), mean, rel_tol=1e-8)
          and math.isclose(float(row[0]["sd"]), sd, rel_tol=1e-8)
          and math.isclose(float(row[0]["ci95_half_width"]), T975_DOF2 * sd / math.sqrt(3),
                           rel_tol=2e-5),  # util/stats tabulates t to 4 decimals (4.3027)
          f"summary.csv all/table1_step_length_mm {row[0]} != mean {mean}, sd {sd}")
    groups = {(r["group_by"], r["group"]) for r in summary_rows}
    for g in [("subject", "dove"), ("subject", "robot"), ("condition", "slow"),
              ("condition", "moderate"), ("bird", "dove1"), ("bird", "robot1")]:
        check(g in groups, f"summary.csv has no group {g}")
    slow = [r for r in summary_rows if r["group_by"] == "condition" and r["group"] == "slow"
            and r["quantity"] == "duty_factor"]
    check(slow and slow[0]["n"] == "2", f"condition=slow should hold 2 trials: {slow}")

    with open(os.path.join(out, "study", "report.html")) as f:
        html = f.read()
    for s in SAMPLES:
        check(f"data-trial='{s[0]}'" in html, f"report.html has no row for {s[0]}")
    check("column 4 (camera)" in html, "report.html does not show the broken row's error")
    check(html.count("<svg") >= 3, "report.html draws no angle curves")
    flagged = [t["trial"] for t in trials if t["flagged"] == "1"]
    order = sorted(((html.index(f"data-trial='{s[0]}'"), s[0]) for s in SAMPLES))
    check([name for _, name in order][:len(flagged)] == [t for t in [n for _, n in order]
                                                         if t in flagged],
          f"report.html should list the flagged trials {flagged} first: {order}")
    return trials


def mtimes(out):
    return {s[0]: os.stat(os.path.join(out, "trials", s[0], "summary.json")).st_mtime_ns
            for s in SAMPLES}


def check_rerun(gaitkit, manifest, out, root, extra, env=None):
    """Changing one trial's input reruns that trial and the study step, nothing else.

    The change is a YAML comment appended to its camera.yaml: new content, same calibration.
    (A bare `touch` is not enough with Snakemake 7.8 and later, which keeps the checksums of
    small inputs and reruns only when the content differs.)"""
    before = mtimes(out)
    study_before = os.stat(os.path.join(out, "study", "trials.csv")).st_mtime_ns
    time.sleep(1.1)
    with open(os.path.join(root, "data", "dove_moderate", "camera.yaml"), "a") as f:
        f.write("# checked again by the rerun test\n")
    run, seconds = run_study(gaitkit, manifest, out, extra, env)
    check(run.returncode == 1, f"rerun exit {run.returncode}:\n{run.stderr}")
    after = mtimes(out)
    changed = sorted(t for t in before if before[t] != after[t])
    check(changed == ["dove_moderate"], f"the rerun should redo only dove_moderate, redid {changed}")
    check(os.stat(os.path.join(out, "study", "trials.csv")).st_mtime_ns != study_before,
          "the rerun did not redo the study step")
    # And a third run with nothing changed does nothing at all.
    again, _ = run_study(gaitkit, manifest, out, extra, env)
    check(mtimes(out) == after, "a run with nothing changed redid a trial")
    return seconds


def main(run_body):
    import argparse
    parser = argparse.ArgumentParser()
    parser.add_argument("--gaitkit", required=True)
    parser.add_argument("--source", required=True)
    args = parser.parse_args()
    root = tempfile.mkdtemp(prefix="gaitkit_study_")
    try:
        code = run_body(os.path.abspath(args.gaitkit), os.path.abspath(args.source), root)
    except Failure as e:
        print(f"FAILED: {e}", file=sys.stderr)
        print(f"(outputs kept in {root})", file=sys.stderr)
        return 1
    shutil.rmtree(root, ignore_errors=True)
    return code
