#!/usr/bin/python3
"""The scale figure of docs/BANDWIDTH.md from one or more scripts/scale_bench outputs.
  plot_scale.py OUT.png LABEL=DIR/scale.json [LABEL=DIR/scale.json ...]"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out = sys.argv[1]
    runs = [(a.split("=", 1)[0], json.load(open(a.split("=", 1)[1]))) for a in sys.argv[2:]]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    markers = "os^v"
    for m, (label, r) in zip(markers, runs):
        ns = sorted(int(k) for k in r)
        for n in ns:
            ag = r[str(n)]["agents"].values()
            axes[0].scatter([x.get("rooms") or 0 for x in ag], [x["bytes_sent"] / 2**20 for x in ag],
                            marker=m, s=16, label=f"{label} N={n}")
        mean = lambda n, k: sum((x.get(k) or 0) for x in r[str(n)]["agents"].values()) / n  # noqa: E731
        axes[1].plot(ns, [mean(n, "bytes_sent") / 2**20 for n in ns], m + "-", label=f"{label}: sent")
        axes[1].plot(ns, [mean(n, "bytes_received") / 2**20 for n in ns], m + "--", label=f"{label}: received")
        axes[2].plot(ns, [mean(n, "cpu_s") for n in ns], m + "-", label=f"{label}: CPU s")
        axes[2].plot(ns, [max((x.get("peak_rss_mib") or 0) for x in r[str(n)]["agents"].values()) / 10 for n in ns],
                     m + "--", label=f"{label}: peak RSS / 10 MiB")
    axes[0].set_xlabel("rooms mapped by the agent")
    axes[0].set_ylabel("MiB sent by the agent")
    axes[0].legend(fontsize=6, ncol=2)
    axes[1].set_xlabel("agents N")
    axes[1].set_ylabel("MiB per agent (mean)")
    axes[2].set_xlabel("agents N")
    for ax in axes[1:]:
        ax.set_xscale("log", base=2)
        ax.legend(fontsize=7)
    axes[0].set_title("per agent: sent vs own rooms")
    axes[1].set_title("bytes per agent vs N")
    axes[2].set_title("CPU and memory per agent vs N")
    fig.suptitle("large_floor, replay 4x, UDP on loopback")
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    main()
