// saucer_edu.view -- client-side animation of a swimming saucer (the anywidget entry).
//
// The kernel sends the sampled trajectory once per parameter change (trait `frames`, a
// float64 little-endian row-major buffer of shape (fields.length, n_samples)). Everything
// else happens here: interpolation, seamless looping over whole periods (each loop is the
// first one moved by the rigid motion the body made during it), the camera, drawing on a
// <canvas>, and the playback controls. No message is sent to the kernel during playback.
//
// This file wires the parts: the state of playback (simulated time s, playing, speed,
// follow, legend), the frame loop and the model's listeners. The maths is in
// trajectory.js, looping.js, camera.js and playback.js (no DOM), the picture in draw.js
// and overlays.js, the buttons in toolbar.js.

import { phaseFraction } from "../shape/model.js";
import { createShapePanel } from "../shape/panel.js";
import { el, fitCanvas } from "../shared/dom.js";
import { createHelpDialog, createLiveRegion } from "./a11y.js";
import { Camera } from "./camera.js";
import { describe } from "./describe.js";
import { drawFrame } from "./draw.js";
import { FLOW_FRAMES, flowInfo, flowNote, fluidWords, Tracers } from "./fluid.js";
import { locate, stateAt, stepTime } from "./looping.js";
import { Playback, timeText } from "./playback.js";
import { DATA_TRAITS, GEOMETRY_TRAITS, PICTURE_TRAITS, readData, readScene } from "./scene.js";
import { createStrip } from "./strip.js";
import { createControls, keyAction } from "./toolbar.js";
import { buildTrajectory } from "./trajectory.js";

const CANVAS_LABEL = "Animation of the saucer swimming.";
const KEYS_HINT = "Keys: space plays or pauses, arrows step, question mark lists all keys.";

/** prefers-reduced-motion: reduce (nothing plays by itself, the camera does not glide). */
function reducedMotion() {
  try {
    return !!window.matchMedia && window.matchMedia("(prefers-reduced-motion: reduce)").matches;
  } catch (_e) {
    return false;
  }
}

function render({ model, el: host }) {
  // ---- state ------------------------------------------------------------------------
  let D = { ok: false, error: "" };
  let dataDirty = true;
  let dataVersion = 0; // trajectories received (tests: which one is on screen)
  const play = new Playback(); // simulated time s, playing, speed
  let follow = !!model.get("follow");
  let showLegend = true;
  let lastNow = null;
  let rafId = 0;
  let draws = 0;
  let cssW = 0;
  let cssH = 0;
  let dpr = 1;
  let destroyed = false;
  const camera = new Camera();
  const motionQuery = window.matchMedia ? window.matchMedia("(prefers-reduced-motion: reduce)") : null;
  camera.instant = reducedMotion();
  const fpsTimes = [];
  // the fluid layer (off by default): streamlines of the chosen frame and tracers, all
  // computed here per frame from the body's velocity in the trajectory (no kernel message)
  const fluid = {
    on: false,
    frame: "lab",
    info: { ok: false, offered: false, text: "" },
    tracers: new Tracers(),
    reducedMotion: reducedMotion(),
  };

  // ---- actions (buttons, keys and the kernel's traits all come here) ------------------
  const actions = {
    togglePlay: () => setPlaying(!play.playing),
    stepForward: () => step(+1),
    stepBack: () => step(-1),
    reset: () => jumpTo(0),
    toggleFollow: () => setFollow(!follow),
    toggleLegend: () => {
      showLegend = !showLegend;
      controls.showLegend(showLegend);
      requestDraw();
    },
    // PNG of the view, made in the browser from the canvas (no kernel round trip)
    snapshot: () => {
      const a = document.createElement("a");
      a.download = "saucer_view.png";
      a.href = canvas.toDataURL("image/png");
      a.className = "saucer-snapshot-link";
      document.body.append(a);
      a.click();
      a.remove();
    },
    help: () => help.open(document.activeElement),
    toggleFlow: () => setFlow(!fluid.on, fluid.frame),
    setFlowFrame: (frame) => setFlow(fluid.on, frame),
    setSpeed: (v) => setSpeed(v),
    scrubTo: (i) => {
      if (!D.ok) return;
      const j = Math.min(D.m - 1, Math.max(0, i));
      jumpTo(D.t[j] - D.t0);
    },
  };

  // ---- DOM --------------------------------------------------------------------------
  const root = el("div", { class: "saucer-view", "data-frame": "0", "data-draws": "0" });
  const stage = el("div", { class: "saucer-stage" });
  const hintId = `saucer-keys-${Math.random().toString(36).slice(2, 9)}`;
  const canvas = el("canvas", {
    class: "saucer-canvas",
    tabindex: "0",
    role: "img",
    "aria-label": CANVAS_LABEL,
    "aria-describedby": hintId,
  });
  const hint = el("p", { id: hintId, class: "saucer-sr-only" });
  hint.textContent = KEYS_HINT;
  const banner = el("div", { class: "saucer-banner", role: "alert" });
  banner.hidden = true;
  stage.append(canvas, banner);
  const controls = createControls(actions);
  // the shape-space panel beside the stage, drawn in the same frame (same clock)
  const shape = createShapePanel();
  const row = el("div", { class: "saucer-view-row" });
  row.append(stage, shape.element);
  const live = createLiveRegion();
  const help = createHelpDialog();
  const strip = createStrip();
  root.append(strip.element, row, controls.element, controls.flowNote, hint, live.element, help.element);
  host.append(root);
  const ctx = canvas.getContext("2d");
  canvas.addEventListener("keydown", (ev) => {
    const action = keyAction(ev.key);
    if (!action) return;
    actions[action]();
    ev.preventDefault();
  });
  countKernelMessages(model, root);

  // ---- sizing -----------------------------------------------------------------------
  function resize() {
    const w = Math.max(200, Math.floor(stage.clientWidth || root.clientWidth || 640));
    const h = Math.max(160, model.get("height") | 0 || 420);
    const r = window.devicePixelRatio || 1;
    if (!fitCanvas(canvas, w, h, r)) return false;
    cssW = w;
    cssH = h;
    dpr = r;
    camera.reset();
    return true;
  }
  const ro =
    typeof ResizeObserver !== "undefined"
      ? new ResizeObserver(() => {
          if (resize()) requestDraw();
        })
      : null;
  if (ro) ro.observe(stage);

  // ---- frame loop -------------------------------------------------------------------
  // data-animating: "true" while a frame is scheduled. Tests wait for "false" (the view has
  // stopped drawing: a glide or playback is over) instead of waiting for a fixed time.
  function requestDraw() {
    if (!rafId && !destroyed) {
      rafId = requestAnimationFrame(frame);
      root.dataset.animating = "true";
    }
  }

  function frame(now) {
    rafId = 0;
    if (destroyed) return;
    const dtWall = lastNow == null ? 0 : Math.min(0.1, Math.max(0, (now - lastNow) / 1000));
    lastNow = now;
    if (dataDirty) rebuild();
    play.advance(D, dtWall, model.get("period"), model.get("seconds_per_period"));
    resize();
    const moving = draw(dtWall);
    draws++;
    root.dataset.drawnVersion = String(dataVersion);
    root.dataset.draws = String(draws);
    if (play.playing) {
      fpsTimes.push(now);
      while (fpsTimes.length && now - fpsTimes[0] > 1000) fpsTimes.shift();
      root.dataset.fps = String(fpsTimes.length);
    }
    if (play.playing || moving) requestDraw();
    else {
      lastNow = null;
      root.dataset.animating = "false";
    }
  }

  function rebuild() {
    dataDirty = false;
    const oldL = D.ok ? D.L : 0;
    D = buildTrajectory(readData(model));
    camera.forgetSizes();
    play.newData(oldL, D); // keep the time fraction
    if (D.ok) {
      controls.setFrameCount(D.m);
      root.dataset.nSamples = String(D.n);
    } else {
      controls.setFrameCount(0);
      root.dataset.nSamples = "0";
    }
    // new data: glide the camera only for a big change of view; a slider step snaps, so
    // the picture settles on the first frame after the data arrives
    camera.retarget("data");
    updateBanner();
    fluid.info = flowInfo(D, readScene(model));
    fluid.tracers.reset();
    showFlow();
    describeView();
  }

  // the canvas's text alternative follows the state (new data), not the frames
  function describeView() {
    const flowText = fluidWords(fluid.info, fluid);
    const words = [describe(D, readScene(model)).text, flowText].filter(Boolean).join(" ");
    canvas.setAttribute("aria-label", `${CANVAS_LABEL} ${words}`);
    root.dataset.description = words;
  }

  function draw(dtWall) {
    const scene = readScene(model);
    // with the fluid on, the body drawn is the hull the flow is round (the robot's own
    // ellipse, or for a robot given by masses the one whose added masses they are)
    if (fluid.on && fluid.info.ok) scene.semiAxes = [fluid.info.a, fluid.info.b];
    const st = D.ok ? stateAt(D, play.s) : null;
    const { S, moving } = camera.update(D, scene, st, follow, cssW, cssH, dtWall);
    if (fluid.on && fluid.info.ok && st) {
      const hw = cssW / 2 / S;
      const hh = cssH / 2 / S;
      const box = { x0: camera.x - hw, x1: camera.x + hw, y0: camera.y - hh, y1: camera.y + hh };
      fluid.tracers.sync(D, fluid.info, play.s, box, !fluid.reducedMotion);
      root.dataset.tracerSteps = String(fluid.tracers.steps);
    }
    const painted = drawFrame(ctx, D, scene, st, camera, S, cssW, cssH, { follow, showLegend, dpr, fluid });
    root.dataset.flowSegments = String(painted.fluidSegments);
    const frameIdx = st ? st.j : 0;
    root.dataset.frame = String(frameIdx);
    root.dataset.simTime = st ? String(play.s) : "0";
    root.dataset.loop = st ? String(st.k) : "0";
    controls.showFrame(frameIdx, timeText(D, scene, st));
    if (D.ok) shape.draw(phaseFraction(D.t0 + play.s, scene.period), scene.projector);
    return moving;
  }

  function updateBanner() {
    const msg = model.get("message") || (D.ok ? "" : D.error || "");
    banner.textContent = msg;
    banner.hidden = !msg;
    root.classList.toggle("saucer-has-message", !!msg);
  }

  // ---- playback (client-side only) ----------------------------------------------------
  function setPlaying(on) {
    play.playing = !!on;
    controls.showPlaying(play.playing);
    root.dataset.playing = play.playing ? "true" : "false";
    lastNow = null;
    fpsTimes.length = 0;
    requestDraw();
  }

  function jumpTo(newS) {
    play.jump(newS);
    camera.retarget();
    if (D.ok) {
      // publish the new position right away; the drawing follows on the next frame
      const { k, j } = locate(D, play.s);
      root.dataset.frame = String(j);
      root.dataset.simTime = String(play.s);
      root.dataset.loop = String(k);
    }
    requestDraw();
  }

  function step(dir) {
    const target = stepTime(D, play.s, dir);
    if (target === null) return;
    setPlaying(false);
    jumpTo(target);
  }

  function setSpeed(v) {
    controls.showSpeed(play.setSpeed(v));
    root.dataset.speed = String(play.speed);
    lastNow = null;
  }

  function showFlow() {
    const note = flowNote(fluid.info, fluid.frame);
    controls.showFlow({ offered: fluid.info.offered, on: fluid.on, frame: fluid.frame, note });
    root.dataset.flow = fluid.on ? "on" : "off";
    root.dataset.flowFrame = fluid.frame;
    root.dataset.flowAvailable = fluid.info.ok ? "true" : "false";
  }

  function setFlow(on, frame) {
    const next = FLOW_FRAMES.includes(frame) ? frame : "lab";
    if (!!on === fluid.on && next === fluid.frame) return;
    if (on && !fluid.on) fluid.tracers.reset();
    fluid.on = !!on;
    fluid.frame = next;
    showFlow();
    describeView();
    camera.forgetSizes(); // the hull drawn may change size
    requestDraw();
  }

  function setFollow(on) {
    follow = !!on;
    controls.showFollow(follow);
    camera.retarget();
    requestDraw();
  }

  // ---- model listeners --------------------------------------------------------------
  const listeners = [];
  const on = (name, cb) => {
    model.on(`change:${name}`, cb);
    listeners.push([`change:${name}`, cb]);
  };
  // one message from the kernel may change several data traits: the version counts
  // messages (Backbone's "change" follows all "change:<trait>" events of one update)
  let dataChanged = false;
  const markData = () => {
    dataDirty = true;
    dataChanged = true;
    requestDraw();
  };
  for (const name of DATA_TRAITS) on(name, markData);
  const countData = () => {
    if (!dataChanged) return;
    dataChanged = false;
    dataVersion++;
    root.dataset.dataVersion = String(dataVersion);
  };
  model.on("change", countData);
  listeners.push(["change", countData]);
  const shapeChanged = () => {
    shape.update(model.get("shape_info"), model.get("shape_frames"));
    resize();
    requestDraw();
  };
  on("shape_info", shapeChanged);
  on("shape_frames", shapeChanged);
  on("playing", () => setPlaying(model.get("playing") && !reducedMotion()));
  on("announce", () => live.say(model.get("announce") || ""));
  on("strip", () => strip.update(model.get("strip")));
  on("mean_velocity", () => {
    if (!dataDirty) describeView();
  });
  const onMotionPref = () => {
    camera.instant = reducedMotion();
    fluid.reducedMotion = camera.instant;
    root.dataset.reducedMotion = camera.instant ? "true" : "false";
    describeView();
    requestDraw();
    if (camera.instant && play.playing) setPlaying(false);
  };
  if (motionQuery?.addEventListener) motionQuery.addEventListener("change", onMotionPref);
  on("speed", () => setSpeed(model.get("speed")));
  on("follow", () => setFollow(model.get("follow")));
  on("message", () => {
    updateBanner();
    requestDraw();
  });
  on("projector", () => {
    root.classList.toggle("saucer-projector", !!model.get("projector"));
    requestDraw();
  });
  on("flow_hull", () => {
    fluid.info = flowInfo(D, readScene(model));
    showFlow();
    if (!dataDirty) describeView();
  });
  for (const name of PICTURE_TRAITS) {
    on(name, () => {
      if (GEOMETRY_TRAITS.includes(name)) {
        camera.retarget();
        camera.forgetSizes();
      }
      requestDraw();
    });
  }

  // test/debug hook: lab-frame state at simulated time s (null without data)
  root.saucerStateAt = (sim) => (D.ok ? { ...stateAt(D, sim), L: D.L, m: D.m } : null);
  // test hook: the tracers' lab positions and the Runge-Kutta steps they have taken
  root.saucerTracers = () => ({
    n: fluid.tracers.n,
    steps: fluid.tracers.steps,
    s: fluid.tracers.s,
    X: Array.from(fluid.tracers.X.subarray(0, fluid.tracers.n)),
    Y: Array.from(fluid.tracers.Y.subarray(0, fluid.tracers.n)),
  });

  // ---- start --------------------------------------------------------------------------
  shape.update(model.get("shape_info"), model.get("shape_frames"));
  strip.update(model.get("strip"));
  root.classList.toggle("saucer-projector", !!model.get("projector"));
  setSpeed(model.get("speed") || 1);
  setFollow(follow);
  showFlow();
  resize();
  if (model.get("playing") && !reducedMotion()) setPlaying(true);
  root.dataset.reducedMotion = reducedMotion() ? "true" : "false";
  if (model.get("announce")) live.say(model.get("announce"));
  requestDraw();

  return () => {
    destroyed = true;
    if (rafId) cancelAnimationFrame(rafId);
    rafId = 0;
    if (ro) ro.disconnect();
    live.destroy();
    motionQuery?.removeEventListener?.("change", onMotionPref);
    for (const [ev, cb] of listeners) model.off(ev, cb);
  };
}

/**
 * Test hook: count every model.save_changes call made through this model in
 * root.dataset.kernelMsgs (it stays 0 during playback: the view never writes to the kernel).
 */
function countKernelMessages(model, root) {
  let kernelMsgs = 0;
  try {
    if (typeof model.save_changes === "function") {
      const orig = model.save_changes.bind(model);
      model.save_changes = (...args) => {
        kernelMsgs++;
        root.dataset.kernelMsgs = String(kernelMsgs);
        return orig(...args);
      };
      root.dataset.kernelMsgsHooked = "true";
    }
  } catch (_e) {
    /* frozen model proxy: nothing in this view calls save_changes anyway */
  }
  root.dataset.kernelMsgs = "0";
}

export default { render };
