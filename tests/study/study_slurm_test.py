#!/usr/bin/env python3
"""The study workflow through pipelines/profiles/slurm on a one-node SLURM cluster that this
test starts on localhost (tests/study/slurm_cluster.py) and shuts down: the same checks as the
local test (three trials, the broken row's line and column, trials.csv = summary.json, the
rerun of one trial), then the study whose rows calibrate from shared board views
(tests/study/study_calibration.py), its calibrations as SLURM jobs of their own. Skipped
(exit 77) with the reason when the daemons cannot run here."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import slurm_cluster
import study_calibration
import study_common as sc

SKIP = 77


def body(gaitkit, source, root):
    cluster = slurm_cluster.Cluster(os.path.join(root, "slurm"))
    try:
        try:
            env = cluster.start()
        except slurm_cluster.Unavailable as e:
            print(f"SKIPPED: the SLURM daemons cannot run here: {e}")
            return SKIP
        manifest = sc.make_study(source, root)
        out = os.path.join(root, "out")
        extra = ["-j", "4", "--profile", os.path.join(source, "pipelines", "profiles", "slurm"),
                 "--snakefile", os.path.join(source, "pipelines", "Snakefile")]
        run, seconds = sc.run_study(gaitkit, manifest, out, extra, env)
        logs = os.path.join(out, "logs", "slurm")
        jobs = sorted(f for f in os.listdir(logs)) if os.path.isdir(logs) else []
        sc.check(len(jobs) == 3, f"expected one SLURM job per trial (3), found logs {jobs}:\n"
                                 f"{run.stdout[-3000:]}\n{run.stderr[-3000:]}")
        sc.check_outputs(out, run)
        rerun = sc.check_rerun(gaitkit, manifest, out, root, extra, env)
        print(f"SLURM study of 3 samples: {seconds:.1f} s wall (one job per trial), rerun of one "
              f"trial {rerun:.1f} s")
        # Board views calibrated in the workflow, as SLURM jobs of their own: 2 camera and 2
        # plane calibrations and 4 trials, then (after a board view is touched) 1 + 1 + 2 again.
        calibrated, recalibrated, compared = study_calibration.run_calibration_study(
            gaitkit, source, root, extra, env)
        logs = os.path.join(root, "calibration_study", "out", "logs", "slurm")
        jobs = sorted(os.listdir(logs))
        for rule, count in (("calibrate_camera", 3), ("calibrate_plane", 3), ("trial", 6)):
            found = [j for j in jobs if j.startswith(rule + "-")]
            sc.check(len(found) == count, f"expected {count} SLURM jobs of rule {rule}, found "
                                          f"{found}")
        print(f"SLURM study with shared board views: {calibrated:.1f} s wall; {compared} "
              f"summary.json numbers equal the manual calibrate + run; rerun after touching one "
              f"view {recalibrated:.1f} s")
        return 0
    finally:
        cluster.stop()


if __name__ == "__main__":
    sys.exit(sc.main(body))
