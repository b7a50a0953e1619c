// The viewer's world model: states ordered by (epoch, step), owners by claim order (higher
// epoch, then lower node id), nodes silent after a lease, models checked, vertices deformed as
// p_WB + R(q_WB) (X + sum_k Phi_k q_k).
//   node --test viewer/test/world_test.mjs
import { test } from 'node:test';
import assert from 'node:assert/strict';

import { LEASE_MS, World, cancellationText, checkObjectModel, deformBody, worldVertex } from '../world.js';

function state(id, owner, epoch, step, extra = {}) {
  return {
    object_id: id, owner_node: owner, epoch, step: BigInt(step),
    p_WB: [0, 0, 0], q_WB: [1, 0, 0, 0], v_WB: [0, 0, 0], w_WB: [0, 0, 0], modes: new Array(12).fill(0), ...extra,
  };
}
function timing(id, step, objects, leaving = false) {
  return { node_id: id, step: BigInt(step), iter_s: 0.004, smoothed_iter_s: 0.004, wait_s: 0.001, objects, cost_s: 0, leaving };
}

test('a state replaces the one shown only when it is later in (epoch, step)', () => {
  const w = new World();
  assert.equal(w.applyModalState(state(1, 2, 1, 10), 0), true);
  assert.equal(w.applyModalState(state(1, 2, 1, 9), 0), false);   // late arrival
  assert.equal(w.applyModalState(state(1, 2, 1, 10), 0), false);  // duplicate
  assert.equal(w.applyModalState(state(1, 2, 1, 11), 0), true);
  assert.equal(w.objects.get(1).state.step, 11n);
  assert.equal(w.worldObjects().length, 1);
});

test('a crash adoption (Ownership ADOPT under a new epoch) shows at once; the dead owner\'s late states are stale', () => {
  const w = new World();
  w.applyModalState(state(5, 3, 1, 100), 0);
  assert.equal(w.ownerOf(5), 3);
  w.applyOwnership({ object_id: 5, kind: 5, from_node: 3, to_node: 1, epoch: 2, step: 101n }, 1500);
  assert.equal(w.ownerOf(5), 1);
  assert.deepEqual(w.ownerEvents.at(-1), { object_id: 5, from: 3, to: 1, how: 'adopted', atMs: 1500 });
  assert.equal(w.applyModalState(state(5, 3, 1, 101), 1501), false);  // in flight from the dead node
  assert.equal(w.ownerOf(5), 1);
  assert.equal(w.applyModalState(state(5, 1, 2, 101), 1502), true);
});

test('a state in a new owner\'s name under a newer epoch moves the owner without an Ownership message', () => {
  const w = new World();
  w.applyNodeTiming(timing(1, 50, 1), 0);
  w.applyModalState(state(7, 1, 1, 50), 0);
  w.applyModalState(state(7, 2, 2, 51), 10);
  assert.equal(w.ownerOf(7), 2);
  assert.equal(w.ownerEvents.at(-1).how, 'migrated');   // node 1 is still heard
  w.applyModalState(state(7, 3, 3, 52), 10 + LEASE_MS + 1);
  assert.equal(w.ownerOf(7), 3);
  assert.equal(w.ownerEvents.at(-1).how, 'adopted');    // node 2 was never heard
});

test('two claims of one epoch go to the lower node id, whichever came first', () => {
  for (const order of [[2, 3], [3, 2]]) {
    const w = new World();
    w.applyModalState(state(9, 1, 1, 10), 0);
    for (const node of order) w.applyOwnership({ object_id: 9, kind: 5, from_node: 1, to_node: node, epoch: 2, step: 11n }, 0);
    assert.equal(w.ownerOf(9), 2, `claims in order ${order}`);
    assert.equal(w.applyModalState(state(9, 3, 2, 12), 0), false);
    assert.equal(w.applyModalState(state(9, 2, 2, 12), 0), true);
  }
});

test('offers, accepts and refusals move nothing; a hand-over does', () => {
  const w = new World();
  w.applyModalState(state(4, 1, 1, 10), 0);
  for (const kind of [1, 2, 3]) w.applyOwnership({ object_id: 4, kind, from_node: 1, to_node: 2, epoch: 2, step: 11n }, 0);
  assert.equal(w.ownerOf(4), 1);
  w.applyOwnership({ object_id: 4, kind: 4, from_node: 1, to_node: 2, epoch: 2, step: 11n }, 0);
  assert.equal(w.ownerOf(4), 2);
  assert.equal(w.ownerEvents.at(-1).how, 'handed over');
});

test('ids of 0 are rejected and counted, not shown', () => {
  const w = new World();
  w.applyModalState(state(0, 1, 1, 1), 0);
  w.applyModalState(state(3, 0, 1, 1), 0);
  w.applyNodeTiming(timing(0, 1, 1), 0);
  assert.equal(w.rejected, 3);
  assert.equal(w.worldObjects().length, 0);
  assert.equal(w.liveNodes(0).length, 0);
});

test('live nodes: lag against the slowest; silent after a lease; a leaving node is not live', () => {
  const w = new World();
  w.applyNodeTiming(timing(1, 120, 8), 0);
  w.applyNodeTiming(timing(2, 118, 9), 0);
  w.applyNodeTiming(timing(3, 121, 8), 500);
  assert.deepEqual(w.liveNodes(600).map((n) => [n.id, n.lag]), [[1, 2n], [2, 0n], [3, 3n]]);
  assert.deepEqual(w.liveNodes(LEASE_MS + 1).map((n) => n.id), [3]);
  assert.deepEqual(w.silentNodes(LEASE_MS + 1).map((n) => n.id), [1, 2]);
  w.applyNodeTiming(timing(3, 122, 8, true), 600);
  assert.deepEqual(w.liveNodes(700).map((n) => n.id), [1, 2]);
  // A node without a quorum is live (it publishes its timing) and said to have yielded.
  w.applyNodeTiming({ ...timing(2, 119, 9), yielded: true, hears: [], members: [1, 2, 3] }, 650);
  assert.deepEqual(w.liveNodes(700).map((n) => [n.id, n.yielded]), [[1, false], [2, true]]);
});

test('sounds: due at their time, a cancelled one never', () => {
  const w = new World();
  const ev = (id, kind, t) => ({ event_id: BigInt(id), kind, node_id: 1, sensor_id: 1, object_id: 20, instrument: 1, scheduled_t_ns: BigInt(t), strike_velocity: 1 });
  w.applySoundEvent(ev(1, 1, 1000));
  w.applySoundEvent(ev(2, 1, 2000));
  w.applySoundEvent(ev(2, 2, 2000));
  assert.deepEqual(w.takeDueSounds(999n), []);
  assert.deepEqual(w.takeDueSounds(5000n).map((s) => s.event_id), [1n]);
  assert.deepEqual(w.takeDueSounds(5000n), []);
});

test('a cancellation is kept with its evidence and said in words', () => {
  const w = new World();
  const ev = (id, kind, extra = {}) => ({ event_id: BigInt(id), kind, node_id: 1, sensor_id: 2, object_id: 20, instrument: 1,
    scheduled_t_ns: 1000n, strike_velocity: 1, cancel_reason: 0, evidence_model: 0, evidence_alarm: 0, evidence_sigma: 0, ...extra });
  w.applySoundEvent(ev(1, 1), 10);
  w.applySoundEvent(ev(1, 2, { cancel_reason: 1, evidence_model: 14, evidence_alarm: 4, evidence_sigma: 3.25 }), 20);
  w.applySoundEvent(ev(3, 2, { cancel_reason: 3, evidence_model: 14, evidence_sigma: 2.5 }), 30);
  assert.equal(w.cancellations.length, 2);
  assert.equal(w.cancellations[0].atMs, 20);
  assert.equal(cancellationText(w.cancellations[0]), 'sensor 2 on object 20: braking, bank: short-memory fit, braking alarm at 3.3 sigma');
  assert.equal(cancellationText(w.cancellations[1]), 'sensor 2 on object 20: late arrival, bank: short-memory fit, 2.5 arrival tolerances late');
  assert.equal(cancellationText({ ...w.cancellations[0], cancel_reason: 9, evidence_model: 99, evidence_alarm: 7 }),
    'sensor 2 on object 20: reason 9, model 99, alarm 7 alarm at 3.3 sigma');
  for (let k = 0; k < 60; ++k) w.applySoundEvent(ev(100 + k, 2, { cancel_reason: 2 }), 40);
  assert.equal(w.cancellations.length, 50);  // the latest 50
});

test('the prediction kept per sensor is the one whose lead is nearest 1/30 s', () => {
  const w = new World();
  const pose = (lead, n) => ({ sensor_id: 1, lead_us: lead, sample_number: BigInt(n), position: [lead, 0, 0], has_orientation: false });
  w.applyPredictedPose(pose(0, 1));
  w.applyPredictedPose(pose(66666, 1));
  w.applyPredictedPose(pose(33333, 1));
  w.applyPredictedPose(pose(0, 2));
  assert.equal(w.sensors.get(1).lead_us, 33333);
  w.applyPredictedPose(pose(33333, 2));
  assert.equal(w.sensors.get(1).sample_number, 2n);
});

const triangle = () => ({
  object_id: 2, vertices: [1, 0, 0, 0, 1, 0, 0, 0, 1], indices: [0, 1, 2],
  modes: [[0.5, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 2, 0, 0, 0, -1]], is_fixed: false,
});

test('object models are checked before they are kept', () => {
  assert.equal(checkObjectModel(triangle()), '');
  assert.match(checkObjectModel({ ...triangle(), indices: [0, 1, 3] }), /object 2: an index is outside the 3 vertices/);
  assert.match(checkObjectModel({ ...triangle(), vertices: [1, 0] }), /vertices must be x, y, z triples/);
  assert.match(checkObjectModel({ ...triangle(), modes: [[0, 0]] }), /mode 0 must have a finite dx, dy, dz for each of the 3 vertices/);
  assert.match(checkObjectModel({ ...triangle(), object_id: 0 }), /object_id 0/);
  const w = new World();
  assert.notEqual(w.applyObjectModel({ ...triangle(), vertices: [NaN, 0, 0, 0, 1, 0, 0, 0, 1] }), '');
  assert.equal(w.rejected, 1);
  assert.equal(w.objects.size, 0);
});

test('a vertex is at p_WB + R(q_WB) (X + sum_k Phi_k q_k)', () => {
  const m = triangle();
  const body = deformBody(m, [0.2, 0.1, 7 /* no third mode: ignored */], new Float64Array(9));
  // X + 0.2 Phi_0 + 0.1 Phi_1
  [1 + 0.5 * 0.2, 0, 0, 0, 1 + 2 * 0.1, 0, 0, 0, 1 - 0.1].forEach((v, i) =>
    assert.ok(Math.abs(body[i] - v) < 1e-15, `body coordinate ${i}: ${body[i]} vs ${v}`));
  // A quarter turn about z (q = cos 45, 0, 0, sin 45) takes x to y; then the translation.
  const h = Math.SQRT1_2;
  const s = state(2, 1, 1, 1, { p_WB: [10, 20, 30], q_WB: [h, 0, 0, h], modes: [0.2, 0.1] });
  const p0 = worldVertex(m, s, 0);
  [10, 21.1, 30].forEach((v, k) => assert.ok(Math.abs(p0[k] - v) < 1e-12, `vertex 0 axis ${k}: ${p0[k]} vs ${v}`));
  const p1 = worldVertex(m, s, 1);
  [10 - 1.2, 20, 30].forEach((v, k) => assert.ok(Math.abs(p1[k] - v) < 1e-12, `vertex 1 axis ${k}: ${p1[k]} vs ${v}`));
});
