// Bessel functions of the first kind of integer order (pure).
//
// J_0(x) .. J_N(x) together by Miller's backward recurrence, normalised by
// J_0 + 2 (J_2 + J_4 + ...) = 1: accurate to round-off in absolute terms for every order
// and the arguments the app uses (|x| up to a few tens), and relatively accurate where
// J_n is small because n > |x| (the recurrence runs in its stable direction).

/**
 * J_0(x), ..., J_N(x).
 *
 * @param {number} N  highest order (>= 0)
 * @param {number} x  argument [rad]
 * @returns {Float64Array} N + 1 values
 */
export function besselJs(N, x) {
  const out = new Float64Array(N + 1);
  if (x === 0) {
    out[0] = 1;
    return out;
  }
  const ax = Math.abs(x);
  const top = Math.max(N, Math.ceil(ax));
  let M = top + 30 + Math.ceil(8 * Math.sqrt(top));
  if (M % 2) M += 1;
  let jp = 0; // J_{k+1}
  let j = 1e-300; // J_k
  let sum = 0;
  for (let k = M; k > 0; k--) {
    const jm = ((2 * k) / ax) * j - jp; // J_{k-1}
    jp = j;
    j = jm;
    if (k - 1 <= N) out[k - 1] = j;
    if ((k - 1) % 2 === 0 && k - 1 > 0) sum += 2 * j;
    if (Math.abs(j) > 1e250) {
      // rescale everything kept so far
      jp *= 1e-250;
      j *= 1e-250;
      sum *= 1e-250;
      for (let i = k - 1; i <= N; i++) out[i] *= 1e-250;
    }
  }
  sum += j; // J_0
  for (let i = 0; i <= N; i++) out[i] /= sum;
  if (x < 0) for (let i = 1; i <= N; i += 2) out[i] = -out[i];
  return out;
}

/** J_n(x) for one integer order n >= 0. */
export function besselJ(n, x) {
  return besselJs(n, x)[n];
}
