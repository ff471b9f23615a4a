#!/usr/bin/env python3
"""Writes a rosbag2 sqlite3 recording (DIR/metadata.yaml + DIR/DIR.db3) of one robot of a
dataset directory written by `sgraphs-sim export`: sensor_msgs/msg/PointCloud2 and
nav_msgs/msg/Odometry as CDR, with Python's sqlite3 module in the rosbag2_storage_sqlite3
schema. Test fixture only; the same content as mcap_writer/write_recording.mjs.

  write_db3.py --dataset DIR/<robot> --out BAGDIR [--frames STAMPS.txt] [--base-lidar x,y,z]
               [--epoch SECONDS] [--backwards]   (--backwards: swap two clouds' stamps)
"""
import argparse
import os
import sqlite3
import struct


class Cdr:
    """Little-endian CDR with the encapsulation header; alignment relative to after it."""

    def __init__(self):
        self.b = bytearray(b"\x00\x01\x00\x00")

    def align(self, n):
        while (len(self.b) - 4) % n:
            self.b.append(0)

    def put(self, fmt, *v):
        self.align(struct.calcsize(fmt))
        self.b += struct.pack("<" + fmt, *v)

    def string(self, s):
        data = s.encode() + b"\x00"
        self.put("I", len(data))
        self.b += data

    def header(self, ns, frame):
        self.put("i", ns // 1_000_000_000)
        self.put("I", ns % 1_000_000_000)
        self.string(frame)


def point_cloud2(ns, raw):
    n = len(raw) // 16
    out = bytearray()
    for k in range(n):
        x, y, z, i = struct.unpack_from("<4f", raw, 16 * k)
        out += struct.pack("<4fI", x, y, z, i, 0)
    c = Cdr()
    c.header(ns, "os_sensor")
    c.put("I", 1)
    c.put("I", n)
    fields = [("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("intensity", 12, 7), ("t", 16, 6)]
    c.put("I", len(fields))
    for name, offset, datatype in fields:
        c.string(name)
        c.put("I", offset)
        c.put("B", datatype)
        c.put("I", 1)
    c.put("B", 0)
    c.put("I", 20)
    c.put("I", 20 * n)
    c.put("I", len(out))
    c.b += out
    c.put("B", 1)
    return bytes(c.b)


def rotate(q, v):
    x, y, z, w = q
    t = (2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0]))
    return (v[0] + w * t[0] + y * t[2] - z * t[1], v[1] + w * t[1] + z * t[0] - x * t[2],
            v[2] + w * t[2] + x * t[1] - y * t[0])


def odometry(ns, p, q):
    c = Cdr()
    c.header(ns, "odom")
    c.string("base_link")
    for v in list(p) + list(q) + [0.0] * 78:
        c.put("d", v)
    return bytes(c.b)


def lines(path):
    with open(path) as f:
        return [l.split() for l in f if l.strip() and not l.startswith("#")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dataset", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--frames")
    ap.add_argument("--base-lidar", default="0,0,0")
    ap.add_argument("--epoch", type=int, default=1700000000)
    ap.add_argument("--backwards", action="store_true")
    a = ap.parse_args()
    base_lidar = [float(v) for v in a.base_lidar.split(",")]
    odom = [[float(v) for v in l] for l in lines(os.path.join(a.dataset, "odometry.tum"))]
    frames = [(int(l[0]), float(l[1]), l[2] == "1") for l in lines(os.path.join(a.dataset, "frames.txt"))]
    wanted = [float(l[0]) for l in lines(a.frames)] if a.frames else None

    os.makedirs(a.out, exist_ok=True)
    name = os.path.basename(os.path.normpath(a.out))
    db = os.path.join(a.out, name + ".db3")
    if os.path.exists(db):
        os.remove(db)
    con = sqlite3.connect(db)
    con.executescript("""
      CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);
      CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);
      CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL,
                          serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL,
                          type_description_hash TEXT NOT NULL);
      CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL,
                            data BLOB NOT NULL);
      CREATE INDEX timestamp_idx ON messages (timestamp ASC);
      INSERT INTO schema VALUES (4, 'humble');
      INSERT INTO topics VALUES (1, '/points', 'sensor_msgs/msg/PointCloud2', 'cdr', '', '');
      INSERT INTO topics VALUES (2, '/odom', 'nav_msgs/msg/Odometry', 'cdr', '', '');
    """)
    rows = []
    for k, o in enumerate(odom):
        stamp, p, q = o[0], o[1:4], o[4:8]
        ns = a.epoch * 1_000_000_000 + round(stamp * 1e9)
        off = rotate(q, base_lidar)
        rows.append((2, ns, odometry(ns, [p[i] - off[i] for i in range(3)], q)))
        index, _, has_scan = frames[k]
        if not has_scan or (wanted is not None and not any(abs(s - stamp) < 1e-3 for s in wanted)):
            continue
        with open(os.path.join(a.dataset, "scans", "%06d.bin" % index), "rb") as f:
            rows.append((1, ns, point_cloud2(ns, f.read())))
    if a.backwards:
        clouds = [i for i, r in enumerate(rows) if r[0] == 1]
        i, j = clouds[2], clouds[3]
        # Each of the two clouds recorded at the other's time: the later stamp comes first.
        rows[i], rows[j] = (1, rows[i][1], rows[j][2]), (1, rows[j][1], rows[i][2])
    con.executemany("INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)", rows)
    con.commit()
    con.close()
    with open(os.path.join(a.out, "metadata.yaml"), "w") as f:
        f.write("rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
                "  relative_file_paths: [%s.db3]\n" % name)
    print("%s: %d messages" % (db, len(rows)))


if __name__ == "__main__":
    main()
