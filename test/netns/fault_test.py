#!/usr/bin/python3
"""Fault tests of construction_site across network namespaces (root), each against a fault-free run.

    fault_test.py MODE --out DIR --domain D [--ref DIR] [--bin DIR] [--rate R] [--seed N]

Robots a and b each run in their own host namespace on one bridge (scripts/netns, prefix
sgf-<pid>), DDS on the namespace's eth0, shared memory off, replaying on one shared clock. MODE:
  reference     no fault: the run every other mode is compared with (judged against ground
                truth by check_run.py: alignment within 5 cm / 0.5 deg, every room in both maps)
  kill_restart  SIGKILL of b once both are aligned (robot time >= 50 s), restart 10 s later
                with the same agent.state_dir; its replay goes on from the last frame saved (on
                its own clock: the robot stood still while it rebooted; on the shared clock the
                frames gone by would be skipped, and what they saw missing from its map)
  link_down     b's link down for 20 s once both are aligned, then up
  packet_loss   10 % of the UDP packets dropped each way on every host's link, the whole run
                (dds.max_message_bytes 8000 and dds.liveliness_lease_s 5, as on a lossy
                robot link)
  late_joiner   b started only after a's input has ended (a lingers for b's whole run)
  peer_leaves   b killed for good (SIGKILL) once both are aligned; a maps on to the end
Then compare_runs.py: each final map matches the reference's (rooms, room centres and walls
within 2 cm / 0.2 deg, alignments within 2 cm / 0.2 deg, no duplicated vertex; with peer_leaves,
a keeps b's rooms frozen), and each agent's stats.json shows the fault (peer absences,
restarts, samples lost). DIR/result.json holds the figures and the phases' wall times.
Namespaces, nft rules (they live in the namespaces) and every process started here are removed
on exit, pass or fail; every wait is bounded.
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NETNS = os.path.join(ROOT, "scripts", "netns")
HERE = os.path.dirname(os.path.abspath(__file__))
ROBOTS = ("a", "b")
ALIGNED_ROBOT_TIME_S = 50.0  # a fault starts once both agents hold each other and this much has been replayed
KILL_RESTART_DELAY_S = 10.0
LINK_DOWN_S = 20.0
LOSS_PCT = 10
LOSSY_MESSAGE_BYTES = 8000
LOSSY_LEASE_S = 5.0  # at 2 s, two status samples lost in a row (~4 % at 19 % end-to-end loss) cut a peer off
LINGER_S = 10.0              # after its input, an agent serves peers this long (every mode)
# On the lossy link the last revisions each agent publishes when its input ends arrive through
# repairs, a few heartbeat rounds with a fifth of the packets gone: both stay longer for them.
LOSSY_LINGER_S = 30.0
START_DELAY_S = 3.0          # robot time 0 is this long after the agents are started
WAIT_MARGIN_S = 120.0        # slack on every bounded wait beyond the replay's own length


class Failure(Exception):
    pass


def log(mode, text):
    print(f"fault test ({mode}): {text}", flush=True)


def run(cmd, **kwargs):
    return subprocess.run(cmd, check=True, timeout=120, **kwargs)


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


class Fabric:
    """The namespaces and the agents started in them; close() removes everything."""

    def __init__(self, args):
        self.args = args
        self.env = dict(os.environ, NETNS_PREFIX=f"sgf-{os.getpid()}")
        self.agents = {}  # robot -> Popen
        self.logs = []
        self.up = False

    def netns(self, *command, capture=False):
        result = subprocess.run([NETNS, *command], env=self.env, check=True, timeout=120,
                                stdout=subprocess.PIPE if capture else subprocess.DEVNULL, text=True)
        return result.stdout.strip() if capture else None

    def open(self, hosts):
        self.netns("gc")
        self.up = True
        self.netns("up", str(hosts))

    def start(self, robot, start_unix_s, extra=()):
        """start_unix_s: robot time 0 of the shared replay clock; None = the agent's own clock."""
        ns = self.netns("ns", str(ROBOTS.index(robot) + 1), capture=True)
        out = self.args.out
        sets = [f"agent.name={robot}", "dds.interfaces=[eth0]", "input.type=sim",
                "input.scenario=construction_site", f"input.seed={self.args.seed}", f"input.robot={robot}",
                f"input.rate={self.args.rate}",
                *([f"input.start_unix_s={start_unix_s:.3f}"] if start_unix_s is not None else []),
                f"agent.linger_s={LINGER_S}", f"dds.domain_id={self.args.domain}", "dds.shared_memory=false",
                f"output.dir={out}/{robot}", f"log.file={out}/{robot}/agent.log", *extra]
        command = ["ip", "netns", "exec", ns, os.path.join(self.args.bin, "sgraphs-agent")]
        for s in sets:
            command += ["--set", s]
        os.makedirs(os.path.join(out, "logs"), exist_ok=True)
        log_file = open(os.path.join(out, "logs", f"{robot}.log"), "a")
        self.logs.append(log_file)
        # `ip netns exec` execs the agent: the pid is the agent's.
        self.agents[robot] = subprocess.Popen(command, stdout=log_file, stderr=subprocess.STDOUT,
                                              stdin=subprocess.DEVNULL)

    def kill(self, robot):
        p = self.agents[robot]
        if p.poll() is None:
            p.send_signal(signal.SIGKILL)
        p.wait(timeout=30)

    def wait_all(self, deadline):
        for robot, p in self.agents.items():
            try:
                p.wait(timeout=max(1.0, deadline - time.time()))
            except subprocess.TimeoutExpired:
                raise Failure(f"agent {robot} still running after the bounded wait")

    def close(self):
        for p in self.agents.values():
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in self.agents.values():
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        if self.up:
            try:
                self.netns("down")
            except (subprocess.SubprocessError, OSError) as e:
                print(f"fault test: netns down failed: {e}", file=sys.stderr)
        for f in self.logs:
            f.close()


def wait_for(what, predicate, deadline, fabric=None, poll_s=0.5):
    """Polls predicate() until it holds; a Failure at the deadline or if an agent died."""
    while time.time() < deadline:
        if predicate():
            return
        if fabric:
            for robot, p in fabric.agents.items():
                if p.poll() is not None and p.returncode != 0:
                    raise Failure(f"agent {robot} exited {p.returncode} while waiting for {what}")
        time.sleep(poll_s)
    raise Failure(f"timed out waiting for {what}")


def stats(out, robot):
    return read_json(os.path.join(out, robot, "stats.json")) or {}


def aligned(out):
    """Both agents hold each other's map and have replayed ALIGNED_ROBOT_TIME_S."""
    def check():
        for robot in ROBOTS:
            s = stats(out, robot)
            other = [r for r in ROBOTS if r != robot][0]
            if other not in s.get("alignments", []) or s.get("robot_time_s", 0.0) < ALIGNED_ROBOT_TIME_S:
                return False
        return True
    return check


def input_ended(out, robot):
    return lambda: stats(out, robot).get("input_ended", False)


def motion_s(world_dir, robot):
    """Robot time of the robot's last ground-truth pose: how long its input lasts."""
    with open(os.path.join(world_dir, robot, "groundtruth.tum")) as f:
        lines = [line for line in f if line.strip() and not line.startswith("#")]
    return float(lines[-1].split()[0])


def check_stats(mode, out, fault, failures):
    """What each mode's fault must leave in stats.json."""
    a, b = stats(out, "a"), stats(out, "b")
    fa, fb = a.get("faults", {}), b.get("faults", {})
    absences_b = [x for x in fa.get("absences", []) if x["peer"] == "b"]
    if mode == "kill_restart":
        # Resumed from its state, b may go on as the same incarnation: a sees it gone, then back.
        if not any(x["back_unix_s"] is not None and x["left_unix_s"] >= fault["killed_unix_s"] - 5.0
                   for x in absences_b):
            failures.append("a's stats show no absence of b from its kill until its restart")
        restarts = b.get("restarts", b.get("recovered"))
        if not restarts:
            failures.append("b's stats show no restart from its state dir (restarts / recovered)")
    if mode == "link_down":
        down = [x for x in absences_b if x["back_unix_s"] is not None and
                x["left_unix_s"] >= fault["down_unix_s"] - 1.0 and x["left_unix_s"] <= fault["up_unix_s"]]
        if not down:
            failures.append("a's stats show no absence of b (liveliness lost, then back) while b's link was down")
        elif any(x["restarted"] for x in down):
            failures.append("a took b's link coming back for a restart")
        if not any(x["peer"] == "a" and x["back_unix_s"] is not None for x in fb.get("absences", [])):
            failures.append("b's stats show no absence of a while its link was down")
    if mode == "late_joiner":
        joined = [e for e in a.get("peer_events", []) if e["peer"] == "b" and e["change"] == "joined"]
        if not joined or joined[0]["unix_s"] < fault["a_input_ended_unix_s"]:
            failures.append("a did not see b join after its own input ended")
    if mode == "peer_leaves":
        if not absences_b or absences_b[-1]["back_unix_s"] is not None:
            failures.append("a's stats do not show b gone for good")
        link = (read_json(os.path.join(out, "a", "alignments.json")) or {}).get("b", {})
        if link.get("peer_alive", True):
            failures.append("a's alignments.json does not mark b as gone (peer_alive)")
    return {robot: {"faults": stats(out, robot).get("faults", {}),
                    "rejected_total": stats(out, robot).get("rejected_total"),
                    "broker_rejected": stats(out, robot).get("broker", {}).get("rejected")}
            for robot in ROBOTS}


def scenario(mode, args, fabric, world_dir, timings):
    """Starts the agents and injects the fault; returns what the checks need to know of it."""
    out = args.out
    duration = max(motion_s(world_dir, r) for r in ROBOTS) / args.rate
    linger = LOSSY_LINGER_S if mode == "packet_loss" else LINGER_S
    deadline = time.time() + duration + START_DELAY_S + linger + WAIT_MARGIN_S
    start = time.time() + START_DELAY_S
    fault = {}
    state_b = [f"agent.state_dir={out}/state_b"] if mode == "kill_restart" else []
    # On a lossy link big samples go as 8 KB fragments (dds.max_message_bytes), so that one lost
    # packet costs one fragment's repair, not the whole sample's.
    lossy = [f"dds.max_message_bytes={LOSSY_MESSAGE_BYTES}", f"dds.liveliness_lease_s={LOSSY_LEASE_S}",
             f"agent.linger_s={LOSSY_LINGER_S:.0f}"] if mode == "packet_loss" else []
    if mode == "late_joiner":
        # a lingers long enough to serve b through b's whole run (its own replay clock).
        linger_a = motion_s(world_dir, "b") / args.rate + START_DELAY_S + 2 * LINGER_S
        fabric.start("a", start, [f"agent.linger_s={linger_a:.0f}"])
        wait_for("a's input to end", input_ended(out, "a"), deadline, fabric)
        fault["a_input_ended_unix_s"] = time.time()
        late_start = time.time() + START_DELAY_S
        fabric.start("b", late_start)
        log(mode, f"b started {fault['a_input_ended_unix_s'] - start:.1f} s after a (a's input over)")
        deadline = time.time() + linger_a + WAIT_MARGIN_S
    else:
        # After a restart b's replay goes on from where it stopped (the robot was still while
        # it rebooted), so a serves it for the time it was down as well.
        linger_a = [f"agent.linger_s={LINGER_S + 2 * KILL_RESTART_DELAY_S}"] if mode == "kill_restart" else []
        for robot in ROBOTS:
            fabric.start(robot, start, lossy + (state_b if robot == "b" else linger_a))
    if mode in ("kill_restart", "link_down", "peer_leaves"):
        wait_for("both agents aligned", aligned(out), deadline, fabric)
        fault["at_robot_time_s"] = stats(out, "b").get("robot_time_s")
        timings["until_fault_s"] = time.time() - timings["t0"]
    if mode == "kill_restart":
        fabric.kill("b")
        fault["killed_unix_s"] = time.time()
        log(mode, f"b killed (SIGKILL) at robot time {fault['at_robot_time_s']:.1f} s; restart in "
                  f"{KILL_RESTART_DELAY_S:.0f} s")
        time.sleep(KILL_RESTART_DELAY_S)
        fabric.start("b", None, state_b)
    if mode == "link_down":
        fabric.netns("link", "down", "2")
        fault["down_unix_s"] = time.time()
        log(mode, f"b's link down at robot time {fault['at_robot_time_s']:.1f} s for {LINK_DOWN_S:.0f} s")
        time.sleep(LINK_DOWN_S)
        fabric.netns("link", "up", "2")
        fault["up_unix_s"] = time.time()
    if mode == "peer_leaves":
        fabric.kill("b")
        fault["left_unix_s"] = time.time()
        log(mode, f"b killed for good at robot time {fault['at_robot_time_s']:.1f} s")
        del fabric.agents["b"]
    fabric.wait_all(deadline)
    for robot, p in fabric.agents.items():
        if p.returncode != 0:
            raise Failure(f"agent {robot} exited {p.returncode} (log: {out}/logs/{robot}.log)")
    return fault


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["reference", "kill_restart", "link_down", "packet_loss", "late_joiner",
                                         "peer_leaves"])
    parser.add_argument("--out", required=True)
    parser.add_argument("--domain", type=int, required=True)
    parser.add_argument("--ref", help="the reference run's directory (every mode but reference)")
    parser.add_argument("--bin", default=os.environ.get("SGRAPHS_BIN_DIR", os.path.join(ROOT, "build", "bin")))
    parser.add_argument("--rate", type=float, default=4.0)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    mode = args.mode

    # Preconditions: a clear message and a failure, never a hang.
    problems = []
    if os.geteuid() != 0:
        problems.append("needs root (network namespaces)")
    for tool in ["ip"] + (["nft"] if mode == "packet_loss" else []):
        if shutil.which(tool) is None:
            problems.append(f"`{tool}` is missing (install {'iproute2' if tool == 'ip' else 'nftables'})")
    for binary in ("sgraphs-agent", "sgraphs-sim", "sgraphs-eval"):
        if not os.access(os.path.join(args.bin, binary), os.X_OK):
            problems.append(f"no {args.bin}/{binary}: build first")
    if mode != "reference" and not (args.ref and os.path.exists(os.path.join(args.ref, "result.json"))):
        problems.append(f"no reference run in {args.ref} (run the reference mode first)")
    elif mode != "reference" and not read_json(os.path.join(args.ref, "result.json")).get("passed"):
        problems.append(f"the reference run in {args.ref} did not pass")
    if problems:
        for p in problems:
            print(f"fault test ({mode}): FAIL: {p}", file=sys.stderr)
        return 1

    # SIGTERM (ctest's timeout, Ctrl-C) runs the cleanup below too.
    def stop(signum, _):
        raise Failure(f"stopped by signal {signum}")
    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    signal.signal(signal.SIGHUP, stop)

    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)
    result = {"mode": mode, "passed": False, "failures": []}
    timings = {"t0": time.time()}
    fabric = Fabric(args)
    try:
        world_dir = os.path.join(args.out, "world")
        run([os.path.join(args.bin, "sgraphs-sim"), "export", "--scenario", "construction_site", "--seed",
             str(args.seed), "--no-scans", "--out", world_dir], stdout=subprocess.DEVNULL)
        fabric.open(2)
        if mode == "packet_loss":
            fabric.netns("loss", str(LOSS_PCT))
        log(mode, f"robots a, b in namespaces {fabric.env['NETNS_PREFIX']}-1, -2, domain {args.domain}")
        result["fault"] = scenario(mode, args, fabric, world_dir, timings)
        timings["agents_s"] = time.time() - timings["t0"]
        failures = result["failures"]
        if mode == "reference":
            check = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "check_run.py"),
                                    os.path.join(args.bin, "sgraphs-eval"), os.path.join(world_dir, "world.yaml"),
                                    args.out, *ROBOTS], timeout=300)
            if check.returncode != 0:
                failures.append("the fault-free run does not meet check_run.py's criteria")
        else:
            compare = ["/usr/bin/python3", os.path.join(HERE, "compare_runs.py"), args.ref, args.out,
                       "--json", os.path.join(args.out, "compare.json")]
            compare += ["a", "--peer-left", "b"] if mode == "peer_leaves" else list(ROBOTS)
            if subprocess.run(compare, timeout=120).returncode != 0:
                failures.append("the final maps differ from the fault-free run's (compare.json)")
            result["stats"] = check_stats(mode, args.out, result["fault"], failures)
        result["passed"] = not failures
    except (Failure, subprocess.SubprocessError, OSError) as e:
        result["failures"].append(str(e))
    finally:
        fabric.close()
        timings["total_s"] = time.time() - timings.pop("t0")
        result["timings"] = timings
        with open(os.path.join(args.out, "result.json"), "w") as f:
            json.dump(result, f, indent=1)
    for failure in result["failures"]:
        print(f"fault test ({mode}): FAIL: {failure}", file=sys.stderr)
    log(mode, f"{'PASS' if result['passed'] else 'FAIL'} in {timings['total_s']:.0f} s")
    return 0 if result["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
