// Drumming with the pointer: the pad over the kit turns pointer movement (mouse, touch, pen;
// every coalesced event, for the device's full rate) into SensorSample of the sensor the bridge
// offers (kit.client_sensors), bound by the scene to a stick, which the bridge writes to DDS; a
// predictor_node for that sensor and the stick's owner do the rest, as for the synthetic
// drummers.
//
// The mapping: the pad's columns are the kit's instruments, left to right by their world x; the
// pointer's x between two column centres moves the stick's tip between those instruments'
// centres (linearly, clamped at the outer ones); its y is the tip's height, from PAD_ABOVE_M
// above the heads at the pad's top to PAD_BELOW_M below them at its bottom, the head's line
// drawn across. A quick downward flick across the line is a stroke; one that stops above it is
// a feint. The page records each crossing of the head (the time, interpolated between the two
// samples around it, on performance.now()), against which each sound of the sensor is timed.

export const PAD_ABOVE_M = 0.30;
export const PAD_BELOW_M = 0.06;
const CROSSINGS_MAX = 500;

export class DrumPad {
  // element: the pad's <div>; publish(sample) sends one {sensor_id, t_ns, sample_number,
  // position, has_orientation, orientation} (false when it could not: no channel, no clock).
  constructor(element, clock, publish) {
    this.el = element;
    this.clock = clock;
    this.publish = publish;
    this.instruments = [];
    this.sensorId = 0;
    this.number = 0;
    this.last = null;          // {perfMs, z, head}
    this.crossings = [];       // {perfMs, instrument, matched}
    this.sent = 0;
    this.skipped = 0;
    const onMove = (e) => this.onPointer(e);
    element.addEventListener('pointermove', onMove);
    element.addEventListener('pointerdown', onMove);
    element.style.touchAction = 'none';
  }

  setKit(kit) {
    this.instruments = [...(kit.instruments ?? [])].sort((a, b) => a.center[0] - b.center[0]);
    this.sensorId = (kit.client_sensors ?? [])[0] ?? 0;
    const on = this.instruments.length > 0 && this.sensorId > 0;
    this.el.hidden = !on;
    if (!on) return;
    this.el.replaceChildren();
    const head = document.createElement('div');
    head.className = 'head';
    head.style.top = `${(100 * PAD_ABOVE_M) / (PAD_ABOVE_M + PAD_BELOW_M)}%`;
    this.el.append(head);
    for (const [i, inst] of this.instruments.entries()) {
      const c = document.createElement('div');
      c.className = 'column';
      c.style.left = `${(100 * i) / this.instruments.length}%`;
      c.style.width = `${100 / this.instruments.length}%`;
      c.textContent = inst.name;
      this.el.append(c);
    }
  }

  // The tip's world position for a point of the pad (fractions u, v of its width and height).
  positionAt(u, v) {
    const n = this.instruments.length;
    const x = Math.min(Math.max(u * n - 0.5, 0), n - 1);
    const i = Math.min(Math.floor(x), n - 2 < 0 ? 0 : n - 2);
    const f = n > 1 ? x - i : 0;
    const a = this.instruments[i], b = this.instruments[Math.min(i + 1, n - 1)];
    const head = a.head_z + f * (b.head_z - a.head_z);
    const z = head + PAD_ABOVE_M - Math.min(Math.max(v, 0), 1) * (PAD_ABOVE_M + PAD_BELOW_M);
    return { p: [a.center[0] + f * (b.center[0] - a.center[0]), a.center[1] + f * (b.center[1] - a.center[1]), z],
      head, instrument: (f < 0.5 ? a : b).code };
  }

  onPointer(e) {
    if (this.el.hidden) return;
    const events = e.getCoalescedEvents ? e.getCoalescedEvents() : [];
    const rect = this.el.getBoundingClientRect();
    for (const ev of events.length ? events : [e]) {
      const t = ev.timeStamp;
      if (this.last && t <= this.last.perfMs) continue;  // times strictly increase on the wire
      const { p, head, instrument } = this.positionAt((ev.clientX - rect.left) / rect.width,
        (ev.clientY - rect.top) / rect.height);
      if (this.last && this.last.z > this.last.head && p[2] <= head) {
        const f = (this.last.z - this.last.head) / (this.last.z - p[2]);
        this.crossings.push({ perfMs: this.last.perfMs + f * (t - this.last.perfMs), instrument, matched: false });
        if (this.crossings.length > CROSSINGS_MAX) this.crossings.shift();
      }
      this.last = { perfMs: t, z: p[2], head };
      if (!this.clock.known) { this.skipped++; continue; }
      const ok = this.publish({ sensor_id: this.sensorId, t_ns: this.clock.toServerNs(t),
        sample_number: BigInt(++this.number), position: p, has_orientation: false, orientation: [1, 0, 0, 0] });
      if (ok) this.sent++; else this.skipped++;
    }
  }

  // The crossing a sound that started at perfMs belongs to: the nearest unmatched one within
  // windowMs; null if none.
  match(perfMs, windowMs) {
    let best = null;
    for (const c of this.crossings) {
      if (c.matched || Math.abs(c.perfMs - perfMs) > windowMs) continue;
      if (!best || Math.abs(c.perfMs - perfMs) < Math.abs(best.perfMs - perfMs)) best = c;
    }
    if (best) best.matched = true;
    return best;
  }
}
