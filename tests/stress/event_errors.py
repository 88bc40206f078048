#!/usr/bin/env python3
"""Every gait event of stress scenes against the truth: which rule timed it, and its error.

A study tool for the gait stage (issue 12, "one rule, not one profile"), not a test: a change
to the event rules moves some scenes' duty factor one way and others' the other way, and
only the events themselves say which rule, profile and frame rate did it. Reads, per scene,
WORK/<scene>/run/events.csv (what stress_scene_test wrote, with GAITKIT_STRESS_WORK=WORK) and
WORK/<scene>/scene/truth.json, and the scene's frame rate and swing profile from
SCENES/<scene>/scene.yaml. Each event is matched to the nearest truth event of its leg and
type; one further than 400 ms from any (about a stride of the slowest scenes) is unmatched
and counted apart.

    python3 tests/stress/event_errors.py SCENES WORK            # the summary per rule
    python3 tests/stress/event_errors.py SCENES WORK --events   # and every event
    python3 tests/stress/event_errors.py S1 W1 S2 W2 ...        # several sets pooled

The summary gives, per (method, event type, frame rate, profile), the count, the median and
the largest absolute error (ms), the mean signed error (ms: > 0 late), and how many miss the
issue's bound (half a frame + 3 ms).
"""

import argparse
import csv
import json
import os
import statistics
import sys

import yaml


def scene_knobs(scene_yaml):
    with open(scene_yaml) as f:
        s = yaml.safe_load(f)
    fps = float(s["camera"]["fps"])
    profile = s.get("gait", {}).get("posture", {}).get("swing_profile", "sin2")
    return fps, profile


def scene_events(scenes_dir, work_dir, scene):
    fps, profile = scene_knobs(os.path.join(scenes_dir, scene, "scene.yaml"))
    with open(os.path.join(work_dir, scene, "scene", "truth.json")) as f:
        truth = json.load(f)["events"]
    rows = []
    with open(os.path.join(work_dir, scene, "run", "events.csv")) as f:
        for e in csv.DictReader(f):
            t = float(e["time_s"])
            same = [x for x in truth if x["leg"] == e["leg"] and x["type"] == e["event"]]
            best = min(same, key=lambda x: abs(x["time_s"] - t)) if same else None
            error_ms = (t - best["time_s"]) * 1000 if best else None
            rows.append({"scene": os.path.join(work_dir, scene), "fps": fps, "profile": profile, "leg": e["leg"],
                         "event": e["event"], "method": e["method"], "time_s": t,
                         "error_ms": error_ms})
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sets", nargs="+", metavar="SCENES WORK",
                        help="pairs: a folder of scene folders (scene.yaml) and the "
                             "GAITKIT_STRESS_WORK of a stress_scene_test run over them")
    parser.add_argument("--events", action="store_true", help="list every event too")
    args = parser.parse_args()
    if len(args.sets) % 2:
        parser.error("give SCENES and WORK folders in pairs")
    rows = []
    for scenes, work in zip(args.sets[::2], args.sets[1::2]):
        for scene in sorted(os.listdir(scenes)):
            if not os.path.exists(os.path.join(work, scene, "run", "events.csv")):
                print(f"{scene}: no run/events.csv in {work}, left out", file=sys.stderr)
                continue
            rows += scene_events(scenes, work, scene)
    if args.events:
        print("scene,fps,profile,leg,event,method,time_s,error_ms")
        for r in rows:
            err = "" if r["error_ms"] is None else f"{r['error_ms']:.1f}"
            print(f"{r['scene']},{r['fps']:g},{r['profile']},{r['leg']},{r['event']},"
                  f"{r['method']},{r['time_s']:.5f},{err}")
        print()
    groups = {}
    unmatched = 0
    for r in rows:
        # An event 400 ms or more from any truth event of its kind is no timing error.
        if r["error_ms"] is None or abs(r["error_ms"]) > 400:
            unmatched += 1
            continue
        key = (r["method"], r["event"], r["fps"], r["profile"])
        groups.setdefault(key, []).append(r["error_ms"])
    print(f"{'method':<16} {'event':<10} {'fps':>5} {'profile':<14} {'n':>4} "
          f"{'median |e|':>10} {'max |e|':>8} {'mean e':>7} {'beyond':>6}")
    for key in sorted(groups):
        method, event, fps, profile = key
        e = groups[key]
        bound = 0.5 * 1000 / fps + 3
        beyond = sum(abs(x) > bound for x in e)
        print(f"{method:<16} {event:<10} {fps:>5g} {profile:<14} {len(e):>4} "
              f"{statistics.median(abs(x) for x in e):>10.1f} {max(abs(x) for x in e):>8.1f} "
              f"{statistics.mean(e):>+7.1f} {beyond:>6}")
    if unmatched:
        print(f"({unmatched} events with no truth event of their kind within 400 ms)")


if __name__ == "__main__":
    main()
