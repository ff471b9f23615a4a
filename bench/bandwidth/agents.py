"""Runs a scenario's agents as processes on loopback through build/bin/sgraphs-launch (the one
launcher, as scripts/demo does), with extra --set overrides and each agent wrapped in
/usr/bin/time -v (CPU seconds, peak RSS); evaluates with sgraphs-eval --fleet. Shared by
scripts/measure_bandwidth and scripts/scale_bench."""
import json
import re
import subprocess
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
    if not (bin_dir() / "sgraphs-launch").exists():
        raise SystemExit(f"no {bin_dir() / 'sgraphs-launch'} (a build dir configured before "
                         "tools/launch existed: cmake -U SGRAPHS_PARTS build)")
    cmd = [str(bin_dir() / "sgraphs-launch"), "--world", str(out / "world" / "world.yaml"),
           "--scenario", str(scenario), "--seed", str(seed), "--out", str(out),
           "--domain", str(domain), "--rate", str(rate), "--timeout", str(timeout_s),
           "--prefix", "/usr/bin/time -v -o {dir}/time.txt"]
    for robot in robots:
        cmd += ["--robot", robot]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
    launch = json.loads((out / "launch.json").read_text())
    return launch["start_unix_s"], {name: a["exit"] for name, a in launch["agents"].items()}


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


def evaluate(out, robots, scenario, seed):
    """sgraphs-baseline (if built), then sgraphs-eval --fleet: report.json with the baselines."""
    world = out / "world" / "world.yaml"
    baseline = bin_dir() / "sgraphs-baseline"
    if baseline.exists():
        cmd = [str(baseline), "--scenario", str(scenario), "--seed", str(seed), "--run", str(out),
               "--out", str(out / "baselines.json")]
        for robot in robots:
            cmd += ["--robot", robot]
        subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL)
    subprocess.run([str(bin_dir() / "sgraphs-eval"), "--world", str(world), "--fleet", str(out)],
                   check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = out / "report.json"
    return json.loads(path.read_text()) if path.exists() else {}


def stats(out, robot):
    path = out / robot / "stats.json"
    return json.loads(path.read_text()) if path.exists() else {}
