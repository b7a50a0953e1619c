// A client of the Foxglove WebSocket protocol v1 (subprotocol foxglove.websocket.v1) as far as
// the viewer needs it: it reads the server's advertisements, subscribes to the channels of the
// topics asked for, and hands each message on decoded: CDR channels (schemaEncoding omgidl)
// through viewer/cdr.js by schema name, JSON channels parsed; the server's Time messages go to
// handlers.onTime. Where the server has the clientPublish capability it advertises the client
// channels asked for (publish()) and sends their messages. It reconnects after a second when
// the connection drops (and advertises again).
//
// Message Data (server to client, binary, little-endian): opcode 0x01 | u32 subscription id |
// u64 receive timestamp (ns) | payload. Time: 0x02 | u64 timestamp (ns). Client Message Data:
// 0x01 | u32 client channel id | payload.

import { DECODERS } from './cdr.js';

export const SUBPROTOCOL = 'foxglove.websocket.v1';
const OP_MESSAGE_DATA = 0x01;
const OP_TIME = 0x02;
const RECONNECT_MS = 1000;

// Parses one binary server message; null for an opcode the viewer does not use.
export function parseBinaryMessage(buffer) {
  const bytes = new Uint8Array(buffer);
  if (bytes.length < 1) throw new Error('empty binary message');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const op = bytes[0];
  if (op === OP_MESSAGE_DATA) {
    if (bytes.length < 13) throw new Error(`Message Data of ${bytes.length} bytes is shorter than its 13-byte header`);
    return {
      op,
      subscriptionId: view.getUint32(1, true),
      timestampNs: view.getBigUint64(5, true),
      payload: bytes.subarray(13),
    };
  }
  if (op === OP_TIME) {
    if (bytes.length < 9) throw new Error(`Time of ${bytes.length} bytes is shorter than 9`);
    return { op, timestampNs: view.getBigUint64(1, true) };
  }
  return null;
}

export class FoxgloveClient {
  // topics: the topic (or schema) names to subscribe to; handlers.onMessage(name, message,
  // timestampNs) with the name asked for,
  // handlers.onState(connected, why), handlers.onError(text).
  constructor(url, topics, handlers) {
    this.url = url;
    this.topics = new Set(topics);
    this.handlers = handlers;
    this.connected = false;
    this.serverName = '';
    this.counts = new Map();    // topic -> messages received
    this.errors = 0;
    this.closed = false;
    this.capabilities = [];
    this.clientChannels = new Map();  // topic -> {id, encoding, schemaName, advertised}
    this.nextClientChannel = 1;
    this.connect();
  }

  connect() {
    this.channels = new Map();        // channel id -> channel
    this.subscriptions = new Map();   // subscription id -> channel
    this.subscribedChannels = new Set();
    this.nextSubscriptionId = 1;
    const ws = new WebSocket(this.url, [SUBPROTOCOL]);
    ws.binaryType = 'arraybuffer';
    this.ws = ws;
    ws.onopen = () => {
      if (ws.protocol !== SUBPROTOCOL) {
        this.error(`server chose subprotocol '${ws.protocol}', not ${SUBPROTOCOL}`);
        ws.close();
        return;
      }
      this.connected = true;
      this.handlers.onState?.(true, '');
    };
    ws.onmessage = (event) => {
      try {
        if (typeof event.data === 'string') this.onText(JSON.parse(event.data));
        else this.onBinary(event.data);
      } catch (e) {
        this.error(e.message);
      }
    };
    ws.onclose = (event) => {
      const was = this.connected;
      this.connected = false;
      if (was || !this.closed) this.handlers.onState?.(false, `closed (${event.code})`);
      if (!this.closed) setTimeout(() => this.connect(), RECONNECT_MS);
    };
  }

  close() {
    this.closed = true;
    this.ws.close();
  }

  error(text) {
    this.errors++;
    this.handlers.onError?.(text);
  }

  onText(msg) {
    switch (msg.op) {
      case 'serverInfo':
        this.serverName = msg.name ?? '';
        this.capabilities = msg.capabilities ?? [];
        for (const ch of this.clientChannels.values()) ch.advertised = false;
        this.advertiseClientChannels();
        break;
      case 'advertise': {
        const subs = [];
        for (const ch of msg.channels ?? []) {
          this.channels.set(ch.id, ch);
          // A channel is asked for by its topic or by its schema name (the bridge's own JSON
          // channels, e.g. dsim.ObjectModel on /dsim/object_model).
          const name = this.topics.has(ch.topic) ? ch.topic : this.topics.has(ch.schemaName) ? ch.schemaName : null;
          if (name === null || this.subscribedChannels.has(ch.id)) continue;
          if (ch.encoding === 'cdr' && !DECODERS[ch.schemaName]) {
            this.error(`channel ${ch.topic}: no decoder for schema ${ch.schemaName}`);
            continue;
          }
          if (ch.encoding !== 'cdr' && ch.encoding !== 'json') {
            this.error(`channel ${ch.topic}: encoding ${ch.encoding} is neither cdr nor json`);
            continue;
          }
          const id = this.nextSubscriptionId++;
          this.subscriptions.set(id, { ...ch, name });
          this.subscribedChannels.add(ch.id);
          subs.push({ id, channelId: ch.id });
        }
        if (subs.length) this.ws.send(JSON.stringify({ op: 'subscribe', subscriptions: subs }));
        break;
      }
      case 'unadvertise':
        for (const id of msg.channelIds ?? []) {
          this.channels.delete(id);
          this.subscribedChannels.delete(id);
          for (const [sub, ch] of this.subscriptions) if (ch.id === id) this.subscriptions.delete(sub);
        }
        break;
      case 'status':
        if (msg.level >= 1) this.error(`server: ${msg.message}`);
        break;
      default:
        break;
    }
  }

  // Asks to publish on `topic` (a channel advertised as soon as the server allows it).
  publish(topic, encoding, schemaName) {
    if (!this.clientChannels.has(topic)) {
      this.clientChannels.set(topic, { id: this.nextClientChannel++, topic, encoding, schemaName, advertised: false });
    }
    this.advertiseClientChannels();
  }

  advertiseClientChannels() {
    if (!this.connected || !this.capabilities.includes('clientPublish')) return;
    const fresh = [...this.clientChannels.values()].filter((c) => !c.advertised);
    if (!fresh.length) return;
    this.ws.send(JSON.stringify({ op: 'advertise', channels: fresh.map(({ id, topic, encoding, schemaName }) =>
      ({ id, topic, encoding, schemaName })) }));
    for (const c of fresh) c.advertised = true;
  }

  // Sends one message on the client channel of `topic`; false when it is not advertised.
  send(topic, payload) {
    const c = this.clientChannels.get(topic);
    if (!c || !c.advertised || !this.connected || this.ws.readyState !== WebSocket.OPEN) return false;
    const frame = new Uint8Array(5 + payload.byteLength);
    frame[0] = 0x01;
    new DataView(frame.buffer).setUint32(1, c.id, true);
    frame.set(payload, 5);
    this.ws.send(frame);
    return true;
  }

  onBinary(buffer) {
    const arrival = performance.now();
    const m = parseBinaryMessage(buffer);
    if (!m) return;
    if (m.op === OP_TIME) {
      this.handlers.onTime?.(m.timestampNs, arrival);
      return;
    }
    const ch = this.subscriptions.get(m.subscriptionId);
    if (!ch) return;  // a message of a subscription just dropped
    const decoded = ch.encoding === 'json'
      ? JSON.parse(new TextDecoder().decode(m.payload))
      : DECODERS[ch.schemaName](m.payload);
    this.counts.set(ch.name, (this.counts.get(ch.name) ?? 0) + 1);
    this.handlers.onMessage(ch.name, decoded, m.timestampNs);
  }
}
