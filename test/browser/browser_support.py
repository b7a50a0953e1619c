"""What the browser tests share: waiting, the processes they start, the bridge's listening line and
a headless Chromium (Debian's chromium and chromium-driver; nothing is downloaded)."""
import json
import os
import signal
import subprocess
import time

CHROMIUM = '/usr/bin/chromium'
CHROMEDRIVER = '/usr/bin/chromedriver'


class Failure(Exception):
    pass


def wait_for(what, condition, timeout_s, interval_s=0.1):
    """Polls condition() until it returns a truthy value; fails with `what` after timeout_s."""
    deadline = time.monotonic() + timeout_s
    last = None
    while time.monotonic() < deadline:
        last = condition()
        if last:
            return last
        time.sleep(interval_s)
    raise Failure(f'timed out after {timeout_s} s waiting for {what} (last: {last!r})')


class Processes:
    """Started processes, each with its log (WORK/NAME.out, WORK/NAME.log); stop_all() ends every
    one still running (SIGTERM, then SIGKILL after 10 s)."""

    def __init__(self, work):
        self.work = work
        self.procs = {}

    def start(self, name, argv):
        out = open(os.path.join(self.work, f'{name}.out'), 'w')
        err = open(os.path.join(self.work, f'{name}.log'), 'w')
        self.procs[name] = subprocess.Popen(argv, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
        return self.procs[name]

    def output(self, name):
        with open(os.path.join(self.work, f'{name}.out')) as f:
            return f.read()

    def stop(self, name):
        p = self.procs[name]
        if p.poll() is None:
            p.send_signal(signal.SIGTERM)
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def stop_all(self):
        for p in self.procs.values():
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        deadline = time.monotonic() + 10
        for p in self.procs.values():
            try:
                p.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def bridge_listening(procs, name, timeout_s):
    """The `listening` event the bridge started as `name` prints on stdout (its port), once it has;
    fails if the bridge exits first."""
    bridge = procs.procs[name]

    def listening():
        if bridge.poll() is not None:
            log_path = os.path.join(procs.work, f'{name}.log')
            raise Failure(f'dsim bridge exited with {bridge.returncode}: {open(log_path).read()[-2000:]}')
        for line in procs.output(name).split('\n')[:-1]:  # whole lines only
            if line.startswith('{'):
                ev = json.loads(line)
                if ev.get('event') == 'listening':
                    return ev
        return None
    return wait_for('dsim bridge to listen', listening, timeout_s)


def chromium(webdriver, service, profile, window_size, extra=()):
    """A headless Chromium with its own profile directory, software WebGL, no background traffic."""
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ['--headless', '--no-sandbox', '--disable-background-networking', '--disable-component-update',
              '--disable-sync', '--no-first-run', '--enable-unsafe-swiftshader', '--disable-dev-shm-usage',
              f'--user-data-dir={profile}', f'--window-size={window_size}', *extra]:
        opts.add_argument(a)
    return webdriver.Chrome(service=service(executable_path=CHROMEDRIVER), options=opts)
