#!/usr/bin/env python3
"""Snakemake cluster-status: prints running, success or failed for a SLURM job id.

scontrol knows a job for MinJobAge (300 s by default) after it ends; sacct, where the site
keeps accounting, knows it after that. Snakemake polls every few seconds, so scontrol is
asked first and sacct only when scontrol no longer knows the job.
"""
import subprocess
import sys

job = sys.argv[1]
RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
           "RESIZING", "SIGNALING", "STAGE_OUT"}


def state_from_scontrol():
    out = subprocess.run(["scontrol", "show", "job", "-o", job], capture_output=True, text=True)
    if out.returncode != 0:
        return None
    for field in out.stdout.split():
        if field.startswith("JobState="):
            return field.split("=", 1)[1]
    return None


def state_from_sacct():
    out = subprocess.run(["sacct", "-j", job, "-X", "-n", "-P", "-o", "State"],
                         capture_output=True, text=True)
    lines = out.stdout.strip().splitlines() if out.returncode == 0 else []
    return lines[0].split()[0] if lines else None


state = state_from_scontrol() or state_from_sacct()
if state is None:
    print("running")  # not known yet (just submitted): ask again
elif state in RUNNING:
    print("running")
elif state == "COMPLETED":
    print("success")
else:
    print("failed")
