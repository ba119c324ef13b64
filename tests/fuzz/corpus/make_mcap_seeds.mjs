// Writes the MCAP reader's seeds (corpus/mcap_reader/) with Foxglove's own
// writer, @mcap/core, so that the fuzzer starts from files of the reference
// implementation rather than of ours: one chunked and indexed, one without
// chunks, and one cut in the middle as a killed writer leaves it.
//   node tests/fuzz/corpus/make_mcap_seeds.mjs build/npm tests/fuzz/corpus/mcap_reader
import { createRequire } from "node:module";
import { writeFileSync } from "node:fs";
import path from "node:path";

const [npmDir, outDir] = process.argv.slice(2);
const { McapWriter, TempBuffer } = createRequire(path.join(path.resolve(npmDir), "package.json"))(
  "@mcap/core",
);

const idl = "module lauv { module msg { struct Depth { double depth; }; }; };";

async function write(options) {
  const buffer = new TempBuffer();
  const w = new McapWriter({ writable: buffer, chunkSize: 64, ...options });
  await w.start({ profile: "", library: "make_mcap_seeds" });
  const schemaId = await w.registerSchema({
    name: "lauv::msg::Depth",
    encoding: "omgidl",
    data: new TextEncoder().encode(idl),
  });
  const channelId = await w.registerChannel({
    schemaId,
    topic: "lauv_1/depth",
    messageEncoding: "cdr",
    metadata: new Map([["vehicle", "lauv_1"]]),
  });
  for (let i = 0; i < 4; ++i) {
    const data = new Uint8Array(12);
    data.set([0, 1, 0, 0]);
    new DataView(data.buffer).setFloat64(4, 0.5 * i, true);
    await w.addMessage({
      channelId,
      sequence: i + 1,
      logTime: BigInt(1_000_000 * (i + 1)),
      publishTime: BigInt(1_000_000 * (i + 1)),
      data,
    });
  }
  await w.end();
  return buffer.get();
}

const chunked = await write({});
writeFileSync(path.join(outDir, "chunked.mcap"), chunked);
writeFileSync(path.join(outDir, "unchunked.mcap"), await write({ useChunks: false }));
writeFileSync(path.join(outDir, "cut.mcap"), chunked.subarray(0, Math.floor(chunked.length / 2)));
