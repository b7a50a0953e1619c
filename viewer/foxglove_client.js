// A client of the Foxglove WebSocket protocol v1 (subprotocol foxglove.websocket.v1) as far as
// the viewer needs it: it reads the server's advertisements, subscribes to the channels of the
// topics asked for, and hands each message on decoded: CDR channels (schemaEncoding omgidl)
// through viewer/cdr.js by schema name, JSON channels parsed. It reconnects after a second when
// the connection drops.
//
// Message Data (server to client, binary, little-endian): opcode 0x01 | u32 subscription id |
// u64 receive timestamp (ns) | payload.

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
  if (op === OP_TIME) return null;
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

  onBinary(buffer) {
    const m = parseBinaryMessage(buffer);
    if (!m) return;
    const ch = this.subscriptions.get(m.subscriptionId);
    if (!ch) return;  // a message of a subscription just dropped
    const decoded = ch.encoding === 'json'
      ? JSON.parse(new TextDecoder().decode(m.payload))
      : DECODERS[ch.schemaName](m.payload);
    this.counts.set(ch.name, (this.counts.get(ch.name) ?? 0) + 1);
    this.handlers.onMessage(ch.name, decoded, m.timestampNs);
  }
}
