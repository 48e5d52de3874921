// Number formatting for canvas labels (pure, no DOM).

/** Round a positive step up to 1, 2 or 5 times a power of ten (1 for bad input). */
export function niceStep(raw) {
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

/** Decimals needed to print multiples of `step` (0..8). */
export function decimalsFor(step) {
  return Math.max(0, Math.min(8, -Math.floor(Math.log10(step) + 1e-9)));
}

/** Fixed decimals with a true minus sign (U+2212) and no "-0". */
export function fmt(x, decimals) {
  const s = x.toFixed(decimals);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s.replace("-", "\u2212");
}

/** `sig` significant figures (at most 8 decimals), via {@link fmt}. */
export function fmtSig(x, sig = 3) {
  if (x === 0) return "0";
  const d = Math.max(0, sig - 1 - Math.floor(Math.log10(Math.abs(x))));
  return fmt(x, Math.min(d, 8));
}
