// saucer_edu.mission.MissionView -- the mission course and the sailed routes, drawn in the
// browser (anywidget entry).
//
// The kernel sends the course once per level and each sailed route once (course.js says
// what the traits hold). Playback runs here (play, pause, restart, step: buttons and keys on
// the canvas); nothing is sent to the kernel. The kernel's `status` (the judge's verdict in
// words) is announced in a polite live region; the canvas has a description in words.

import { el } from "../shared/dom.js";
import { bounds, describeMission, duration, readCourse, readPath } from "./course.js";
import { drawMission } from "./draw.js";

const KEYS_HINT = "Keys on the course: space plays or pauses, Home restarts, End shows the end, arrows step.";

function reducedMotion() {
  try {
    return !!window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  } catch (_e) {
    return false;
  }
}

function render({ model, el: host }) {
  const root = el("div", { class: "saucer-mission-view", "data-draws": "0", "data-playing": "false" });
  const hintId = `saucer-mission-keys-${Math.random().toString(36).slice(2, 9)}`;
  const canvas = el("canvas", {
    class: "saucer-mission-canvas",
    role: "img",
    tabindex: "0",
    "aria-describedby": hintId,
  });
  const hint = el("p", { id: hintId, class: "saucer-mission-keys" });
  hint.textContent = KEYS_HINT;
  const banner = el("div", { class: "saucer-mission-banner", role: "alert" });
  banner.hidden = true;
  const bar = el("div", { class: "saucer-mission-bar" });
  const playBtn = el("button", { type: "button", class: "saucer-mission-play" });
  const restartBtn = el("button", { type: "button", class: "saucer-mission-restart" });
  restartBtn.textContent = "Restart";
  const clock = el("span", { class: "saucer-mission-clock", "aria-hidden": "true" });
  bar.append(playBtn, restartBtn, clock);
  const live = el("div", { class: "saucer-mission-live", role: "status", "aria-live": "polite" });
  root.append(banner, canvas, bar, hint, live);
  host.append(root);

  let course = null;
  let path = { ok: true, n: 0 };
  let plan = { ok: true, n: 0 };
  let box = [-1, 1, -1, 1];
  let s = 0;
  let playing = false;
  let last = null;
  let rafId = 0;
  let draws = 0;
  let version = 0;
  let destroyed = false;
  let cssW = 0;
  let cssH = 0;

  const total = () => Math.max(duration(path), duration(plan));
  const rate = () => {
    const p = Number(model.get("period")) || 2 * Math.PI;
    const spp = Number(model.get("seconds_per_period")) || 1;
    return p / spp; // simulated seconds per wall-clock second
  };

  function readAll() {
    const errors = [];
    const C = readCourse(model.get("course"));
    course = C.ok ? C.course : null;
    if (!C.ok && model.get("course") && Object.keys(model.get("course")).length) errors.push(C.error);
    const P = readPath(model.get("path"), model.get("path_samples"));
    path = P.ok ? P : { ok: true, n: 0 };
    if (!P.ok) errors.push(`your route: ${P.error}`);
    const Q = readPath(model.get("plan"), model.get("plan_samples"));
    plan = Q.ok ? Q : { ok: true, n: 0 };
    if (!Q.ok) errors.push(`the planner's route: ${Q.error}`);
    banner.textContent = errors.length ? `The course cannot be drawn as sent: ${errors.join("; ")}.` : "";
    banner.hidden = !errors.length;
    box = bounds(course, [path, plan]);
    canvas.setAttribute("aria-label", describeMission(course, path, plan));
    version++;
    root.dataset.dataVersion = String(version);
    root.dataset.pathSamples = String(path.n);
    root.dataset.planSamples = String(plan.n);
  }

  function showClock() {
    const T = total();
    clock.textContent = T > 0 ? `t = ${s.toFixed(0)} s of ${T.toFixed(0)} s` : "";
    root.dataset.progress = T > 0 ? String(Math.round((1000 * s) / T) / 1000) : "0";
  }

  function setPlaying(on) {
    playing = !!on && total() > 0;
    if (playing && s >= total()) s = 0;
    playBtn.textContent = playing ? "Pause" : "Play";
    playBtn.setAttribute("aria-label", playing ? "Pause the route" : "Play the route");
    root.dataset.playing = String(playing);
    last = null;
    request();
  }

  function jump(t) {
    s = Math.min(Math.max(t, 0), total());
    request();
  }

  function size() {
    const w = Math.max(200, Math.floor(root.clientWidth || 360));
    const h = Math.round(Math.min(440, Math.max(240, w * 0.75)));
    const dpr = window.devicePixelRatio || 1;
    if (w !== cssW || h !== cssH) {
      cssW = w;
      cssH = h;
      canvas.style.width = `${w}px`;
      canvas.style.height = `${h}px`;
      canvas.width = Math.round(w * dpr);
      canvas.height = Math.round(h * dpr);
    }
    return dpr;
  }

  function frame(now) {
    rafId = 0;
    if (destroyed) return;
    if (playing) {
      if (last !== null) s += ((now - last) / 1000) * rate();
      last = now;
      if (s >= total()) {
        s = total();
        playing = false;
        playBtn.textContent = "Play";
        playBtn.setAttribute("aria-label", "Play the route");
        root.dataset.playing = "false";
      }
    }
    const dpr = size();
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawMission(ctx, cssW, cssH, { course, path, plan, box, s });
    draws++;
    root.dataset.draws = String(draws);
    root.dataset.drawnVersion = String(version);
    showClock();
    root.dataset.animating = String(playing);
    if (playing) request();
  }

  function request() {
    root.dataset.animating = "true";
    if (!rafId && !destroyed) rafId = requestAnimationFrame(frame);
  }

  function newData() {
    readAll();
    s = 0;
    if (reducedMotion()) {
      s = total();
      setPlaying(false);
    } else setPlaying(total() > 0);
  }

  let liveTimer = 0;
  function announce() {
    if (liveTimer) clearTimeout(liveTimer);
    // a short settle, so that a burst of changes is announced once
    liveTimer = setTimeout(() => {
      liveTimer = 0;
      live.textContent = String(model.get("status") || "");
    }, 300);
  }

  playBtn.addEventListener("click", () => setPlaying(!playing));
  restartBtn.addEventListener("click", () => {
    jump(0);
    setPlaying(true);
  });
  canvas.addEventListener("keydown", (e) => {
    const T = total();
    const stepT = Math.max(T / 50, 1e-9);
    const keys = {
      " ": () => setPlaying(!playing),
      Home: () => jump(0),
      End: () => {
        setPlaying(false);
        jump(T);
      },
      ArrowRight: () => {
        setPlaying(false);
        jump(s + stepT);
      },
      ArrowLeft: () => {
        setPlaying(false);
        jump(s - stepT);
      },
    };
    const act = keys[e.key];
    if (act) {
      e.preventDefault();
      act();
    }
  });
  const events = [
    ["change:course", newData],
    ["change:path", newData],
    ["change:plan", newData],
    ["change:status", announce],
  ];
  for (const [ev, fn] of events) model.on(ev, fn);
  const ro = typeof ResizeObserver !== "undefined" ? new ResizeObserver(() => request()) : null;
  if (ro) ro.observe(root);
  readAll();
  s = total();
  setPlaying(false);
  live.textContent = String(model.get("status") || "");
  request();
  return () => {
    destroyed = true;
    if (rafId) cancelAnimationFrame(rafId);
    if (liveTimer) clearTimeout(liveTimer);
    if (ro) ro.disconnect();
    for (const [ev, fn] of events) model.off(ev, fn);
  };
}

export default { render };
