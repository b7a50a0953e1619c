// The drum kit in Web Audio: every SoundEvent played at its scheduled time, a cancellation that
// arrives in time stops its sound before it starts.
//
// Each instrument's sample is the bridge's /sounds/<instrument>.wav (sound/'s synthesis of one
// full-volume strike, the same that sound_node writes into its WAV), played through a gain of
// min(1, v / full_strike_speed): louder for faster strikes, as in the WAV. A sound scheduled
// for server time t (ns) starts when the context's currentTime reaches the value it has at t:
// the server's clock on the page's (clock.js), and the page's on currentTime by pairs of
// (performance.now(), currentTime) read every 10 ms. currentTime advances in the audio thread's
// bursts, ahead of the page by a lead that varies within one burst; the largest lead of the last
// 2 s is taken, so a source never starts before its time and at most a burst after it. A
// cancellation that reaches the page before the sound's time (sim_node cancels before its
// release, 5 ms before it) therefore always stops it. The sound is heard outputLatency after
// it starts (the panel shows it). A sound whose time has passed when it arrives starts at
// once, counted late.
//
// The log (log(), for tests and the panel): {kind, event_id (string), sensor_id, instrument,
// when (context s), perfMs (performance.now() it was to start at), ...} with kind 'scheduled'
// (start() called), 'started' (the context passed its time unstopped: it sounds), 'stopped'
// (cancelled before its time: never sounds), 'cancel_too_late' (a cancellation after it started).

const LOG_MAX = 2000;

export class DrumAudio {
  constructor(clock) {
    this.clock = clock;
    this.ctx = null;
    this.buffers = new Map();   // instrument code -> AudioBuffer
    this.pending = new Map();   // event id (string) -> {source, when, entry}
    this.known = new Set();     // event ids seen (a repeat is ignored)
    this.entries = [];
    this.muted = false;
    this.fullSpeed = 4.0;
    this.samplesAsked = false;
    this.errors = [];
    this.pendingKit = null;
    this.tick = setInterval(() => this.advance(), 10);
  }

  // Creates the context (a browser lets it run after a user gesture: call from a click, or
  // at load where autoplay is allowed) and loads the samples once the kit is known.
  start() {
    if (!this.ctx) {
      const Ctx = window.AudioContext || window.webkitAudioContext;
      if (!Ctx) { this.errors.push('no Web Audio in this browser'); return; }
      this.ctx = new Ctx({ latencyHint: 'interactive' });
      this.master = this.ctx.createGain();
      this.master.gain.value = this.muted ? 0 : 1;
      this.master.connect(this.ctx.destination);
      if (this.pendingKit) this.setKit(this.pendingKit);
    }
    if (this.ctx.state === 'suspended') this.ctx.resume();
  }

  get running() { return !!this.ctx && this.ctx.state === 'running'; }

  setMuted(m) {
    this.muted = m;
    if (this.master) this.master.gain.value = m ? 0 : 1;
  }

  // The kit (/dsim/kit): the samples' URLs by instrument code and the full-volume speed.
  setKit(kit) {
    this.fullSpeed = kit.full_strike_speed_m_s ?? this.fullSpeed;
    if (!this.ctx) { this.pendingKit = kit; return; }
    if (this.samplesAsked) return;
    this.samplesAsked = true;
    for (const [code, url] of Object.entries(kit.samples ?? {})) {
      fetch(url, { credentials: 'same-origin' })
        .then((r) => { if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`); return r.arrayBuffer(); })
        .then((b) => this.ctx.decodeAudioData(b))
        .then((buf) => this.buffers.set(Number(code), buf))
        .catch((e) => this.errors.push(`sample ${url}: ${e.message}`));
    }
  }

  ready() { return this.running && this.buffers.size > 0 && this.clock.known; }

  // The context's currentTime at performance.now() perfMs (the largest lead of the last pairs).
  contextTimeAt(perfMs) {
    this.pair();
    const lead = Math.max(...this.leads);
    return perfMs / 1000 + lead;
  }

  pair() {
    if (!this.leads) this.leads = [];
    this.leads.push(this.ctx.currentTime - performance.now() / 1000);
    if (this.leads.length > 200) this.leads.shift();
  }

  log(entry) {
    this.entries.push(entry);
    if (this.entries.length > LOG_MAX) this.entries.shift();
  }

  // A SoundEvent (decoded: event_id BigInt, kind 1 scheduled / 2 cancelled) and its writer's
  // source time (BigInt ns, the Message Data timestamp): the entries carry pathMs, its age here.
  onSoundEvent(e, timestampNs) {
    const id = e.event_id.toString();
    const pathMs = timestampNs !== undefined && this.clock.known
      ? Number(this.clock.toServerNs(performance.now()) - BigInt(timestampNs)) / 1e6 : null;
    if (e.kind === 2) { this.cancel(id, pathMs); return; }
    if (e.kind !== 1 || this.known.has(id)) return;
    this.known.add(id);
    if (this.known.size > 4 * LOG_MAX) this.known = new Set([...this.known].slice(-LOG_MAX));
    const buf = this.buffers.get(e.instrument);
    const base = { event_id: id, sensor_id: e.sensor_id, instrument: e.instrument, object_id: e.object_id };
    if (!this.ready() || !buf) {
      this.log({ ...base, kind: 'unplayable', why: !this.running ? 'audio not started' : !buf ? 'no sample' : 'clock unknown' });
      return;
    }
    const nowPerf = performance.now();
    const perfMs = this.clock.toPerfMs(e.scheduled_t_ns);
    let when = this.contextTimeAt(perfMs);
    const late = when < this.ctx.currentTime;
    if (late) when = this.ctx.currentTime;
    const source = this.ctx.createBufferSource();
    source.buffer = buf;
    const gain = this.ctx.createGain();
    gain.gain.value = Math.min(1, Math.max(0, e.strike_velocity / this.fullSpeed));
    source.connect(gain).connect(this.master);
    source.start(when);
    const entry = { ...base, kind: 'scheduled', when, perfMs: late ? nowPerf : perfMs, scheduledPerfMs: perfMs,
      aheadMs: perfMs - nowPerf, late, gain: gain.gain.value, ctxNow: this.ctx.currentTime, pathMs };
    this.log(entry);
    const p = { source, when, entry };
    source.onended = () => { this.pending.delete(id); };
    this.pending.set(id, p);
  }

  cancel(id, pathMs = null) {
    const p = this.pending.get(id);
    if (!p) {
      // After its sound ended, or of a sound never played here.
      if (this.known.has(id)) this.log({ event_id: id, kind: 'cancel_too_late', ended: true, pathMs });
      return;
    }
    const now = this.ctx.currentTime;
    if (!p.started && now < p.when) {
      p.source.stop();  // before its start: it never sounds
      p.stopped = true;
      this.pending.delete(id);
      this.log({ ...p.entry, kind: 'stopped', ctxNow: now, beforeMs: (p.when - now) * 1000, cancelPathMs: pathMs });
    } else {
      this.log({ ...p.entry, kind: 'cancel_too_late', ctxNow: now, cancelPathMs: pathMs });
    }
  }

  // Milliseconds from performance.now() nowPerf to the next source due to start (Infinity if
  // none).
  msToNextStart(nowPerf) {
    let next = Infinity;
    for (const p of this.pending.values()) {
      if (!p.started && p.entry.perfMs >= nowPerf) next = Math.min(next, p.entry.perfMs - nowPerf);
    }
    return next;
  }

  // Sources whose time the context has passed, unstopped, have started.
  advance() {
    if (!this.ctx) return;
    if (this.running) this.pair();
    const now = this.ctx.currentTime;
    for (const p of this.pending.values()) {
      if (!p.started && now >= p.when) {
        p.started = true;
        this.log({ ...p.entry, kind: 'started', ctxNow: now });
        this.onStarted?.(p.entry);
      }
    }
  }
}
