// Checks an MCAP recording with the MCAP project's own reader (@mcap/core) and the Foxglove
// message schemas (@foxglove/schemas' JSON Schemas, through ajv). Test client only.
//
//   node check_mcap.mjs FILE [--stream]
//
// Prints one JSON object:
//   complete        the file ends with its Footer and magic and was read by its index; with
//                   --stream, or when the index cannot be read (index_error), the messages are
//                   checked from the streaming reader alone
//   channels        [{topic, schema, schema_encoding, message_encoding, messages}], by topic
//   invalid         [{topic, log_time, error}]: messages whose JSON does not parse or does not
//                   validate against the @foxglove/schemas schema of the channel's schema name
//                   (at most 20 listed; invalid_count counts them all)
//   statistics      the Statistics record (messages, chunks, per-topic counts), when indexed
//   stream          what McapStreamReader (CRCs validated) found: messages per topic, done
//   last_scene      per topic of schema foxglove.SceneUpdate, its last message's entities:
//                   {id: {frame_id, cubes, lines, texts, ...}} (primitive counts)
// Exit code 0 when it could read the file (whatever it found), 1 otherwise (message on stderr).
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import * as zstd from "@foxglove/wasm-zstd";
import Ajv from "ajv";
import { open, readFile } from "node:fs/promises";
import { createRequire } from "node:module";

const foxgloveSchemas = createRequire(import.meta.url)("@foxglove/schemas/jsonschema");

const kMaxListed = 20;

function fileReadable(handle, size) {
  return {
    size: async () => BigInt(size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buffer, 0, Number(length), Number(offset));
      if (bytesRead !== Number(length)) throw new Error(`short read at ${offset}`);
      return buffer;
    },
  };
}

// foxglove.SceneUpdate -> the SceneUpdate schema of @foxglove/schemas (ajv, compiled once).
function makeValidators() {
  const ajv = new Ajv({ allErrors: false, strict: false });
  const compiled = new Map();
  return (schemaName) => {
    if (!compiled.has(schemaName)) {
      const short = schemaName.startsWith("foxglove.") ? schemaName.slice("foxglove.".length) : undefined;
      const schema = short ? foxgloveSchemas[short] : undefined;
      compiled.set(schemaName, schema ? ajv.compile(schema) : undefined);
    }
    return compiled.get(schemaName);
  };
}

function entitySummary(update) {
  const out = {};
  for (const e of update.entities ?? []) {
    const counts = { frame_id: e.frame_id };
    for (const [key, value] of Object.entries(e)) {
      if (Array.isArray(value) && key !== "metadata") counts[key] = value.length;
    }
    out[e.id] = counts;
  }
  return out;
}

class Checker {
  constructor() {
    this.validatorOf = makeValidators();
    this.decoder = new TextDecoder();
    this.invalid = [];
    this.invalidCount = 0;
    this.counts = new Map();      // topic -> messages
    this.lastScene = {};
  }
  message(channel, schemaName, message) {
    const topic = channel.topic;
    this.counts.set(topic, (this.counts.get(topic) ?? 0) + 1);
    if (channel.messageEncoding !== "json") return;
    const fail = (error) => {
      ++this.invalidCount;
      if (this.invalid.length < kMaxListed) this.invalid.push({ topic, log_time: String(message.logTime), error });
    };
    let value;
    try {
      value = JSON.parse(this.decoder.decode(message.data));
    } catch (e) {
      fail(`JSON: ${e.message}`);
      return;
    }
    const validate = this.validatorOf(schemaName);
    if (!validate) {
      fail(`no @foxglove/schemas schema named ${schemaName}`);
      return;
    }
    if (!validate(value)) {
      const err = validate.errors[0];
      fail(`${err.instancePath || "/"} ${err.message}`);
      return;
    }
    if (schemaName === "foxglove.SceneUpdate") this.lastScene[topic] = entitySummary(value);
  }
}

async function indexedPass(path, checker) {
  const handle = await open(path, "r");
  try {
    const { size } = await handle.stat();
    const reader = await McapIndexedReader.Initialize({
      readable: fileReadable(handle, size),
      decompressHandlers: { zstd: (buffer, decompressedSize) => zstd.decompress(buffer, Number(decompressedSize)) },
    });
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      const channel = reader.channelsById.get(message.channelId);
      const schema = reader.schemasById.get(channel.schemaId);
      checker.message(channel, schema?.name ?? "", message);
    }
    const channels = [...reader.channelsById.values()].map((c) => {
      const schema = reader.schemasById.get(c.schemaId);
      return { topic: c.topic, schema: schema?.name ?? "", schema_encoding: schema?.encoding ?? "",
               message_encoding: c.messageEncoding, messages: checker.counts.get(c.topic) ?? 0 };
    });
    const stats = reader.statistics;
    const perTopic = {};
    if (stats) {
      for (const [id, n] of stats.channelMessageCounts) perTopic[reader.channelsById.get(id).topic] = Number(n);
    }
    return {
      channels,
      header: { profile: reader.header.profile, library: reader.header.library },
      statistics: stats && { messages: Number(stats.messageCount), chunks: stats.chunkCount,
                             start_time: String(stats.messageStartTime), end_time: String(stats.messageEndTime),
                             per_topic: perTopic },
      chunk_indexes: reader.chunkIndexes.length,
      data_section_crc: reader.dataSectionCrc ?? null,
    };
  } finally {
    await handle.close();
  }
}

// Every record from the start, as a live reader would: works on files that were never finished.
async function streamPass(path, checker) {
  const reader = new McapStreamReader({
    validateCrcs: true,
    decompressHandlers: { zstd: (buffer, decompressedSize) => zstd.decompress(buffer, Number(decompressedSize)) },
  });
  reader.append(await readFile(path));
  const channels = new Map();
  const schemas = new Map();
  const perTopic = {};
  let messages = 0;
  for (let record; (record = reader.nextRecord());) {
    if (record.type === "Schema") schemas.set(record.id, record);
    else if (record.type === "Channel") channels.set(record.id, record);
    else if (record.type === "Message") {
      ++messages;
      const channel = channels.get(record.channelId);
      if (checker && channel) checker.message(channel, schemas.get(channel.schemaId)?.name ?? "", record);
      const topic = channels.get(record.channelId)?.topic ?? `channel ${record.channelId}`;
      perTopic[topic] = (perTopic[topic] ?? 0) + 1;
    }
  }
  return { messages, per_topic: perTopic, done: reader.done(), bytes_left: reader.bytesRemaining() };
}

async function main() {
  const args = process.argv.slice(2);
  const path = args.find((a) => !a.startsWith("--"));
  if (!path) throw new Error("usage: node check_mcap.mjs FILE [--stream]");
  await zstd.isLoaded;
  const checker = new Checker();
  const out = { file: path, complete: false };
  if (!args.includes("--stream")) {
    try {
      Object.assign(out, await indexedPass(path, checker));
      out.complete = true;
    } catch (e) {
      out.index_error = e.message;
    }
  }
  // Messages are checked once: by the indexed pass, or by the stream when there is no index.
  out.stream = await streamPass(path, out.complete ? null : checker);
  out.invalid = checker.invalid;
  out.invalid_count = checker.invalidCount;
  out.last_scene = checker.lastScene;
  if (out.channels) out.channels.sort((a, b) => a.topic.localeCompare(b.topic));
  process.stdout.write(JSON.stringify(out, null, 1) + "\n");
}

main().catch((e) => {
  process.stderr.write(`check_mcap.mjs: ${e.message}\n`);
  process.exit(1);
});
