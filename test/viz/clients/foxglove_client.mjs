// A Foxglove WebSocket client for the live view's tests: @foxglove/ws-protocol's FoxgloveClient
// over the ws package. It lists the advertised channels, subscribes to all of them, decodes the
// messages (JSON) and checks those of foxglove.* schemas against @foxglove/schemas with ajv.
//
//   node foxglove_client.mjs ws://127.0.0.1:PORT [--seconds S] [--expect-topics a,b]
//
// Runs for S seconds (default 3), or less: with --expect-topics it ends once each of those
// topics has a message. Prints one JSON summary: serverInfo, channels (id, topic, schemaName),
// messages per topic, validation failures, the last message per topic, missing expected topics,
// status messages. Exit 1: no connection; 2: an expected topic had no message; 0 otherwise.
import Ajv from "ajv";
import WebSocket from "ws";
import pkg from "@foxglove/ws-protocol";
import * as schemas from "@foxglove/schemas/jsonschema.js";

const { FoxgloveClient } = pkg;

function parseArgs(argv) {
  const args = { url: null, seconds: 3, expect: [] };
  for (let i = 0; i < argv.length; i += 1) {
    if (argv[i] === "--seconds") args.seconds = Number(argv[++i]);
    else if (argv[i] === "--expect-topics") args.expect = (argv[++i] ?? "").split(",").filter(Boolean);
    else if (!args.url) args.url = argv[i];
    else throw new Error(`unexpected argument ${argv[i]}`);
  }
  if (!args.url || !(args.seconds > 0)) {
    throw new Error("usage: foxglove_client.mjs ws://HOST:PORT [--seconds S] [--expect-topics a,b]");
  }
  return args;
}

let args;
try {
  args = parseArgs(process.argv.slice(2));
} catch (e) {
  console.error(e.message);
  process.exit(64);
}

const ajv = new Ajv({ strict: false, allErrors: true });
const validators = new Map();
function validatorOf(schemaName) {
  if (!validators.has(schemaName)) {
    const schema = schemas[schemaName.replace(/^foxglove\./, "")];
    validators.set(schemaName, schema ? ajv.compile(schema) : null);
  }
  return validators.get(schemaName);
}

const summary = {
  url: args.url,
  connected: false,
  serverInfo: null,
  channels: [],
  unadvertised: [],
  messages: {},
  failures: [],
  last: {},
  missingTopics: [],
  statuses: [],
  error: null,
};
const channels = new Map();       // channel id -> channel
const subscriptions = new Map();  // subscription id -> channel
const decoder = new TextDecoder();

let finished = false;
function finish(code) {
  if (finished) return;
  finished = true;
  summary.missingTopics = args.expect.filter((topic) => !summary.messages[topic]);
  if (code === 0 && summary.missingTopics.length) code = 2;
  // process.exit does not wait for a pipe to take a large summary: exit once it is written.
  process.stdout.write(JSON.stringify(summary) + "\n", () => process.exit(code));
}

const client = new FoxgloveClient({
  ws: new WebSocket(args.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
});
client.on("open", () => { summary.connected = true; });
client.on("error", (error) => {
  summary.error = String(error?.message ?? error);
  if (!summary.connected) finish(1);
});
client.on("close", () => {
  if (!summary.connected) {
    summary.error ??= "connection closed before it opened";
    finish(1);
  }
  finish(0);
});
client.on("serverInfo", (info) => { summary.serverInfo = info; });
client.on("status", (status) => { summary.statuses.push(status); });
client.on("advertise", (advertised) => {
  for (const channel of advertised) {
    channels.set(channel.id, channel);
    summary.channels.push({ id: channel.id, topic: channel.topic, encoding: channel.encoding,
                            schemaName: channel.schemaName, schemaEncoding: channel.schemaEncoding });
    subscriptions.set(client.subscribe(channel.id), channel);
  }
});
client.on("unadvertise", (ids) => { summary.unadvertised.push(...ids); });
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const channel = subscriptions.get(subscriptionId);
  if (!channel) {
    summary.failures.push({ subscriptionId, error: "message for an unknown subscription" });
    return;
  }
  const topic = channel.topic;
  summary.messages[topic] = (summary.messages[topic] ?? 0) + 1;
  let message;
  try {
    message = JSON.parse(decoder.decode(data));
  } catch (e) {
    summary.failures.push({ topic, schemaName: channel.schemaName, error: `not JSON: ${e.message}` });
    return;
  }
  summary.last[topic] = { logTimeNs: String(timestamp), message };
  if (channel.schemaName.startsWith("foxglove.")) {
    const validate = validatorOf(channel.schemaName);
    if (!validate) {
      summary.failures.push({ topic, schemaName: channel.schemaName, error: "no such schema in @foxglove/schemas" });
    } else if (!validate(message)) {
      summary.failures.push({ topic, schemaName: channel.schemaName, error: ajv.errorsText(validate.errors) });
    }
  }
  if (args.expect.length && args.expect.every((t) => summary.messages[t])) {
    client.close();
    finish(0);
  }
});

setTimeout(() => {
  if (!summary.connected) {
    summary.error ??= `no connection within ${args.seconds} s`;
    finish(1);
  }
  client.close();
  finish(0);
}, args.seconds * 1000);
