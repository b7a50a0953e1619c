// What the viewer knows of the shared world, from the samples the bridge forwards; no DOM, no
// three.js (viewer/test/world_test.mjs runs it under node).
//
// Objects: the latest ModalState of each object, ordered as the nodes order them, by
// (epoch, step) (idl/ModalState.idl); its ObjectSpec and its mesh model (dsim.ObjectModel).
// The owner shown is the claim with the highest epoch, and of two claims of one epoch the lower
// node id's (as sim_node/claim_order.h settles them on every node), whether the claim came as an
// Ownership hand-over or adoption or as a state in the new owner's name, so a migration or a
// crash adoption shows as soon as the first message of the new owner arrives.
// Nodes: the latest NodeTiming of each node; a node not heard for a lease (1 s, the NodeTiming
// liveliness lease of the QoS profiles) is silent and counts for nothing, as in `dsim status`.

import { CANCEL_REASON, PREDICTION_KIND, PREDICTOR_MODEL } from './cdr.js';

export const LEASE_MS = 1000;

const OWNERSHIP_HANDOVER = 4;
const OWNERSHIP_ADOPT = 5;

// Claim (epoch a, node a) supersedes (epoch b, node b)?
function claimSupersedes(epochA, nodeA, epochB, nodeB) {
  return epochA > epochB || (epochA === epochB && nodeA < nodeB);
}

export class World {
  constructor() {
    this.objects = new Map();   // object id -> ObjectEntry
    this.nodes = new Map();     // node id -> {id, timing, heardMs}
    this.ownerEvents = [];      // latest owner changes (not first claims), newest last: {object_id, from, to, how, atMs}
    this.sensors = new Map();   // sensor id -> latest PredictedPose nearest the render lead
    this.sounds = [];           // scheduled SoundEvents not yet played or cancelled
    this.cancellations = [];    // latest cancellations, newest last: the SoundEvent and atMs
    this.rejected = 0;          // samples that contradict the IDL's ranges (object id 0, ...)
    this.version = 0;           // bumped on every change the panel shows
  }

  entry(id) {
    let e = this.objects.get(id);
    if (!e) {
      e = { id, state: null, spec: null, model: null, owner: 0, epoch: 0, stateEpoch: -1, stateStep: -1n };
      this.objects.set(id, e);
    }
    return e;
  }

  claim(e, epoch, node, how, nowMs) {
    if (e.owner !== 0 && !claimSupersedes(epoch, node, e.epoch, e.owner)) return;
    if (node !== e.owner && e.owner !== 0) {
      this.ownerEvents.push({ object_id: e.id, from: e.owner, to: node, how, atMs: nowMs });
      if (this.ownerEvents.length > 50) this.ownerEvents.shift();
    }
    e.owner = node;
    e.epoch = epoch;
    this.version++;
  }

  applyModalState(m, nowMs) {
    if (m.object_id === 0 || m.owner_node === 0) { this.rejected++; return false; }
    const e = this.entry(m.object_id);
    if (e.state === null) this.version++;
    // A state under a new claim without its Ownership message (yet): a node that is still heard
    // handed the object over, a silent one died and was adopted from.
    const previous = this.nodes.get(e.owner);
    const how = previous && nowMs - previous.heardMs <= LEASE_MS ? 'migrated' : 'adopted';
    this.claim(e, m.epoch, m.owner_node, how, nowMs);
    // A state under a superseded claim is stale: the nodes refuse it too.
    if (m.epoch !== e.epoch || m.owner_node !== e.owner) return false;
    if (m.epoch < e.stateEpoch || (m.epoch === e.stateEpoch && m.step <= e.stateStep)) return false;
    e.state = m;
    e.stateEpoch = m.epoch;
    e.stateStep = m.step;
    e.stateMs = nowMs;
    return true;
  }

  applyOwnership(o, nowMs) {
    if (o.object_id === 0) { this.rejected++; return; }
    if (o.kind !== OWNERSHIP_HANDOVER && o.kind !== OWNERSHIP_ADOPT) return;  // offers, accepts, refusals
    if (o.to_node === 0) { this.rejected++; return; }
    this.claim(this.entry(o.object_id), o.epoch, o.to_node,
      o.kind === OWNERSHIP_ADOPT ? 'adopted' : 'handed over', nowMs);
  }

  applyObjectSpec(s) {
    if (s.object_id === 0) { this.rejected++; return; }
    this.entry(s.object_id).spec = s;
    this.version++;
  }

  // dsim.ObjectModel: {object_id, vertices: [x, y, z, ...], indices: [...], modes: [[dx, dy, dz,
  // ...] per kept mode], is_fixed}. Checked before it is kept: a model that does not fit
  // together would draw garbage.
  applyObjectModel(model) {
    const problem = checkObjectModel(model);
    if (problem) { this.rejected++; return problem; }
    this.entry(model.object_id).model = model;
    this.version++;
    return '';
  }

  applyNodeTiming(t, nowMs) {
    if (t.node_id === 0) { this.rejected++; return; }
    const n = this.nodes.get(t.node_id);
    if (!n) this.version++;
    this.nodes.set(t.node_id, { id: t.node_id, timing: t, heardMs: nowMs });
  }

  // Keeps, per sensor, the prediction whose lead is nearest the render lead (1/30 s).
  applyPredictedPose(p) {
    const RENDER_LEAD_US = 33333;
    const cur = this.sensors.get(p.sensor_id);
    const better = !cur || Math.abs(p.lead_us - RENDER_LEAD_US) < Math.abs(cur.lead_us - RENDER_LEAD_US) ||
      (p.lead_us === cur.lead_us && p.sample_number >= cur.sample_number);
    if (better) this.sensors.set(p.sensor_id, p);
  }

  applySoundEvent(s, nowMs = 0) {
    if (s.kind === 2) {  // SOUND_CANCELLED: the scheduled one with this id is not played
      this.sounds = this.sounds.filter((x) => x.event_id !== s.event_id);
      this.cancellations.push({ ...s, atMs: nowMs });
      if (this.cancellations.length > 50) this.cancellations.shift();
    } else if (s.kind === 1) {
      this.sounds.push(s);
      if (this.sounds.length > 200) this.sounds.shift();
    }
  }

  // Sounds whose time (CLOCK_REALTIME ns) has come by nowNs; removed from the pending list.
  takeDueSounds(nowNs) {
    const due = this.sounds.filter((s) => s.scheduled_t_ns <= nowNs);
    if (due.length) this.sounds = this.sounds.filter((s) => s.scheduled_t_ns > nowNs);
    return due;
  }

  // Nodes heard within a lease, by id, each with its lag: steps ahead of the slowest of them.
  liveNodes(nowMs) {
    const live = [...this.nodes.values()].filter((n) => nowMs - n.heardMs <= LEASE_MS && !n.timing.leaving)
      .sort((a, b) => a.id - b.id);
    const slowest = live.reduce((m, n) => (m === null || n.timing.step < m ? n.timing.step : m), null);
    return live.map((n) => ({
      id: n.id,
      step: n.timing.step,
      iter_s: n.timing.iter_s,
      smoothed_iter_s: n.timing.smoothed_iter_s,
      wait_s: n.timing.wait_s,
      objects: n.timing.objects,
      yielded: Boolean(n.timing.yielded),  // it sees no quorum of the world: simulates none of them
      lag: n.timing.step - slowest,
    }));
  }

  silentNodes(nowMs) {
    return [...this.nodes.values()].filter((n) => nowMs - n.heardMs > LEASE_MS || n.timing.leaving)
      .map((n) => ({ id: n.id, silentMs: nowMs - n.heardMs, leaving: n.timing.leaving }))
      .sort((a, b) => a.id - b.id);
  }

  // Objects in the world: those with a state.
  worldObjects() {
    return [...this.objects.values()].filter((e) => e.state !== null).sort((a, b) => a.id - b.id);
  }

  ownerOf(id) {
    const e = this.objects.get(id);
    return e ? e.owner : 0;
  }
}

// '' when the model fits together, else what is wrong.
export function checkObjectModel(m) {
  if (typeof m !== 'object' || m === null) return 'not an object';
  if (!Number.isInteger(m.object_id) || m.object_id < 1) return `object_id ${m.object_id} is not an id >= 1`;
  const id = `object ${m.object_id}`;
  if (!Array.isArray(m.vertices) || m.vertices.length % 3 !== 0 || m.vertices.length === 0) {
    return `${id}: vertices must be x, y, z triples`;
  }
  const n = m.vertices.length / 3;
  if (!m.vertices.every(Number.isFinite)) return `${id}: a vertex coordinate is not a finite number`;
  if (!Array.isArray(m.indices) || m.indices.length % 3 !== 0) return `${id}: indices must be triangles`;
  if (!m.indices.every((i) => Number.isInteger(i) && i >= 0 && i < n)) {
    return `${id}: an index is outside the ${n} vertices`;
  }
  if (!Array.isArray(m.modes)) return `${id}: modes must be a list`;
  if (m.modes.length > 12) return `${id}: ${m.modes.length} modes, ModalState carries at most 12`;
  for (const [k, mode] of m.modes.entries()) {
    if (!Array.isArray(mode) || mode.length !== 3 * n || !mode.every(Number.isFinite)) {
      return `${id}: mode ${k} must have a finite dx, dy, dz for each of the ${n} vertices`;
    }
  }
  return '';
}

// A vertex's world position, p_WB + R(q_WB) (X + sum_k modes[k] q_k) (thesis eq. 2.12 with the
// kept modes), into out (a Float32Array of 3n) in the body frame: the caller applies the rigid
// motion as the mesh's transform.
export function deformBody(model, q, out) {
  const v = model.vertices;
  for (let i = 0; i < v.length; ++i) out[i] = v[i];
  const kept = Math.min(model.modes.length, q.length);
  for (let k = 0; k < kept; ++k) {
    const a = q[k];
    if (a === 0) continue;
    const phi = model.modes[k];
    for (let i = 0; i < v.length; ++i) out[i] += phi[i] * a;
  }
  return out;
}

// The same in the world frame, for checks: q_WB is w, x, y, z.
export function worldVertex(model, state, index) {
  const body = deformBody(model, state.modes, new Float64Array(model.vertices.length));
  const [w, x, y, z] = state.q_WB;
  const b = [body[3 * index], body[3 * index + 1], body[3 * index + 2]];
  // R(q) b = b + 2 w (u x b) + 2 u x (u x b), u = (x, y, z)
  const cross = (p, r) => [p[1] * r[2] - p[2] * r[1], p[2] * r[0] - p[0] * r[2], p[0] * r[1] - p[1] * r[0]];
  const u = [x, y, z];
  const t = cross(u, b);
  const t2 = cross(u, t);
  return [0, 1, 2].map((k) => state.p_WB[k] + b[k] + 2 * w * t[k] + 2 * t2[k]);
}

// A cancelled sound and its evidence in words (idl/SoundEvent.idl): "sensor 1 on object 20:
// braking, bank: short-memory fit, braking alarm at 3.2 sigma".
export function cancellationText(c) {
  const reason = CANCEL_REASON[c.cancel_reason] ?? `reason ${c.cancel_reason}`;
  const model = PREDICTOR_MODEL[c.evidence_model] ?? `model ${c.evidence_model}`;
  const sigma = Number(c.evidence_sigma).toFixed(1);
  const what = c.cancel_reason === 3
    ? `${sigma} arrival tolerances late`
    : `${PREDICTION_KIND[c.evidence_alarm] ?? `alarm ${c.evidence_alarm}`} alarm at ${sigma} sigma`;
  return `sensor ${c.sensor_id} on object ${c.object_id}: ${reason.replace('_', ' ')}, ${model}, ${what}`;
}
