// A Foxglove client of lauvsim-foxglove, made of Foxglove's own npm packages:
// @foxglove/ws-protocol's FoxgloveClient (over the `ws` WebSocket) speaks the
// protocol; every "cdr" channel's omgidl schema goes through
// @foxglove/omgidl-parser and its messages through
// @foxglove/omgidl-serialization; every "json" foxglove.* message is checked
// (ajv) against @foxglove/schemas' JSON Schema of that name, Foxglove's own.
// It subscribes to every channel as it is advertised, including later ones.
//
//   node ws_client.mjs NPM_DIR URL [--seconds S] [--stall-after S [--stall-for D]] [--bad-requests]
//     --seconds S       stay connected S seconds (default 8), then print the summary
//     --stall-after S   S seconds after connecting, stop reading the socket (a
//                       slow client: the kernel's buffers, then the server's
//                       queue for us fill); --stall-for D: read again D s later
//     --bad-requests    also send requests the server must refuse: a subscribe
//                       to an unknown channel, text that is not JSON, an
//                       unknown op, a field of the wrong type, an unknown
//                       unsubscribe, a subscription id in use, a channel
//                       subscribed twice
// stderr gets "open PORT" (our local port, as the server's log names us),
// "subscribed N" as channels are subscribed and "stalled"/"resumed" (for
// tests to wait on); stdout one JSON object at the end:
//   serverInfo, local_port, connected, failed, statuses [{level, message}],
//   time {frames, first, last},
//   channels {topic: {id, encoding, schemaName, schemaEncoding, schema_ok,
//             advertised_ms, messages, decoded, errors, first_error,
//             first_message_ms (since its subscription), last_message_ms
//             (since the start), last_timestamp (the message's, ns), last (decoded, a
//             few fields)}}
// Exit 0 after the summary, 1 if the connection failed, 2 on bad usage or a
// missing package.
import { createRequire } from "node:module";
import path from "node:path";

const args = process.argv.slice(2);
const [npmDir, url] = args;
if (!npmDir || !url) {
  console.error("usage: node ws_client.mjs NPM_DIR URL [--seconds S] [--stall-after S] [--bad-requests]");
  process.exit(2);
}
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i < 0 ? fallback : Number(args[i + 1]);
};
const seconds = option("--seconds", 8);
const stallAfter = option("--stall-after", -1);
const stallFor = option("--stall-for", -1);
const badRequests = args.includes("--bad-requests");

let wsp, WebSocket, omgidlParser, omgidlSerialization, schemas, Ajv;
try {
  const load = createRequire(path.join(path.resolve(npmDir), "package.json"));
  wsp = load("@foxglove/ws-protocol");
  WebSocket = load("ws");
  omgidlParser = load("@foxglove/omgidl-parser");
  omgidlSerialization = load("@foxglove/omgidl-serialization");
  schemas = load("@foxglove/schemas/jsonschema");
  Ajv = load("ajv");
} catch (e) {
  console.error(`npm packages not found under ${npmDir} (run scripts/install-deps): ${e.message}`);
  process.exit(2);
}
const ajv = new (Ajv.default ?? Ajv)({ strict: false, allErrors: false });
const validators = new Map(); // "foxglove.X" -> validate function
const validatorOf = (schemaName) => {
  if (!validators.has(schemaName)) {
    const official = schemas[schemaName.replace(/^foxglove\./, "")];
    validators.set(schemaName, official ? ajv.compile(official) : null);
  }
  return validators.get(schemaName);
};

const plain = (v) => (typeof v === "bigint" ? Number(v) : v);
const start = Date.now();
const ms = () => Date.now() - start;
const summary = { serverInfo: null, statuses: [], time: { frames: 0, first: null, last: null }, channels: {} };
const byId = new Map(); // channel id -> {channel, reader, entry}
const bySubscription = new Map(); // subscription id -> channel id
let subscribedAt = new Map(); // channel id -> ms
let sentDuplicates = false;

const ws = new WebSocket(url, [wsp.FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new wsp.FoxgloveClient({ ws });
let failed = null;
client.on("error", (e) => { failed = failed ?? String(e?.message ?? e); });
client.on("close", () => {});
client.on("serverInfo", (info) => { summary.serverInfo = info; });
client.on("status", (s) => { summary.statuses.push({ level: s.level, message: s.message }); });
client.on("time", (t) => {
  ++summary.time.frames;
  const ns = plain(t.timestamp);
  summary.time.first = summary.time.first ?? ns;
  summary.time.last = ns;
});
client.on("advertise", (channels) => {
  for (const c of channels) {
    const entry = { id: c.id, encoding: c.encoding, schemaName: c.schemaName,
                    schemaEncoding: c.schemaEncoding, schema_ok: true, schema_error: "",
                    advertised_ms: ms(), messages: 0, decoded: 0, errors: 0, first_error: "",
                    first_message_ms: null, last_message_ms: null, last: null };
    let reader = null;
    try {
      if (c.encoding === "cdr" && c.schemaEncoding === "omgidl") {
        reader = new omgidlSerialization.MessageReader(c.schemaName, omgidlParser.parseIDL(c.schema));
      } else if (c.encoding === "json" && c.schemaEncoding === "jsonschema") {
        JSON.parse(c.schema); // our own schema must at least be JSON
        const validate = validatorOf(c.schemaName);
        if (!validate) throw new Error(`@foxglove/schemas has no schema '${c.schemaName}'`);
        reader = { readMessage: (bytes) => {
          const m = JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(bytes));
          if (!validate(m)) throw new Error(ajv.errorsText(validate.errors));
          return m;
        } };
      } else {
        throw new Error(`encoding ${c.encoding} / ${c.schemaEncoding}`);
      }
    } catch (e) {
      entry.schema_ok = false;
      entry.schema_error = String(e.message).split("\n")[0];
    }
    summary.channels[c.topic] = entry;
    byId.set(c.id, { channel: c, reader, entry });
    const sub = client.subscribe(c.id);
    bySubscription.set(sub, c.id);
    subscribedAt.set(c.id, ms());
  }
  if (badRequests && !sentDuplicates && bySubscription.size >= 2) {
    sentDuplicates = true;
    const [[firstSub, firstChannel], [, secondChannel]] = [...bySubscription.entries()];
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: firstSub, channelId: secondChannel }] }));
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 700007, channelId: firstChannel }] }));
  }
  console.error(`subscribed ${byId.size}`);
});
// A few fields of the last message, for the tests' checks.
const keep = (m) => {
  const out = {};
  for (const k of ["header", "position", "attitude", "translation", "rotation", "child_frame_id",
                   "parent_frame_id", "latitude", "longitude", "valid", "tick", "entities"]) {
    if (m[k] !== undefined) out[k] = m[k];
  }
  return JSON.parse(JSON.stringify(out, (_, v) => plain(v)));
};
client.on("message", ({ subscriptionId, timestamp, data }) => {
  const id = bySubscription.get(subscriptionId);
  const c = byId.get(id);
  if (!c) return;
  const e = c.entry;
  ++e.messages;
  if (e.first_message_ms === null) e.first_message_ms = ms() - subscribedAt.get(id);
  e.last_message_ms = ms();
  e.last_timestamp = plain(timestamp);
  if (!c.reader) { ++e.errors; return; }
  try {
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    e.last = keep(c.reader.readMessage(bytes));
    ++e.decoded;
  } catch (err) {
    ++e.errors;
    e.first_error = e.first_error || String(err.message).split("\n")[0];
  }
});

ws.on("open", () => {
  summary.local_port = ws._socket.localPort; // how the server's log names us
  console.error(`open ${summary.local_port}`);
  if (badRequests) {
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 900001, channelId: 999999 }] }));
    ws.send("this is not JSON");
    ws.send(JSON.stringify({ op: "getParameters", parameterNames: [] }));
    ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: "x", channelId: 1 }] }));
    ws.send(JSON.stringify({ op: "unsubscribe", subscriptionIds: [424242] }));
  }
  if (stallAfter >= 0) {
    setTimeout(() => {
      // ws's own pause: a bare ws._socket.pause() is undone by ws itself, which
      // resumes the socket whenever its frame parser drains (receiverOnDrain).
      ws.pause(); // nothing more is read: the kernel's buffers, then the server's queue, fill
      console.error("stalled");
      if (stallFor >= 0) {
        setTimeout(() => {
          ws.resume();
          summary.resumed_ms = ms();
          console.error("resumed");
        }, stallFor * 1000);
      }
    }, stallAfter * 1000);
  }
});
ws.on("unexpected-response", (_, res) => { failed = `HTTP ${res.statusCode}`; });

setTimeout(() => {
  if (stallAfter >= 0) ws.resume();
  summary.failed = failed;
  summary.connected = summary.serverInfo !== null;
  process.stdout.write(JSON.stringify(summary) + "\n", () => process.exit(summary.connected ? 0 : 1));
}, seconds * 1000);
