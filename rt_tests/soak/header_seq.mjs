// Per topic of a lauvsimd recording, read with Foxglove's own @mcap/core:
// how many samples the daemon's writer wrote (the highest Header.seq: every
// writer numbers its samples from 1) and how many the recorder received, so
// that a loss shows as a gap. Prints one JSON object on stdout.
//   node header_seq.mjs NPM_DIR FILE.mcap
// CDR (XCDR1, either endianness): after the 4-byte encapsulation header,
// Header { string<31> vehicle; int64 sim_time_ns; uint64 seq; int64 wall_time_ns }.
import { createRequire } from "node:module";
import { readFileSync } from "node:fs";
import path from "node:path";

const [npmDir, file] = process.argv.slice(2);
if (!npmDir || !file) {
  console.error("usage: node header_seq.mjs NPM_DIR FILE.mcap");
  process.exit(2);
}
let mcap;
try {
  mcap = createRequire(path.join(path.resolve(npmDir), "package.json"))("@mcap/core");
} catch (e) {
  console.error(`@mcap/core not found under ${npmDir} (run scripts/install-deps): ${e.message}`);
  process.exit(2);
}

function headerSeq(data) {
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const little = data[1] === 1;  // encapsulation kind: CDR_LE = 0x0001
  const body = 4;
  const strlen = view.getUint32(body, little);
  let at = 4 + strlen;  // offsets within the body are relative to it
  at = Math.ceil(at / 8) * 8 + 8;  // align to 8, skip sim_time_ns
  return view.getBigUint64(body + at, little);
}

const bytes = new Uint8Array(readFileSync(file));
const readable = {
  size: async () => BigInt(bytes.byteLength),
  read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
};
const reader = await mcap.McapIndexedReader.Initialize({ readable });
const topics = {};
for await (const m of reader.readMessages()) {
  const topic = reader.channelsById.get(m.channelId).topic;
  const t = (topics[topic] ??= { received: 0, first_seq: null, last_seq: 0, out_of_order: 0 });
  const seq = Number(headerSeq(m.data));
  t.received += 1;
  if (t.first_seq === null) t.first_seq = seq;
  if (seq < t.last_seq) t.out_of_order += 1;
  t.last_seq = Math.max(t.last_seq, seq);
}
for (const t of Object.values(topics)) t.lost = t.last_seq - t.first_seq + 1 - t.received;
console.log(JSON.stringify({ file, topics }));
