// The viewer page: connects back to the `dsim bridge` that served it (ws://<page host>/),
// keeps the world it hears in a World, and draws it. Exposes window.dsimViewer for tests and
// the console: objectCount(), meshCount(), nodes() -> [{id, step, objects}], ownerOf(id),
// ownerChanges(), connected, paused; the sound: audioLog(), crossings(), latencies(),
// clockOffsetMs(), padSamples(). Times are the wall clock (Date.now(), ms) but for the sound
// and the pointer, which are on performance.now() and the AudioContext's clock, with the
// bridge's clock estimated from its Time messages (clock.js).
//
// Sound (audio.js) starts with the first click anywhere (browsers let audio start after a user
// gesture) or at once where autoplay is allowed. A bridge that wants a token gets the page's
// own (/?token=...): the bridge sets it as a cookie for the page's files, and the WebSocket URL
// carries it.

import { DrumAudio } from './audio.js';
import { encodeSensorSample } from './cdr.js';
import { ServerClock } from './clock.js';
import { DrumPad } from './drum_pad.js';
import { FoxgloveClient } from './foxglove_client.js';
import { Panel } from './panel.js';
import { SceneView } from './scene_view.js';
import { World } from './world.js';

// PredictedPose is not among them: three leads per sensor sample (1,000 messages a second with
// two drummers) cost the page's thread more than the sensor markers are worth, and a page that
// falls behind plays every sound late; the sticks themselves follow their predictions as objects.
export const TOPICS = ['ModalState', 'ObjectSpec', 'NodeTiming', 'Ownership', 'SoundEvent',
  'dsim.ObjectModel', '/dsim/kit'];
// The view is drawn at most this often: a software renderer's frame takes the thread the
// sound's messages need.
const VIEW_MS = 33;
// A page whose latest state is older than BEHIND_MS when it applies it has fallen behind the
// messages (a busy machine): it draws only every BEHIND_VIEW_MS until it has caught up, so that
// the sound's messages are not queued behind frames (seconds, on a loaded 2-core machine).
const BEHIND_MS = 100;
const BEHIND_VIEW_MS = 500;
// A frame holds the thread longer than its script: with a software renderer (headless
// Chromium's SwiftShader) the page's timers and messages waited 40-50 ms after a frame drawn at
// full resolution, about 20 ms at the half it draws at now, 7 ms at most without frames. So no frame is begun while a sound is due to start within the
// thread's measured hold after a frame (the largest of the last 10) plus QUIET_MARGIN_MS: a
// cancellation, or a pointer sample of the stroke, that comes then is handled at once. At most
// QUIET_MAX_MS without a frame.
const QUIET_MARGIN_MS = 10;
const QUIET_MAX_MS = 250;
// A sound of the pointer's stick is timed against the head crossing nearest it within this.
const MATCH_WINDOW_MS = 150;
const PANEL_MS = 250;

const world = new World();
const view = new SceneView(document.getElementById('view'), world);
const panel = new Panel(document.getElementById('panel'), world, {
  onSelect: (id) => { view.selected = id; },
});
let paused = false;
const errors = [];
const clock = new ServerClock();
const audio = new DrumAudio(clock);
let kit = null;
const latencies = [];  // {event_id, instrument, ms}: sound start - head crossing, newest last

// The age of the latest state when the page applied it: its writer's source time (the Message
// Data timestamp) to the page's clock, the network, the bridge and the page's own backlog.
let dataAgeMs = NaN;

function onMessage(topic, m, timestampNs) {
  const now = Date.now();
  if (topic === 'ModalState') {
    dataAgeMs = clock.known ? performance.now() - clock.toPerfMs(timestampNs)
      : now - Number(timestampNs / 1000000n);
  }
  switch (topic) {
    case 'ModalState': world.applyModalState(m, now); break;
    case 'ObjectSpec': world.applyObjectSpec(m); break;
    case 'NodeTiming': world.applyNodeTiming(m, now); break;
    case 'Ownership': world.applyOwnership(m, now); break;
    case 'PredictedPose': world.applyPredictedPose(m); break;
    case 'SoundEvent':
      world.applySoundEvent(m, now);
      audio.onSoundEvent(m, timestampNs);
      break;
    case '/dsim/kit':
      kit = m;
      audio.setKit(m);
      pad.setKit(m);
      if (pad.sensorId) client.publish('SensorSample', 'cdr', 'dsim::SensorSample');
      panel.setKit?.(m);
      break;
    case 'dsim.ObjectModel':
      for (const model of Array.isArray(m) ? m : [m]) {
        const problem = world.applyObjectModel(model);
        if (problem) onError(`dsim.ObjectModel: ${problem}`);
      }
      break;
    default: break;
  }
}

function onError(text) {
  errors.push(text);
  if (errors.length > 20) errors.shift();
  console.warn(`dsim viewer: ${text}`);
}

let connectedText = '';
const token = new URLSearchParams(location.search).get('token');
const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/${token ? `?token=${encodeURIComponent(token)}` : ''}`;
const client = new FoxgloveClient(url, TOPICS, {
  onMessage,
  onError,
  onTime: (ns, arrival) => clock.onTime(ns, arrival),
  onState: (up, why) => {
    connectedText = up ? `connected to ${location.host}` : `disconnected: ${why}; retrying`;
    panel.setStatus(connectedText, up);
  },
});
panel.setStatus(`connecting to ${url}`, false);

const pad = new DrumPad(document.getElementById('pad'), clock,
  (sample) => client.send('SensorSample', encodeSensorSample(sample)));

// Sound: on the first gesture, or now where autoplay is allowed.
const muteButton = document.getElementById('mute');
function updateMute() {
  muteButton.textContent = !audio.running ? 'Sound on' : audio.muted ? 'Unmute' : 'Mute';
}
muteButton.addEventListener('click', () => {
  if (!audio.running) audio.start(); else audio.setMuted(!audio.muted);
  updateMute();
});
window.addEventListener('pointerdown', () => { if (!audio.ctx) { audio.start(); updateMute(); } }, { once: true });
audio.start();
setTimeout(updateMute, 100);

// Each started sound of the pointer's sensor against the crossing it belongs to, once the
// crossing can no longer come (MATCH_WINDOW_MS after the sound).
const unmatched = [];
audio.onStarted = (entry) => { if (entry.sensor_id === pad.sensorId) unmatched.push(entry); };
setInterval(() => {
  const now = performance.now();
  while (unmatched.length && now > unmatched[0].perfMs + MATCH_WINDOW_MS) {
    const e = unmatched.shift();
    const c = pad.match(e.perfMs, MATCH_WINDOW_MS);
    latencies.push({ event_id: e.event_id, instrument: e.instrument, ms: c ? e.perfMs - c.perfMs : null });
    if (latencies.length > 500) latencies.shift();
  }
}, 20);

function median(xs) {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
}

const pauseButton = document.getElementById('pause');
function setPaused(p) {
  paused = p;
  pauseButton.textContent = paused ? 'Resume' : 'Pause';
  document.body.classList.toggle('paused', paused);
}
pauseButton.addEventListener('click', () => setPaused(!paused));
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && e.target === document.body) { e.preventDefault(); setPaused(!paused); }
});

// A click that did not drag the camera selects the object under it.
let down = null;
view.canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
view.canvas.addEventListener('pointerup', (e) => {
  if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) {
    const id = view.pick(e.clientX, e.clientY);
    if (id) panel.select(id);
  }
  down = null;
});

let lastPanel = -Infinity;
let lastView = -Infinity;
let framesShed = 0;  // frames of VIEW_MS not drawn because the page was behind
let lastShed = -Infinity;
let framesHeld = 0;  // frames put off for a sound due to start
const holds = [];  // ms from a frame's start to the next animation frame, latest last
let drawnAtPerf = null;
function frame() {
  const now = Date.now();
  const perfNow = performance.now();
  if (drawnAtPerf !== null) {
    holds.push(perfNow - drawnAtPerf);
    if (holds.length > 10) holds.shift();
    drawnAtPerf = null;
  }
  const behind = Number.isFinite(dataAgeMs) && dataAgeMs > BEHIND_MS;
  const viewMs = behind ? BEHIND_VIEW_MS : VIEW_MS;
  if (behind && now - lastView < viewMs && now - Math.max(lastView, lastShed) >= VIEW_MS) {
    ++framesShed;
    lastShed = now;
  }
  if (now - lastView >= viewMs) {
    const hold = holds.length ? Math.max(...holds) : VIEW_MS;
    if (now - lastView < QUIET_MAX_MS && audio.msToNextStart(perfNow) < hold + QUIET_MARGIN_MS) {
      ++framesHeld;
    } else {
      view.update(now, paused);
      lastView = now;
      drawnAtPerf = perfNow;
    }
  }
  if (now - lastPanel >= PANEL_MS) {
    if (!paused) {
      panel.render(now);
      const timed = latencies.filter((l) => l.ms !== null);
      panel.renderSound({
        running: audio.running, muted: audio.muted, clockKnown: clock.known,
        outputLatencyMs: audio.ctx ? 1000 * (audio.ctx.outputLatency || 0) : NaN,
        recent: latencies.slice(-8).reverse(),
        median20: median(timed.slice(-20).map((l) => l.ms)),
        started: audio.entries.filter((x) => x.kind === 'started').length,
        stopped: audio.entries.filter((x) => x.kind === 'stopped').length,
      });
    }
    if (client.connected && Number.isFinite(dataAgeMs)) {
      panel.setStatus(`${connectedText}; states ${Math.max(0, dataAgeMs).toFixed(0)} ms old`, true);
    }
    lastPanel = now;
  }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

window.dsimViewer = {
  objectCount: () => world.worldObjects().length,
  meshCount: () => view.meshes.size,
  nodes: () => world.liveNodes(Date.now()).map((n) => ({ id: n.id, step: Number(n.step), objects: n.objects })),
  ownerOf: (id) => world.ownerOf(id),
  // The owner changes the page has shown: {object_id, from, to, how, atMs} (ms since the epoch).
  ownerChanges: () => world.ownerEvents.map((e) => ({ ...e })),
  owners: () => Object.fromEntries(world.worldObjects().map((e) => [e.id, e.owner])),
  get connected() { return client.connected; },
  get paused() { return paused; },
  dataAgeMs: () => dataAgeMs,
  framesShed: () => framesShed,
  framesHeld: () => framesHeld,
  setPixelRatio: (r) => view.setPixelRatio(r),
  frameHoldMs: () => (holds.length ? Math.max(...holds) : null),
  messages: () => Object.fromEntries(client.counts),
  errors: () => [...errors, ...audio.errors],
  rejected: () => world.rejected,
  // The sound: every source scheduled, started, stopped (audio.js), on the context's clock.
  audioLog: () => audio.entries.map((e) => ({ ...e })),
  audioState: () => ({ running: audio.running, samples: audio.buffers.size, clockKnown: clock.known,
    contextTime: audio.ctx ? audio.ctx.currentTime : NaN, outputLatency: audio.ctx ? audio.ctx.outputLatency || 0 : NaN }),
  // The pointer: head crossings on performance.now(), samples sent, sounds timed against them.
  crossings: () => pad.crossings.map((c) => ({ ...c })),
  padSamples: () => ({ sent: pad.sent, skipped: pad.skipped, sensor: pad.sensorId }),
  latencies: () => latencies.map((l) => ({ ...l })),
  clockOffsetMs: () => clock.offsetMs,
  kit: () => kit,
  // performance.now() and the bridge's clock (ns, as a string) at once, for tests.
  now: () => { const p = performance.now(); return { perfMs: p, serverNs: clock.known ? clock.toServerNs(p).toString() : null }; },
};
