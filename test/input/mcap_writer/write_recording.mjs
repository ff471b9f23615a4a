// Writes a ROS 2 MCAP recording (sensor_msgs/msg/PointCloud2 + nav_msgs/msg/Odometry, CDR) of
// one robot of a dataset directory written by `sgraphs-sim export`, with the MCAP project's own
// writer (@mcap/core). Test fixture only.
//
//   node write_recording.mjs --dataset DIR/<robot> --out FILE.mcap [--compression lz4|zstd|none]
//        [--frames STAMPS.txt] [--base-lidar x,y,z] [--epoch SECONDS] [--cloud-topic T]
//        [--odom-topic T] [--no-xyz] [--chunk-size BYTES]
//
// Odometry: every frame of odometry.tum, as T_odom_base = T_odom_sensor * inverse(T_base_lidar)
// (T_base_lidar a translation). Clouds: the frames with a scan whose stamp is listed in
// --frames (one stamp in seconds per line, first column; default every scan), Ouster-like
// layout: float32 x y z intensity, uint32 t (ns after the header stamp; 0: the simulated sweep
// is instantaneous). Header stamps: --epoch + the frame's stamp.
import { McapWriter } from "@mcap/core";
import { open } from "node:fs/promises";
import { readFileSync, existsSync } from "node:fs";
import path from "node:path";
import { compressFrameSync } from "lz4-napi";
import * as zstd from "@foxglove/wasm-zstd";

function parseArgs(argv) {
  const args = { compression: "lz4", baseLidar: [0, 0, 0], epoch: 1700000000, cloudTopic: "/points",
                 odomTopic: "/odom", xyz: true, chunkSize: 4 * 1024 * 1024 };
  for (let i = 2; i < argv.length; ++i) {
    const a = argv[i];
    const v = () => argv[++i];
    if (a === "--dataset") args.dataset = v();
    else if (a === "--out") args.out = v();
    else if (a === "--compression") args.compression = v();
    else if (a === "--frames") args.frames = v();
    else if (a === "--base-lidar") args.baseLidar = v().split(",").map(Number);
    else if (a === "--epoch") args.epoch = Number(v());
    else if (a === "--cloud-topic") args.cloudTopic = v();
    else if (a === "--odom-topic") args.odomTopic = v();
    else if (a === "--no-xyz") args.xyz = false;
    else if (a === "--chunk-size") args.chunkSize = Number(v());
    else throw new Error(`unknown argument ${a}`);
  }
  if (!args.dataset || !args.out) throw new Error("--dataset and --out are required");
  return args;
}

// Little-endian CDR with the 4-byte encapsulation header; alignment relative to after it.
class CdrWriter {
  constructor(capacity) {
    this.buf = new ArrayBuffer(capacity);
    this.view = new DataView(this.buf);
    this.bytes = new Uint8Array(this.buf);
    this.bytes.set([0x00, 0x01, 0x00, 0x00]);
    this.pos = 4;
  }
  align(n) { while ((this.pos - 4) % n !== 0) this.bytes[this.pos++] = 0; }
  u8(v) { this.bytes[this.pos++] = v; }
  u32(v) { this.align(4); this.view.setUint32(this.pos, v, true); this.pos += 4; }
  i32(v) { this.align(4); this.view.setInt32(this.pos, v, true); this.pos += 4; }
  f64(v) { this.align(8); this.view.setFloat64(this.pos, v, true); this.pos += 8; }
  string(s) { const b = Buffer.from(s, "utf8"); this.u32(b.length + 1); this.bytes.set(b, this.pos); this.pos += b.length; this.u8(0); }
  blob(b) { this.u32(b.length); this.bytes.set(b, this.pos); this.pos += b.length; }
  header(sec, nanosec, frame) { this.i32(sec); this.u32(nanosec); this.string(frame); }
  result() { return this.bytes.slice(0, this.pos); }
}

const kFloat32 = 7, kUint32 = 6;

function pointCloud2(sec, nanosec, points, withXyz) {
  const n = points.length / 4;
  const fields = withXyz ? [["x", 0, kFloat32], ["y", 4, kFloat32], ["z", 8, kFloat32]] : [];
  fields.push(["intensity", 12, kFloat32], ["t", 16, kUint32]);
  const step = 20;
  const data = new Uint8Array(n * step);
  const dv = new DataView(data.buffer);
  for (let k = 0; k < n; ++k) {
    dv.setFloat32(k * step, points[4 * k], true);
    dv.setFloat32(k * step + 4, points[4 * k + 1], true);
    dv.setFloat32(k * step + 8, points[4 * k + 2], true);
    dv.setFloat32(k * step + 12, points[4 * k + 3], true);
    dv.setUint32(k * step + 16, 0, true);
  }
  const w = new CdrWriter(data.length + 512);
  w.header(sec, nanosec, "os_sensor");
  w.u32(1); w.u32(n);
  w.u32(fields.length);
  for (const [name, offset, type] of fields) { w.string(name); w.u32(offset); w.u8(type); w.u32(1); }
  w.u8(0);  // is_bigendian
  w.u32(step); w.u32(step * n);
  w.blob(data);
  w.u8(1);  // is_dense
  return w.result();
}

function odometry(sec, nanosec, p, q) {
  const w = new CdrWriter(1024);
  w.header(sec, nanosec, "odom");
  w.string("base_link");
  for (const v of p) w.f64(v);
  for (const v of q) w.f64(v);  // x y z w
  for (let i = 0; i < 36; ++i) w.f64(0);
  for (let i = 0; i < 6; ++i) w.f64(0);
  for (let i = 0; i < 36; ++i) w.f64(0);
  return w.result();
}

// Rotates v by the unit quaternion q = (x, y, z, w).
function rotate([x, y, z, w], v) {
  const t = [2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])];
  return [v[0] + w * t[0] + y * t[2] - z * t[1], v[1] + w * t[1] + z * t[0] - x * t[2],
          v[2] + w * t[2] + x * t[1] - y * t[0]];
}

function readLines(file) {
  return readFileSync(file, "utf8").split("\n").map((l) => l.trim()).filter((l) => l && !l.startsWith("#"));
}

async function main() {
  const args = parseArgs(process.argv);
  await zstd.isLoaded;
  const odom = readLines(path.join(args.dataset, "odometry.tum")).map((l) => l.split(/\s+/).map(Number));
  const framesFile = path.join(args.dataset, "frames.txt");
  const frames = existsSync(framesFile)
    ? readLines(framesFile).map((l) => l.split(/\s+/).map(Number))
    : odom.map((o, k) => [k, o[0], existsSync(path.join(args.dataset, "scans", String(k).padStart(6, "0") + ".bin")) ? 1 : 0]);
  const wanted = args.frames ? readLines(args.frames).map((l) => Number(l.split(/\s+/)[0])) : null;
  const isWanted = (stamp) => !wanted || wanted.some((s) => Math.abs(s - stamp) < 1e-3);

  const handle = await open(args.out, "w");
  let position = 0n;
  const writable = {
    write: async (buffer) => { await handle.write(buffer); position += BigInt(buffer.byteLength); },
    position: () => position,
  };
  const compressChunk = args.compression === "none" ? undefined
    : args.compression === "lz4" ? (data) => ({ compression: "lz4", compressedData: compressFrameSync(Buffer.from(data.buffer, data.byteOffset, data.byteLength)) })
    : (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) });
  const writer = new McapWriter({ writable, useChunks: true, chunkSize: args.chunkSize, compressChunk });
  await writer.start({ profile: "ros2", library: "sgraphs test writer (@mcap/core)" });
  const cloudSchema = await writer.registerSchema({ name: "sensor_msgs/msg/PointCloud2", encoding: "ros2msg", data: new Uint8Array() });
  const odomSchema = await writer.registerSchema({ name: "nav_msgs/msg/Odometry", encoding: "ros2msg", data: new Uint8Array() });
  const cloudChannel = await writer.registerChannel({ topic: args.cloudTopic, schemaId: cloudSchema, messageEncoding: "cdr", metadata: new Map() });
  const odomChannel = await writer.registerChannel({ topic: args.odomTopic, schemaId: odomSchema, messageEncoding: "cdr", metadata: new Map() });

  let sequence = 0, clouds = 0;
  for (let k = 0; k < odom.length; ++k) {
    const [stamp, tx, ty, tz, qx, qy, qz, qw] = odom[k];
    const ns = BigInt(args.epoch) * 1000000000n + BigInt(Math.round(stamp * 1e9));
    const sec = Number(ns / 1000000000n), nanosec = Number(ns % 1000000000n);
    const q = [qx, qy, qz, qw];
    const offset = rotate(q, args.baseLidar);
    const base = [tx - offset[0], ty - offset[1], tz - offset[2]];
    await writer.addMessage({ channelId: odomChannel, sequence: sequence++, logTime: ns, publishTime: ns,
                              data: odometry(sec, nanosec, base, q) });
    if (!frames[k] || frames[k][2] !== 1 || !isWanted(stamp)) continue;
    const file = path.join(args.dataset, "scans", String(frames[k][0]).padStart(6, "0") + ".bin");
    const raw = readFileSync(file);
    const points = new Float32Array(raw.buffer, raw.byteOffset, raw.byteLength / 4);
    await writer.addMessage({ channelId: cloudChannel, sequence: sequence++, logTime: ns, publishTime: ns,
                              data: pointCloud2(sec, nanosec, points, args.xyz) });
    ++clouds;
  }
  await writer.end();
  await handle.close();
  console.log(`${args.out}: ${odom.length} odometry messages, ${clouds} clouds, ${args.compression}`);
}

main().catch((e) => { console.error(`write_recording: ${e.message}`); process.exit(1); });
