// The convergence chart: per pipeline, the median best cost over the runs after each iteration,
// and the band between its quartiles, on a 2-D canvas. The cost axis is logarithmic when every
// value is positive (costs of one campaign often span decades).

import { formatNumber } from "./geometry.js";

const MARGIN = { left: 62, right: 12, top: 12, bottom: 38 };

function niceTicks(low, high, count) {
  const step0 = (high - low) / count;
  const magnitude = Math.pow(10, Math.floor(Math.log10(step0)));
  const step = [1, 2, 5, 10].map((m) => m * magnitude).find((s) => s >= step0);
  const ticks = [];
  for (let t = Math.ceil(low / step) * step; t <= high + 1e-9 * step; t += step) ticks.push(t);
  return ticks;
}

export class ConvergenceChart {
  constructor(canvas) {
    this.canvas = canvas;
    this.curves = [];
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  // curves: [{pipeline, iteration, median, q25, q75}]; colours: a colour per pipeline index.
  show(curves, colours, hiddenPipelines) {
    this.curves = curves.filter((c) => !hiddenPipelines.has(c.pipeline) && c.iteration.length);
    this.colours = colours;
    this.draw();
  }

  scales(width, height) {
    let maxIteration = 1, low = Infinity, high = -Infinity;
    for (const c of this.curves) {
      maxIteration = Math.max(maxIteration, c.iteration[c.iteration.length - 1]);
      for (const v of [...c.q25, ...c.q75, ...c.median]) {
        if (v === null) continue;
        low = Math.min(low, v); high = Math.max(high, v);
      }
    }
    if (!Number.isFinite(low)) { low = 0; high = 1; }
    const log = low > 0;
    const f = log ? Math.log10 : (v) => v;
    let y0 = f(low), y1 = f(high);
    if (y1 - y0 < 1e-12) { y0 -= 0.5; y1 += 0.5; }
    const plotW = width - MARGIN.left - MARGIN.right, plotH = height - MARGIN.top - MARGIN.bottom;
    return {
      log, y0, y1, maxIteration,
      x: (it) => MARGIN.left + (it / maxIteration) * plotW,
      y: (v) => MARGIN.top + (1 - (f(v) - y0) / (y1 - y0)) * plotH,
    };
  }

  draw() {
    const ratio = window.devicePixelRatio || 1;
    const width = this.canvas.clientWidth, height = this.canvas.clientHeight;
    if (!width || !height) return;
    this.canvas.width = width * ratio;
    this.canvas.height = height * ratio;
    const g = this.canvas.getContext("2d");
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.clearRect(0, 0, width, height);
    const s = this.scales(width, height);
    this.drawAxes(g, s, width, height);
    for (const c of this.curves) this.drawCurve(g, s, c);
  }

  drawAxes(g, s, width, height) {
    g.strokeStyle = "#999";
    g.fillStyle = "#333";
    g.font = "11px sans-serif";
    g.strokeRect(MARGIN.left, MARGIN.top, width - MARGIN.left - MARGIN.right,
                 height - MARGIN.top - MARGIN.bottom);
    g.textAlign = "center";
    for (const it of niceTicks(0, s.maxIteration, 5))
      g.fillText(formatNumber(it, 3), s.x(it), height - MARGIN.bottom + 14);
    g.fillText("iteration", (MARGIN.left + width - MARGIN.right) / 2, height - 6);
    g.textAlign = "right";
    const ticks = s.log
      ? niceTicks(Math.floor(s.y0), Math.ceil(s.y1), Math.min(6, Math.ceil(s.y1) - Math.floor(s.y0)))
          .filter((e) => e >= s.y0 - 1e-9 && e <= s.y1 + 1e-9).map((e) => Math.pow(10, e))
      : niceTicks(s.y0, s.y1, 5);
    for (const v of ticks) g.fillText(formatNumber(v, 3), MARGIN.left - 4, s.y(v) + 4);
    g.save();
    g.translate(12, (MARGIN.top + height - MARGIN.bottom) / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = "center";
    g.fillText(s.log ? "best cost (log scale)" : "best cost", 0, 0);
    g.restore();
  }

  drawCurve(g, s, c) {
    const colour = this.colours[c.pipeline];
    g.globalAlpha = 0.18;
    g.fillStyle = colour;
    g.beginPath();
    c.iteration.forEach((it, k) => g.lineTo(s.x(it), s.y(c.q75[k])));
    for (let k = c.iteration.length - 1; k >= 0; k--) g.lineTo(s.x(c.iteration[k]), s.y(c.q25[k]));
    g.closePath();
    g.fill();
    g.globalAlpha = 1;
    g.strokeStyle = colour;
    g.lineWidth = 2;
    g.beginPath();
    c.iteration.forEach((it, k) => g.lineTo(s.x(it), s.y(c.median[k])));
    g.stroke();
  }
}
