#!/usr/bin/python3
"""Merges one demo run into DIR/report.json, prints the summary table, draws DIR/merged_map.svg.

Per agent it takes sgraphs-eval's DIR/<robot>/report.json (trajectory and rooms against ground
truth) and adds what needs several agents or the ground-truth start poses: alignment error per
peer (T_a_b estimated vs T_world_a^-1 T_world_b), time to align, time to a complete map, bytes.
Usage: demo_report.py WORLD_YAML RUN_DIR
"""
import json
import math
import sys
from pathlib import Path

import yaml


def quat_to_matrix(x, y, z, qx, qy, qz, qw):
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
    r = [[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
         [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
         [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)]]
    return [r[0] + [x], r[1] + [y], r[2] + [z], [0, 0, 0, 1]]


def pose_matrix(p):
    """A pose as the agents write it ({x, y, z, qx, qy, qz, qw}) as a 4x4 matrix."""
    return quat_to_matrix(*(p[k] for k in ("x", "y", "z", "qx", "qy", "qz", "qw")))


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def inv(t):
    r = [[t[j][i] for j in range(3)] for i in range(3)]
    p = [-sum(r[i][k] * t[k][3] for k in range(3)) for i in range(3)]
    return [r[0] + [p[0]], r[1] + [p[1]], r[2] + [p[2]], [0, 0, 0, 1]]


def apply(t, p):
    return [sum(t[i][k] * p[k] for k in range(3)) + t[i][3] for i in range(3)]


def error(t_true, t_est):
    """Translation (m) and rotation (deg) of T_true^-1 T_est."""
    d = mul(inv(t_true), t_est)
    trace = d[0][0] + d[1][1] + d[2][2]
    angle = math.degrees(math.acos(max(-1.0, min(1.0, (trace - 1) / 2))))
    return math.sqrt(d[0][3] ** 2 + d[1][3] ** 2 + d[2][3] ** 2), angle


def load(path, default=None):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return default


def time_to_complete(timeline, gt_rooms, t_world_map):
    """Robot time at which every ground-truth room holds the centre of a room of this map (the
    rule sgraphs-eval counts rooms_in_map by: inside the room's footprint)."""
    times = []
    for gt in gt_rooms:
        best = None
        for entry in timeline:
            c = apply(t_world_map, entry["centre_map"])
            if all(abs(c[i] - gt["centre"][i]) <= 0.5 * gt["size"][i] for i in range(2)):
                best = entry["time_s"] if best is None else min(best, entry["time_s"])
        if best is None:
            return None
        times.append(best)
    return max(times) if times else None


def add_bandwidth_baselines(world, run, report):
    """Issue 7: what raw map sharing and a descriptor-based system would have sent on the same
    keyframes, per agent, from build/bin/sgraphs-baseline (skipped if it is not built)."""
    import os
    import subprocess
    tool = Path(os.environ.get("SGRAPHS_BIN_DIR", Path(__file__).resolve().parents[1] / "build" / "bin")) / "sgraphs-baseline"
    if not tool.exists() or not world.get("scenario"):
        return
    out = run / "baselines.json"
    cmd = [str(tool), "--scenario", str(world["scenario"]), "--seed", str(world.get("seed", 1)),
           "--run", str(run), "--out", str(out)]
    for name in report["agents"]:
        cmd += ["--robot", name]
    if subprocess.run(cmd, stdout=subprocess.DEVNULL, check=False).returncode != 0:
        return
    for name, b in load(out, {}).get("agents", {}).items():
        if name in report["agents"]:
            for key in ("baseline_raw_clouds_bytes", "baseline_keyframe_descriptors_bytes"):
                report["agents"][name][key] = b[key]


def main():
    world = yaml.safe_load(Path(sys.argv[1]).read_text())
    run = Path(sys.argv[2])
    robots = [r["name"] for r in world["robots"]]
    t_world = {r["name"]: quat_to_matrix(*r["T_world_odom"]) for r in world["robots"]}
    report = {"scenario": world.get("scenario"), "seed": world.get("seed"), "agents": {}}
    for name in robots:
        entry = (load(run / name / "report.json", {}).get("agents", {}) or {}).get(name, {})
        stats = load(run / name / "stats.json", {})
        alignments = load(run / name / "alignments.json", {})
        errors_m, errors_deg, found = {}, {}, []
        for peer, a in alignments.items():
            if peer not in t_world:
                continue
            est = pose_matrix(a["T_self_peer"])
            true = mul(inv(t_world[name]), t_world[peer])
            errors_m[peer], errors_deg[peer] = error(true, est)
            found.append(a["time_found_s"])
        entry["alignment_error_m"] = errors_m
        entry["alignment_error_deg"] = errors_deg
        entry["alignment_via"] = {peer: a.get("via", [name, peer]) for peer, a in alignments.items()}
        entry["time_to_align_s"] = min(found) if found else None
        entry["time_to_complete_map_s"] = time_to_complete(
            load(run / name / "rooms_timeline.json", []), world["rooms"], t_world[name])
        entry["bytes_sent"] = stats.get("bytes_sent", 0)
        entry["bytes_received"] = stats.get("bytes_received", 0)
        entry["rejected_samples"] = stats.get("rejected_total", 0)
        report["agents"][name] = entry
    add_consistency(run, report)
    add_bandwidth_baselines(world, run, report)
    (run / "report.json").write_text(json.dumps(report, indent=1) + "\n")
    print_table(report)
    draw_merged(run, robots, report)


def add_consistency(run, report):
    """Mutual consistency of each pair: T_a_b (a's) * T_b_a (b's), ideally the identity."""
    for name, entry in report["agents"].items():
        mine = load(run / name / "alignments.json", {})
        cons_m, cons_deg = {}, {}
        for peer, a in mine.items():
            theirs = load(run / peer / "alignments.json", {}).get(name)
            if theirs is None:
                continue
            cons_m[peer], cons_deg[peer] = error(inv(pose_matrix(a["T_self_peer"])),
                                                 pose_matrix(theirs["T_self_peer"]))
        entry["alignment_consistency_m"] = cons_m
        entry["alignment_consistency_deg"] = cons_deg


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def print_table(report):
    head = ("agent", "rooms own/imp/gt", "in map", "align err", "aligned at", "complete at",
            "ATE / odom", "sent", "received")
    rows = []
    for name, a in report["agents"].items():
        err = ", ".join(f"{p}: {a['alignment_error_m'][p] * 100:.1f} cm {a['alignment_error_deg'][p]:.2f}°"
                        for p in sorted(a["alignment_error_m"])) or "not aligned"
        own = a.get("rooms_detected", 0)
        rows.append((name, f"{own}/{a.get('rooms_imported', 0)}/{a.get('rooms_gt', '?')}",
                     str(a.get("rooms_in_map", "?")), err, fmt(a["time_to_align_s"], ".1f") + " s",
                     fmt(a["time_to_complete_map_s"], ".1f") + " s",
                     f"{fmt(a.get('ate_rmse_m'), '.3f')} / {fmt(a.get('odometry_ate_rmse_m'), '.3f')} m",
                     f"{a['bytes_sent'] / 1024:.0f} KiB", f"{a['bytes_received'] / 1024:.0f} KiB"))
    widths = [max(len(str(r[i])) for r in rows + [head]) for i in range(len(head))]
    for r in [head] + rows:
        print("  ".join(str(c).ljust(w) for c, w in zip(r, widths)))


COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"]


def draw_merged(run, robots, report):
    """Every agent's own walls and rooms in the first agent's frame, through the estimated
    alignments (like the paper's Fig. 3), coloured by source agent."""
    base = robots[0]
    base_alignments = load(run / base / "alignments.json", {})
    frames = {base: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}
    for peer, a in base_alignments.items():
        frames[peer] = pose_matrix(a["T_self_peer"])
    shapes = []
    for i, name in enumerate(robots):
        if name not in frames:
            continue
        m = load(run / name / "map.json", {})
        colour = COLOURS[i % len(COLOURS)]
        for p in m.get("planes", []):
            if p.get("source_agent", name) != name or p.get("kind") != "vertical":
                continue
            for seg in p.get("segments", []):
                a, b = apply(frames[name], seg[0]), apply(frames[name], seg[1])
                shapes.append(("line", colour, a, b))
        for r in m.get("rooms", []):
            if r.get("source_agent", name) != name:
                continue
            shapes.append(("room", colour, apply(frames[name], r["centre"]), f"{name}:{r['id']}"))
    if not shapes:
        return
    xs = [p[0] for s in shapes for p in s[2:4] if isinstance(p, list)]
    ys = [p[1] for s in shapes for p in s[2:4] if isinstance(p, list)]
    x0, x1, y0, y1 = min(xs) - 2, max(xs) + 2, min(ys) - 2, max(ys) + 2
    scale = 20.0
    w, h = (x1 - x0) * scale, (y1 - y0) * scale
    sx = lambda x: (x - x0) * scale
    sy = lambda y: (y1 - y) * scale
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w:.0f}" height="{h + 30:.0f}">',
           '<rect width="100%" height="100%" fill="white"/>']
    for s in shapes:
        if s[0] == "line":
            out.append(f'<line x1="{sx(s[2][0]):.1f}" y1="{sy(s[2][1]):.1f}" x2="{sx(s[3][0]):.1f}" '
                       f'y2="{sy(s[3][1]):.1f}" stroke="{s[1]}" stroke-width="2" opacity="0.7"/>')
        else:
            out.append(f'<circle cx="{sx(s[2][0]):.1f}" cy="{sy(s[2][1]):.1f}" r="5" fill="{s[1]}"/>')
            out.append(f'<text x="{sx(s[2][0]) + 7:.1f}" y="{sy(s[2][1]) + 4:.1f}" font-size="11" '
                       f'fill="{s[1]}">{s[3]}</text>')
    legend = "  ".join(f"{n}" for n in robots if n in frames)
    out.append(f'<text x="10" y="{h + 20:.0f}" font-size="13">Merged map in the frame of {base} '
               f'(through its estimated alignments); colours by source agent: {legend}</text>')
    out.append("</svg>")
    (run / "merged_map.svg").write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
