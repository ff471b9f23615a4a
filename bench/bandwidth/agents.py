"""Runs a scenario's agents as processes on loopback, like scripts/demo, with extra --set
overrides and each agent wrapped in /usr/bin/time -v (CPU seconds, peak RSS). Shared by
scripts/measure_bandwidth and scripts/scale_bench."""
import json
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def bin_dir():
    import os
    return Path(os.environ.get("SGRAPHS_BIN_DIR", ROOT / "build" / "bin"))


def export_world(scenario, seed, out):
    subprocess.run([str(bin_dir() / "sgraphs-sim"), "export", "--scenario", str(scenario),
                    "--seed", str(seed), "--no-scans", "--out", str(out / "world")],
                   check=True, stdout=subprocess.DEVNULL)
    import yaml
    world = yaml.safe_load((out / "world" / "world.yaml").read_text())
    return [r["name"] for r in world["robots"]]


def run_agents(scenario, seed, out, robots, rate, domain, sets=(), timeout_s=1800):
    """Starts one agent per robot on one shared clock; returns (start_unix_s, exit codes)."""
    start = time.time() + 2.0 + 0.1 * len(robots)
    procs = {}
    for robot in robots:
        d = out / robot
        d.mkdir(parents=True, exist_ok=True)
        args = {"agent.name": robot, "input.type": "sim", "input.scenario": scenario,
                "input.seed": seed, "input.robot": robot, "input.rate": rate,
                "input.start_unix_s": f"{start:.3f}", "agent.linger_s": 5,
                "dds.domain_id": domain, "output.dir": d, "log.file": d / "agent.log"}
        cmd = ["/usr/bin/time", "-v", "-o", str(d / "time.txt"), str(bin_dir() / "sgraphs-agent")]
        for k, v in args.items():
            cmd += ["--set", f"{k}={v}"]
        for s in sets:
            cmd += ["--set", s]
        procs[robot] = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + timeout_s
    codes = {}
    try:
        for robot, p in procs.items():
            codes[robot] = p.wait(timeout=max(1.0, deadline - time.time()))
    finally:
        for p in procs.values():
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    p.kill()
    return start, codes


def process_usage(time_txt):
    """CPU seconds (user + system) and peak RSS (MiB) from /usr/bin/time -v."""
    text = Path(time_txt).read_text() if Path(time_txt).exists() else ""
    def num(label):
        m = re.search(re.escape(label) + r":\s*([0-9.]+)", text)
        return float(m.group(1)) if m else None
    user, system, rss = num("User time (seconds)"), num("System time (seconds)"), \
        num("Maximum resident set size (kbytes)")
    return {"cpu_s": None if user is None else round(user + (system or 0.0), 2),
            "peak_rss_mib": None if rss is None else round(rss / 1024.0, 1)}


def evaluate(out, robots):
    """sgraphs-eval per agent, then scripts/demo_report.py (report.json with the baselines)."""
    for robot in robots:
        subprocess.run([str(bin_dir() / "sgraphs-eval"), "--world", str(out / "world" / "world.yaml"),
                        "--robot", robot, "--run", str(out / robot)],
                       check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    subprocess.run([sys.executable, str(ROOT / "scripts" / "demo_report.py"),
                    str(out / "world" / "world.yaml"), str(out)], check=False,
                   stdout=subprocess.DEVNULL)
    path = out / "report.json"
    return json.loads(path.read_text()) if path.exists() else {}


def stats(out, robot):
    path = out / robot / "stats.json"
    return json.loads(path.read_text()) if path.exists() else {}
