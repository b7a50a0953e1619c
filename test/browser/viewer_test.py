#!/usr/bin/env python3
"""The viewer page in headless Chromium against a live world.

Starts 3 sim_nodes on a scene (bench_25) on a DDS domain of this test's own and `dsim bridge`
on a free loopback port, opens the page the bridge serves and checks, with deadlines:
  - it connects (subprotocol foxglove.websocket.v1) and shows every object of the scene, each
    drawn as a mesh, and the 3 nodes, stepping, whose object counts add up to the scene's and
    agree with the owners the page shows;
  - the canvas has drawn the objects: its screenshot has saturated pixels (the owner colours;
    background, floor and grid are grey) and more than one colour;
  - an object clicked in the list is selected; a paused view does not change;
  - after a SIGKILL of one node, every object it owned shows a surviving owner within 3 s
    (two 1 s leases until the survivors declare it dead, then a second for the adopter's
    claim to reach the page) and the node leaves the live list.
Screenshots (viewer.png, viewer_after_kill.png) go to --work, and to --screenshots as well
when given (docs/images for the README and docs/bridge.md). Every process is stopped whatever happens.
Exit 77 (skipped) when Chromium, chromedriver or Selenium is missing.
"""
import argparse
import os
import re
import shutil
import signal
import struct
import sys
import tempfile
import time
import urllib.request
import zlib

from browser_support import CHROMEDRIVER, CHROMIUM, Failure, Processes, bridge_listening, chromium, wait_for

SKIP = 77
T0 = time.monotonic()
NODES = 3
ADOPTION_DEADLINE_S = 3.0
# Steps per second of each node: the world moves (bench_25 falls and settles), and 3 nodes, the
# bridge and a browser drawing in software share the CPUs of a small machine.
RATE = 60


def skip(why):
    print(f'viewer_test: skipped: {why}')
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.by import By
except ImportError:
    skip('python3-selenium is not installed (apt-get install python3-selenium)')


def scene_object_ids(path):
    with open(path) as f:
        return sorted(int(m.group(1)) for m in re.finditer(r'^\s*-\s*id:\s*(\d+)\s*$', f.read(), re.M))


def png_pixels(data):
    """Decodes an 8-bit RGB or RGBA PNG (as Chromium writes screenshots): (width, height, rows)."""
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise Failure('screenshot is not a PNG')
    pos, idat, width = 8, b'', None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            width, height, depth, color = struct.unpack('>IIBB', body[:10])
            if depth != 8 or color not in (2, 6):
                raise Failure(f'screenshot PNG of depth {depth}, colour type {color}: expected 8-bit RGB(A)')
            channels = 3 if color == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def canvas_colours(png):
    """(distinct colours, share of saturated pixels, hues of the saturated pixels in 12 bins)."""
    width, height, rows = png_pixels(png)
    colours, saturated, hues = set(), 0, set()
    for row in rows:
        for (r, g, b) in row:
            colours.add((r, g, b))
            hi, lo = max(r, g, b), min(r, g, b)
            if hi - lo > 60:
                saturated += 1
                d = hi - lo
                h = ((g - b) / d) % 6 if hi == r else (b - r) / d + 2 if hi == g else (r - g) / d + 4
                hues.add(int(h * 2) % 12)
    return len(colours), saturated / (width * height), hues


def save(png, name, dirs):
    for d in dirs:
        if d:
            os.makedirs(d, exist_ok=True)
            with open(os.path.join(d, name), 'wb') as f:
                f.write(png)


def log(text):
    print(f'viewer_test: {time.monotonic() - T0:5.1f} s: {text}', flush=True)


def snapshot(js):
    """The live nodes and the owner of each object, as the page shows them, in one call."""
    nodes, owners = js('return [dsimViewer.nodes(), dsimViewer.owners()]')
    return nodes, {int(k): v for k, v in owners.items()}


def run(args, procs, state):
    ids = scene_object_ids(args.scene)
    if not ids:
        raise Failure(f'no objects in {args.scene}')
    domain = args.domain if args.domain is not None else 10 + (os.getpid() + 97) % 211
    qos = os.path.join(os.path.dirname(args.bin), 'share', 'dsim_qos_udp.xml')
    # UDP only: with shared memory a node killed mid-send can stall its peers' transport.
    node_flags = ['--qos', qos] if os.path.exists(qos) else []
    for k in range(1, NODES + 1):
        procs.start(f'node_{k}', [os.path.join(args.bin, 'sim_node'), '--node-id', str(k), '--nodes', str(NODES),
                                  '--scene', args.scene, '--domain', str(domain), '--steps', '1000000', '--rate', str(RATE),
                                  '--metrics', os.path.join(args.work, f'node_{k}.jsonl')] + node_flags)
    procs.start('bridge', [os.path.join(args.bin, 'dsim'), 'bridge', '--domain', str(domain),
                                    '--port', '0'] + node_flags)

    ev = bridge_listening(procs, 'bridge', 30)
    url = f'http://127.0.0.1:{ev["port"]}/'
    with urllib.request.urlopen(url, timeout=5) as r:
        page = r.read().decode()
    if 'importmap' not in page:
        raise Failure(f'{url} is not the viewer page: {page[:200]!r}')

    driver = chromium(webdriver, Service, state['profile'], '1280,800')
    state['driver'] = driver
    driver.set_script_timeout(60)
    driver.get(url)
    js = driver.execute_script

    # Each call into the page waits for its thread, which also decodes thousands of samples a
    # second: the deadlines below are for a loaded machine, each poll reads everything at once.
    wait_for('the page to connect', lambda: js('return !!window.dsimViewer && window.dsimViewer.connected'), 60)
    log(f'connected to {url} (domain {domain})')
    wait_for(f'all {len(ids)} objects with a state and a mesh',
             lambda: js('return [dsimViewer.objectCount(), dsimViewer.meshCount()]') == [len(ids), len(ids)], 60)

    def world_agrees():
        nodes, owners = snapshot(js)
        if [n['id'] for n in nodes] != list(range(1, NODES + 1)) or sorted(owners) != ids:
            return None
        if sum(n['objects'] for n in nodes) != len(ids):
            return None
        for n in nodes:
            if n['objects'] != sum(1 for o in owners.values() if o == n['id']):
                return None
        return nodes, owners
    nodes, owners = wait_for(f'{NODES} nodes owning the {len(ids)} objects, as the page shows them', world_agrees, 60)
    log(f'nodes {nodes}')
    steps0 = {n['id']: n['step'] for n in nodes}
    seen = []

    def stepped():
        seen[:] = [js('return dsimViewer.nodes()')]
        return len(seen[0]) == NODES and all(n['step'] > steps0[n['id']] for n in seen[0])
    try:
        wait_for('every node to step on', stepped, 30)
    except Failure as e:
        raise Failure(f'{e}; nodes first {nodes}, last {seen}')

    canvas = driver.find_element(By.ID, 'view')
    png = canvas.screenshot_as_png
    n_colours, saturated, hues = canvas_colours(png)
    log(f'canvas {n_colours} colours, {saturated:.1%} saturated pixels, hue bins {sorted(hues)}')
    if n_colours < 2:
        raise Failure('the canvas is one colour: nothing was drawn')
    if saturated < 0.005:
        raise Failure(f'only {saturated:.2%} of the canvas is in an owner colour: the objects were not drawn')
    save(driver.get_screenshot_as_png(), 'viewer.png', [args.work, args.screenshots])

    # Select an object from the list.
    pick = ids[len(ids) // 2]
    driver.find_element(By.CSS_SELECTOR, f'button[data-object="{pick}"]').click()
    wait_for(f'object {pick} selected', lambda: f'object {pick}' in driver.find_element(By.ID, 'detail').text
             and 'selected' in driver.find_element(By.CSS_SELECTOR, f'button[data-object="{pick}"]').get_attribute('class'), 30)

    # A paused view stays as it is while the world steps on.
    driver.find_element(By.ID, 'pause').click()
    # From the click on, every frame draws the meshes as the last frame before it left them.
    wait_for('the view to pause', lambda: js('return dsimViewer.paused'), 30)
    a = canvas.screenshot_as_png
    steps_paused = {n['id']: n['step'] for n in js('return dsimViewer.nodes()')}
    wait_for('the world to step on while the view is paused', lambda: all(
        n['step'] > steps_paused[n['id']] + 20 for n in js('return dsimViewer.nodes()')), 30)
    b = canvas.screenshot_as_png
    if a != b and png_pixels(a)[2] != png_pixels(b)[2]:
        raise Failure('the paused view changed')
    driver.find_element(By.ID, 'pause').click()
    wait_for('the view to resume', lambda: not js('return dsimViewer.paused'), 30)
    driver.find_element(By.CSS_SELECTOR, f'button[data-object="{pick}"]').click()  # deselect

    # Kill the node that owns the most objects; its objects must show a survivor as owner. The
    # page stamps each owner change with its wall clock when it applies it, so the time is the
    # page's, not that of this test's polling (a loaded machine delays each call into the page).
    owners = snapshot(js)[1]
    victim = max(range(1, NODES + 1), key=lambda k: sum(1 for o in owners.values() if o == k))
    orphans = [i for i, o in owners.items() if o == victim]
    log(f'states {js("return dsimViewer.dataAgeMs()"):.0f} ms old when the page applied them')
    kill_ms = time.time() * 1000
    procs.procs[f'node_{victim}'].send_signal(signal.SIGKILL)

    def adopted():
        now = {int(k): v for k, v in js('return dsimViewer.owners()').items()}
        return all(now.get(i) not in (None, victim) for i in orphans) and now
    now = wait_for(f'the {len(orphans)} objects of node {victim} to show another owner', adopted, 30, 0.05)
    changes = [c for c in js('return dsimViewer.ownerChanges()') if c['from'] == victim and c['atMs'] >= kill_ms]
    shown = {}
    for c in changes:
        shown.setdefault(c['object_id'], c['atMs'] - kill_ms)
    if sorted(shown) != sorted(orphans):
        raise Failure(f'owner changes after the kill name objects {sorted(shown)}, node {victim} owned {sorted(orphans)}')
    adoption_s = max(shown.values()) / 1000
    log(f'node {victim} killed; its {len(orphans)} objects shown adopted '
          f'{min(shown.values()) / 1000:.2f}..{adoption_s:.2f} s after the kill: '
          f'{ {i: (now[i], next(c["how"] for c in changes if c["object_id"] == i)) for i in orphans} }')
    if adoption_s > ADOPTION_DEADLINE_S:
        raise Failure(f'the last of node {victim}\'s objects showed its new owner {adoption_s:.2f} s after the kill, '
                      f'more than {ADOPTION_DEADLINE_S} s')
    wait_for(f'node {victim} to leave the live list',
             lambda: [n['id'] for n in js('return dsimViewer.nodes()')] == [k for k in range(1, NODES + 1) if k != victim], 30)
    wait_for(f'the survivors to own all {len(ids)} objects', lambda: sum(
        n['objects'] for n in js('return dsimViewer.nodes()')) == len(ids), 30)
    wait_for(f'the panel to list {NODES - 1} nodes', lambda: len(
        driver.find_elements(By.CSS_SELECTOR, '#nodes tbody tr')) == NODES - 1, 30)
    save(driver.get_screenshot_as_png(), 'viewer_after_kill.png', [args.work, args.screenshots])

    errors = js('return dsimViewer.errors()')
    if errors or js('return dsimViewer.rejected()'):
        raise Failure(f'the page rejected samples or met errors: {errors}, rejected {js("return dsimViewer.rejected()")}')
    counts = js('return dsimViewer.messages()')
    log(f'messages received {counts}')
    for topic in ['ModalState', 'NodeTiming', 'dsim.ObjectModel']:
        if not counts.get(topic):
            raise Failure(f'no {topic} message reached the page: {counts}')


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--bin', required=True, help='the build tree\'s bin/ (sim_node, dsim)')
    ap.add_argument('--scene', required=True)
    ap.add_argument('--work', required=True, help='logs and screenshots')
    ap.add_argument('--screenshots', help='also write the screenshots here (docs/images)')
    ap.add_argument('--domain', type=int)
    args = ap.parse_args()
    for path, pkg in [(CHROMIUM, 'chromium'), (CHROMEDRIVER, 'chromium-driver')]:
        if not os.access(path, os.X_OK):
            skip(f'{path} is missing (apt-get install {pkg})')
    for b in ['sim_node', 'dsim']:
        if not os.access(os.path.join(args.bin, b), os.X_OK):
            print(f'viewer_test: no {b} in {args.bin}: build it first', file=sys.stderr)
            return 1
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    procs = Processes(args.work)
    # A SIGTERM (ctest's timeout, Ctrl-C's cousin) still stops every process started.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit('viewer_test: terminated'))
    state = {'profile': tempfile.mkdtemp(prefix='dsim_viewer_chromium_'), 'driver': None}
    try:
        run(args, procs, state)
        print('viewer_test: 1 passed, 0 failed')
        return 0
    except Failure as e:
        print(f'viewer_test: FAILED: {e} (logs and failure.png in {args.work})', file=sys.stderr)
        if state['driver'] is not None:
            state['driver'].save_screenshot(os.path.join(args.work, 'failure.png'))
        return 1
    finally:
        if state['driver'] is not None:
            try:
                state['driver'].quit()
            except Exception as e:  # the browser may be gone already; its process is ended below
                print(f'viewer_test: closing the browser: {e}', file=sys.stderr)
        procs.stop_all()
        shutil.rmtree(state['profile'], ignore_errors=True)


if __name__ == '__main__':
    sys.exit(main())
