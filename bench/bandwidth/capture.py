"""Reads a loopback capture of one DDS domain with tshark's RTPS dissector and attributes
every datagram to the participant (agent) that sent it and, for user data, to the topic.

What "bytes" means here (docs/BANDWIDTH.md): IP datagram bytes (IPv4 header + UDP + RTPS),
as `ip.len`. A datagram carrying at least one DATA or DATA_FRAG submessage of a user writer is
user data of that writer's topic (any HEARTBEAT piggybacked on it included); the others are
overhead: `discovery` (SPDP / SEDP / liveliness data of builtin writers) and `control`
(HEARTBEAT, ACKNACK, GAP, NACK_FRAG, ... alone in a datagram).

Senders are the RTPS header's GUID prefix; participants are named by the SPDP announcement's
entity name ("sgraphs-agent/<robot>"); writers are mapped to topics by the SEDP publication
announcements (endpoint GUID + topic name); receivers by destination port, from the unicast
locators each participant announces."""
import subprocess
from collections import defaultdict

DATA, DATA_FRAG = 0x15, 0x16
# Submessages that carry a writer entity id, in tshark's order of rtps.sm.wrEntityId.
WITH_WRITER = {0x06, 0x07, 0x08, 0x12, 0x13, DATA, DATA_FRAG}
FIELDS = ["frame.time_epoch", "ip.len", "ip.dst", "udp.dstport", "rtps.guidPrefix.src",
          "rtps.sm.id", "rtps.sm.wrEntityId", "rtps.param.topicName", "rtps.param.endpoint_guid",
          "rtps.param.entityName", "rtps.locator.port"]


def _hex(text):
    return text.replace(":", "").lower()


def _ints(text):
    return [int(v, 0) for v in text.split(",") if v] if text else []


def read(pcap):
    cmd = ["tshark", "-r", str(pcap), "-Y", "rtps", "-T", "fields",
           "-E", "separator=|", "-E", "occurrence=a", "-E", "aggregator=,"]
    for f in FIELDS:
        cmd += ["-e", f]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True)
    rows = []
    for line in out.stdout.splitlines():
        parts = line.split("|")
        if len(parts) < len(FIELDS):
            continue
        rows.append(dict(zip(FIELDS, parts)))
    return rows


def analyse(pcap, multicast_port):
    rows = read(pcap)
    names, writers, ports = {}, {}, {}
    # Pass 1: discovery announcements.
    for r in rows:
        src = _hex(r["rtps.guidPrefix.src"].split(",")[0])
        for name in r["rtps.param.entityName"].split(","):
            if name.startswith("sgraphs-agent/"):
                names[src] = name.split("/", 1)[1]
                for port in _ints(r["rtps.locator.port"]):
                    if port != multicast_port:
                        ports[port] = src
        topics = [t for t in r["rtps.param.topicName"].split(",") if t]
        guids = [_hex(g) for g in r["rtps.param.endpoint_guid"].split(",") if g]
        for topic, guid in zip(topics, guids):
            writers[guid] = topic  # readers' GUIDs too; harmless: only writer ids are looked up
    # Pass 2: every datagram.
    sent = defaultdict(lambda: defaultdict(lambda: {"bytes": 0, "datagrams": 0}))
    received = defaultdict(lambda: defaultdict(lambda: {"bytes": 0, "datagrams": 0}))
    series = defaultdict(list)  # agent -> [(time, user bytes)]
    for r in rows:
        src = _hex(r["rtps.guidPrefix.src"].split(",")[0])
        length = int(r["ip.len"].split(",")[0] or 0)
        ids = _ints(r["rtps.sm.id"])
        wr = _ints(r["rtps.sm.wrEntityId"])
        with_writer = [i for i in ids if i in WITH_WRITER]
        category = None
        for sm, entity in zip(with_writer, wr):
            if sm not in (DATA, DATA_FRAG):
                continue
            if entity & 0xC0:  # builtin (0xc2, 0xc3, ...) vs user (0x02, 0x03) writer
                category = category or "discovery"
            else:
                # tshark names the topic of user submessages itself (from the SEDP it saw).
                inferred = [t for t in r["rtps.param.topicName"].split(",") if t]
                category = writers.get(src + f"{entity:08x}",
                                       inferred[0] if inferred else "unknown_user_topic")
                break
        if category is None:
            category = "control"
        agent = names.get(src, src)
        sent[agent][category]["bytes"] += length
        sent[agent][category]["datagrams"] += 1
        if category.startswith("sgraphs/"):
            series[agent].append((float(r["frame.time_epoch"]), length))
        port = int(r["udp.dstport"].split(",")[0] or 0)
        if r["ip.dst"].startswith("239."):  # loopback multicast: every other participant
            receivers = [p for p in names if p != src]
        else:
            receivers = [ports[port]] if port in ports else []
        for prefix in receivers:
            dst = names.get(prefix, prefix)
            received[dst][category]["bytes"] += length
            received[dst][category]["datagrams"] += 1
    return {"participants": names, "sent": sent, "received": received, "series": series}


def user_total(per_category):
    return sum(v["bytes"] for k, v in per_category.items() if k.startswith("sgraphs/"))


def overhead_total(per_category):
    return sum(v["bytes"] for k, v in per_category.items() if not k.startswith("sgraphs/"))
