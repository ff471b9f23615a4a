#!/usr/bin/env python3
"""Writes a ROS 1 bag from a dataset exported by `sgraphs-sim export` (DIR/<robot>/), with
Debian's python3-rosbag and the real sensor_msgs/nav_msgs message classes.

  /usr/bin/python3 write_bag.py DIR/a OUT.bag [--compression none|bz2|lz4] [--duration S]

Topics:
  /velodyne_points  sensor_msgs/PointCloud2 per frame that has a scan (scans/NNNNNN.bin), laid
                    out like the Velodyne driver's XYZIRT clouds: x y z intensity float32 at
                    0/4/8/12, ring uint16 at 16, time float32 at 18 (seconds after the stamp),
                    point_step 22. The dataset has no ring or time: ring is the nearest VLP-16
                    laser (-15..15 deg in 2 deg steps) to the point's elevation, time the
                    azimuth's share of a 0.1 s sweep.
  /odom             nav_msgs/Odometry per frame: odometry.tum's pose of the sensor (frame_id
                    odom, child_frame_id velodyne, the cloud's frame).
  /imu              sensor_msgs/Imu per frame, header only: a topic the reader must skip.
Stamps and record times are --stamp-offset (s, integer) + the dataset's stamp_s.
--unfinished COPY also copies the bag before it is closed (header without index_pos, like a
recording that was killed). Prints `clouds N odometry M` on success.
"""
import argparse
import math
import os
import shutil
import struct
import sys

import genpy
import rosbag
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, PointCloud2, PointField

POINT = struct.Struct("<ffffHf")
SWEEP_S = 0.1


def stamp(offset_s, t):
    whole = math.floor(t)
    nsecs = int(round((t - whole) * 1e9))
    if nsecs >= 1000000000:
        whole, nsecs = whole + 1, nsecs - 1000000000
    return genpy.Time(offset_s + int(whole), nsecs)


def read_frames(robot_dir):
    """(index, stamp_s, has_scan) per frame, from frames.txt."""
    frames = []
    with open(os.path.join(robot_dir, "frames.txt")) as f:
        for line in f:
            fields = line.split()
            if not fields or fields[0].startswith("#"):
                continue
            frames.append((int(fields[0]), float(fields[1]), fields[2] == "1"))
    return frames


def read_tum(robot_dir):
    poses = []
    with open(os.path.join(robot_dir, "odometry.tum")) as f:
        for line in f:
            fields = line.split()
            if fields and not fields[0].startswith("#"):
                poses.append([float(v) for v in fields])
    return poses


def cloud_message(scan_path, header_stamp, frame_id):
    with open(scan_path, "rb") as f:
        raw = f.read()
    count = len(raw) // 16
    data = bytearray(count * POINT.size)
    for i, (x, y, z, intensity) in enumerate(struct.iter_unpack("<ffff", raw[: count * 16])):
        elevation = math.degrees(math.atan2(z, math.hypot(x, y)))
        ring = min(15, max(0, int(round((elevation + 15.0) / 2.0))))
        time = (math.atan2(y, x) % (2.0 * math.pi)) / (2.0 * math.pi) * SWEEP_S
        POINT.pack_into(data, i * POINT.size, x, y, z, intensity, ring, time)
    msg = PointCloud2()
    msg.header.stamp = header_stamp
    msg.header.frame_id = frame_id
    msg.height = 1
    msg.width = count
    msg.fields = [
        PointField("x", 0, PointField.FLOAT32, 1),
        PointField("y", 4, PointField.FLOAT32, 1),
        PointField("z", 8, PointField.FLOAT32, 1),
        PointField("intensity", 12, PointField.FLOAT32, 1),
        PointField("ring", 16, PointField.UINT16, 1),
        PointField("time", 18, PointField.FLOAT32, 1),
    ]
    msg.is_bigendian = False
    msg.point_step = POINT.size
    msg.row_step = POINT.size * count
    msg.data = bytes(data)
    msg.is_dense = True
    return msg


def odometry_message(pose, header_stamp, child_frame_id):
    msg = Odometry()
    msg.header.stamp = header_stamp
    msg.header.frame_id = "odom"
    msg.child_frame_id = child_frame_id
    p = msg.pose.pose
    p.position.x, p.position.y, p.position.z = pose[1:4]
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = pose[4:8]
    return msg


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("robot_dir")
    parser.add_argument("out")
    parser.add_argument("--compression", choices=["none", "bz2", "lz4"], default="none")
    parser.add_argument("--duration", type=float, default=float("inf"), help="seconds of the dataset to write")
    parser.add_argument("--stamp-offset", type=int, default=1700000000)
    parser.add_argument("--cloud-topic", default="/velodyne_points")
    parser.add_argument("--odom-topic", default="/odom")
    parser.add_argument("--frame-id", default="velodyne")
    parser.add_argument("--frames", metavar="STAMPS",
                        help="only the clouds of frames whose stamp (s, first column) is listed here")
    parser.add_argument("--unfinished", metavar="COPY",
                        help="also copy the bag to COPY before closing it: a recording cut off (no index)")
    args = parser.parse_args()

    frames = read_frames(args.robot_dir)
    poses = read_tum(args.robot_dir)
    if len(poses) != len(frames):
        sys.exit(f"{args.robot_dir}: odometry.tum has {len(poses)} poses, frames.txt {len(frames)} frames")
    wanted = None
    if args.frames:
        with open(args.frames) as f:
            wanted = [float(line.split()[0]) for line in f if line.strip() and not line.startswith("#")]
    clouds = odometry = 0
    with rosbag.Bag(args.out, "w", compression=args.compression) as bag:
        for (index, stamp_s, has_scan), pose in zip(frames, poses):
            if stamp_s - frames[0][1] > args.duration:
                break
            t = stamp(args.stamp_offset, stamp_s)
            bag.write(args.odom_topic, odometry_message(pose, t, args.frame_id), t)
            odometry += 1
            imu = Imu()
            imu.header.stamp = t
            imu.header.frame_id = "imu"
            bag.write("/imu", imu, t)
            scan_path = os.path.join(args.robot_dir, "scans", f"{index:06d}.bin")
            listed = wanted is None or any(abs(w - stamp_s) < 1e-3 for w in wanted)
            if has_scan and listed and os.path.exists(scan_path):
                bag.write(args.cloud_topic, cloud_message(scan_path, t, args.frame_id), t)
                clouds += 1
        if args.unfinished:
            bag.flush()
            shutil.copyfile(args.out, args.unfinished)
    print(f"clouds {clouds} odometry {odometry}")


if __name__ == "__main__":
    main()
