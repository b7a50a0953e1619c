// dsim bridge from the client side: Foxglove's own client library (@foxglove/ws-protocol with
// ws) against `dsim bridge` on a running world of 3 sim_nodes, ModalState decoded from the
// advertised OMG IDL schema with @foxglove/omgidl-parser and -serialization; bad client input;
// HTTP files; and a load check (8 clients on bench_400, one client that never reads).
//
// Environment: DSIM_BIN_DIR (the build's bin/), DSIM_SOURCE_DIR, DSIM_TEST_TMP (scratch),
// DSIM_NODE_MODULES (where `npm ci` put the packages; default: beside this file).
import { test } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import crypto from "node:crypto";
import fs from "node:fs";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import readline from "node:readline";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const SRC = process.env.DSIM_SOURCE_DIR ?? path.resolve(here, "../..");
const BIN = process.env.DSIM_BIN_DIR ?? path.join(SRC, "build", "bin");
const TMP = fs.mkdtempSync(path.join(process.env.DSIM_TEST_TMP ?? os.tmpdir(), "ws_bridge_"));
const resolver = createRequire(path.join(process.env.DSIM_NODE_MODULES ?? path.join(here, "node_modules"), "x.js"));
// A package's export: CommonJS packages reach ESM as named exports or only under default.
const load = async (name, what) => {
  const m = await import(pathToFileURL(resolver.resolve(name)).href);
  return what === "default" ? m.default : m[what] ?? m.default?.[what];
};

const FoxgloveClient = await load("@foxglove/ws-protocol", "FoxgloveClient");
const WebSocket = await load("ws", "default");
const parseIDL = await load("@foxglove/omgidl-parser", "parseIDL");
const MessageReader = await load("@foxglove/omgidl-serialization", "MessageReader");
const MessageWriter = await load("@foxglove/omgidl-serialization", "MessageWriter");

// A DDS domain of this test process's own (0..232), as the C++ tests pick theirs.
const DOMAIN = Number(process.env.DSIM_TEST_DOMAIN ?? 20 + (process.pid % 180));

const children = new Set();
process.on("exit", () => {
  for (const c of children) c.kill("SIGKILL");
});

// Starts a process; its stdout lines are kept (and waited on with waitLine), stderr goes to a log.
function start(name, args, logName) {
  const log = fs.openSync(path.join(TMP, `${logName}.log`), "w");
  const child = spawn(path.join(BIN, name), args, { stdio: ["ignore", "pipe", log] });
  children.add(child);
  child.lines = [];
  child.exited = new Promise((resolve) =>
    child.on("exit", (code, signal) => {
      children.delete(child);
      resolve({ code, signal });
    }),
  );
  readline.createInterface({ input: child.stdout }).on("line", (l) => child.lines.push(l));
  return child;
}

async function waitFor(what, predicate, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const v = predicate();
    if (v) return v;
    if (Date.now() > deadline) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

async function stop(child, timeoutMs = 15000) {
  if (child.exitCode !== null || child.signalCode !== null) return child.exited;
  child.kill("SIGTERM");
  const timer = setTimeout(() => child.kill("SIGKILL"), timeoutMs);
  const r = await child.exited;
  clearTimeout(timer);
  return r;
}

function startWorld(scene, domain, rateHz) {
  const nodes = [];
  for (let k = 1; k <= 3; ++k) {
    const args = ["--node-id", `${k}`, "--nodes", "3", "--scene", path.join(SRC, "scenes", scene), "--domain", `${domain}`];
    if (rateHz) args.push("--rate", `${rateHz}`);
    nodes.push(start("sim_node", args, `${scene}_node_${k}`));
  }
  return nodes;
}

async function startBridge(domain, extra = []) {
  const bridge = start("dsim", ["bridge", "--domain", `${domain}`, "--port", "0", ...extra], `bridge_${domain}`);
  const line = await waitFor("the bridge to listen", () => bridge.lines[0] ?? (bridge.exitCode !== null ? "exit" : null), 30000);
  assert.notEqual(line, "exit", "dsim bridge exited before it listened");
  const info = JSON.parse(line);
  assert.equal(info.event, "listening");
  bridge.port = info.port;
  return bridge;
}

async function summaryOf(bridge) {
  const r = await stop(bridge);
  assert.equal(r.code, 0, `dsim bridge exited with ${JSON.stringify(r)}`);
  const s = bridge.lines.map((l) => JSON.parse(l)).find((j) => j.event === "summary");
  assert.ok(s, "no summary on stdout");
  return s;
}

// A FoxgloveClient on ws, with what it heard.
async function connect(port, protocol = FoxgloveClient.SUPPORTED_SUBPROTOCOL, query = "", headers = undefined) {
  const ws = new WebSocket(`ws://127.0.0.1:${port}/${query}`, [protocol], headers ? { headers } : undefined);
  const client = new FoxgloveClient({ ws });
  const c = { ws, client, channels: new Map(), statuses: [], serverInfo: null, closed: null };
  client.on("serverInfo", (i) => (c.serverInfo = i));
  client.on("advertise", (chs) => chs.forEach((ch) => c.channels.set(ch.topic, ch)));
  client.on("status", (s) => c.statuses.push(s));
  client.on("close", (e) => (c.closed = e));
  await waitFor("advertise", () => c.channels.size > 0, 10000);
  return c;
}

function decoderFor(channel) {
  assert.equal(channel.encoding, "cdr");
  assert.equal(channel.schemaEncoding, "omgidl");
  return new MessageReader(channel.schemaName, parseIDL(channel.schema));
}

function allFinite(values) {
  return values.every((v) => Number.isFinite(v));
}

function bytesOf(dataView) {
  return new Uint8Array(dataView.buffer, dataView.byteOffset, dataView.byteLength);
}

// One raw HTTP request (no client-side path normalisation): status and body.
function rawHttp(port, target, extraHeaders = "") {
  return new Promise((resolve, reject) => {
    const s = net.connect(port, "127.0.0.1", () => s.write(`GET ${target} HTTP/1.1\r\nHost: 127.0.0.1\r\n${extraHeaders}Connection: close\r\n\r\n`));
    const chunks = [];
    s.on("data", (d) => chunks.push(d));
    s.on("error", reject);
    s.on("close", () => {
      const text = Buffer.concat(chunks).toString("latin1");
      const [head, ...body] = text.split("\r\n\r\n");
      resolve({ status: Number(head.split(" ")[1]), head, body: body.join("\r\n\r\n") });
    });
  });
}

// A client frame (masked, FIN) of the given opcode.
function wsFrame(opcode, payload) {
  const mask = crypto.randomBytes(4);
  const n = payload.length;
  const head = n < 126 ? Buffer.from([0x80 | opcode, 0x80 | n]) : Buffer.alloc(4);
  if (n >= 126) {
    head[0] = 0x80 | opcode;
    head[1] = 0x80 | 126;
    head.writeUInt16BE(n, 2);
  }
  const body = Buffer.from(payload);
  for (let i = 0; i < n; ++i) body[i] ^= mask[i % 4];
  return Buffer.concat([head, mask, body]);
}

// A WebSocket client over a bare socket that subscribes and then never reads again.
function stalledClient(port, channelIds) {
  return new Promise((resolve, reject) => {
    const s = net.connect(port, "127.0.0.1");
    const key = crypto.randomBytes(16).toString("base64");
    let got = "";
    s.on("error", reject);
    s.on("connect", () =>
      s.write(
        `GET / HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n` +
          `Sec-WebSocket-Key: ${key}\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n`,
      ),
    );
    const onData = (d) => {
      got += d.toString("latin1");
      if (!got.includes("\r\n\r\n")) return;
      s.off("data", onData);
      if (!got.startsWith("HTTP/1.1 101")) return reject(new Error(`handshake refused: ${got.split("\r\n")[0]}`));
      s.write(wsFrame(1, JSON.stringify({ op: "subscribe", subscriptions: channelIds.map((channelId, id) => ({ id, channelId })) })));
      s.pause(); // never reads again: the kernel's buffers fill, then the bridge's send limit acts
      resolve(s);
    };
    s.on("data", onData);
  });
}

// CPU seconds (user + system) of a process so far, from /proc/PID/stat.
function cpuSeconds(pid) {
  const stat = fs.readFileSync(`/proc/${pid}/stat`, "utf8");
  const f = stat.slice(stat.lastIndexOf(")") + 2).split(" ");
  return (Number(f[11]) + Number(f[12])) / 100; // utime, stime in clock ticks (USER_HZ 100)
}

function rssBytes(pid) {
  const m = fs.readFileSync(`/proc/${pid}/status`, "utf8").match(/VmRSS:\s+(\d+) kB/);
  return Number(m[1]) * 1024;
}

test("a Foxglove client sees every object of a 3-node world, decoded from the advertised schema", { timeout: 240000 }, async (t) => {
  const www = path.join(TMP, "www");
  fs.mkdirSync(www, { recursive: true });
  fs.writeFileSync(path.join(www, "index.html"), "<!doctype html><title>viewer</title>");
  fs.writeFileSync(path.join(www, "app.js"), "export const ok = 1;");
  fs.writeFileSync(path.join(TMP, "secret.txt"), "not for clients");
  const nodes = startWorld("bench_25.yaml", DOMAIN, 100);
  const bridge = await startBridge(DOMAIN, ["--www", www]);
  t.after(async () => {
    for (const n of nodes) await stop(n);
    await stop(bridge);
  });

  const c = await connect(bridge.port);
  assert.equal(c.ws.protocol, "foxglove.websocket.v1");
  assert.ok(c.serverInfo, "serverInfo comes first");
  for (const topic of ["ObjectSpec", "ModalState", "NodeTiming", "Ownership", "Command"]) {
    const ch = c.channels.get(topic);
    assert.ok(ch, `${topic} advertised`);
    assert.equal(ch.schemaName, `dsim::${topic}`);
    assert.match(ch.schema, new RegExp(`struct ${topic}\\b`));
    assert.doesNotMatch(ch.schema, /#include/, "schemas are self-contained");
  }

  // ModalState: every object, owned by one of the 3 nodes, nothing NaN.
  const modal = c.channels.get("ModalState");
  const reader = decoderFor(modal);
  const latest = new Map();
  let decoded = 0;
  const modalSubs = new Set([c.client.subscribe(modal.id)]);
  c.client.on("message", ({ subscriptionId, data }) => {
    if (!modalSubs.has(subscriptionId)) return;
    const bytes = bytesOf(data);
    assert.equal(bytes.length, 124, "ModalState is 120 bytes and its 4-byte encapsulation");
    const m = reader.readMessage(bytes);
    ++decoded;
    latest.set(m.object_id, m);
  });
  await waitFor("all 25 objects' states", () => latest.size >= 25, 90000);
  const ids = [...latest.keys()].sort((a, b) => a - b);
  assert.deepEqual(ids, Array.from({ length: 25 }, (_, i) => i + 1));
  for (const m of latest.values()) {
    assert.ok(m.owner_node >= 1 && m.owner_node <= 3, `object ${m.object_id} owner ${m.owner_node}`);
    const values = [...m.p_WB, ...m.q_WB, ...m.v_WB, ...m.w_WB, ...m.modes];
    assert.equal(values.length, 3 + 4 + 3 + 3 + 12);
    assert.ok(allFinite(values), `object ${m.object_id} has a non-finite value`);
    const qn = Math.hypot(...m.q_WB);
    assert.ok(Math.abs(qn - 1) < 1e-3, `object ${m.object_id}: |q| = ${qn}`);
  }
  const owners = new Set([...latest.values()].map((m) => m.owner_node));
  assert.equal(owners.size, 3, "the objects are spread over the 3 nodes");
  for (const s of modalSubs) c.client.unsubscribe(s);
  modalSubs.clear();

  // The foxglove.sdk.v1 subprotocol is answered as offered.
  const sdk = await connect(bridge.port, "foxglove.sdk.v1");
  assert.equal(sdk.ws.protocol, "foxglove.sdk.v1");

  // A late joiner gets every object's model at once (ObjectSpec is published once, at start).
  const specCh = sdk.channels.get("ObjectSpec");
  const specReader = decoderFor(specCh);
  const specs = new Map();
  const specSub = sdk.client.subscribe(specCh.id);
  const models = new Map();
  const modelSub = sdk.client.subscribe(sdk.channels.get("/dsim/object_model").id);
  const scenes = new Map();
  const sceneSub = sdk.client.subscribe(sdk.channels.get("/dsim/scene").id);
  const frames = new Map();
  const tfSub = sdk.client.subscribe(sdk.channels.get("/dsim/tf").id);
  sdk.client.on("message", ({ subscriptionId, data }) => {
    if (subscriptionId === specSub) {
      const s = specReader.readMessage(bytesOf(data));
      specs.set(s.object_id, s);
    } else if (subscriptionId === modelSub) {
      const m = JSON.parse(new TextDecoder().decode(data));
      models.set(m.object_id, m);
    } else if (subscriptionId === sceneSub) {
      for (const e of JSON.parse(new TextDecoder().decode(data)).entities) scenes.set(e.id, e);
    } else if (subscriptionId === tfSub) {
      for (const f of JSON.parse(new TextDecoder().decode(data)).transforms) frames.set(f.child_frame_id, f);
    }
  });
  await waitFor("25 ObjectSpec, 25 models, 25 meshes, 25 frames", () => specs.size >= 25 && models.size >= 25 && scenes.size >= 25 && frames.size >= 25, 30000);
  for (const [id, m] of models) {
    const V = m.vertices.length / 3;
    assert.ok(Number.isInteger(V) && V > 0);
    assert.equal(m.indices.length % 3, 0);
    assert.ok(m.indices.every((i) => Number.isInteger(i) && i >= 0 && i < V), `object ${id}: index out of range`);
    assert.equal(m.modes.length, Math.min(specs.get(id).mode_count, 12), `object ${id}: one displacement field per wire mode`);
    for (const mode of m.modes) assert.equal(mode.length, m.vertices.length);
    assert.equal(m.is_fixed, specs.get(id).is_fixed);
    assert.ok(allFinite(m.vertices) && m.modes.every(allFinite));
    const e = scenes.get(`obj/${id}`);
    assert.equal(e.frame_id, `obj/${id}`);
    assert.equal(e.triangles[0].points.length, V);
    assert.deepEqual(e.triangles[0].indices, m.indices);
    assert.equal(frames.get(`obj/${id}`).parent_frame_id, "world");
  }

  // Bad input: a status error each, nothing else; the connection and the bridge carry on.
  const before = sdk.statuses.length;
  const raw = sdk.ws;
  raw.send("{not json");
  raw.send(JSON.stringify({ op: "advertise", channels: [{ id: 1, topic: "Command", encoding: "cdr", schemaName: "x" }] }));
  raw.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 99, channelId: 424242 }] }));
  raw.send(Buffer.from([1, 1, 0, 0, 0, 9, 9, 9]));
  await waitFor("4 status errors", () => sdk.statuses.length >= before + 4, 5000);
  assert.ok(sdk.statuses.slice(before).every((s) => s.level === 2));
  assert.match(sdk.statuses[before + 1].message, /no client publishing/);
  assert.match(sdk.statuses[before + 2].message, /no channel 424242/);
  assert.match(sdk.statuses[before + 3].message, /client publish: 1 message\(s\) refused.*channel 1, which this connection has not advertised/);
  // A frame over the bridge's 1 MiB limit closes that connection (1009 "message too big", or
  // 1006 when the socket is gone before the client has finished sending), not the bridge.
  const big = new WebSocket(`ws://127.0.0.1:${bridge.port}`, ["foxglove.websocket.v1"]);
  const bigClosed = new Promise((r) => big.on("close", (code) => r(code)));
  big.on("error", () => {});
  big.on("open", () => big.send("x".repeat(2 << 20)));
  assert.ok([1006, 1009].includes(await bigClosed));
  // No subprotocol offered: refused at the handshake.
  const none = new WebSocket(`ws://127.0.0.1:${bridge.port}`);
  const refused = await new Promise((r) => none.on("unexpected-response", (_req, res) => r(res.statusCode)).on("open", () => r("open")));
  assert.equal(refused, 400);
  const stillFlowing = decoded;
  const again = c.client.subscribe(modal.id);
  modalSubs.add(again);
  await waitFor("states after the bad clients", () => decoded > stillFlowing + 25, 10000);
  c.client.unsubscribe(again);

  // HTTP on the same port: the viewer's files, never anything outside them.
  let r = await rawHttp(bridge.port, "/");
  assert.equal(r.status, 200);
  assert.match(r.head, /Content-Type: text\/html/i);
  assert.equal(r.body, "<!doctype html><title>viewer</title>");
  r = await rawHttp(bridge.port, "/app.js");
  assert.match(r.head, /Content-Type: text\/javascript/i);
  for (const target of ["/../secret.txt", "/%2e%2e/secret.txt", "/..%2fsecret.txt", "//../secret.txt"]) {
    r = await rawHttp(bridge.port, target);
    assert.ok(r.status === 403 || r.status === 400, `${target}: ${r.status}`);
    assert.ok(!r.body.includes("not for clients"), `${target} leaked a file outside --www`);
  }
  assert.equal((await rawHttp(bridge.port, "/missing.js")).status, 404);

  c.client.close();
  sdk.client.close();
  const s = await summaryOf(bridge);
  assert.ok(s.published.ModalState > 0);
  assert.equal(s.objects, 25);
  for (const conn of s.connections) assert.equal(conn.dropped, 0, "a reading client on loopback loses nothing");
  t.diagnostic(`ModalState decoded ${decoded}; bridge published ${JSON.stringify(s.published)}`);
});

// The world's rate for the load check: 400 ModalStates a step to each of 8 reading clients
// (8,000 messages a second each at 20 steps/s). The bridge forwards that on a 2-core machine
// with a fifth of a core and the clients read it with a seventh; a world stepping as fast as
// it can takes both cores, and the bridge, starved, drops 15-40 % (docs/bridge.md:
// launch_scripts/bridge_load.sh).
const LOAD_RATE_HZ = 20;

test("load: 8 clients on bench_400, and a client that never reads cannot grow the bridge's memory", { timeout: 300000 }, async (t) => {
  const domain = (DOMAIN + 1) % 233;
  const sendBuffer = 256 * 1024;
  // A budget that leaves the hand-off from DDS a quarter (1 MiB) and room for 12 clients.
  const budget = 4 * 2 ** 20;
  const nodes = startWorld("bench_400.yaml", domain, LOAD_RATE_HZ);
  const bridge = await startBridge(domain, ["--send-buffer", `${sendBuffer}`, "--memory-budget", `${budget}`, "--stats-interval", "0.25"]);
  t.after(async () => {
    for (const n of nodes) await stop(n);
    await stop(bridge);
  });
  const clients = [];
  for (let i = 0; i < 8; ++i) clients.push(await connect(bridge.port));
  const modal = clients[0].channels.get("ModalState");
  const tf = clients[0].channels.get("/dsim/tf");
  for (const c of clients) {
    c.received = 0;
    c.objects = new Set();
    const reader = decoderFor(modal);
    const sub = c.client.subscribe(modal.id);
    c.client.on("message", ({ subscriptionId, data }) => {
      ++c.received;
      // Decoded until every object was seen; counted after that (8 clients share one Node).
      if (subscriptionId === sub && c.objects.size < 400) c.objects.add(reader.readMessage(bytesOf(data)).object_id);
    });
  }
  await waitFor("every client to see the 400 objects", () => clients.every((c) => c.objects.size >= 400), 180000);

  // It also asks for every object's model: the late joiner's history alone (400 models of tens
  // of kB) is many times the send limit, so the limit is loaded whatever the world's rate.
  const stalled = await stalledClient(bridge.port, [modal.id, tf.id, clients[0].channels.get("/dsim/object_model").id]);
  const rss = [];
  const memoryLines = () => bridge.lines.filter((l) => l.includes('"event":"memory"')).length;
  const t0 = Date.now();
  const cpu0 = { bridge: cpuSeconds(bridge.pid), clients: process.cpuUsage() };
  const received0 = clients.map((c) => c.received);
  let settledLine = null;
  while (rss.length < 40 || Date.now() - t0 < 12000) {
    rss.push(rssBytes(bridge.pid));
    if (rss.length === 8) settledLine = memoryLines();
    await new Promise((r) => setTimeout(r, 250));
  }
  const wall = (Date.now() - t0) / 1000;
  const perClient = clients.map((c, i) => (c.received - received0[i]) / wall);
  const cpu = {
    bridge_cores: (cpuSeconds(bridge.pid) - cpu0.bridge) / wall,
    clients_cores: (() => { const d = process.cpuUsage(cpu0.clients); return (d.user + d.system) / 1e6 / wall; })(),
    received_per_client_per_s: Math.round(Math.min(...perClient)),
  };
  t.diagnostic(`cpu ${JSON.stringify(cpu)}`);

  for (const c of clients) c.client.close();
  await new Promise((r) => setTimeout(r, 300));
  const s = await summaryOf(bridge);
  stalled.destroy();
  const conns = s.connections;
  assert.equal(conns.length, 9);
  const report = clients.map((c, i) => ({ client: i + 1, received: c.received, forwarded: conns[i].forwarded, dropped: conns[i].dropped }));
  report.push({ client: "stalled", received: 0, forwarded: conns[8].forwarded, dropped: conns[8].dropped, peak_held_bytes: conns[8].peak_held_bytes });
  t.diagnostic(`per client: ${JSON.stringify(report)}`);
  for (let i = 0; i < 8; ++i) {
    assert.ok(clients[i].received > 0);
    assert.ok(clients[i].received <= conns[i].forwarded, "a client receives nothing the bridge did not forward");
  }
  // What reading clients lose depends on the CPU the machine gives the bridge, not on its
  // correctness: reported here, measured by launch_scripts/bridge_load.sh (docs/bridge.md).
  const lost = conns.slice(0, 8).map((c) => c.dropped / Math.max(1, c.forwarded + c.dropped));
  t.diagnostic(`reading clients' dropped share: ${Math.min(...lost).toFixed(3)}..${Math.max(...lost).toFixed(3)}`);

  // The bound by design (docs/bridge_memory.md): each connection's queue and socket hold at
  // most its send buffer (heap cost: bytes + a per-frame overhead measured in the unit tests),
  // the hand-off from DDS at most its limit; everything else the bridge holds (DDS histories,
  // the per-object caches, the scene) is sized by the world, which does not change here. After
  // the first 2 s (the stalled client's socket and queue filling) memory may move within that.
  const m = s.memory_budget;
  assert.equal(m.send_buffer_bytes, sendBuffer);
  assert.equal(m.max_clients, Math.floor((budget - m.handoff_limit_bytes) / sendBuffer));
  const bound = conns.length * (sendBuffer + 512) + m.handoff_limit_bytes;
  t.diagnostic(`peaks ${JSON.stringify(conns.map((c) => c.peak_held_bytes))}`);
  // A connection's data stays within its send buffer; one drop warning may wait beside it.
  for (const c of conns) assert.ok(c.peak_held_bytes <= sendBuffer + 512, `a connection held ${c.peak_held_bytes} bytes`);
  assert.ok(m.handoff_peak_bytes <= m.handoff_limit_bytes);
  // Without the limit the bridge would have kept what it dropped: more than the bound.
  assert.ok(conns[8].dropped_bytes > bound, `only ${conns[8].dropped_bytes} bytes were dropped: the check did not load the limit`);
  // Judged by the kernel (RSS) and by the allocator (heap in use, every arena), not by the
  // bridge's own accounting; the allocator's share beyond the heap in use (free chunks it
  // keeps between the bridge's trims, once a second) is shown beside it.
  const settled = rss.slice(8);
  const growth = Math.max(...settled) - settled[0];
  const mem = bridge.lines.filter((l) => l.includes('"event":"memory"')).slice(settledLine).map((l) => JSON.parse(l))
    .filter((j) => j.clients === 9);
  assert.ok(mem.length >= 20, `only ${mem.length} memory lines while the 9 clients were connected`);
  const inUse = mem.map((j) => j.heap_in_use_bytes);
  const heapGrowth = Math.max(...inUse) - inUse[0];
  const gap = mem.map((j) => j.rss_bytes - j.heap_in_use_bytes);
  const mib = (b) => (b / 2 ** 20).toFixed(2);
  t.diagnostic(`bound ${mib(bound)} MiB; after settling: RSS grew ${mib(growth)} MiB (${mib(rss[0])} -> ${mib(rss.at(-1))}), heap in use ${mib(heapGrowth)} MiB, RSS beyond the heap ${mib(Math.min(...gap))}..${mib(Math.max(...gap))} MiB`);
  assert.ok(heapGrowth < bound, `the bridge's heap grew ${heapGrowth} bytes with a client that never reads (bound ${bound})`);
  assert.ok(growth < bound, `bridge RSS grew ${growth} bytes with a client that never reads (bound ${bound})`);
});

// A SensorSample as a client writes it, from the bridge's own schema of the topic.
function sensorWriter(channels) {
  const ch = channels.get("SensorSample");
  return new MessageWriter(ch.schemaName, parseIDL(ch.schema));
}

test("client publishing: only valid samples of the offered sensor reach DDS, the rest is counted; the rate is limited", { timeout: 120000 }, async (t) => {
  const domain = (DOMAIN + 2) % 233;
  const scene = path.join(SRC, "scenes", "musicworld_live.yaml");
  const echo = start("dsim", ["echo", "SensorSample", "--domain", `${domain}`, "--timeout", "60"], `echo_${domain}`);
  const bridge = await startBridge(domain, ["--scene", scene, "--client-sensors", "3", "--client-rate", "200", "--client-burst", "50"]);
  t.after(async () => {
    await stop(echo);
    await stop(bridge);
  });
  const c = await connect(bridge.port);
  assert.deepEqual(c.serverInfo.capabilities, ["clientPublish", "time"]);
  assert.deepEqual(c.serverInfo.supportedEncodings, ["cdr"]);
  const writer = sensorWriter(c.channels);
  // Times strictly increase with n (a microsecond per sample on the wall clock's milliseconds).
  const now = (k) => BigInt(Date.now()) * 1000000n + BigInt(k) * 1000n;
  const sample = (sensor, k, z, tNs = now(k)) => writer.writeMessage({
    sensor_id: sensor, t_ns: tNs, sample_number: BigInt(n), position: [0.0, 0.0, z],
    has_orientation: false, orientation: [1, 0, 0, 0],
  });

  // Command is not offered without --client-command: its advertise is refused.
  const before = c.statuses.length;
  c.client.advertise({ topic: "Command", encoding: "cdr", schemaName: "dsim::Command" });
  await waitFor("the Command advertise's refusal", () => c.statuses.length > before, 5000);
  assert.match(c.statuses[before].message, /may not publish on topic "Command"/);
  const ch = c.client.advertise({ topic: "SensorSample", encoding: "cdr", schemaName: "dsim::SensorSample" });

  // Valid samples (z = 1 m) until DDS shows them, each 10 ms apart (well under the rate).
  let n = 0;
  const valid = new Set();
  const echoed = () => echo.lines.map((l) => JSON.parse(l));
  const deadline = Date.now() + 30000;
  while (echoed().length < 20) {
    assert.ok(Date.now() < deadline, "timed out waiting for the bridge's samples on DDS");
    ++n;
    valid.add(n);
    c.client.sendMessage(ch, sample(3, n, 1.0));
    await new Promise((r) => setTimeout(r, 10));
  }
  // Every kind of bad message, 5 times each, interleaved with valid ones.
  const bad = {
    foreign_sensor: () => sample(1, ++n, 1.0),
    out_of_range: () => sample(3, ++n, 50.0),
    invalid: () => sample(3, ++n, NaN),
    malformed: () => sample(3, ++n, 1.0).subarray(0, 40),
    stale: () => { ++n; return sample(3, n, 1.0, now(n) - 5000000000n); },
  };
  for (let k = 0; k < 5; ++k) {
    for (const make of Object.values(bad)) {
      c.client.sendMessage(ch, make());
      await new Promise((r) => setTimeout(r, 10));
      ++n;
      valid.add(n);
      c.client.sendMessage(ch, sample(3, n, 1.0));
      await new Promise((r) => setTimeout(r, 10));
    }
  }
  // A message on a channel never advertised, and raw bytes that are no Client Message Data.
  c.client.sendMessage(4242, sample(3, ++n, 1.0));
  c.ws.send(Buffer.from([9, 9, 9]));
  await new Promise((r) => setTimeout(r, 500));
  const beforeFlood = echoed().length;
  // A flood: 600 valid samples at once, against a burst of 50 and 200 per second.
  const floodFrom = n + 1;
  for (let k = 0; k < 600; ++k) c.client.sendMessage(ch, sample(3, ++n, 1.0));
  await new Promise((r) => setTimeout(r, 1500));
  c.client.close();
  await new Promise((r) => setTimeout(r, 300));
  const s = await summaryOf(bridge);
  const got = echoed();
  t.diagnostic(`client_publish ${JSON.stringify(s.client_publish)}; DDS got ${got.length}`);
  // Nothing malformed or foreign reached DDS: every sample there is one of the valid ones.
  for (const m of got) {
    assert.equal(m.sensor_id, 3);
    assert.deepEqual(m.position, [0, 0, 1]);
    assert.ok(valid.has(m.sample_number) || m.sample_number >= floodFrom, `sample ${m.sample_number} was not a valid one`);
  }
  const r = s.client_publish.rejected;
  assert.equal(r.foreign_sensor, 5);
  assert.equal(r.out_of_range, 10, "5 outside the scene's bounds and 5 with a time 5 s old");
  assert.equal(r.invalid, 5);
  assert.equal(r.malformed, 6, "5 cut short and the raw bytes");
  assert.equal(r.foreign_channel, 1);
  // The flood: at most the burst plus what the rate refilled while it was read (a generous
  // second), the rest dropped and counted.
  const flooded = got.filter((m) => m.sample_number >= floodFrom).length;
  assert.ok(s.client_publish.rate_limited >= 600 - 50 - 200, `rate_limited ${s.client_publish.rate_limited}`);
  assert.ok(flooded <= 50 + 200, `${flooded} flooded samples reached DDS`);
  assert.equal(s.client_publish.accepted + s.client_publish.rate_limited, valid.size + 600);
  assert.equal(s.client_publish.written, s.client_publish.accepted);
  assert.ok(got.length - beforeFlood <= 50 + 200);
  assert.equal(s.connections[0].client_rejected, 5 * 5 + 2);
});

test("a bridge beyond loopback refuses to start without --token; with one, a client without it gets nothing", { timeout: 60000 }, async (t) => {
  const domain = (DOMAIN + 3) % 233;
  const refused = start("dsim", ["bridge", "--domain", `${domain}`, "--port", "0", "--address", "0.0.0.0"], `bridge_notoken_${domain}`);
  const r0 = await refused.exited;
  assert.notEqual(r0.code, 0, "a bridge on 0.0.0.0 without --token or --insecure must not start");
  assert.match(fs.readFileSync(path.join(TMP, `bridge_notoken_${domain}.log`), "utf8"), /--token FILE/);

  const tokenFile = path.join(TMP, "token");
  const token = crypto.randomBytes(24).toString("hex");
  fs.writeFileSync(tokenFile, `${token}\n`);
  const bridge = await startBridge(domain, ["--address", "0.0.0.0", "--token", tokenFile]);
  t.after(async () => stop(bridge));
  // Without the token, or with a wrong one: 401 to the handshake and to every file.
  // A wrong token: the right one with its last digit changed (never the same digit).
  const wrong = token.slice(0, -1) + (token.endsWith("0") ? "1" : "0");
  for (const q of ["", "?token=" + wrong]) {
    const ws = new WebSocket(`ws://127.0.0.1:${bridge.port}/${q}`, ["foxglove.websocket.v1"]);
    const status = await new Promise((res) => ws.on("unexpected-response", (_req, resp) => res(resp.statusCode)).on("open", () => res("open")).on("error", () => {}));
    assert.equal(status, 401);
  }
  for (const target of ["/", "/main.js", "/sounds/snare.wav"]) {
    const r = await rawHttp(bridge.port, target);
    assert.equal(r.status, 401, `${target} without the token`);
  }
  // With it: in the query (the page's URL; a cookie carries it to the page's own requests), as
  // a bearer header, or as that cookie.
  const page = await rawHttp(bridge.port, `/?token=${token}`);
  assert.equal(page.status, 200);
  assert.match(page.head, new RegExp(`Set-Cookie: dsim_token=${token}; Path=/; HttpOnly; SameSite=Strict`, "i"));
  const wav = await rawHttp(bridge.port, "/sounds/snare.wav", `Cookie: dsim_token=${token}\r\n`);
  assert.equal(wav.status, 200);
  assert.match(wav.head, /Content-Type: audio\/wav/i);
  const q = await connect(bridge.port, undefined, `?token=${token}`);
  assert.ok(q.serverInfo);
  const h = await connect(bridge.port, undefined, "", { Authorization: `Bearer ${token}` });
  assert.ok(h.channels.get("ModalState"));
  q.client.close();
  h.client.close();
  const s = await summaryOf(bridge);
  assert.equal(s.unauthorized, 5);
});
