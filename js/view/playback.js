// Playback maths of the saucer view (pure, no DOM): speeds, the simulated-time rate and
// the time readout. The buttons that drive it are in toolbar.js.

import { fmt } from "../shared/format.js";

/** Playback-rate choices offered (as in saucer_edu.view.SPEEDS). */
export const SPEEDS = [0.25, 0.5, 1, 2, 4];

/** The rate actually used for a requested speed v: clamped to 0.25..4, 1 for bad input. */
export function clampSpeed(v) {
  return Number.isFinite(v) && v > 0 ? Math.min(4, Math.max(0.25, v)) : 1;
}

/** The offered speed nearest to v (on a log scale), to show in the menu. */
export function nearestSpeed(v) {
  let best = SPEEDS[0];
  for (const c of SPEEDS) if (Math.abs(Math.log(c / v)) < Math.abs(Math.log(best / v))) best = c;
  return best;
}

/**
 * Simulated time per wall-clock second at 1x: one period (or the looped span when there
 * is no period) takes `secondsPerPeriod` seconds (4 when unset).
 */
export function simPerWallSecond(period, secondsPerPeriod, L) {
  const spp = secondsPerPeriod || 4;
  const ref = period > 0 ? period : L || 1;
  return ref / spp;
}

/** Unit suffix of times: " s" when lengths have a unit, else none (dimensionless). */
export function timeUnit(scene) {
  return scene.units ? " s" : "";
}

/** The time readout under the canvas, e.g. "t = 3.14 s  (0.50 T)". */
export function timeText(D, scene, st) {
  if (!st) return "t = \u2013";
  const P = scene.period;
  const t = D.t0 + st.s;
  const per = P > 0 ? `  (${fmt(st.s / P, 2)} T)` : "";
  return `t = ${fmt(t, 2)}${timeUnit(scene)}${per}`;
}

/**
 * Playback state: simulated time s since t0 (it runs on past the samples: looping), whether
 * it plays, and the rate. The widget's buttons, keys and traits change it; the frame loop
 * advances it.
 */
export class Playback {
  constructor() {
    this.s = 0;
    this.playing = false;
    this.speed = 1;
  }

  /** Set the rate from a requested speed; returns the menu choice to show. */
  setSpeed(v) {
    this.speed = clampSpeed(v);
    return nearestSpeed(v);
  }

  /** Go to simulated time s (never before t0). */
  jump(s) {
    this.s = Math.max(0, s);
  }

  /** Advance by dtWall [s of wall clock] if playing and there is something to loop. */
  advance(D, dtWall, period, secondsPerPeriod) {
    if (this.playing && D.ok && D.L > 0) {
      this.s += dtWall * this.speed * simPerWallSecond(period, secondsPerPeriod, D.L);
    }
  }

  /** A new trajectory D replaced one of looped span oldL: keep the fraction of the loop. */
  newData(oldL, D) {
    if (!D.ok) {
      this.s = 0;
      return;
    }
    if (oldL > 0 && D.L > 0) this.s = (this.s / oldL) * D.L;
    if (!(D.L > 0)) this.s = 0;
  }
}
