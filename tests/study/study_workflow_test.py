#!/usr/bin/env python3
"""`gaitkit study` locally (Snakemake, 2 cores) on the three samples plus one broken row:
three trials finish and the broken row reports its line and column; study/trials.csv equals
each trial's summary.json; summary.csv's mean, SD and 95 % interval are recomputed here;
touching one trial's input reruns only that trial and the study step."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import study_common as sc


def body(gaitkit, source, root):
    manifest = sc.make_study(source, root)
    out = os.path.join(root, "out")
    extra = ["-j", "2", "--snakefile", os.path.join(source, "pipelines", "Snakefile")]
    run, seconds = sc.run_study(gaitkit, manifest, out, extra)
    sc.check_outputs(out, run)
    rerun = sc.check_rerun(gaitkit, manifest, out, root, extra)
    print(f"local study of 3 samples: {seconds:.1f} s wall (2 cores), rerun of one trial "
          f"{rerun:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(sc.main(body))
