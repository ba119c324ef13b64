// Decodes every message of a lauvsim MCAP recording the way Foxglove does:
// each channel's schema (encoding "omgidl") through @foxglove/omgidl-parser,
// each message's CDR bytes through @foxglove/omgidl-serialization's
// MessageReader for the schema's name; the records come from @mcap/core.
// All three are Foxglove's own npm packages, installed by scripts/install-deps
// into NPM_DIR. Prints one JSON object on stdout:
//   schemas  {name: "ok" | the parser's error}
//   topics   {topic: {messages, decoded, errors, first_error, seq_first, seq_last,
//             seq_steps_by_one, sim_time_ordered}}
//   truth    [[topic, sim_time_ns, x, y, z], ...] for every ground-truth message
//
//   node decode_mcap.mjs NPM_DIR FILE.mcap
// Exit code 0 when the file was read (decoding errors are reported in the
// JSON), 1 when the MCAP library threw, 2 on bad usage or a missing library.
import { createRequire } from "node:module";
import { readFileSync } from "node:fs";
import path from "node:path";

const [npmDir, file] = process.argv.slice(2);
if (!npmDir || !file) {
  console.error("usage: node decode_mcap.mjs NPM_DIR FILE.mcap");
  process.exit(2);
}

let mcap, omgidlParser, omgidlSerialization;
try {
  const load = createRequire(path.join(path.resolve(npmDir), "package.json"));
  mcap = load("@mcap/core");
  omgidlParser = load("@foxglove/omgidl-parser");
  omgidlSerialization = load("@foxglove/omgidl-serialization");
} catch (e) {
  console.error(`Foxglove's npm packages not found under ${npmDir} (run scripts/install-deps): ${e.message}`);
  process.exit(2);
}

const bytes = new Uint8Array(readFileSync(file));
const readable = {
  size: async () => BigInt(bytes.byteLength),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};

// CDR's 64-bit integers decode as BigInt: JSON carries them as numbers (the
// values here stay far below 2^53).
const plain = (v) => (typeof v === "bigint" ? Number(v) : v);

try {
  const reader = await mcap.McapIndexedReader.Initialize({ readable });
  const schemas = {};
  const readers = new Map();  // schema id -> MessageReader
  for (const [id, s] of reader.schemasById) {
    if (s.encoding !== "omgidl") {
      schemas[s.name] = `encoding '${s.encoding}', not omgidl`;
      continue;
    }
    try {
      const definitions = omgidlParser.parseIDL(new TextDecoder("utf-8", { fatal: true }).decode(s.data));
      readers.set(id, new omgidlSerialization.MessageReader(s.name, definitions));
      schemas[s.name] = "ok";
    } catch (e) {
      schemas[s.name] = String(e.message).split("\n")[0];
    }
  }
  const topics = {};
  for (const c of reader.channelsById.values()) {
    topics[c.topic] = { messages: 0, decoded: 0, errors: 0, first_error: "", seq_first: null,
                        seq_last: null, seq_steps_by_one: true, sim_time_ordered: true };
  }
  const truth = [];
  const lastSimTime = {};
  for await (const m of reader.readMessages()) {
    const channel = reader.channelsById.get(m.channelId);
    const t = topics[channel.topic];
    ++t.messages;
    const r = readers.get(channel.schemaId);
    if (!r) {
      ++t.errors;
      continue;
    }
    let msg;
    try {
      msg = r.readMessage(m.data);
    } catch (e) {
      ++t.errors;
      t.first_error ||= String(e.message);
      continue;
    }
    ++t.decoded;
    const seq = plain(msg.header.seq);
    const simTime = plain(msg.header.sim_time_ns);
    if (t.seq_last !== null && seq !== t.seq_last + 1) t.seq_steps_by_one = false;
    if (t.seq_first === null) t.seq_first = seq;
    t.seq_last = seq;
    if (lastSimTime[channel.topic] !== undefined && simTime < lastSimTime[channel.topic])
      t.sim_time_ordered = false;
    lastSimTime[channel.topic] = simTime;
    if (channel.topic.endsWith("/truth"))
      truth.push([channel.topic, simTime, ...Array.from(msg.position, plain)]);
  }
  console.log(JSON.stringify({ schemas, topics, truth }));
} catch (e) {
  console.error(`@mcap/core could not read ${file}: ${e.message}`);
  process.exit(1);
}
