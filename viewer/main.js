// The viewer page: connects back to the `dsim bridge` that served it (ws://<page host>/),
// keeps the world it hears in a World, and draws it. Exposes window.dsimViewer for tests and
// the console: objectCount(), meshCount(), nodes() -> [{id, step, objects}], ownerOf(id),
// ownerChanges(), connected, paused. Times are the wall clock (Date.now(), ms), which the
// sound events' CLOCK_REALTIME times are compared with as well.

import { FoxgloveClient } from './foxglove_client.js';
import { Panel } from './panel.js';
import { SceneView } from './scene_view.js';
import { World } from './world.js';

export const TOPICS = ['ModalState', 'ObjectSpec', 'NodeTiming', 'Ownership', 'PredictedPose', 'SoundEvent',
  'dsim.ObjectModel'];
const PANEL_MS = 250;

const world = new World();
const view = new SceneView(document.getElementById('view'), world);
const panel = new Panel(document.getElementById('panel'), world, {
  onSelect: (id) => { view.selected = id; },
});
let paused = false;
const errors = [];

// The age of the latest state when the page applied it: its writer's source time (the Message
// Data timestamp) to the page's clock, the network, the bridge and the page's own backlog.
let dataAgeMs = NaN;

function onMessage(topic, m, timestampNs) {
  const now = Date.now();
  if (topic === 'ModalState') dataAgeMs = now - Number(timestampNs / 1000000n);
  switch (topic) {
    case 'ModalState': world.applyModalState(m, now); break;
    case 'ObjectSpec': world.applyObjectSpec(m); break;
    case 'NodeTiming': world.applyNodeTiming(m, now); break;
    case 'Ownership': world.applyOwnership(m, now); break;
    case 'PredictedPose': world.applyPredictedPose(m); break;
    case 'SoundEvent': world.applySoundEvent(m, now); break;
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
const url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/`;
const client = new FoxgloveClient(url, TOPICS, {
  onMessage,
  onError,
  onState: (up, why) => {
    connectedText = up ? `connected to ${location.host}` : `disconnected: ${why}; retrying`;
    panel.setStatus(connectedText, up);
  },
});
panel.setStatus(`connecting to ${url}`, false);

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
function frame() {
  const now = Date.now();
  view.update(now, paused);
  if (now - lastPanel >= PANEL_MS) {
    if (!paused) panel.render(now);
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
  messages: () => Object.fromEntries(client.counts),
  errors: () => [...errors],
  rejected: () => world.rejected,
};
