// The plots panel's data: the kernel's chart descriptions checked against its buffer, and
// the axes of each chart (pure, no DOM).

import { asFloat64 } from "../shared/buffers.js";
import { decimalsFor, fmt, fmtSig, niceStep } from "../shared/format.js";

const KINDS = ["xy", "bars", "hbars"];
const STYLES = ["line", "point", "bar"];

const text = (v, max = 200) => (typeof v === "string" ? v.slice(0, max) : "");

/**
 * Read the charts of `spec` (a list from the kernel) with their numbers from `data`.
 * Whatever comes from the kernel is untrusted: a chart whose slices fall outside the buffer
 * or whose numbers are not finite is dropped and named in `errors`.
 *
 * @returns {{charts: object[], errors: string[]}}
 */
export function readCharts(spec, data) {
  const arr = asFloat64(data);
  const charts = [];
  const errors = [];
  if (!Array.isArray(spec)) return { charts, errors: spec == null ? [] : ["bad chart list"] };
  for (const c of spec.slice(0, 12)) {
    if (!c || typeof c !== "object") continue;
    const key = text(c.key, 40) || `chart${charts.length}`;
    try {
      const kind = KINDS.includes(c.kind) ? c.kind : "xy";
      const series = (Array.isArray(c.series) ? c.series : []).slice(0, 8).map((s) => {
        const x = slice(arr, s?.x);
        const y = slice(arr, s?.y);
        if (x.length !== y.length) throw new Error("x and y differ in length");
        return {
          name: text(s.name, 80),
          style: STYLES.includes(s.style) ? s.style : "line",
          color: text(s.color, 20) || "blue",
          x,
          y,
        };
      });
      const categories = Array.isArray(c.categories) ? c.categories.map((t) => text(t, 60)) : [];
      const xticks = Array.isArray(c.xticks)
        ? c.xticks.filter((t) => Array.isArray(t) && Number.isFinite(t[0])).map((t) => [t[0], text(t[1], 12)])
        : [];
      charts.push({
        key,
        kind,
        title: text(c.title),
        xlabel: text(c.xlabel),
        ylabel: text(c.ylabel),
        note: text(c.note),
        equal: !!c.equal,
        log: !!c.log,
        categories,
        xticks,
        series,
      });
    } catch (e) {
      errors.push(`${key}: ${e.message}`);
    }
  }
  return { charts, errors };
}

function slice(arr, ref) {
  if (!Array.isArray(ref) || ref.length !== 2) throw new Error("bad slice");
  const [off, n] = ref;
  if (!Number.isInteger(off) || !Number.isInteger(n) || off < 0 || n < 0 || off + n > arr.length)
    throw new Error("slice outside the data");
  const out = arr.subarray(off, off + n);
  for (let i = 0; i < n; i++) if (!Number.isFinite(out[i])) throw new Error("not finite");
  return out;
}

/** Data range [lo, hi] of some arrays (a small symmetric range for a constant). */
export function extent(arrays, includeZero = false) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const a of arrays)
    for (const v of a) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  if (includeZero) {
    lo = Math.min(lo, 0);
    hi = Math.max(hi, 0);
  }
  if (!Number.isFinite(lo)) return [0, 1];
  if (hi - lo <= 1e-12 * Math.max(Math.abs(lo), Math.abs(hi), 1e-300)) {
    const d = Math.abs(lo) > 0 ? Math.abs(lo) * 0.1 : 1;
    return [lo - d, hi + d];
  }
  return [lo, hi];
}

/** About `count` round ticks covering [lo, hi]: {lo, hi, ticks: [[value, label]]}. */
export function linearTicks(lo, hi, count = 5) {
  const step = niceStep((hi - lo) / Math.max(1, count));
  const a = Math.floor(lo / step + 1e-9) * step;
  const b = Math.ceil(hi / step - 1e-9) * step;
  const d = decimalsFor(step);
  const ticks = [];
  for (let v = a; v <= b + step * 1e-6; v += step) ticks.push([v, fmt(Math.abs(v) < step * 1e-9 ? 0 : v, d)]);
  return { lo: a, hi: b, ticks };
}

/** Decade ticks for a log axis covering the positive values in [lo, hi]. */
export function logTicks(lo, hi) {
  const a = Math.floor(Math.log10(lo));
  const b = Math.ceil(Math.log10(hi));
  const ticks = [];
  const every = Math.max(1, Math.ceil((b - a) / 7));
  for (let k = a; k <= b; k += every) ticks.push([10 ** k, k === 0 ? "1" : `10${sup(k)}`]);
  return { lo: 10 ** a, hi: 10 ** b, ticks };
}

const SUP = {
  "-": "\u207B",
  0: "\u2070",
  1: "\u00B9",
  2: "\u00B2",
  3: "\u00B3",
  4: "\u2074",
  5: "\u2075",
  6: "\u2076",
  7: "\u2077",
  8: "\u2078",
  9: "\u2079",
};
function sup(k) {
  return String(k)
    .split("")
    .map((ch) => SUP[ch] || ch)
    .join("");
}

/** One short sentence per chart for screen readers (and tests): what it shows, axes, values. */
export function describeChart(c) {
  const parts = [c.title || "chart"];
  if (c.kind === "xy") {
    const all = c.series.filter((s) => s.x.length);
    if (all.length) {
      const [x0, x1] = extent(all.map((s) => s.x));
      const [y0, y1] = extent(all.map((s) => s.y));
      parts.push(`horizontal axis ${c.xlabel} from ${fmtSig(x0)} to ${fmtSig(x1)}`);
      parts.push(`vertical axis ${c.ylabel} from ${fmtSig(y0)} to ${fmtSig(y1)}`);
    }
    for (const s of c.series)
      if (s.style === "point" && s.x.length)
        parts.push(`${s.name} at (${fmtSig(s.x[0])}, ${fmtSig(s.y[0])})`);
  } else {
    const s = c.series[0];
    const unit = c.kind === "hbars" ? c.xlabel : c.ylabel;
    if (s)
      parts.push(`${unit}: ${c.categories.map((name, i) => `${name} ${fmtSig(s.y[i] ?? 0)}`).join(", ")}`);
  }
  if (c.note) parts.push(c.note);
  return `${parts.join("; ")}.`;
}
