// Camera of the saucer view (pure, no DOM): where the view looks (lab coordinates x, y)
// and at which scale S = exp(logS) (CSS pixels per length unit).
//
// Two modes: follow (the period-averaged centroid, at a zoom that holds the whole in-period
// oscillation) and whole path (the bounding box of the current loop). The camera is its
// target plus an offset that decays with time constant EASE_SECONDS of wall clock: a jump
// (new data, a mode switch, the next loop of the whole-path view) glides, while tracking
// the target has no lag.
//
// `scene` is the snapshot of the widget's traits that the view reads each frame
// (see readScene in widget.js): semiAxes, actuatorRadius, inertialRadius, meanVelocity,
// period, ... in the trajectory's length and time units.

import { stateAt } from "./looping.js";

/** Camera glide time constant [s of wall clock]. */
export const EASE_SECONDS = 0.35;

/** Radius of a circle about the centroid that holds the body and the actuator disc. */
export function bodyRadius(D, scene) {
  const [a, b] = scene.semiAxes;
  return Math.max(a, b, (D.ok ? D.rmax : 0) + scene.actuatorRadius);
}

/** Simulated time per unit length of the velocity arrows: max |V*| maps to ~1.1 body radii. */
export function arrowTime(D, scene) {
  const Rb = bodyRadius(D, scene);
  const vm = D.ok ? Math.max(D.vmax, Math.hypot(...scene.meanVelocity)) : 0;
  return vm > 0 ? (1.1 * Rb) / vm : 0;
}

/**
 * Centroid averaged over one period centred on sNow: the camera glides with the mean
 * motion while the oscillation within a period stays visible.
 */
export function periodAverage(D, scene, sNow) {
  const P = scene.period > 0 ? scene.period : D.L;
  const N = 24;
  let x = 0;
  let y = 0;
  for (let q = 0; q < N; q++) {
    const st = stateAt(D, sNow + P * ((q + 0.5) / N - 0.5)); // s < 0: virtual past loop
    x += st.X;
    y += st.Y;
  }
  return [x / N, y / N];
}

/** Half the side of the square the follow camera keeps in view. */
export function followHalfExtent(D, scene) {
  const Rb = bodyRadius(D, scene);
  let osc = 0;
  if (D.ok && D.L > 0) {
    const N = 96;
    for (let q = 0; q < N; q++) {
      const sq = (q / N) * D.L;
      const st = stateAt(D, sq);
      const [ax, ay] = periodAverage(D, scene, sq);
      osc = Math.max(osc, Math.hypot(st.X - ax, st.Y - ay));
    }
  }
  const extra = Math.max(0.3 * Rb, scene.inertialRadius + (D.ok ? D.x0max : 0));
  return Math.max(1e-9, 1.15 * (Rb + osc + extra));
}

/** Padded bounding box {xmin, xmax, ymin, ymax} of the centroid over loop k. */
export function fitBox(D, scene, k) {
  let xmin = Infinity;
  let xmax = -Infinity;
  let ymin = Infinity;
  let ymax = -Infinity;
  const N = 200;
  for (let q = 0; q <= N; q++) {
    const st = stateAt(D, k * D.L + (q / N) * D.L);
    xmin = Math.min(xmin, st.X);
    xmax = Math.max(xmax, st.X);
    ymin = Math.min(ymin, st.Y);
    ymax = Math.max(ymax, st.Y);
  }
  const pad = bodyRadius(D, scene) * 1.6 + scene.inertialRadius;
  return { xmin: xmin - pad, xmax: xmax + pad, ymin: ymin - pad, ymax: ymax + pad };
}

/** The camera: target, glide and the caches of the sizes it needs. */
export class Camera {
  constructor() {
    this.x = 0;
    this.y = 0;
    this.logS = Math.log(100);
    this.init = false;
    this.off = { x: 0, y: 0, logS: 0 };
    this.pending = false; // false | true (glide) | "data" (glide unless the change is small)
    this.lastFitK = null;
    this.fit = { k: null, box: null, D: null };
    this.half = { D: null, value: 0 };
    this.instant = false; // prefers-reduced-motion: jump to every new target, never glide
  }

  /** The canvas changed size: start again from the target. */
  reset() {
    this.off.x = this.off.y = this.off.logS = 0;
    this.init = false;
  }

  /** Glide to the new target from where the camera is (kind "data": snap if close). */
  retarget(kind = true) {
    this.pending = kind;
  }

  /** New data or geometry: the cached extents are stale. */
  forgetSizes() {
    this.fit = { k: null, box: null, D: null };
    this.half = { D: null, value: 0 };
  }

  followHalf(D, scene) {
    if (this.half.D === D && this.half.value) return this.half.value;
    const half = followHalfExtent(D, scene);
    if (D.ok) this.half = { D, value: half };
    return half;
  }

  fitBox(D, scene, k) {
    if (this.fit.D === D && this.fit.k === k) return this.fit.box;
    const box = fitBox(D, scene, k);
    this.fit = { k, box, D };
    return box;
  }

  /** Target {x, y, logS} for state st in a W x H view [CSS px]. */
  target(D, scene, st, follow, W, H) {
    if (!D.ok) {
      return { x: 0, y: 0, logS: Math.log(Math.min(W, H) / (2 * 2.2 * bodyRadius(D, scene))) };
    }
    if (follow || !(D.L > 0)) {
      const [x, y] = D.L > 0 ? periodAverage(D, scene, st.s) : [st.X, st.Y];
      const half = this.followHalf(D, scene);
      return { x, y, logS: Math.log(Math.min(W, H) / (2 * half)) };
    }
    const b = this.fitBox(D, scene, st.k);
    const sc = Math.min(W / (b.xmax - b.xmin), H / (b.ymax - b.ymin));
    return { x: (b.xmin + b.xmax) / 2, y: (b.ymin + b.ymax) / 2, logS: Math.log(sc) };
  }

  /**
   * Advance the camera by dtWall [s of wall clock] towards the target of state st (null:
   * no data). Returns {S, moving}: the scale and whether the glide is still visible.
   */
  update(D, scene, st, follow, W, H, dtWall) {
    const off = this.off;
    let prevFit = null;
    if (!follow && st && this.lastFitK !== null && this.lastFitK !== st.k) {
      // whole-path view moves to the next loop
      prevFit = this.target(D, scene, { ...st, k: this.lastFitK }, follow, W, H);
    }
    const tgt = this.target(D, scene, st || { s: 0, k: 0, X: 0, Y: 0 }, follow, W, H);
    this.lastFitK = !follow && st ? st.k : null;
    if (!this.init) {
      this.x = tgt.x;
      this.y = tgt.y;
      this.logS = tgt.logS;
      this.init = true;
      off.x = off.y = off.logS = 0;
      this.pending = false;
    } else if (this.pending) {
      off.x = this.x - tgt.x;
      off.y = this.y - tgt.y;
      off.logS = this.logS - tgt.logS;
      const small = Math.hypot(off.x, off.y) * Math.exp(this.logS) < 40 && Math.abs(off.logS) < 0.1;
      if (this.pending === "data" && small) off.x = off.y = off.logS = 0;
      this.pending = false;
    } else if (prevFit) {
      off.x += prevFit.x - tgt.x;
      off.y += prevFit.y - tgt.y;
      off.logS += prevFit.logS - tgt.logS;
    }
    const decay = this.instant ? 0 : Math.exp(-dtWall / EASE_SECONDS);
    off.x *= decay;
    off.y *= decay;
    off.logS *= decay;
    this.x = tgt.x + off.x;
    this.y = tgt.y + off.y;
    this.logS = tgt.logS + off.logS;
    const S = Math.exp(this.logS);
    const moving = Math.hypot(off.x, off.y) * S > 0.3 || Math.abs(off.logS) > 1e-3;
    return { S, moving };
  }
}
