// The mission view's data: the course and the sailed paths, checked, and what the canvas
// says in words (pure: no DOM, no canvas).
//
// The kernel sends the course once per level (trait `course`, JSON) and each sailed route
// once (traits `path` / `plan`: float64 little-endian rows t, X, Y, phi, xi, eta of
// `path_samples` / `plan_samples` columns). Whatever arrives is checked here: a bad course or
// path gives {ok: false, error}, never an exception.

import { asFloat64 } from "../shared/buffers.js";
import { fmt } from "../shared/format.js";

/** Rows of a path buffer, in order. */
export const PATH_ROWS = ["t", "X", "Y", "phi", "xi", "eta"];

const finite = (x) => typeof x === "number" && Number.isFinite(x);
const point = (p) => Array.isArray(p) && p.length === 2 && p.every(finite);

/**
 * Check the course sent by the kernel.
 * @returns {{ok: true, course: object} | {ok: false, error: string}}
 */
export function readCourse(raw) {
  if (!raw || typeof raw !== "object") return { ok: false, error: "no course" };
  const buoys = Array.isArray(raw.buoys) ? raw.buoys : [];
  const gates = Array.isArray(raw.gates) ? raw.gates : [];
  for (const b of buoys) {
    if (!b || !point([b.x, b.y]) || !(finite(b.radius) && b.radius > 0))
      return { ok: false, error: "a buoy is not a point with a positive radius" };
  }
  for (const g of gates) {
    if (!g || !Array.isArray(g.posts) || g.posts.length !== 2 || !g.posts.every(point))
      return { ok: false, error: "a gate does not have two posts" };
    if (!point([g.x, g.y]) || !finite(g.direction))
      return { ok: false, error: "a gate has no centre or direction" };
  }
  let dock = null;
  if (raw.dock) {
    const d = raw.dock;
    if (!point([d.x, d.y]) || !finite(d.heading) || !(finite(d.radius) && d.radius > 0))
      return { ok: false, error: "the dock is not a point with a heading and a radius" };
    dock = { x: d.x, y: d.y, heading: d.heading, radius: d.radius };
  }
  const hull = raw.hull;
  if (!Array.isArray(hull) || hull.length !== 2 || !hull.every((a) => finite(a) && a > 0))
    return { ok: false, error: "the hull's semi-axes are not two positive numbers" };
  const actuator = finite(raw.actuator_radius) && raw.actuator_radius >= 0 ? raw.actuator_radius : 0;
  const postRadius = finite(raw.post_radius) && raw.post_radius > 0 ? raw.post_radius : 0.05;
  return {
    ok: true,
    course: {
      buoys: buoys.map((b) => ({ x: b.x, y: b.y, radius: b.radius })),
      gates: gates.map((g) => ({ x: g.x, y: g.y, direction: g.direction, posts: g.posts })),
      dock,
      hull,
      actuator,
      postRadius,
      title: typeof raw.title === "string" ? raw.title : "",
    },
  };
}

/**
 * A path buffer as named rows: {ok, n, t, X, Y, phi, xi, eta} (n = 0: no path).
 * Times must increase strictly and every number be finite.
 */
export function readPath(buffer, n) {
  const count = Number.isInteger(n) && n >= 0 ? n : -1;
  if (count < 0) return { ok: false, error: "the number of samples is not a whole number" };
  if (count === 0) return { ok: true, n: 0 };
  const a = asFloat64(buffer);
  if (a.length !== PATH_ROWS.length * count)
    return { ok: false, error: `the path holds ${a.length} numbers, not ${PATH_ROWS.length} × ${count}` };
  const out = { ok: true, n: count };
  PATH_ROWS.forEach((name, r) => {
    out[name] = a.subarray(r * count, (r + 1) * count);
  });
  for (let i = 0; i < a.length; i++)
    if (!Number.isFinite(a[i])) return { ok: false, error: "NaN in the path" };
  for (let i = 1; i < count; i++)
    if (!(out.t[i] > out.t[i - 1])) return { ok: false, error: "the path's times do not increase" };
  return out;
}

/** Duration of a path [s] (0 without one). */
export function duration(P) {
  return P?.ok && P.n > 1 ? P.t[P.n - 1] - P.t[0] : 0;
}

/** The pose {X, Y, phi, xi, eta} at time s (clamped to the path), linear between samples. */
export function poseAt(P, s) {
  if (!P?.ok || !P.n) return null;
  const n = P.n;
  if (n === 1 || s <= P.t[0])
    return { X: P.X[0], Y: P.Y[0], phi: P.phi[0], xi: P.xi[0], eta: P.eta[0], i: 0 };
  if (s >= P.t[n - 1])
    return { X: P.X[n - 1], Y: P.Y[n - 1], phi: P.phi[n - 1], xi: P.xi[n - 1], eta: P.eta[n - 1], i: n - 1 };
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (P.t[mid] <= s) lo = mid;
    else hi = mid;
  }
  const f = (s - P.t[lo]) / (P.t[hi] - P.t[lo]);
  const lerp = (row) => row[lo] + f * (row[hi] - row[lo]);
  return { X: lerp(P.X), Y: lerp(P.Y), phi: lerp(P.phi), xi: lerp(P.xi), eta: lerp(P.eta), i: lo };
}

/** The lab box [x0, x1, y0, y1] that holds the course, the paths and the hull about them. */
export function bounds(course, paths) {
  let x0 = 0;
  let x1 = 0;
  let y0 = 0;
  let y1 = 0;
  const add = (x, y, r = 0) => {
    x0 = Math.min(x0, x - r);
    x1 = Math.max(x1, x + r);
    y0 = Math.min(y0, y - r);
    y1 = Math.max(y1, y + r);
  };
  const reach = course ? Math.max(course.hull[0], course.hull[1]) : 1;
  add(0, 0, reach);
  if (course) {
    for (const b of course.buoys) add(b.x, b.y, b.radius);
    for (const g of course.gates) for (const p of g.posts) add(p[0], p[1], course.postRadius);
    if (course.dock) add(course.dock.x, course.dock.y, reach);
  }
  for (const P of paths) {
    if (!P?.ok) continue;
    for (let i = 0; i < P.n; i++) add(P.X[i], P.Y[i], reach);
  }
  return [x0, x1, y0, y1];
}

const deg = (rad) => `${fmt((rad * 180) / Math.PI, 0)}°`;
const at = (x, y) => `(${fmt(x, 2)}, ${fmt(y, 2)}) m`;

/** The canvas in words: the course, then each path's end. */
export function describeMission(course, path, plan) {
  if (!course) return "Mission course: not loaded.";
  const parts = [];
  course.buoys.forEach((b, i) => {
    parts.push(`buoy ${i + 1} at ${at(b.x, b.y)}`);
  });
  course.gates.forEach((g, i) => {
    parts.push(`gate ${i + 1} centred at ${at(g.x, g.y)}, crossed towards ${deg(g.direction)}`);
  });
  if (course.dock)
    parts.push(`a dock at ${at(course.dock.x, course.dock.y)} facing ${deg(course.dock.heading)}`);
  let text = `Mission course: the saucer starts at the origin facing 0°; ${parts.join("; ")}.`;
  const end = (P, who) => {
    if (!P?.ok || !P.n) return "";
    const k = P.n - 1;
    return ` ${who} takes ${fmt(duration(P), 0)} s and ends at ${at(P.X[k], P.Y[k])} facing ${deg(P.phi[k])}.`;
  };
  text += end(path, "Your route");
  text += end(plan, "The planner's route");
  return text;
}
