// The side panel: connection, the live nodes (step, iteration time, objects owned, lag), the
// objects by owner (a list to click: selects and highlights), the latest owner changes, the
// latest cancelled sounds with their evidence and the selected object's state. Redrawn a few times a second from the World.

import { nodeColor } from './scene_view.js';
import { cancellationText } from './world.js';

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'style') e.style.cssText = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

const css = (node) => `#${nodeColor(node).getHexString()}`;
const ms = (s) => (s * 1000).toFixed(2);
const fixed = (v, n = 3) => Number(v).toFixed(n);

export class Panel {
  constructor(root, world, { onSelect }) {
    this.root = root;
    this.world = world;
    this.onSelect = onSelect;
    this.selected = 0;
    this.status = root.querySelector('#status');
    this.nodesBody = root.querySelector('#nodes tbody');
    this.silent = root.querySelector('#silent');
    this.objectList = root.querySelector('#objects');
    this.buttons = new Map();   // object id -> its button
    this.events = root.querySelector('#events');
    this.cancellations = root.querySelector('#cancellations');
    this.detail = root.querySelector('#detail');
    this.sound = root.querySelector('#sound');
    this.latency = root.querySelector('#latency');
  }

  // The sound's state and, per sound of the pointer's stick, how early (-) or late (+) it
  // started against the stroke's crossing of the head, and the median of the last 20.
  renderSound(s) {
    if (!this.sound) return;
    const state = !s.running ? 'off (click to start)' : s.muted ? 'muted' : 'on';
    const out = Number.isFinite(s.outputLatencyMs) ? `, heard ${s.outputLatencyMs.toFixed(1)} ms after start` : '';
    this.sound.textContent = `sound ${state}${s.clockKnown ? '' : ', bridge clock unknown'}; ${s.started} started, ${s.stopped} stopped${out}`;
    const name = (code) => ({ 1: 'snare', 2: 'tom', 3: 'cymbal', 4: 'bell' })[code] ?? `instrument ${code}`;
    this.latency.replaceChildren(
      el('div', { class: 'median' }, Number.isFinite(s.median20)
        ? `median of the last 20: ${s.median20 >= 0 ? '+' : ''}${s.median20.toFixed(1)} ms` : 'no stroke timed yet'),
      ...s.recent.map((l) => el('div', {}, l.ms === null ? `${name(l.instrument)}: no stroke crossed the head`
        : `${name(l.instrument)}: ${l.ms >= 0 ? '+' : ''}${l.ms.toFixed(1)} ms`)));
  }

  setStatus(text, ok) {
    this.status.textContent = text;
    this.status.className = ok ? 'ok' : 'bad';
  }

  select(id) {
    this.selected = id === this.selected ? 0 : id;
    this.onSelect(this.selected);
    this.render(Date.now());
  }

  render(nowMs) {
    const live = this.world.liveNodes(nowMs);
    this.nodesBody.replaceChildren(...live.map((n) => el('tr', { 'data-node': n.id },
      el('td', {}, el('span', { class: 'swatch', style: `background:${css(n.id)}` }), ` ${n.id}`),
      el('td', {}, n.step.toString()),
      el('td', { title: `last ${ms(n.iter_s)} ms, wait ${ms(n.wait_s)} ms` }, ms(n.smoothed_iter_s)),
      n.yielded
        ? el('td', { class: 'bad', title: 'sees no quorum of the world: simulates and publishes none of its objects' },
          `${n.objects} (yielded)`)
        : el('td', {}, String(n.objects)),
      el('td', {}, n.lag.toString()))));
    const silent = this.world.silentNodes(nowMs);
    this.silent.textContent = silent.length
      ? `silent: ${silent.map((n) => `${n.id} (${n.leaving ? 'left' : `${(n.silentMs / 1000).toFixed(1)} s`})`).join(', ')}`
      : '';

    // The object buttons are kept and updated in place, so that a click is never lost to a
    // redraw between press and release.
    const objects = this.world.worldObjects();
    const seen = new Set();
    for (const [k, e] of objects.entries()) {
      seen.add(e.id);
      let b = this.buttons.get(e.id);
      if (!b) {
        b = el('button', { 'data-object': e.id, onclick: () => this.select(e.id) },
          el('span', { class: 'swatch' }), String(e.id));
        this.buttons.set(e.id, b);
      }
      if (this.objectList.children[k] !== b) this.objectList.insertBefore(b, this.objectList.children[k] ?? null);
      b.className = `obj${e.id === this.selected ? ' selected' : ''}${e.model ? '' : ' nomodel'}`;
      b.style.borderColor = css(e.owner);
      b.firstChild.style.background = css(e.owner);
      b.title = `object ${e.id}: node ${e.owner}, epoch ${e.epoch}${e.model ? '' : ' (no model yet)'}`;
    }
    for (const [id, b] of this.buttons) {
      if (!seen.has(id)) { b.remove(); this.buttons.delete(id); }
    }

    this.events.replaceChildren(...this.world.ownerEvents.slice(-8).reverse()
      .map((ev) => el('li', {},
        `${((nowMs - ev.atMs) / 1000).toFixed(1)} s ago: ${ev.object_id} `,
        el('span', { class: 'swatch', style: `background:${css(ev.from)}` }), ` ${ev.from} \u2192 `,
        el('span', { class: 'swatch', style: `background:${css(ev.to)}` }), ` ${ev.to} ${ev.how}`)));

    if (this.cancellations) {
      this.cancellations.replaceChildren(...this.world.cancellations.slice(-8).reverse()
        .map((c) => el('li', {}, `${((nowMs - c.atMs) / 1000).toFixed(1)} s ago: ${cancellationText(c)}`)));
    }

    const e = this.world.objects.get(this.selected);
    if (!e || !e.state) {
      this.detail.textContent = 'Click an object (list or view) to select it.';
      return;
    }
    const s = e.state;
    const lines = [
      `object ${e.id}${e.model?.is_fixed || e.spec?.is_fixed ? ' (fixed)' : ''}: node ${e.owner}, epoch ${e.epoch}, step ${s.step}`,
      `p_WB ${s.p_WB.map((v) => fixed(v)).join(', ')} m`,
      `v_WB ${s.v_WB.map((v) => fixed(v)).join(', ')} m/s`,
      `q ${s.modes.slice(0, e.model ? e.model.modes.length : 12).map((v) => v.toExponential(1)).join(' ')}`,
    ];
    if (e.spec) lines.push(`size ${e.spec.size.map((v) => fixed(v)).join(' x ')} m, e ${e.spec.exponents.join(', ')}, ${e.spec.mode_count} modes`);
    this.detail.replaceChildren(...lines.map((l) => el('div', {}, l)));
  }
}
