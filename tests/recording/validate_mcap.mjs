// Independent check of lauvsim's MCAP files with the official TypeScript
// library, @mcap/core (Foxglove's own reader), installed by scripts/install-deps
// into a project-local folder. Prints one JSON object on stdout.
//
//   node validate_mcap.mjs NPM_DIR indexed FILE   McapIndexedReader: footer, summary
//                                                 CRC, chunk indexes, message indexes
//   node validate_mcap.mjs NPM_DIR stream FILE    McapStreamReader: every record from the
//                                                 start, chunk CRCs; stops at a cut file
// Exit code 0 when the library read the file, 1 when it threw (message on stderr),
// 2 on bad usage or a missing library.
import { createRequire } from "node:module";
import { readFileSync } from "node:fs";
import path from "node:path";

const [npmDir, mode, file] = process.argv.slice(2);
if (!npmDir || !file || (mode !== "indexed" && mode !== "stream")) {
  console.error("usage: node validate_mcap.mjs NPM_DIR indexed|stream FILE.mcap");
  process.exit(2);
}

let mcap;
try {
  mcap = createRequire(path.join(path.resolve(npmDir), "package.json"))("@mcap/core");
} catch (e) {
  console.error(`@mcap/core not found under ${npmDir} (run scripts/install-deps): ${e.message}`);
  process.exit(2);
}

const bytes = new Uint8Array(readFileSync(file));

function countChannel(counts, topic) {
  counts[topic] = (counts[topic] ?? 0) + 1;
}

async function readIndexed() {
  const readable = {
    size: async () => BigInt(bytes.byteLength),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await mcap.McapIndexedReader.Initialize({ readable });
  const counts = {};
  let messages = 0;
  let lastSequence = {};
  let inOrder = true;
  for await (const m of reader.readMessages()) {
    const topic = reader.channelsById.get(m.channelId).topic;
    countChannel(counts, topic);
    if (lastSequence[topic] !== undefined && m.sequence !== lastSequence[topic] + 1) inOrder = false;
    lastSequence[topic] = m.sequence;
    ++messages;
  }
  const channels = [...reader.channelsById.values()].map((c) => ({
    topic: c.topic,
    encoding: c.messageEncoding,
    schema: reader.schemasById.get(c.schemaId)?.name ?? "",
    schemaEncoding: reader.schemasById.get(c.schemaId)?.encoding ?? "",
  }));
  return {
    reader: "McapIndexedReader",
    library: reader.header.library,
    messages,
    counts,
    sequencesInOrder: inOrder,
    chunks: reader.chunkIndexes.length,
    statisticsMessages: Number(reader.statistics?.messageCount ?? -1n),
    channels,
  };
}

function readStream() {
  const reader = new mcap.McapStreamReader({ validateCrcs: true });
  reader.append(bytes);
  const topics = new Map();
  const counts = {};
  let messages = 0;
  let sawDataEnd = false;
  for (let rec; (rec = reader.nextRecord()); ) {
    if (rec.type === "Channel") topics.set(rec.id, rec.topic);
    else if (rec.type === "Message") {
      countChannel(counts, topics.get(rec.channelId) ?? `#${rec.channelId}`);
      ++messages;
    } else if (rec.type === "DataEnd") sawDataEnd = true;
  }
  return {
    reader: "McapStreamReader",
    messages,
    counts,
    done: reader.done(),
    sawDataEnd,
    bytesRemaining: reader.bytesRemaining(),
    channels: [...topics.values()].map((t) => ({ topic: t })),
  };
}

try {
  const result = mode === "indexed" ? await readIndexed() : readStream();
  console.log(JSON.stringify(result));
} catch (e) {
  console.error(`@mcap/core rejected ${file}: ${e.message}`);
  process.exit(1);
}
