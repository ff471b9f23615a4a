#!/usr/bin/python3
"""Pass criteria of a deployed construction_site run (compose and namespace tests).

    check_run.py EVAL_BIN WORLD_YAML OUT_DIR ROBOT...

Runs the fleet evaluation (sgraphs-eval --fleet: OUT_DIR/<robot>/report.json and
OUT_DIR/report.json, alignments against ground truth), then checks
each robot: every other robot aligned within 5 cm and 0.5 deg of ground truth, and every
ground-truth room in its map (own or imported). Exit 1 if any check fails.
"""
import json
import subprocess
import sys

MAX_ERROR_M = 0.05
MAX_ERROR_DEG = 0.5


def main():
    eval_bin, world, out, robots = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    failures = []
    result = subprocess.run([eval_bin, "--world", world, "--fleet", out],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        return fail([f"sgraphs-eval --fleet failed ({result.stderr.strip()[-200:]})"])
    agents = json.load(open(f"{out}/report.json"))["agents"]
    for robot in robots:
        report = agents.get(robot, {})
        errors_m = report.get("alignment_error_m", {})
        errors_deg = report.get("alignment_error_deg", {})
        figures = []
        for peer in robots:
            if peer == robot:
                continue
            if peer not in errors_m:
                failures.append(f"{robot}: never aligned with {peer}")
                continue
            figures.append(f"{peer} {errors_m[peer]:.3f} m {errors_deg[peer]:.3f} deg")
            if errors_m[peer] > MAX_ERROR_M or errors_deg[peer] > MAX_ERROR_DEG:
                failures.append(f"{robot} -> {peer}: alignment error {errors_m[peer]:.3f} m "
                                f"{errors_deg[peer]:.3f} deg (limits {MAX_ERROR_M} m, {MAX_ERROR_DEG} deg)")
        rooms, rooms_gt = report.get("rooms_in_map", 0), report.get("rooms_gt", -1)
        if rooms_gt <= 0 or rooms != rooms_gt:
            failures.append(f"{robot}: {rooms} of {rooms_gt} ground-truth rooms in the map")
        print(f"check: {robot}: rooms {rooms}/{rooms_gt}, alignment {', '.join(figures) or 'none'}")
    return fail(failures) if failures else 0


def fail(failures):
    for failure in failures:
        print(f"FAIL {failure}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
