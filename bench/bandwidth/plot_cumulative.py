#!/usr/bin/python3
"""Cumulative bytes sent over robot time per approach, log scale, from a measure_bandwidth run
(DIR/bandwidth.json: the capture's user-data bytes of this system) and DIR/baselines.json.
  plot_cumulative.py RUN_DIR OUT.png"""
import json
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    run, out = Path(sys.argv[1]), Path(sys.argv[2])
    ours = json.loads((run / "bandwidth.json").read_text())
    base = json.loads((run / "baselines.json").read_text())
    fig, ax = plt.subplots(figsize=(7, 4.2))
    styles = {"a": "-", "b": "--"}
    for robot, e in ours["agents"].items():
        ls = styles.get(robot, ":")
        b = base["agents"][robot]
        ax.plot(b["raw_clouds_series"]["time_s"], b["raw_clouds_series"]["bytes"], ls,
                color="tab:red", label=f"(1) raw keyframe clouds, {robot}")
        ax.plot(b["keyframe_descriptors_series"]["time_s"], b["keyframe_descriptors_series"]["bytes"],
                ls, color="tab:orange", label=f"(2) Scan Context + candidate clouds, {robot}")
        s = e["capture_series"]
        ax.step(s["time_s"], s["bytes"], ls, where="post", color="tab:blue",
                label=f"(3) this system (captured), {robot}")
    ax.set_yscale("log")
    ax.set_xlabel("robot time (s)")
    ax.set_ylabel("cumulative bytes sent (IP)")
    ax.set_title(f"{ours['scenario']} seed {ours['seed']}: bytes sent per agent")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
