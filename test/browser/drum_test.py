#!/usr/bin/env python3
"""MusicWorld live in headless Chromium: the page's sound and drumming with the pointer.

Starts 2 sim_nodes on scenes/musicworld_live.yaml, a predictor_node for the pointer's sensor 3 and
`dsim bridge --scene ... --client-sensors 3` on a DDS domain of this test's own, opens the page
with Web Audio allowed to start (--autoplay-policy=no-user-gesture-required) and:
  1. drives scripted pointer strokes over the pad at 120 Hz for --seconds (pointermove events
     dispatched in the page, each with its own time and position: CDP's Input.dispatchMouseEvent
     takes 16 ms a call on a loaded 2-core machine, too slow for 120 Hz): strokes that go 2 cm
     through the head's line, every fifth a feint that stops 2 cm above it. The page publishes
     them as SensorSample through the bridge; the predictor and the stick's owner schedule the
     sounds. Targets, by the page's own clocks (its log of Web Audio sources: audioLog, crossings,
     latencies): >= 90 % of the strokes that crossed the head got a source started, >= 90 % of
     those within 20 ms of the crossing (the perceptual bound), none near a feint's bottom, and no
     source started for a sound that was cancelled;
  2. with --drummers S: the two synthetic drummers (sensors 1, 2) and sound_node for S seconds:
     the page starts a source for >= 95 % of the sounds sound_node plays and for none it cancels.
Prints one JSON line of the figures, with the targets it missed (`targets_missed`), per run
(--runs N: N runs, each with its own processes and browser, then a line {"summary": ...} of the
figures' medians, least and greatest values): a benchmark, it exits 1 only when it could not run,
and 77 (skipped) when Chromium, chromedriver or Selenium is missing.
"""
import argparse
import json
import os
import shutil
import signal
import sys
import tempfile
import time

from browser_support import CHROMEDRIVER, CHROMIUM, Failure, Processes, bridge_listening, chromium, wait_for

SKIP = 77
PERCEPTUAL_MS = 20.0

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
except ImportError:
    print('drum_test: skipped: python3-selenium is not installed')
    sys.exit(SKIP)


def log(text):
    print(f'drum_test: {text}', flush=True)


# The strokes, run in the page: every 1000/120 ms a pointermove over the pad, its position that of
# the stroke at that moment. A stroke of T s from height A above the head: z = h - D + (A + D) |cos(pi u)|
# (a hit, D = 2 cm through the line), or h + d + (A - d) cos^2(pi u) (a feint, d = 2 cm above it).
STROKES_JS = r'''
const [seconds, done] = [arguments[0], arguments[arguments.length - 1]];
const pad = document.getElementById('pad');
const r = pad.getBoundingClientRect();
const ABOVE = 0.30, BELOW = 0.06, D = 0.02, d = 0.02;
const n = dsimViewer.kit().instruments.length;
const strokes = [];
let t0 = performance.now() + 100, k = 0;
for (let t = t0; t < t0 + 1000 * seconds; ++k) {
  const T = 300 + 120 * ((k * 7) % 5) / 4, A = 0.12 + 0.1 * ((k * 3) % 4) / 3;
  strokes.push({ start: t, T, A, feint: k % 5 === 4, column: (k * 3) % n, bottom: t + T / 2 });
  t += T;
}
function at(t) {
  const s = strokes.find((x) => t >= x.start && t < x.start + x.T) ?? strokes[strokes.length - 1];
  const u = Math.min(1, (t - s.start) / s.T);
  const z = s.feint ? d + (s.A - d) * Math.cos(Math.PI * u) ** 2 : -D + (s.A + D) * Math.abs(Math.cos(Math.PI * u));
  return { x: r.left + r.width * (s.column + 0.5) / n, y: r.top + r.height * (ABOVE - z) / (ABOVE + BELOW) };
}
const sent = [];
const timer = setInterval(() => {
  const now = performance.now();
  if (now < t0) return;
  if (now > t0 + 1000 * seconds) {
    clearInterval(timer);
    done({ strokes, sent: sent.length, intervals: sent.slice(1).map((t, i) => t - sent[i]) });
    return;
  }
  const p = at(now);
  const e = new PointerEvent('pointermove', { clientX: p.x, clientY: p.y, pointerType: 'mouse', bubbles: true });
  pad.dispatchEvent(e);
  sent.push(e.timeStamp);
}, 1000 / 120);
'''


def median(xs):
    s = sorted(xs)
    return s[len(s) // 2] if len(s) % 2 else (s[len(s) // 2 - 1] + s[len(s) // 2]) / 2


def run(args, procs, state):
    b = lambda name: os.path.join(args.bin, name)
    domain = args.domain if args.domain is not None else 10 + (os.getpid() + 41) % 211
    common = ['--domain', str(domain)]
    for k in (1, 2):
        procs.start(f'node_{k}', [b('sim_node'), '--node-id', str(k), '--nodes', '2', '--scene', args.scene,
                                  '--rate', '250'] + common)
    sensors = [3] + ([1, 2] if args.drummers > 0 else [])
    for s in sensors:
        procs.start(f'predictor_{s}', [b('predictor_node'), '--sensor-id', str(s), '--model', 'kalman',
                                       '--leads', '0.0333,0.0667'] + common)
    procs.start('bridge', [b('dsim'), 'bridge', '--port', '0', '--scene', args.scene,
                                    '--client-sensors', '3'] + common)

    ev = bridge_listening(procs, 'bridge', 60)
    url = f'http://127.0.0.1:{ev["port"]}/'
    driver = chromium(webdriver, Service, state['profile'], args.window, ['--autoplay-policy=no-user-gesture-required'])
    state['driver'] = driver
    driver.set_script_timeout(args.seconds + 60)
    driver.get(url)
    js = driver.execute_script
    wait_for('the page to connect', lambda: js('return !!window.dsimViewer && dsimViewer.connected'), 60)
    wait_for('sound: the context running, 4 samples, the bridge\'s clock',
             lambda: (lambda s: s['running'] and s['samples'] == 4 and s['clockKnown'])(js('return dsimViewer.audioState()')), 60)
    wait_for('the pad (the kit and sensor 3 offered)', lambda: js('return !document.getElementById("pad").hidden'), 30)
    # The clock estimate settles over its window of arrivals.
    time.sleep(3)
    figures = {'clock_offset_ms': js('return dsimViewer.clockOffsetMs()')}
    log(f'page at {url} (domain {domain}); clock offset {figures["clock_offset_ms"]:.2f} ms')

    drive = driver.execute_async_script(STROKES_JS, args.seconds)
    time.sleep(1.0)  # the last sounds and their matching (150 ms) come in
    strokes = drive['strokes']
    crossings = js('return dsimViewer.crossings()')
    audio = js('return dsimViewer.audioLog()')
    lat = js('return dsimViewer.latencies()')
    pad = js('return dsimViewer.padSamples()')
    intervals = drive['intervals']
    with open(os.path.join(args.work, 'page.json'), 'w') as f:
        json.dump({'strokes': strokes, 'crossings': crossings, 'audio': audio, 'latencies': lat}, f)
    hits = [s for s in strokes if not s['feint']]
    feints = [s for s in strokes if s['feint']]
    started = [e for e in audio if e['kind'] == 'started' and e['sensor_id'] == 3]
    timed = [l['ms'] for l in lat if l['ms'] is not None]
    on_time = [m for m in timed if abs(m) <= PERCEPTUAL_MS]
    near_feint = [e for e in started if any(abs(e['perfMs'] - f['bottom']) < f['T'] / 2 for f in feints)]
    figures.update({
        'pointer_samples': pad['sent'], 'sample_interval_ms_median': median(intervals) if intervals else None,
        'strokes': len(hits), 'feints': len(feints), 'crossings': len(crossings),
        'sounded': len(timed), 'sounded_share': len(timed) / max(1, len(crossings)),
        'within_20ms': len(on_time), 'within_20ms_share': len(on_time) / max(1, len(timed)),
        'latency_ms_median': median(timed) if timed else None,
        'latency_ms_p10_p90': [sorted(timed)[int(0.1 * len(timed))], sorted(timed)[int(0.9 * len(timed))]] if timed else None,
        'sounds_unmatched': sum(1 for l in lat if l['ms'] is None), 'sounds_at_feints': len(near_feint),
        # (null from a page without these counters)
        'frames_shed_behind': js('return dsimViewer.framesShed?.() ?? null'),
        'frames_held_for_sounds': js('return dsimViewer.framesHeld?.() ?? null'),
        'frame_hold_ms': js('return dsimViewer.frameHoldMs?.() ?? null'),
    })
    cancelled = {e['event_id'] for e in audio if e['kind'] in ('stopped', 'cancel_too_late')}
    started_ids = {e['event_id'] for e in audio if e['kind'] == 'started'}
    figures['cancelled'] = len(cancelled)
    figures['cancelled_but_started'] = len(cancelled & started_ids)
    log(json.dumps(figures))
    problems = []
    if len(crossings) < 0.9 * len(hits):
        problems.append(f'the page saw {len(crossings)} crossings of {len(hits)} strokes')
    if figures['sounded_share'] < 0.9:
        problems.append(f'{len(timed)} of {len(crossings)} strokes sounded (< 90 %)')
    if figures['within_20ms_share'] < 0.9:
        problems.append(f'{len(on_time)} of {len(timed)} sounds within 20 ms of their crossing (< 90 %)')
    if near_feint:
        problems.append(f'{len(near_feint)} sounds at feints')
    if figures['cancelled_but_started']:
        problems.append(f'{figures["cancelled_but_started"]} cancelled sounds started')

    if args.drummers > 0:
        procs.start('sound_node', [b('sound_node'), '--out', os.path.join(args.work, 'drums.wav'), '--log',
                                   os.path.join(args.work, 'sounds.jsonl'), '--duration', str(args.drummers + 3)] + common)
        time.sleep(1.5)
        mark = len(js('return dsimViewer.audioLog()'))
        for k in (1, 2):
            procs.start(f'drummer_{k}', [b('sensor_source'), '--sensor-id', str(k), '--synthetic', 'drum', '--seed',
                                         str(k * 3 - 1), '--duration', str(args.drummers)] + common)
        procs.procs['sound_node'].wait(args.drummers + 60)
        time.sleep(0.5)
        audio = js('return dsimViewer.audioLog()')
        with open(os.path.join(args.work, 'page_drummers.json'), 'w') as f:
            json.dump({'audio': audio}, f)
        page_started = {e['event_id'] for e in audio if e['kind'] == 'started' and e['sensor_id'] in (1, 2)}
        played, node_cancelled = set(), set()
        with open(os.path.join(args.work, 'sounds.jsonl')) as f:
            for line in f:
                j = json.loads(line)
                if j.get('sensor_id') not in (1, 2):
                    continue
                (played if j['event'] == 'played' else node_cancelled if j['event'] == 'cancelled' else set()).add(str(j['event_id']))
        both = played & page_started
        figures.update({'sound_node_played': len(played), 'page_started_of_them': len(both),
                        'page_share': len(both) / max(1, len(played)), 'sound_node_cancelled': len(node_cancelled),
                        'page_started_cancelled': len(node_cancelled & page_started)})
        log(json.dumps({k: figures[k] for k in ('sound_node_played', 'page_started_of_them', 'page_share',
                                                 'sound_node_cancelled', 'page_started_cancelled')}))
        if not played:
            problems.append('sound_node played nothing')
        elif figures['page_share'] < 0.95:
            problems.append(f'the page started {len(both)} of the {len(played)} sounds sound_node played (< 95 %)')
        if figures['page_started_cancelled']:
            problems.append(f'the page started {figures["page_started_cancelled"]} sounds sound_node cancelled')
    # A benchmark: the targets missed are figures too; only a failure to run exits non-zero.
    figures['targets_missed'] = problems
    print(json.dumps(figures))
    if args.screenshot:
        js('dsimViewer.setPixelRatio(1)')  # sharp, where a software renderer draws at a half
        time.sleep(1.0)
        driver.save_screenshot(args.screenshot)
    return figures


# The figures summarised over the runs (--runs): their medians, least and greatest values.
SUMMARISED = ['crossings', 'sounded_share', 'within_20ms_share', 'latency_ms_median', 'sounds_at_feints',
              'cancelled_but_started', 'page_share', 'page_started_cancelled', 'sample_interval_ms_median']


def summary(runs):
    out = {'runs': len(runs), 'runs_meeting_every_target': sum(1 for r in runs if not r['targets_missed'])}
    for key in SUMMARISED:
        xs = [r[key] for r in runs if r.get(key) is not None]
        if xs:
            out[key] = {'median': median(xs), 'min': min(xs), 'max': max(xs)}
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--bin', required=True)
    ap.add_argument('--scene', required=True, help='scenes/musicworld_live.yaml')
    ap.add_argument('--work', required=True)
    ap.add_argument('--seconds', type=float, default=20)
    ap.add_argument('--drummers', type=float, default=20, help='seconds of synthetic drummers (0: none)')
    ap.add_argument('--screenshot', help='also save the page here (docs/images/viewer_drums.png)')
    ap.add_argument('--window', default='960,600', help='the browser window, W,H pixels')
    ap.add_argument('--domain', type=int)
    ap.add_argument('--runs', type=int, default=1, help='run it this many times (fresh processes and browser each) '
                    'and print the medians last')
    args = ap.parse_args()
    for path, pkg in [(CHROMIUM, 'chromium'), (CHROMEDRIVER, 'chromium-driver')]:
        if not os.access(path, os.X_OK):
            print(f'drum_test: skipped: {path} is missing (apt-get install {pkg})')
            return SKIP
    signal.signal(signal.SIGTERM, lambda *_: sys.exit('drum_test: terminated'))
    work, runs = args.work, []
    shutil.rmtree(work, ignore_errors=True)
    for k in range(args.runs):
        args.work = work if args.runs == 1 else os.path.join(work, f'run_{k + 1}')
        os.makedirs(args.work)
        procs = Processes(args.work)
        state = {'profile': tempfile.mkdtemp(prefix='dsim_drum_chromium_'), 'driver': None}
        try:
            runs.append(run(args, procs, state))
        except Failure as e:
            print(f'drum_test: FAILED: {e} (logs in {args.work})', file=sys.stderr)
            return 1
        finally:
            if state['driver'] is not None:
                try:
                    state['driver'].quit()
                except Exception as e:  # the browser may be gone already
                    print(f'drum_test: closing the browser: {e}', file=sys.stderr)
            procs.stop_all()
            shutil.rmtree(state['profile'], ignore_errors=True)
    if args.runs > 1:
        print(json.dumps({'summary': summary(runs)}))
    return 0


if __name__ == '__main__':
    sys.exit(main())
