// The bridge's clock on the page's. The bridge sends its time (CLOCK_REALTIME, ns) 10 times a
// second (the Foxglove protocol's Time message); each arrival gives server - page = offset -
// delay, where the delay (network, the bridge's loop, the page's own) is never negative, so the
// largest difference of the last WINDOW arrivals is the estimate nearest the true offset, and it
// follows a drift within WINDOW / 10 s. Page times are performance.timeOrigin +
// performance.now() (ms; pointer events' timeStamps are on performance.now()).

const WINDOW = 50;

export class ServerClock {
  constructor() {
    this.samples = [];  // server ms - page ms, newest last
    this.offsetMs = NaN;
  }

  // A Time message: its timestamp (BigInt ns) and the performance.now() of its arrival.
  onTime(serverNs, arrivalPerfMs) {
    const d = Number(serverNs) / 1e6 - (performance.timeOrigin + arrivalPerfMs);
    if (!Number.isFinite(d)) return;
    this.samples.push(d);
    if (this.samples.length > WINDOW) this.samples.shift();
    this.offsetMs = Math.max(...this.samples);
  }

  get known() { return Number.isFinite(this.offsetMs); }

  // A server time (BigInt or Number ns) as performance.now() ms of this page.
  toPerfMs(serverNs) {
    return Number(serverNs) / 1e6 - this.offsetMs - performance.timeOrigin;
  }

  // A performance.now() time of this page as server ns (BigInt).
  toServerNs(perfMs) {
    const ms = performance.timeOrigin + perfMs + this.offsetMs;
    const whole = Math.floor(ms);
    return BigInt(whole) * 1000000n + BigInt(Math.round((ms - whole) * 1e6));
  }
}
