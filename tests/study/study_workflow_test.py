#!/usr/bin/env python3
"""`gaitkit study` locally (Snakemake, 2 cores) on the three samples plus one broken row:
three trials finish and the broken row reports its line and column; study/trials.csv equals
each trial's summary.json; summary.csv's mean, SD and 95 % interval are recomputed here;
touching one trial's input reruns only that trial and the study step. Then a second study
whose rows calibrate from board views (tests/study/study_calibration.py)."""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_calibration
import study_common as sc


def check_exports(gaitkit, trial):
    """gaitkit run wrote the three exports; gaitkit export writes the same from the folder's
    markers.csv and joints.csv, and refuses to overwrite without --force. The run's exports
    come from the unrounded values, the CLI's from the CSV tables, which keep 3 decimals
    (confidence) to 6 (time): cells agree within 1e-3."""
    names = ("trial.trc", "angles.mot", "dlc.csv")
    before = {}
    for name in names:
        with open(os.path.join(trial, name)) as f:
            before[name] = f.read()
    refused = subprocess.run([gaitkit, "export", trial, "--format", "mot"], capture_output=True,
                             text=True)
    sc.check(refused.returncode == 1 and "--force" in refused.stderr,
             f"export over an existing file should exit 1 naming --force: {refused.stderr}")
    again = subprocess.run([gaitkit, "export", trial, "--format", "trc,mot,dlc", "--force"],
                           capture_output=True, text=True)
    sc.check(again.returncode == 0, f"gaitkit export failed: {again.stderr}")
    for name in names:
        with open(os.path.join(trial, name)) as f:
            after = f.read()
        a_lines, b_lines = before[name].splitlines(), after.splitlines()
        sc.check(len(a_lines) == len(b_lines), f"{name}: {len(b_lines)} lines, run wrote "
                                               f"{len(a_lines)}")
        for n, (a, b) in enumerate(zip(a_lines, b_lines), 1):
            a_cells, b_cells = re.split("[,\t]", a), re.split("[,\t]", b)
            sc.check(len(a_cells) == len(b_cells), f"{name}:{n}: cells differ: {a!r} / {b!r}")
            for x, y in zip(a_cells, b_cells):
                if x == y:
                    continue
                try:
                    close = abs(float(x) - float(y)) <= 1e-3
                except ValueError:
                    close = False
                sc.check(close, f"{name}:{n}: gaitkit export wrote {y!r} where gaitkit run "
                                f"wrote {x!r}")


def body(gaitkit, source, root):
    manifest = sc.make_study(source, root)
    out = os.path.join(root, "out")
    extra = ["-j", "2", "--snakefile", os.path.join(source, "pipelines", "Snakefile")]
    run, seconds = sc.run_study(gaitkit, manifest, out, extra)
    sc.check_outputs(out, run)
    check_exports(gaitkit, os.path.join(out, "trials", "dove_slow"))
    rerun = sc.check_rerun(gaitkit, manifest, out, root, extra)
    print(f"local study of 3 samples: {seconds:.1f} s wall (2 cores), rerun of one trial "
          f"{rerun:.1f} s")
    calibrated, recalibrated, compared = study_calibration.run_calibration_study(
        gaitkit, source, root, extra)
    print(f"study with shared board views: {calibrated:.1f} s wall (2 cores); {compared} "
          f"summary.json numbers equal the manual calibrate + run; rerun after touching one "
          f"view {recalibrated:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(sc.main(body))
