// WAI-ARIA slider keys as a pure function (no DOM): which value a key press leads to.
//
// Arrows move one step (Shift: a tenth of a step, the fine step), PageUp/PageDown ten
// steps, Home/End the ends of the range. Values are kept inside [min, max] and on the
// grid of fine steps counted from min, so repeated presses never drift.

/** Number of fine steps in one step (Shift + arrow). */
export const FINE = 10;
/** Number of steps in one PageUp/PageDown. */
export const PAGE = 10;

/** Clamp `v` to [min, max] and round it to the fine grid (step / FINE) from min. */
export function snap(v, min, max, step) {
  if (!Number.isFinite(v)) return min;
  const fine = step > 0 ? step / FINE : 0;
  let x = Math.min(max, Math.max(min, v));
  if (fine > 0) x = min + Math.round((x - min) / fine) * fine;
  x = Math.min(max, Math.max(min, x));
  return Number(x.toPrecision(12)); // no 0.30000000000000004 in labels and messages
}

/**
 * New value after a key press, or null when the key is not a slider key.
 * `key` is KeyboardEvent.key; `shift` is KeyboardEvent.shiftKey.
 */
export function keyValue(key, shift, value, min, max, step) {
  const d = shift ? step / FINE : step;
  switch (key) {
    case "ArrowRight":
    case "ArrowUp":
      return snap(value + d, min, max, step);
    case "ArrowLeft":
    case "ArrowDown":
      return snap(value - d, min, max, step);
    case "PageUp":
      return snap(value + PAGE * step, min, max, step);
    case "PageDown":
      return snap(value - PAGE * step, min, max, step);
    case "Home":
      return min;
    case "End":
      return max;
    default:
      return null;
  }
}

/** Value at horizontal position `x` [px] of a track from `left` of width `width` [px]. */
export function valueAt(x, left, width, min, max, step) {
  if (!(width > 0)) return min;
  const f = Math.min(1, Math.max(0, (x - left) / width));
  return snap(min + f * (max - min), min, max, step);
}

/** The spoken value: the number as the text box shows it, then the unit. */
export function valueText(value, decimals, unit) {
  const n = Number.isFinite(value) ? value.toFixed(Math.max(0, Math.min(10, decimals | 0))) : "";
  const s = n.replace("-", "\u2212");
  return unit ? `${s} ${unit}` : s;
}

/**
 * `value` as Python's `format(value, ".6g")` writes it (the parameters' format,
 * `saucer_edu.state.Param.fmt`): the text box shows a move of the slider exactly as the kernel
 * would. Rounding is from the exact binary value, as Python's; only an exact tie (a decimal
 * digit 5 that the double holds exactly, beyond the sixth digit) rounds up here, not to even.
 */
export function formatG(value, precision = 6) {
  if (Number.isNaN(value)) return "nan";
  if (!Number.isFinite(value)) return value > 0 ? "inf" : "-inf";
  if (value === 0) return Object.is(value, -0) ? "-0" : "0";
  const [mant, e] = value.toExponential(precision - 1).split("e");
  const exp = Number(e);
  const trim = (s) => (s.includes(".") ? s.replace(/\.?0+$/, "") : s);
  if (exp < -4 || exp >= precision) {
    return `${trim(mant)}e${exp < 0 ? "-" : "+"}${String(Math.abs(exp)).padStart(2, "0")}`;
  }
  return trim(value.toFixed(precision - 1 - exp));
}
