// Decoders for the dsim DDS types as `dsim bridge` forwards them: each payload is one sample's
// serialized form, a 4-byte encapsulation header followed by plain CDR (XCDR1; every struct in
// idl/*.idl is @final, so there are no member headers). Each primitive is aligned to its own
// size (1, 4 or 8 bytes) relative to the first byte after the header; fixed arrays are their
// elements back to back. The header's second byte says the byte order (0x00 big-endian CDR,
// 0x01 little-endian CDR); the last two bytes are options that may announce up to 3 bytes of
// padding after the data.
//
// 64-bit integers are returned as BigInt (steps, ids and nanosecond times stay exact);
// everything else as Number, booleans as Boolean. A payload that is too short, has an unknown
// encapsulation or leaves more than the announced padding unread throws a CdrError naming the
// type and the offset.

export class CdrError extends Error {
  constructor(message) {
    super(message);
    this.name = 'CdrError';
  }
}

const ENCAPSULATION_CDR_BE = 0x0000;
const ENCAPSULATION_CDR_LE = 0x0001;

// Reads primitives in order from one payload, aligning each to its size.
export class CdrReader {
  constructor(bytes, typeName) {
    if (!(bytes instanceof Uint8Array)) {
      throw new CdrError(`${typeName}: payload must be a Uint8Array, got ${typeof bytes}`);
    }
    this.typeName = typeName;
    if (bytes.byteLength < 4) {
      throw new CdrError(`${typeName}: payload of ${bytes.byteLength} bytes has no 4-byte encapsulation header`);
    }
    const kind = (bytes[0] << 8) | bytes[1];
    if (kind !== ENCAPSULATION_CDR_LE && kind !== ENCAPSULATION_CDR_BE) {
      throw new CdrError(`${typeName}: encapsulation 0x${kind.toString(16).padStart(4, '0')} is not plain CDR ` +
        '(0x0000 big-endian or 0x0001 little-endian; the types are @final, XCDR1)');
    }
    this.littleEndian = kind === ENCAPSULATION_CDR_LE;
    this.padding = bytes[3] & 0x03;  // options: the low two bits count padding bytes at the end
    this.view = new DataView(bytes.buffer, bytes.byteOffset + 4, bytes.byteLength - 4);
    this.offset = 0;
  }

  take(size) {
    this.offset += (size - (this.offset % size)) % size;
    const at = this.offset;
    if (at + size > this.view.byteLength) {
      throw new CdrError(`${this.typeName}: payload ends at byte ${this.view.byteLength} of the data, ` +
        `reading ${size} bytes at ${at}`);
    }
    this.offset += size;
    return at;
  }

  bool() {
    const v = this.view.getUint8(this.take(1));
    if (v > 1) throw new CdrError(`${this.typeName}: boolean byte ${v} at ${this.offset - 1} is neither 0 nor 1`);
    return v === 1;
  }
  u32() { return this.view.getUint32(this.take(4), this.littleEndian); }
  i64() { return this.view.getBigInt64(this.take(8), this.littleEndian); }
  u64() { return this.view.getBigUint64(this.take(8), this.littleEndian); }
  f32() { return this.view.getFloat32(this.take(4), this.littleEndian); }
  f64() { return this.view.getFloat64(this.take(8), this.littleEndian); }
  f32s(n) { return Array.from({ length: n }, () => this.f32()); }
  f64s(n) { return Array.from({ length: n }, () => this.f64()); }
  // A bounded sequence<unsigned long, max>: its length, then the elements.
  u32seq(max) {
    const n = this.u32();
    if (n > max) throw new CdrError(`${this.typeName}: sequence of ${n} elements at ${this.offset - 4}, at most ${max}`);
    return Array.from({ length: n }, () => this.u32());
  }

  // Checks that the data is used up, but for the padding the header announces (and what
  // aligns the end to 4 bytes, which some writers add without announcing it).
  end() {
    const left = this.view.byteLength - this.offset;
    if (left > Math.max(this.padding, 3)) {
      throw new CdrError(`${this.typeName}: ${left} bytes left after the last member at ${this.offset} ` +
        `(expected ${this.offset} bytes of data); is the payload of another type?`);
    }
  }
}

// idl/ModalState.idl
export function decodeModalState(bytes) {
  const r = new CdrReader(bytes, 'ModalState');
  const m = {
    object_id: r.u32(),
    owner_node: r.u32(),
    step: r.u64(),
    epoch: r.u32(),
    p_WB: r.f32s(3),
    q_WB: r.f32s(4),
    v_WB: r.f32s(3),
    w_WB: r.f32s(3),
    modes: r.f32s(12),
  };
  r.end();
  return m;
}

// idl/ObjectSpec.idl
export function decodeObjectSpec(bytes) {
  const r = new CdrReader(bytes, 'ObjectSpec');
  const m = {
    object_id: r.u32(),
    size: r.f64s(3),
    exponents: r.f64s(2),
    density: r.f64(),
    youngs_modulus: r.f64(),
    poisson_ratio: r.f64(),
    rayleigh_damping: r.f64s(2),
    mode_count: r.u32(),
    mesh_vertices: r.u32(),
    spike_count: r.u32(),
    spike_height: r.f64(),
    is_fixed: r.bool(),
    mode_scale: r.f32s(12),
  };
  r.end();
  return m;
}

// idl/NodeTiming.idl
export function decodeNodeTiming(bytes) {
  const r = new CdrReader(bytes, 'NodeTiming');
  const m = {
    node_id: r.u32(),
    step: r.u64(),
    iter_s: r.f64(),
    smoothed_iter_s: r.f64(),
    wait_s: r.f64(),
    objects: r.u32(),
    cost_s: r.f64(),
    leaving: r.bool(),
    yielded: r.bool(),
    hears: r.u32seq(255),
    members: r.u32seq(255),
  };
  r.end();
  return m;
}

// idl/Ownership.idl
export function decodeOwnership(bytes) {
  const r = new CdrReader(bytes, 'Ownership');
  const m = {
    object_id: r.u32(),
    kind: r.u32(),
    from_node: r.u32(),
    to_node: r.u32(),
    epoch: r.u32(),
    step: r.u64(),
    p_WB: r.f64s(3),
    q_WB: r.f64s(4),
    v_WB: r.f64s(3),
    w_WB: r.f64s(3),
    modes: r.f64s(75),
    mode_rates: r.f64s(75),
    mode_count: r.u32(),
    cost_s: r.f64(),
  };
  r.end();
  return m;
}

// idl/PredictedPose.idl
export function decodePredictedPose(bytes) {
  const r = new CdrReader(bytes, 'PredictedPose');
  const m = {
    sensor_id: r.u32(),
    lead_us: r.u32(),
    sample_t_ns: r.i64(),
    target_t_ns: r.i64(),
    sample_number: r.u64(),
    position: r.f64s(3),
    velocity: r.f64s(3),
    position_covariance: r.f64s(9),
    has_orientation: r.bool(),
    orientation: r.f64s(4),
    model: r.u32(),
  };
  r.end();
  return m;
}

// idl/SoundEvent.idl
export function decodeSoundEvent(bytes) {
  const r = new CdrReader(bytes, 'SoundEvent');
  const m = {
    event_id: r.u64(),
    kind: r.u32(),
    node_id: r.u32(),
    sensor_id: r.u32(),
    object_id: r.u32(),
    instrument: r.u32(),
    scheduled_t_ns: r.i64(),
    strike_velocity: r.f64(),
    cancel_reason: r.u32(),
    evidence_model: r.u32(),
    evidence_alarm: r.u32(),
    evidence_sigma: r.f64(),
  };
  r.end();
  return m;
}

// idl/PredictionEvent.idl
export function decodePredictionEvent(bytes) {
  const r = new CdrReader(bytes, 'PredictionEvent');
  const m = {
    sensor_id: r.u32(),
    event_id: r.u64(),
    t_ns: r.i64(),
    kind: r.u32(),
    from_model: r.u32(),
    to_model: r.u32(),
    nis: r.f64(),
    lead_s: r.f64(),
  };
  r.end();
  return m;
}

// Ownership kinds and sound kinds (idl/Ownership.idl, idl/SoundEvent.idl).
export const OWNERSHIP_KIND = { 1: 'offer', 2: 'accept', 3: 'refuse', 4: 'handover', 5: 'adopt' };
export const SOUND_SCHEDULED = 1;
export const SOUND_CANCELLED = 2;
// A cancellation's reason (cancel_reason, idl/SoundEvent.idl); 0 for a scheduled sound.
export const CANCEL_REASON = { 0: 'none', 1: 'braking', 2: 'not_reaching', 3: 'late_arrival' };
// Predictor codes (PREDICTOR_*, idl/PredictedPose.idl): who made a prediction, or whose
// evidence cancelled a sound.
export const PREDICTOR_MODEL = {
  0: 'hold', 1: 'constant velocity', 2: 'smoothing + velocity', 3: 'DESP', 4: 'Kalman',
  10: 'bank: constant position', 11: 'bank: constant velocity', 12: 'bank: constant acceleration',
  13: 'bank: manoeuvre', 14: 'bank: short-memory fit', 15: 'bank: hold',
};
// Alarm kinds (idl/PredictionEvent.idl).
export const PREDICTION_KIND = { 1: 'model_switch', 2: 'innovation_outlier', 3: 'reset', 4: 'braking' };

// The decoder of each schema name the bridge advertises ("dsim::<Type>").
export const DECODERS = {
  'dsim::ModalState': decodeModalState,
  'dsim::ObjectSpec': decodeObjectSpec,
  'dsim::NodeTiming': decodeNodeTiming,
  'dsim::Ownership': decodeOwnership,
  'dsim::PredictedPose': decodePredictedPose,
  'dsim::SoundEvent': decodeSoundEvent,
  'dsim::PredictionEvent': decodePredictionEvent,
};

// idl/SensorSample.idl as CDR, little-endian, with its encapsulation header (92 bytes): what
// the viewer publishes through the bridge's client publishing. t_ns and sample_number BigInt.
export function encodeSensorSample(s) {
  const bytes = new Uint8Array(4 + 88);
  bytes[1] = 0x01;  // CDR little-endian
  const v = new DataView(bytes.buffer, 4);
  v.setUint32(0, s.sensor_id, true);
  v.setBigInt64(8, BigInt(s.t_ns), true);
  v.setBigUint64(16, BigInt(s.sample_number), true);
  for (let k = 0; k < 3; ++k) v.setFloat64(24 + 8 * k, s.position[k], true);
  v.setUint8(48, s.has_orientation ? 1 : 0);
  for (let k = 0; k < 4; ++k) v.setFloat64(56 + 8 * k, s.orientation[k], true);
  return bytes;
}

// The reverse, for tests.
export function decodeSensorSample(bytes) {
  const r = new CdrReader(bytes, 'SensorSample');
  const m = {
    sensor_id: r.u32(),
    t_ns: r.i64(),
    sample_number: r.u64(),
    position: r.f64s(3),
    has_orientation: r.bool(),
    orientation: r.f64s(4),
  };
  r.end();
  return m;
}
