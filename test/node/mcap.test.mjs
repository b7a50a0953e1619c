// dsim record's MCAP files read by the MCAP project's own TypeScript library: @mcap/core's
// indexed reader (summary, chunk indexes, zstd and lz4 chunks through Foxglove's WebAssembly
// decompressors) opens recordings of a real 2-node world and counts, per channel, the
// messages and bytes that `dsim info --json` reports; a ModalState decodes from the file's own
// omgidl schema.
//
// Environment: DSIM_BIN_DIR (the build's bin/), DSIM_SOURCE_DIR, DSIM_TEST_TMP (scratch),
// DSIM_NODE_MODULES (where `npm ci` put the packages; default: beside this file).
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawn, spawnSync } from "node:child_process";
import { createRequire } from "node:module";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const SRC = process.env.DSIM_SOURCE_DIR ?? path.resolve(here, "../..");
const BIN = process.env.DSIM_BIN_DIR ?? path.join(SRC, "build", "bin");
const TMP = fs.mkdtempSync(path.join(process.env.DSIM_TEST_TMP ?? os.tmpdir(), "mcap_"));
const resolver = createRequire(path.join(process.env.DSIM_NODE_MODULES ?? path.join(here, "node_modules"), "x.js"));
const load = async (name) => import(pathToFileURL(resolver.resolve(name)).href);

const { McapIndexedReader } = await load("@mcap/core");
const zstd = await load("@foxglove/wasm-zstd");
const lz4 = (await load("@foxglove/wasm-lz4")).default;
const { parseIDL } = await load("@foxglove/omgidl-parser");
const { MessageReader } = await load("@foxglove/omgidl-serialization");
await zstd.isLoaded;
await lz4.isLoaded;
const decompressHandlers = {
  zstd: (data, size) => zstd.decompress(data, Number(size)),
  lz4: (data, size) => lz4(data, Number(size)),
};

// A DDS domain of this test process's own, away from the bridge test's (20..199).
const DOMAIN = Number(process.env.DSIM_TEST_DOMAIN ?? 200 + (process.pid % 30));
const STEPS = 200;

const children = new Set();
process.on("exit", () => {
  for (const c of children) c.kill("SIGKILL");
});

function start(name, args, logName) {
  const log = fs.openSync(path.join(TMP, `${logName}.log`), "w");
  const child = spawn(path.join(BIN, name), args, { stdio: ["ignore", log, log] });
  children.add(child);
  child.exited = new Promise((resolve) =>
    child.on("exit", (code, signal) => {
      children.delete(child);
      resolve({ code, signal });
    }),
  );
  return child;
}

async function stop(child, timeoutMs = 20000) {
  if (child.exitCode !== null || child.signalCode !== null) return child.exited;
  child.kill("SIGTERM");
  const timer = setTimeout(() => child.kill("SIGKILL"), timeoutMs);
  const r = await child.exited;
  clearTimeout(timer);
  return r;
}

async function within(what, promise, timeoutMs) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`timed out after ${timeoutMs} ms waiting for ${what}`)), timeoutMs);
  });
  try {
    return await Promise.race([promise, timeout]);
  } finally {
    clearTimeout(timer);
  }
}

// @mcap/core's IReadable over a file handle.
function readable(handle) {
  return {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buf = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buf, 0, buf.length, Number(offset));
      assert.equal(bytesRead, buf.length, "short read");
      return buf;
    },
  };
}

const show = (o) => JSON.stringify(o, (_, v) => (typeof v === "bigint" ? `${v}` : v));

const recordings = { zstd: path.join(TMP, "run_zstd.mcap"), lz4: path.join(TMP, "run_lz4.mcap") };

test("dsim record writes MCAP of a 2-node world", async () => {
  const topics = "ObjectSpec,ModalState,NodeTiming";
  const recorders = Object.entries(recordings).map(([compression, file]) =>
    start("dsim", ["record", "--out", file, "--topics", topics, "--compression", compression, "--domain", `${DOMAIN}`],
      `record_${compression}`),
  );
  // The recorders' readers need a moment to match the nodes' writers (as the C++ tests allow).
  await new Promise((r) => setTimeout(r, 500));
  const nodes = [1, 2].map((k) =>
    start("sim_node", ["--node-id", `${k}`, "--nodes", "2", "--scene", path.join(SRC, "scenes", "bench_25.yaml"),
      "--domain", `${DOMAIN}`, "--steps", `${STEPS}`, "--rate", "100"], `node_${k}`),
  );
  for (const n of nodes) assert.equal((await within("a sim_node to finish", n.exited, 60000)).code, 0);
  await new Promise((r) => setTimeout(r, 500));  // the last samples in flight
  for (const r of recorders) assert.equal((await stop(r)).code, 0);
});

for (const [compression, file] of Object.entries(recordings)) {
  test(`@mcap/core's indexed reader counts what dsim info counts (${compression})`, async () => {
    const info = spawnSync(path.join(BIN, "dsim"), ["info", file, "--json"], { encoding: "utf8" });
    assert.equal(info.status, 0, info.stderr);
    const expected = JSON.parse(info.stdout);
    assert.ok(!("problems" in expected), info.stdout);
    // 25 objects' states at each of 200 steps, less those sent before the recorder matched the
    // nodes' writers (on a loaded machine discovery can take a good part of the run): most of
    // them; at most one more of each object's for each of the two recorders (a node gives a
    // reader that matches while it runs every state at once, and this one records the states
    // the other's match brings too). What this test checks is that both readers count the same.
    assert.ok(expected.topics.ModalState.messages > (25 * STEPS) / 2, info.stdout);
    assert.ok(expected.topics.ModalState.messages <= 25 * (STEPS + 1 + 2), info.stdout);

    const handle = await fs.promises.open(file, "r");
    try {
      const reader = await McapIndexedReader.Initialize({ readable: readable(handle), decompressHandlers });
      assert.equal(reader.header.profile, "");
      assert.match(reader.header.library, /^dsim /);
      assert.ok(reader.chunkIndexes.length > 0);
      for (const c of reader.chunkIndexes) assert.equal(c.compression, compression);
      const byTopic = new Map();
      for (const channel of reader.channelsById.values()) {
        assert.equal(channel.messageEncoding, "cdr");
        const schema = reader.schemasById.get(channel.schemaId);
        assert.equal(schema.encoding, "omgidl");
        assert.equal(schema.name, expected.topics[channel.topic].type);
        byTopic.set(channel.topic, { channel, schema, messages: 0, bytes: 0 });
      }
      assert.deepEqual([...byTopic.keys()].sort(), Object.keys(expected.topics).sort());

      let first = null;
      let lastLogTime = 0n;
      for await (const m of reader.readMessages()) {
        const t = byTopic.get(reader.channelsById.get(m.channelId).topic);
        t.messages += 1;
        t.bytes += m.data.byteLength;
        assert.ok(m.logTime >= lastLogTime, "messages in log-time order");
        lastLogTime = m.logTime;
        if (first === null && t.channel.topic === "ModalState") first = m;
      }
      let total = 0;
      for (const [topic, t] of byTopic) {
        assert.equal(t.messages, expected.topics[topic].messages, `${topic} messages`);
        assert.equal(t.bytes, expected.topics[topic].bytes, `${topic} bytes`);
        assert.equal(Number(reader.statistics.channelMessageCounts.get(t.channel.id)), t.messages);
        total += t.messages;
      }
      assert.equal(total, expected.messages);
      assert.equal(Number(reader.statistics.messageCount), expected.messages);

      // The first ModalState, decoded from the file's own schema: a scene object, owned by one
      // of the 2 nodes, with a unit quaternion (float32: |q| = 1 to about 1e-6).
      const state = byTopic.get("ModalState");
      const definitions = parseIDL(new TextDecoder().decode(state.schema.data));
      const decoded = new MessageReader("dsim::ModalState", definitions).readMessage(first.data);
      assert.ok(decoded.object_id >= 1 && decoded.object_id <= 25, show(decoded));
      assert.ok(decoded.owner_node === 1 || decoded.owner_node === 2, show(decoded));
      const q = Array.from(decoded.q_WB);
      assert.equal(q.length, 4);
      assert.ok(Math.abs(Math.hypot(...q) - 1) < 1e-5, show(decoded));
      assert.ok(first.publishTime <= first.logTime, "written before it was received");
    } finally {
      await handle.close();
    }
  });
}
