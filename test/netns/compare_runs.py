#!/usr/bin/python3
"""Compares the final maps of two runs of one scenario and seed (a fault run against a fault-free one).

    compare_runs.py REF_DIR RUN_DIR ROBOT... [--peer-left PEER] [--json FILE]

Reads each robot's outputs (ROBOT/map.json, alignments.json, trajectory.tum) in both run
directories and checks, per robot:
  - rooms: the same rooms, own and imported (per source agent, matched by nearest centre), each
    centre within 2 cm of the reference's;
  - wall planes: the same planes per source agent, normals within 0.2 deg, and the plane within
    2 cm of the reference's where the reference wall is (the two planes' signed distances at the
    centre of the reference plane's segments, or of its extent for a horizontal plane, differ by
    at most 2 cm); a peer's walls, at the revision it last sent, within 5 cm / 0.5 deg;
  - alignments: every peer the reference aligned, within 2 cm and 0.2 deg
    (T_ref^-1 * T_run at the peer's map origin);
  - no duplicated vertex: rooms and planes unique per (source agent, id), no two rooms of the
    map with centres closer than 0.5 m, keyframe stamps strictly increasing.
--peer-left PEER: PEER left the run for good before the end; the rooms and planes imported from
it must each match one of the reference's (kept, frozen at its last alignment), at least one of
its rooms must be there, and they may be fewer. Exit 1 if any check fails; --json writes the figures.
"""
import argparse
import json
import math
import os
import sys

MAX_OFFSET_M = 0.02
MAX_ANGLE_DEG = 0.2
MIN_ROOM_SEPARATION_M = 0.5
MAX_PAIR_M = 1.0  # a room or wall this far from any of the other run's has no counterpart
# A peer's walls in a map are at the revision the peer last sent, and a peer sends a wall again
# only once it turned by publish.angle_deg (1 deg) or moved by publish.distance_m (2 cm): which
# revision was sent last differs from run to run (and a peer that left sends none after), so
# imported walls are compared this much more loosely than the robot's own.
PEER_WALL_FACTOR = 2.5


def load(run, robot):
    path = os.path.join(run, robot)
    mapping = json.load(open(os.path.join(path, "map.json")))
    alignments_path = os.path.join(path, "alignments.json")
    alignments = json.load(open(alignments_path)) if os.path.exists(alignments_path) else {}
    stamps = []
    trajectory = os.path.join(path, "trajectory.tum")
    if os.path.exists(trajectory):
        stamps = [float(line.split()[0]) for line in open(trajectory) if line.strip()]
    return mapping, alignments, stamps


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def norm(v):
    return math.sqrt(sum(x * x for x in v))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def angle_deg(n1, n2):
    c = dot(n1, n2) / (norm(n1) * norm(n2))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def plane_centre(plane):
    points = [p for segment in plane.get("segments", []) for p in segment]
    if not points:
        points = [plane.get("min", [0, 0, 0]), plane.get("max", [0, 0, 0])]
    return [sum(p[i] for p in points) / len(points) for i in range(3)]


def plane_offset(ref, run):
    """How far apart the two planes are where the reference's wall is (its points' centre)."""
    c = plane_centre(ref)
    return abs((dot(run["n"], c) + run["d"]) - (dot(ref["n"], c) + ref["d"]))


def greedy_match(ref_items, run_items, cost, max_cost=math.inf):
    """Pairs each reference item with the cheapest unused run item: [(ref, run or None)]."""
    used, pairs = set(), []
    for r in ref_items:
        best, best_cost = None, max_cost
        for i, x in enumerate(run_items):
            if i in used:
                continue
            c = cost(r, x)
            if c < best_cost:
                best, best_cost = i, c
        if best is not None:
            used.add(best)
        pairs.append((r, run_items[best] if best is not None else None))
    return pairs


def by_source(items):
    out = {}
    for item in items:
        out.setdefault(item["source_agent"], []).append(item)
    return out


def rotation(q):
    x, y, z, w = q["qx"], q["qy"], q["qz"], q["qw"]
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def transform_difference(a, b):
    """Translation (m) and rotation (deg) of a^-1 * b for two poses {x, y, z, qx, qy, qz, qw}."""
    Ra, Rb = rotation(a), rotation(b)
    dt = [b["x"] - a["x"], b["y"] - a["y"], b["z"] - a["z"]]
    t = [sum(Ra[k][i] * dt[k] for k in range(3)) for i in range(3)]  # Ra^T (tb - ta)
    trace = sum(Ra[k][i] * Rb[k][i] for i in range(3) for k in range(3))  # trace(Ra^T Rb)
    return norm(t), math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1.0) / 2.0))))


def pair_up(robot, layer, source, ref, run, subset, cost, max_cost, failures):
    """Matched (reference, run) pairs of one layer ("room", "plane") of one source agent; counts that
    differ and items with no counterpart are failures. With `subset` every run item needs a
    reference one, not the other way round."""
    if subset:
        pairs = [(r, x) for x, r in greedy_match(run, ref, lambda a, b: cost(b, a), max_cost)]
    else:
        if len(run) != len(ref):
            failures.append(f"{robot}: {len(run)} {layer}s of {source}, the reference has {len(ref)}")
        pairs = greedy_match(ref, run, cost, max_cost)
    for r, x in pairs:
        if r is None or x is None:
            missing = r if r is not None else x
            failures.append(f"{robot}: {layer} {missing['id']} of {source} has no counterpart "
                            f"({'missing from the run' if r is not None else 'not in the reference'})")
    return [(r, x) for r, x in pairs if r is not None and x is not None]


def compare_rooms(robot, source, ref, run, subset, failures, figures):
    if subset and not run:
        failures.append(f"{robot}: no room of {source} kept")
    pairs = pair_up(robot, "room", source, ref, run, subset, lambda a, b: norm(sub(a["centre"], b["centre"])),
                    MAX_PAIR_M, failures)
    worst = 0.0
    for r, x in pairs:
        d = norm(sub(r["centre"], x["centre"]))
        worst = max(worst, d)
        if d > MAX_OFFSET_M or r["kind"] != x["kind"]:
            failures.append(f"{robot}: room {x['id']} of {source} {d * 100:.1f} cm from the reference's "
                            f"room {r['id']} ({x['kind']} vs {r['kind']})")
    figures[f"rooms_{source}"] = {"reference": len(ref), "run": len(run), "worst_centre_m": worst}


def compare_planes(robot, source, ref, run, subset, failures, figures):
    def cost(a, b):
        if a["kind"] != b["kind"]:
            return math.inf
        return (angle_deg(a["n"], b["n"]) / MAX_ANGLE_DEG + plane_offset(a, b) / MAX_OFFSET_M +
                norm(sub(plane_centre(a), plane_centre(b))))

    max_cost = 10.0 / MAX_ANGLE_DEG + MAX_PAIR_M / MAX_OFFSET_M + MAX_PAIR_M  # 10 deg, 1 m apart
    pairs = pair_up(robot, "plane", source, ref, run, subset, cost, max_cost, failures)
    max_m, max_deg = (MAX_OFFSET_M, MAX_ANGLE_DEG) if source == robot else \
        (PEER_WALL_FACTOR * MAX_OFFSET_M, PEER_WALL_FACTOR * MAX_ANGLE_DEG)
    worst_m = worst_deg = 0.0
    for r, x in pairs:
        offset = plane_offset(r, x)
        angle = angle_deg(r["n"], x["n"])
        worst_m, worst_deg = max(worst_m, offset), max(worst_deg, angle)
        if offset > max_m or angle > max_deg:
            failures.append(f"{robot}: plane {x['id']} of {source} {offset * 100:.1f} cm / {angle:.2f} deg "
                            f"from the reference's plane {r['id']}")
    figures[f"planes_{source}"] = {"reference": len(ref), "run": len(run), "worst_offset_m": worst_m,
                                   "worst_angle_deg": worst_deg}


def duplicates(robot, mapping, stamps, failures):
    for layer in ("rooms", "planes"):
        keys = [(v["source_agent"], v["id"]) for v in mapping[layer]]
        for key in sorted(set(k for k in keys if keys.count(k) > 1)):
            failures.append(f"{robot}: {layer[:-1]} {key[1]} of {key[0]} appears {keys.count(key)} times")
    rooms = mapping["rooms"]
    for i in range(len(rooms)):
        for j in range(i + 1, len(rooms)):
            d = norm(sub(rooms[i]["centre"][:2], rooms[j]["centre"][:2]))
            if d < MIN_ROOM_SEPARATION_M:
                failures.append(f"{robot}: rooms {rooms[i]['source_agent']}:{rooms[i]['id']} and "
                                f"{rooms[j]['source_agent']}:{rooms[j]['id']} {d:.2f} m apart (one room twice)")
    for before, after in zip(stamps, stamps[1:]):
        if after <= before:
            failures.append(f"{robot}: keyframe stamps not increasing ({before} then {after})")
            break


def compare(ref_dir, run_dir, robot, peer_left, failures):
    figures = {}
    ref_map, ref_alignments, ref_stamps = load(ref_dir, robot)
    run_map, run_alignments, run_stamps = load(run_dir, robot)
    figures["keyframes"] = {"reference": len(ref_stamps), "run": len(run_stamps)}
    ref_rooms, run_rooms = by_source(ref_map["rooms"]), by_source(run_map["rooms"])
    ref_planes, run_planes = by_source(ref_map["planes"]), by_source(run_map["planes"])
    for source in sorted(set(ref_rooms) | set(run_rooms)):
        compare_rooms(robot, source, ref_rooms.get(source, []), run_rooms.get(source, []), source == peer_left,
                      failures, figures)
    for source in sorted(set(ref_planes) | set(run_planes)):
        compare_planes(robot, source, ref_planes.get(source, []), run_planes.get(source, []),
                       source == peer_left, failures, figures)
    for peer, ref in ref_alignments.items():
        run = run_alignments.get(peer)
        if run is None:
            failures.append(f"{robot}: not aligned with {peer} (the reference is)")
            continue
        dt, dr = transform_difference(ref["T_self_peer"], run["T_self_peer"])
        figures[f"alignment_{peer}"] = {"translation_m": dt, "rotation_deg": dr}
        if dt > MAX_OFFSET_M or dr > MAX_ANGLE_DEG:
            failures.append(f"{robot} -> {peer}: alignment {dt * 100:.1f} cm / {dr:.2f} deg from the reference's")
    duplicates(robot, run_map, run_stamps, failures)
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("ref")
    parser.add_argument("run")
    parser.add_argument("robots", nargs="+")
    parser.add_argument("--peer-left", help="a peer that left for good before the end of the run")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args()
    failures, report = [], {}
    for robot in args.robots:
        try:
            report[robot] = compare(args.ref, args.run, robot, args.peer_left, failures)
        except (OSError, ValueError, KeyError) as e:
            failures.append(f"{robot}: cannot read its outputs ({e})")
            continue
        summary = ", ".join(
            f"{k} {v['run']}/{v['reference']}" for k, v in report[robot].items() if k.startswith("rooms_"))
        aligned = ", ".join(f"{k[10:]} {v['translation_m'] * 100:.2f} cm {v['rotation_deg']:.3f} deg"
                            for k, v in report[robot].items() if k.startswith("alignment_"))
        print(f"compare: {robot}: {summary}; alignment vs reference: {aligned or 'none'}")
    if args.json:
        with open(args.json, "w") as out:
            json.dump({"figures": report, "failures": failures}, out, indent=1)
    for failure in failures:
        print(f"FAIL {failure}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
