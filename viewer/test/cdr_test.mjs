// The viewer's CDR decoders against the bytes Fast DDS's generated type support writes.
// DSIM_CDR_SAMPLES names the viewer_cdr_samples program of a build tree (CTest sets it):
//   DSIM_CDR_SAMPLES=build/bin/viewer_cdr_samples node --test viewer/test/cdr_test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';

import {
  CdrError, DECODERS, decodeModalState, decodeNodeTiming, decodeSoundEvent,
} from '../cdr.js';

function fromHex(hex) {
  const out = new Uint8Array(hex.length / 2);
  for (let k = 0; k < out.length; ++k) out[k] = parseInt(hex.substr(2 * k, 2), 16);
  return out;
}

// BigInts as decimal strings, as the sample program writes them.
function plain(value) {
  return JSON.parse(JSON.stringify(value, (_, v) => (typeof v === 'bigint' ? v.toString() : v)));
}

// Bytes of data after the header, from the IDL by the CDR alignment rules (each primitive at a
// multiple of its size): e.g. NodeTiming u32 @0, u64 @8, 3 x f64 @16..40, u32 @40, f64 @48,
// 2 booleans @56, then two sequences of u32 (a u32 length and the elements) @60: 68 + 4 per
// element; Ownership 5 x u32, u64 @24, 13 + 150 f64 @32..1336, u32 @1336, f64 @1344;
// SoundEvent u64, 5 x u32 @8..28, i64 @32, f64 @40, 3 x u32 @48..60, f64 @64 = 72;
// PredictionEvent u32, u64 @8, i64 @16, 3 x u32 @24..36, 2 x f64 @40..56.
const DATA_BYTES = {
  ModalState: 120, ObjectSpec: 164, NodeTiming: (t) => 68 + 4 * (t.hears.length + t.members.length), Ownership: 1352, PredictedPose: 196, SoundEvent: 72,
  PredictionEvent: 56,
};

const program = process.env.DSIM_CDR_SAMPLES;
const samples = (() => {
  if (!program) {
    throw new Error('set DSIM_CDR_SAMPLES to the viewer_cdr_samples program of a build tree ' +
      '(e.g. build/bin/viewer_cdr_samples)');
  }
  return JSON.parse(execFileSync(program, { encoding: 'utf8' })).samples;
})();

test('every type the viewer subscribes to has a sample from the type support', () => {
  const types = new Set(samples.map((s) => s.type));
  for (const schema of Object.keys(DECODERS)) assert.ok(types.has(schema.slice('dsim::'.length)), schema);
});

for (const [index, sample] of samples.entries()) {
  test(`${sample.type} #${index}: every field decodes to the value serialized`, () => {
    const bytes = fromHex(sample.payload_hex);
    const decoded = DECODERS[`dsim::${sample.type}`](bytes);
    assert.deepEqual(plain(decoded), sample.expected);
  });

  test(`${sample.type} #${index}: the data is as long as the IDL says; one byte less is refused`, () => {
    const bytes = fromHex(sample.payload_hex);
    const known = DATA_BYTES[sample.type];
    const size = typeof known === 'function' ? known(sample.expected) : known;
    // The writer may pad the data to a multiple of 4 bytes.
    assert.ok(bytes.length - 4 >= size && bytes.length - 4 <= Math.ceil(size / 4) * 4,
      `${bytes.length - 4} bytes of data, the IDL gives ${size}`);
    const decode = DECODERS[`dsim::${sample.type}`];
    assert.deepEqual(plain(decode(bytes.subarray(0, 4 + size))), sample.expected);
    assert.throws(() => decode(bytes.subarray(0, 4 + size - 1)),
      (e) => e instanceof CdrError && e.message.startsWith(`${sample.type}: payload ends at byte ${size - 1}`));
  });
}

test('ModalState is 120 bytes of data after the 4-byte header, little-endian CDR', () => {
  const ms = samples.find((s) => s.type === 'ModalState');
  const bytes = fromHex(ms.payload_hex);
  assert.equal(bytes.length, 4 + 120);
  assert.deepEqual([bytes[0], bytes[1]], [0x00, 0x01]);
});

test('a big-endian payload decodes alike', () => {
  // NodeTiming written big-endian by hand: node_id @0, step @8, iter_s @16, smoothed @24,
  // wait @32, objects @40, cost @48, leaving @56, yielded @57, hears @60 (none), members @64
  // (one: 7 @68) (offsets after the header).
  const bytes = new Uint8Array(4 + 72);
  const v = new DataView(bytes.buffer, 4);
  v.setUint32(0, 7);
  v.setBigUint64(8, 2n ** 60n + 1n);
  v.setFloat64(16, 0.004);
  v.setFloat64(24, 0.005);
  v.setFloat64(32, 0.25);
  v.setUint32(40, 12);
  v.setFloat64(48, 0.003);
  v.setUint8(56, 1);
  v.setUint32(60, 0);
  v.setUint32(64, 1);
  v.setUint32(68, 7);
  const t = decodeNodeTiming(bytes);
  assert.deepEqual(plain(t), {
    node_id: 7, step: (2n ** 60n + 1n).toString(), iter_s: 0.004, smoothed_iter_s: 0.005,
    wait_s: 0.25, objects: 12, cost_s: 0.003, leaving: true, yielded: false, hears: [], members: [7],
  });
});

test('bad payloads get a clear error', () => {
  assert.throws(() => decodeModalState(new Uint8Array([0, 1])), /ModalState: payload of 2 bytes has no 4-byte/);
  const xcdr2 = new Uint8Array(4 + 120);
  xcdr2[1] = 0x07;
  assert.throws(() => decodeModalState(xcdr2), /ModalState: encapsulation 0x0007 is not plain CDR/);
  // A ModalState (120 bytes of data) handed to the SoundEvent decoder (72 bytes) is refused.
  const ms = fromHex(samples.find((s) => s.type === 'ModalState').payload_hex);
  assert.throws(() => decodeSoundEvent(ms), /SoundEvent: 48 bytes left after the last member at 72/);
  // A SoundEvent of before the evidence (48 bytes of data) is too short for today's.
  const se = fromHex(samples.find((s) => s.type === 'SoundEvent').payload_hex);
  assert.throws(() => decodeSoundEvent(se.subarray(0, 4 + 48)),
    /SoundEvent: payload ends at byte 48 of the data, reading 4 bytes at 48/);
  const nt = fromHex(samples.find((s) => s.type === 'NodeTiming').payload_hex);
  nt[4 + 56] = 2;
  assert.throws(() => decodeNodeTiming(nt), /NodeTiming: boolean byte 2 at 56/);
  nt[4 + 56] = 0;
  nt[4 + 60] = 0;  // hears: a length above the IDL's bound (little-endian 256 + the rest)
  nt[4 + 61] = 1;
  assert.throws(() => decodeNodeTiming(nt), /NodeTiming: sequence of \d+ elements at 60, at most 255/);
  assert.throws(() => decodeModalState('not bytes'), /ModalState: payload must be a Uint8Array/);
});
