// Rolling plots of the last few seconds, drawn by hand on 2-D canvases (no
// chart library: the page loads nothing but three.js and its own files).

export const WINDOW_S = 5;
// A larger step between two samples than this is drawn as a gap (a seek, or
// a page that was in the background), not as a straight line across it.
const GAP_S = 0.25;

const UNIT_TOKENS = new Set(['N', 'J', 'm', 'mm', 's', 'W', 'kg', 'Hz', 'rad', 'deg', 'V', 'A', 'Pa']);

export function magnitude(v) {
  return Array.isArray(v) ? Math.hypot(v[0] ?? 0, v[1] ?? 0, v[2] ?? 0) : NaN;
}

// Haptic lengths are millimetres and stiffnesses N/mm: SI signals are
// shown in those, as the scenes write them.
const DISPLAY_UNITS = { m: { unit: 'mm', scale: 1e3 }, 'N/m': { unit: 'N/mm', scale: 1e-3 } };

// Signal names end with their SI unit ("offset_N", "energy_J",
// "gain_N_per_m", "damping_N_s_per_m"): split the longest trailing run of
// unit tokens (joined by "per") from the name. `scale` turns the SI value
// into `unit`.
export function splitUnit(name) {
  const tokens = String(name).split('_');
  for (let i = 1; i < tokens.length; i++) {
    const tail = tokens.slice(i);
    if (isUnit(tail)) {
      const si = tail.join(' ').split(' per ').map((part) => part.split(' ').join('·')).join('/');
      const shown = DISPLAY_UNITS[si] ?? { unit: si, scale: 1 };
      return { label: tokens.slice(0, i).join(' '), ...shown };
    }
  }
  return { label: String(name).split('_').join(' '), unit: '', scale: 1 };
}

function isUnit(tokens) {
  // unit (per unit)*, each unit one or more unit tokens
  let expectUnit = true;
  for (const t of tokens) {
    if (t === 'per') {
      if (expectUnit) return false;
      expectUnit = true;
    } else if (UNIT_TOKENS.has(t)) {
      expectUnit = false;
    } else {
      return false;
    }
  }
  return !expectUnit;
}

// Short, width-stable numbers for axis labels.
export function formatValue(v) {
  if (!Number.isFinite(v)) return '–';
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 1e4 || a < 1e-2) return v.toExponential(2);
  return String(Number(v.toPrecision(3)));
}

export class RollingPlot {
  constructor(parent, title, unit, color) {
    this.unit = unit;
    this.color = color;
    this.times_s = [];
    this.values = [];
    this.root = document.createElement('div');
    this.root.className = 'plot';
    const heading = document.createElement('div');
    heading.className = 'title';
    heading.textContent = unit ? `${title} (${unit})` : title;
    this.canvas = document.createElement('canvas');
    this.root.append(heading, this.canvas);
    parent.append(this.root);
  }

  // value null (or missing) is stored as NaN and drawn as a gap.
  push(time_s, value) {
    this.times_s.push(time_s);
    this.values.push(value === null || value === undefined ? NaN : Number(value));
    const oldest_s = time_s - WINDOW_S;
    let drop = 0;
    while (drop < this.times_s.length && this.times_s[drop] < oldest_s) drop++;
    if (drop > 0) {
      this.times_s.splice(0, drop);
      this.values.splice(0, drop);
    }
  }

  clear() {
    this.times_s.length = 0;
    this.values.length = 0;
  }

  hasData() {
    return this.values.some(Number.isFinite);
  }

  remove() {
    this.root.remove();
  }

  draw() {
    const dpr = window.devicePixelRatio || 1;
    const width_px = Math.max(1, Math.round(this.canvas.clientWidth * dpr));
    const height_px = Math.max(1, Math.round(this.canvas.clientHeight * dpr));
    if (this.canvas.width !== width_px || this.canvas.height !== height_px) {
      this.canvas.width = width_px;
      this.canvas.height = height_px;
    }
    const g = this.canvas.getContext('2d');
    g.clearRect(0, 0, width_px, height_px);
    g.font = `${10 * dpr}px system-ui, sans-serif`;
    g.textBaseline = 'top';

    let lo = Infinity;
    let hi = -Infinity;
    for (const v of this.values) {
      if (Number.isFinite(v)) {
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
      }
    }
    if (lo > hi) {
      g.fillStyle = '#5a606a';
      g.fillText('no data', 4 * dpr, 4 * dpr);
      return;
    }
    // Never zoom into noise: a flat trace gets a band around it.
    if (hi - lo < 1e-12 + Math.abs(hi) * 1e-3) {
      const pad = Math.abs(hi) * 0.1 || 1e-3;
      lo -= pad;
      hi += pad;
    }
    const margin = (hi - lo) * 0.08;
    lo -= margin;
    hi += margin;

    const end_s = this.times_s[this.times_s.length - 1];
    const start_s = end_s - WINDOW_S;
    const x = (t) => ((t - start_s) / WINDOW_S) * width_px;
    const y = (v) => height_px - ((v - lo) / (hi - lo)) * height_px;

    if (lo < 0 && hi > 0) {
      g.strokeStyle = '#3a404a';
      g.lineWidth = dpr;
      g.beginPath();
      g.moveTo(0, y(0));
      g.lineTo(width_px, y(0));
      g.stroke();
    }

    g.strokeStyle = this.color;
    g.lineWidth = 1.5 * dpr;
    g.beginPath();
    let penDown = false;
    let last_s = -Infinity;
    for (let i = 0; i < this.values.length; i++) {
      const v = this.values[i];
      const t = this.times_s[i];
      if (!Number.isFinite(v) || t - last_s > GAP_S) penDown = false;
      last_s = t;
      if (!Number.isFinite(v)) continue;
      if (penDown) g.lineTo(x(t), y(v));
      else g.moveTo(x(t), y(v));
      penDown = true;
    }
    g.stroke();

    g.fillStyle = '#8a919c';
    g.fillText(formatValue(hi), 3 * dpr, 2 * dpr);
    g.textBaseline = 'bottom';
    g.fillText(formatValue(lo), 3 * dpr, height_px - 2 * dpr);
    const latest = this.values[this.values.length - 1];
    g.textAlign = 'right';
    g.fillStyle = this.color;
    g.fillText(`${formatValue(latest)} ${this.unit}`, width_px - 3 * dpr, height_px - 2 * dpr);
    g.textAlign = 'left';
  }
}

const SIGNAL_COLORS = ['#c792ea', '#ffcb6b', '#89ddff', '#f78c6c', '#c3e88d', '#ff5370', '#82aaff', '#b2ccd6'];

// The page's set of plots: three fixed ones from the tick's own keys, plus
// one per stabilizer signal, added when it appears and dropped once it has
// had no value for a whole window (after a swap to another stabilizer).
export class PlotPanel {
  constructor(container) {
    this.container = container;
    this.penetration = new RollingPlot(container, 'penetration', 'mm', '#ff8a65');
    this.force = new RollingPlot(container, '|force|', 'N', '#ffd54f');
    // F.n / e: the secant stiffness (docs/view.md); not the bench's
    // displayed stiffness, which is a slope over a whole press.
    this.stiffness = new RollingPlot(container, 'secant stiffness F·n/e', 'N/mm', '#4fc3f7');
    this.signals = new Map();
    this.lastTime_s = null;
    this.dirty = false;
  }

  pushTick(tick) {
    const t = Number(tick.time_s);
    if (!Number.isFinite(t)) return;
    // The scene repeats (and logs seek): time going back starts a new history.
    if (this.lastTime_s !== null && t < this.lastTime_s) this.clear();
    this.lastTime_s = t;

    const pen_m = tick.penetration_m;
    this.penetration.push(t, Number.isFinite(pen_m) ? pen_m * 1e3 : null);
    this.force.push(t, magnitude(tick.force_N));
    const k = tick.secant_stiffness_N_per_m;
    this.stiffness.push(t, Number.isFinite(k) ? k / 1e3 : null);

    const signals = tick.signals && typeof tick.signals === 'object' ? tick.signals : {};
    for (const name of Object.keys(signals)) {
      if (!this.signals.has(name)) {
        const { label, unit, scale } = splitUnit(name);
        const color = SIGNAL_COLORS[this.signals.size % SIGNAL_COLORS.length];
        const plot = new RollingPlot(this.container, label, unit, color);
        plot.scale = scale;
        this.signals.set(name, plot);
      }
    }
    for (const [name, plot] of this.signals) {
      const v = name in signals ? signals[name] : null;
      plot.push(t, Number.isFinite(v) ? v * plot.scale : null);
      if (!plot.hasData()) {
        plot.remove();
        this.signals.delete(name);
      }
    }
    this.dirty = true;
  }

  clear() {
    for (const plot of [this.penetration, this.force, this.stiffness]) plot.clear();
    for (const plot of this.signals.values()) plot.remove();
    this.signals.clear();
    this.lastTime_s = null;
    this.dirty = true;
  }

  // Called from the animation frame, so plots redraw at most at display rate.
  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    for (const plot of [this.penetration, this.force, this.stiffness, ...this.signals.values()]) plot.draw();
  }
}
