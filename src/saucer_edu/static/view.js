// saucer_edu.view -- client-side animation of a swimming saucer (anywidget ESM module).
//
// The kernel sends the sampled trajectory once per parameter change (trait `frames`, a
// float64 little-endian row-major buffer of shape (fields.length, n_samples)). Everything
// else happens here: interpolation, seamless looping over whole periods (each loop is the
// first one moved by the rigid motion the body made during it), the camera, drawing on a
// <canvas>, and the playback controls. No message is sent to the kernel during playback.

// Okabe-Ito colour-blind-safe palette.
const OI = {
  black: "#000000",
  orange: "#E69F00",
  sky: "#56B4E9",
  green: "#009E73",
  yellow: "#F0E442",
  blue: "#0072B2",
  vermillion: "#D55E00",
  purple: "#CC79A7",
};

const THEME = {
  bg: "#F6F9FC",
  gridMinor: "rgba(31, 45, 61, 0.055)",
  gridMajor: "rgba(31, 45, 61, 0.14)",
  text: "#1F2328",
  muted: "#57606A",
  panel: "rgba(255, 255, 255, 0.88)",
  panelStroke: "rgba(31, 45, 61, 0.18)",
  bodyFill: "rgba(86, 180, 233, 0.30)",
  bodyStroke: OI.blue,
  bodyAxes: "rgba(0, 60, 110, 0.55)",
  rail: "#5B6570",
  orbit: "#5B6570",
  actuator: OI.orange,
  actuatorStroke: "#6B4600",
  trail: OI.blue,
  mean: OI.green,
  vstar: OI.vermillion,
  inertial: OI.purple,
};

const SPEEDS = [0.25, 0.5, 1, 2, 4];
const FONT = '"Helvetica Neue", Arial, "Liberation Sans", "DejaVu Sans", sans-serif';
const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
const EASE_SECONDS = 0.35; // camera glide time constant (wall clock)

const ICONS = {
  play: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M4 2.5v11l9-5.5z"/></svg>',
  pause:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z"/></svg>',
  step:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3 2.5v11l7-5.5z"/><path d="M11 2.5h2.5v11H11z"/></svg>',
  back:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M13 2.5v11L6 8z"/><path d="M2.5 2.5H5v11H2.5z"/></svg>',
  reset:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M2.5 2.5H5v11H2.5z"/><path d="M14 2.5v11L6 8z"/></svg>',
};

// ---------------------------------------------------------------------------------------
// small helpers

function asFloat64(value) {
  if (value == null) return new Float64Array(0);
  let buffer;
  let offset = 0;
  let length;
  if (value instanceof ArrayBuffer) {
    buffer = value;
    length = value.byteLength;
  } else if (ArrayBuffer.isView(value)) {
    // DataView (what ipywidgets hands out for binary buffers) or any typed array
    buffer = value.buffer;
    offset = value.byteOffset;
    length = value.byteLength;
  } else if (Array.isArray(value)) {
    return Float64Array.from(value);
  } else {
    return new Float64Array(0);
  }
  const count = Math.floor(length / 8);
  if (LITTLE_ENDIAN && offset % 8 === 0) return new Float64Array(buffer, offset, count);
  const dv = new DataView(buffer, offset, length);
  const out = new Float64Array(count);
  for (let i = 0; i < count; i++) out[i] = dv.getFloat64(8 * i, true);
  return out;
}

function unwrapped(row) {
  const out = Float64Array.from(row);
  let offset = 0;
  for (let i = 1; i < out.length; i++) {
    const d = row[i] - row[i - 1];
    if (d > Math.PI) offset -= 2 * Math.PI * Math.round(d / (2 * Math.PI));
    else if (d < -Math.PI) offset += 2 * Math.PI * Math.round(-d / (2 * Math.PI));
    out[i] = row[i] + offset;
  }
  return out;
}

function niceStep(raw) {
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

function decimalsFor(step) {
  return Math.max(0, Math.min(8, -Math.floor(Math.log10(step) + 1e-9)));
}

function fmt(x, decimals) {
  const s = x.toFixed(decimals);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s.replace("-", "\u2212");
}

function fmtSig(x, sig = 3) {
  if (x === 0) return "0";
  const d = Math.max(0, sig - 1 - Math.floor(Math.log10(Math.abs(x))));
  return fmt(x, Math.min(d, 8));
}

function el(tag, attrs = {}, html = "") {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (html) e.innerHTML = html;
  return e;
}

// ---------------------------------------------------------------------------------------
// trajectory model: samples + rigid-motion looping

const ZERO = (n) => new Float64Array(n);

function buildTrajectory(model) {
  const fields = model.get("fields") || [];
  const n = model.get("n_samples") | 0;
  if (n < 1 || fields.length === 0) return { ok: false, error: "" };
  const flat = asFloat64(model.get("frames"));
  if (flat.length !== fields.length * n) {
    return {
      ok: false,
      error: `Trajectory data is inconsistent: ${flat.length} numbers for ${fields.length} rows \u00d7 ${n} samples.`,
    };
  }
  const rows = {};
  fields.forEach((name, r) => {
    rows[name] = flat.subarray(r * n, (r + 1) * n);
  });
  for (const need of ["t", "X", "Y"]) {
    if (!rows[need]) return { ok: false, error: `Trajectory data has no "${need}" row.` };
  }
  const t = rows.t;
  for (let i = 1; i < n; i++) {
    if (!(t[i] > t[i - 1])) return { ok: false, error: "Trajectory time must increase." };
  }
  const D = {
    ok: true,
    n,
    t,
    X: rows.X,
    Y: rows.Y,
    phi: rows.phi ? unwrapped(rows.phi) : ZERO(n),
    spin: rows.spin ? unwrapped(rows.spin) : ZERO(n),
    xi: rows.xi || ZERO(n),
    eta: rows.eta || ZERO(n),
    X0x: rows.X0x || ZERO(n),
    X0y: rows.X0y || ZERO(n),
    Vsx: rows.Vsx || ZERO(n),
    Vsy: rows.Vsy || ZERO(n),
    hasX0: !!(rows.X0x && rows.X0y),
    hasVs: !!(rows.Vsx && rows.Vsy),
    hasActuator: !!(rows.xi && rows.eta),
  };
  const t0 = t[0];
  const span = n > 1 ? t[n - 1] - t0 : 0;
  const dt = n > 1 ? span / (n - 1) : 0;
  const period = model.get("period");
  let L = span;
  let periods = 0;
  if (n > 1 && period > 0 && span + 1.01 * dt >= period) {
    periods = Math.floor((span + 1.01 * dt) / period + 1e-9);
    L = periods * period;
  }
  D.t0 = t0;
  D.span = span;
  D.dt = dt;
  D.L = L; // looped span of simulated time (whole periods when possible)
  D.periods = periods;
  D.epsT = 1e-9 * Math.max(1, Math.abs(t0), span);
  // m = number of samples belonging to one loop: those with t - t0 < L
  let m = n;
  if (n > 1) {
    const tol = 1e-6 * dt;
    while (m > 1 && t[m - 1] - t0 >= L - tol) m--;
  }
  D.m = m;
  // state at t0 + L (sample if present, else inter/extrapolation)
  const end = rawAtTime(D, t0 + L);
  const start = rawAtTime(D, t0);
  const dphi = n > 1 ? end.phi - start.phi : 0;
  D.dphi = dphi;
  D.dspin = n > 1 ? end.spin - start.spin : 0;
  const c = Math.cos(dphi);
  const s = Math.sin(dphi);
  D.G = {
    c,
    s,
    tx: end.X - (c * start.X - s * start.Y),
    ty: end.Y - (s * start.X + c * start.Y),
  };
  D.loopCache = new Map([[0, { c: 1, s: 0, tx: 0, ty: 0, ang: 0 }]]);
  // sizes used by the camera and arrows
  let rmax = 0;
  let vmax = 0;
  let x0max = 0;
  for (let i = 0; i < n; i++) {
    rmax = Math.max(rmax, Math.hypot(D.xi[i], D.eta[i]));
    if (D.hasVs) vmax = Math.max(vmax, Math.hypot(D.Vsx[i], D.Vsy[i]));
    if (D.hasX0) x0max = Math.max(x0max, Math.hypot(D.X0x[i], D.X0y[i]));
  }
  D.rmax = rmax;
  D.vmax = vmax;
  D.x0max = x0max;
  return D;
}

// linear inter/extrapolation of the raw (un-looped) samples at absolute time `time`
function rawAtTime(D, time) {
  const { t, n } = D;
  if (n === 1) return sampleRaw(D, 0, 0, 0);
  let lo = 0;
  let hi = n - 1;
  if (time <= t[0]) hi = 1;
  else if (time >= t[n - 1]) lo = n - 2;
  else {
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid;
      else hi = mid;
    }
  }
  const j = Math.min(lo, n - 2);
  const w = (time - t[j]) / (t[j + 1] - t[j]);
  return sampleRaw(D, j, j + 1, w);
}

function sampleRaw(D, i, j, w) {
  const lerp = (a) => a[i] + (a[j] - a[i]) * w;
  return {
    X: lerp(D.X),
    Y: lerp(D.Y),
    phi: lerp(D.phi),
    spin: lerp(D.spin),
    xi: lerp(D.xi),
    eta: lerp(D.eta),
    X0x: lerp(D.X0x),
    X0y: lerp(D.X0y),
    Vsx: lerp(D.Vsx),
    Vsy: lerp(D.Vsy),
  };
}

// rigid motion G^k mapping loop 0 onto loop k: p -> R(k dphi) p + T_k
function loopTransform(D, k) {
  const cache = D.loopCache;
  if (cache.has(k)) return cache.get(k);
  const { c, s, tx, ty } = D.G;
  let kk = k > 0 ? k - 1 : k + 1;
  while (!cache.has(kk)) kk += k > 0 ? -1 : 1;
  let cur = cache.get(kk);
  while (kk !== k) {
    if (k > kk) {
      // G o G^kk
      cur = {
        c: c * cur.c - s * cur.s,
        s: s * cur.c + c * cur.s,
        tx: c * cur.tx - s * cur.ty + tx,
        ty: s * cur.tx + c * cur.ty + ty,
        ang: cur.ang + D.dphi,
      };
      kk++;
    } else {
      // G^-1 o G^kk : p -> R^-1 (p - T)
      const ux = cur.tx - tx;
      const uy = cur.ty - ty;
      cur = {
        c: c * cur.c + s * cur.s,
        s: c * cur.s - s * cur.c,
        tx: c * ux + s * uy,
        ty: -s * ux + c * uy,
        ang: cur.ang - D.dphi,
      };
      kk--;
    }
    if (cache.size < 100000) cache.set(kk, cur);
  }
  return cur;
}

// split simulated time s (>= 0, measured from t0) into loop number and local sample info
function locate(D, s) {
  if (!(D.L > 0)) return { k: 0, tau: 0, j: 0 };
  const k = Math.floor((s + D.epsT) / D.L);
  let tau = s - k * D.L;
  if (tau < 0) tau = 0;
  // largest j < m with t[j] - t0 <= tau (+eps)
  const time = D.t0 + tau + D.epsT;
  let lo = 0;
  let hi = D.m; // exclusive
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (D.t[mid] <= time) lo = mid;
    else hi = mid;
  }
  return { k, tau, j: lo };
}

// full lab-frame state at simulated time s
function stateAt(D, s) {
  const { k, tau, j } = locate(D, s);
  let st;
  if (D.n === 1 || !(D.L > 0)) st = sampleRaw(D, 0, 0, 0);
  else if (j < D.m - 1) {
    const w = (D.t0 + tau - D.t[j]) / (D.t[j + 1] - D.t[j]);
    st = sampleRaw(D, j, j + 1, w);
  } else {
    // between the last sample of the loop and the first sample of the next loop
    const a = sampleRaw(D, j, j, 0);
    const b = sampleRaw(D, 0, 0, 0);
    const G = D.G;
    const bx = G.c * b.X - G.s * b.Y + G.tx;
    const by = G.s * b.X + G.c * b.Y + G.ty;
    const rot = (x, y) => [G.c * x - G.s * y, G.s * x + G.c * y];
    const [b0x, b0y] = rot(b.X0x, b.X0y);
    const [bvx, bvy] = rot(b.Vsx, b.Vsy);
    const tj = D.t[j] - D.t0;
    const w = D.L > tj ? Math.min(1, Math.max(0, (tau - tj) / (D.L - tj))) : 0;
    const L = (p, q) => p + (q - p) * w;
    st = {
      X: L(a.X, bx),
      Y: L(a.Y, by),
      phi: L(a.phi, b.phi + D.dphi),
      spin: L(a.spin, b.spin + D.dspin),
      xi: L(a.xi, b.xi),
      eta: L(a.eta, b.eta),
      X0x: L(a.X0x, b0x),
      X0y: L(a.X0y, b0y),
      Vsx: L(a.Vsx, bvx),
      Vsy: L(a.Vsy, bvy),
    };
  }
  if (k !== 0) {
    const T = loopTransform(D, k);
    const x = st.X;
    const y = st.Y;
    st.X = T.c * x - T.s * y + T.tx;
    st.Y = T.s * x + T.c * y + T.ty;
    const rx = (vx, vy) => [T.c * vx - T.s * vy, T.s * vx + T.c * vy];
    [st.X0x, st.X0y] = rx(st.X0x, st.X0y);
    [st.Vsx, st.Vsy] = rx(st.Vsx, st.Vsy);
    st.phi += k * D.dphi;
    st.spin += k * D.dspin;
  }
  st.k = k;
  st.tau = tau;
  st.j = j;
  st.s = s;
  return st;
}

// ---------------------------------------------------------------------------------------

function render({ model, el: host }) {
  // ---- DOM --------------------------------------------------------------------------
  const root = el("div", { class: "saucer-view", "data-frame": "0", "data-draws": "0" });
  const stage = el("div", { class: "saucer-stage" });
  const canvas = el("canvas", {
    class: "saucer-canvas",
    tabindex: "0",
    role: "img",
    "aria-label":
      "Animation of the saucer swimming. Keys: space play or pause, right and left arrows step, Home reset.",
  });
  const banner = el("div", { class: "saucer-banner", role: "alert" });
  banner.hidden = true;
  stage.append(canvas, banner);

  const controls = el("div", { class: "saucer-controls", role: "group", "aria-label": "Playback" });
  const btnReset = el(
    "button",
    { type: "button", class: "saucer-btn saucer-reset", title: "Back to t = 0 (Home)" },
    `${ICONS.reset}<span>Reset</span>`,
  );
  const btnBack = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-step-back",
      title: "Step back one frame (\u2190)",
      "aria-label": "Step back one frame",
    },
    ICONS.back,
  );
  const btnPlay = el(
    "button",
    { type: "button", class: "saucer-btn saucer-play saucer-primary", "aria-pressed": "false", title: "Play / pause (space)" },
    `${ICONS.play}<span>Play</span>`,
  );
  const btnStep = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-step",
      title: "Step forward one frame (\u2192)",
      "aria-label": "Step forward one frame",
    },
    ICONS.step,
  );
  const speedLabel = el("label", { class: "saucer-speed-label" });
  const speedText = el("span", {}, "Speed");
  const speedSel = el("select", { class: "saucer-speed", "aria-label": "Playback speed" });
  for (const v of SPEEDS) {
    const o = el("option", { value: String(v) });
    o.textContent = `${v}\u00d7`;
    speedSel.append(o);
  }
  speedLabel.append(speedText, speedSel);
  const scrubber = el("input", {
    type: "range",
    class: "saucer-scrubber",
    min: "0",
    max: "0",
    step: "1",
    value: "0",
    "aria-label": "Time",
  });
  const timeOut = el("output", { class: "saucer-time", "aria-live": "off" });
  const btnFollow = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-toggle saucer-follow",
      "aria-pressed": "true",
      title: "On: the camera follows the saucer. Off: the whole path is shown (f)",
    },
    "<span>Follow</span>",
  );
  const btnLegend = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-toggle saucer-legend-toggle",
      "aria-pressed": "true",
      title: "Show or hide the legend (l)",
    },
    "<span>Legend</span>",
  );
  const btnSnapshot = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-snapshot",
      title: "Save the picture as a PNG file",
    },
    "<span>PNG</span>",
  );
  controls.append(
    btnReset,
    btnBack,
    btnPlay,
    btnStep,
    speedLabel,
    scrubber,
    timeOut,
    btnFollow,
    btnLegend,
    btnSnapshot,
  );
  root.append(stage, controls);
  host.append(root);
  const ctx = canvas.getContext("2d");

  // ---- state ------------------------------------------------------------------------
  let D = { ok: false, error: "" };
  let dataDirty = true;
  let s = 0; // simulated time since t0 (may exceed the sampled span: looping)
  let playing = false;
  let speed = 1;
  let follow = !!model.get("follow");
  let showLegend = true;
  let lastNow = null;
  let rafId = 0;
  let draws = 0;
  let kernelMsgs = 0;
  let cssW = 0;
  let cssH = 0;
  let dpr = 1;
  const cam = { x: 0, y: 0, logS: Math.log(100), init: false };
  const camOff = { x: 0, y: 0, logS: 0 };
  let retarget = false;
  let fitCache = { k: null, box: null, D: null };
  let lastFitK = null;
  let lastTimeText = "";
  let scrubbing = false;
  const fpsTimes = [];
  let destroyed = false;

  // count every model.save_changes call made through this model (stays 0 in playback)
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

  // ---- sizing -----------------------------------------------------------------------
  function resize() {
    const w = Math.max(200, Math.floor(stage.clientWidth || root.clientWidth || 640));
    const h = Math.max(160, model.get("height") | 0 || 420);
    const r = window.devicePixelRatio || 1;
    if (w === cssW && h === cssH && r === dpr) return false;
    cssW = w;
    cssH = h;
    dpr = r;
    canvas.style.width = `${w}px`;
    canvas.style.height = `${h}px`;
    canvas.width = Math.round(w * r);
    canvas.height = Math.round(h * r);
    camOff.x = camOff.y = camOff.logS = 0;
    cam.init = false;
    return true;
  }
  const ro = typeof ResizeObserver !== "undefined" ? new ResizeObserver(() => {
    if (resize()) requestDraw();
  }) : null;
  if (ro) ro.observe(stage);

  // ---- scheduling -------------------------------------------------------------------
  function requestDraw() {
    if (!rafId && !destroyed) rafId = requestAnimationFrame(frame);
  }

  function frame(now) {
    rafId = 0;
    if (destroyed) return;
    const dtWall = lastNow == null ? 0 : Math.min(0.1, Math.max(0, (now - lastNow) / 1000));
    lastNow = now;
    if (dataDirty) rebuild();
    if (playing && D.ok && D.L > 0) {
      s += dtWall * speed * simPerWallSecond();
    }
    resize();
    const moving = draw(dtWall);
    draws++;
    root.dataset.drawnVersion = String(dataVersion);
    root.dataset.draws = String(draws);
    if (playing) {
      fpsTimes.push(now);
      while (fpsTimes.length && now - fpsTimes[0] > 1000) fpsTimes.shift();
      root.dataset.fps = String(fpsTimes.length);
    }
    if (playing || moving) requestDraw();
    else lastNow = null;
  }

  function simPerWallSecond() {
    const P = model.get("period");
    const spp = model.get("seconds_per_period") || 4;
    const ref = P > 0 ? P : D.L || 1;
    return ref / spp;
  }

  function rebuild() {
    dataDirty = false;
    const oldL = D.ok ? D.L : 0;
    D = buildTrajectory(model);
    fitCache = { k: null, box: null, D: null };
    if (D.ok) {
      if (oldL > 0 && D.L > 0) s = (s / oldL) * D.L; // keep the time fraction
      if (!(D.L > 0)) s = 0;
      scrubber.max = String(Math.max(0, D.m - 1));
      root.dataset.nSamples = String(D.n);
    } else {
      s = 0;
      scrubber.max = "0";
      root.dataset.nSamples = "0";
    }
    // new data: glide the camera only for a big change of view; a slider step snaps, so
    // the picture settles on the first frame after the data arrives
    retarget = "data";
    updateBanner();
  }

  // ---- playback control (client-side only) ------------------------------------------
  function setPlaying(on) {
    playing = !!on;
    btnPlay.setAttribute("aria-pressed", playing ? "true" : "false");
    btnPlay.innerHTML = playing ? `${ICONS.pause}<span>Pause</span>` : `${ICONS.play}<span>Play</span>`;
    root.dataset.playing = playing ? "true" : "false";
    lastNow = null;
    fpsTimes.length = 0;
    requestDraw();
  }

  function jumpTo(newS) {
    s = Math.max(0, newS);
    retarget = true;
    if (D.ok) {
      // publish the new position right away; the drawing follows on the next frame
      const { k, j } = locate(D, s);
      root.dataset.frame = String(j);
      root.dataset.simTime = String(s);
      root.dataset.loop = String(k);
    }
    requestDraw();
  }

  function step(dir) {
    if (!D.ok || !(D.L > 0)) return;
    setPlaying(false);
    const { k, tau, j } = locate(D, s);
    const tj = D.t[j] - D.t0;
    if (dir > 0) {
      if (j + 1 < D.m) jumpTo(k * D.L + (D.t[j + 1] - D.t0));
      else jumpTo((k + 1) * D.L);
    } else {
      if (tau > tj + D.epsT * 10) jumpTo(k * D.L + tj);
      else if (j > 0) jumpTo(k * D.L + (D.t[j - 1] - D.t0));
      else if (k > 0) jumpTo((k - 1) * D.L + (D.t[D.m - 1] - D.t0));
      else jumpTo(0);
    }
  }

  function setSpeed(v) {
    let best = SPEEDS[0];
    for (const c of SPEEDS) if (Math.abs(Math.log(c / v)) < Math.abs(Math.log(best / v))) best = c;
    speed = Number.isFinite(v) && v > 0 ? Math.min(4, Math.max(0.25, v)) : 1;
    speedSel.value = String(best);
    root.dataset.speed = String(speed);
    lastNow = null;
  }

  function setFollow(on) {
    follow = !!on;
    btnFollow.setAttribute("aria-pressed", follow ? "true" : "false");
    retarget = true;
    requestDraw();
  }

  btnPlay.addEventListener("click", () => setPlaying(!playing));
  btnStep.addEventListener("click", () => step(+1));
  btnBack.addEventListener("click", () => step(-1));
  btnReset.addEventListener("click", () => jumpTo(0));
  btnFollow.addEventListener("click", () => setFollow(!follow));
  const toggleLegend = () => {
    showLegend = !showLegend;
    btnLegend.setAttribute("aria-pressed", showLegend ? "true" : "false");
    requestDraw();
  };
  btnLegend.addEventListener("click", toggleLegend);
  // PNG of the view, made in the browser from the canvas (no kernel round trip)
  btnSnapshot.addEventListener("click", () => {
    const a = document.createElement("a");
    a.download = "saucer_view.png";
    a.href = canvas.toDataURL("image/png");
    a.className = "saucer-snapshot-link";
    document.body.append(a);
    a.click();
    a.remove();
  });
  speedSel.addEventListener("change", () => setSpeed(parseFloat(speedSel.value)));
  scrubber.addEventListener("input", () => {
    if (!D.ok) return;
    const i = Math.min(D.m - 1, Math.max(0, parseInt(scrubber.value, 10) || 0));
    jumpTo(D.t[i] - D.t0);
  });
  scrubber.addEventListener("pointerdown", () => (scrubbing = true));
  const endScrub = () => (scrubbing = false);
  scrubber.addEventListener("pointerup", endScrub);
  scrubber.addEventListener("pointercancel", endScrub);
  scrubber.addEventListener("blur", endScrub);
  canvas.addEventListener("keydown", (ev) => {
    let handled = true;
    if (ev.key === " " || ev.key === "k") setPlaying(!playing);
    else if (ev.key === "ArrowRight" || ev.key === ".") step(+1);
    else if (ev.key === "ArrowLeft" || ev.key === ",") step(-1);
    else if (ev.key === "Home" || ev.key === "0") jumpTo(0);
    else if (ev.key === "f") setFollow(!follow);
    else if (ev.key === "l") toggleLegend();
    else handled = false;
    if (handled) ev.preventDefault();
  });

  // ---- model listeners --------------------------------------------------------------
  const listeners = [];
  const on = (name, cb) => {
    model.on(`change:${name}`, cb);
    listeners.push([`change:${name}`, cb]);
  };
  let dataVersion = 0; // trajectories received (tests: which one is on screen)
  const markData = () => {
    dataDirty = true;
    dataVersion++;
    root.dataset.dataVersion = String(dataVersion);
    requestDraw();
  };
  on("frames", markData);
  on("fields", markData);
  on("n_samples", markData);
  on("period", markData);
  on("playing", () => setPlaying(model.get("playing")));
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
  for (const name of [
    "semi_axes",
    "actuator_radius",
    "rail_angle",
    "mean_velocity",
    "inertial_radius",
    "trail_time",
    "units",
    "height",
    "seconds_per_period",
  ]) {
    on(name, () => {
      if (name === "semi_axes" || name === "actuator_radius" || name === "inertial_radius") {
        retarget = true;
        if (D.ok) D.followHalf = 0;
        fitCache = { k: null, box: null, D: null };
      }
      requestDraw();
    });
  }

  function updateBanner() {
    const msg = model.get("message") || (D.ok ? "" : D.error || "");
    banner.textContent = msg;
    banner.hidden = !msg;
    root.classList.toggle("saucer-has-message", !!msg);
  }

  // ---- camera -----------------------------------------------------------------------
  function bodyRadius() {
    const [a, b] = model.get("semi_axes") || [1, 0.6];
    const ra = model.get("actuator_radius") || 0;
    return Math.max(a, b, (D.ok ? D.rmax : 0) + ra);
  }

  function arrowTime() {
    // seconds (simulated) per unit length: max |V*| maps to ~1.1 body radii
    const Rb = bodyRadius();
    const vm = D.ok ? Math.max(D.vmax, Math.hypot(...(model.get("mean_velocity") || [0, 0]))) : 0;
    return vm > 0 ? (1.1 * Rb) / vm : 0;
  }

  function periodAverage(sNow) {
    // centroid averaged over one period centred on sNow: the camera glides with the mean
    // motion while the oscillation within a period stays visible.
    const P = model.get("period") > 0 ? model.get("period") : D.L;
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

  function followHalfExtent() {
    if (D.followHalf) return D.followHalf;
    const Rb = bodyRadius();
    let osc = 0;
    if (D.ok && D.L > 0) {
      const N = 96;
      for (let q = 0; q < N; q++) {
        const sq = (q / N) * D.L;
        const st = stateAt(D, sq);
        const [ax, ay] = periodAverage(sq);
        osc = Math.max(osc, Math.hypot(st.X - ax, st.Y - ay));
      }
    }
    const extra = Math.max(0.3 * Rb, (model.get("inertial_radius") || 0) + (D.ok ? D.x0max : 0));
    const half = Math.max(1e-9, 1.15 * (Rb + osc + extra));
    if (D.ok) D.followHalf = half;
    return half;
  }

  function fitBox(k) {
    if (fitCache.D === D && fitCache.k === k) return fitCache.box;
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
    const pad = bodyRadius() * 1.6 + (model.get("inertial_radius") || 0);
    const box = { xmin: xmin - pad, xmax: xmax + pad, ymin: ymin - pad, ymax: ymax + pad };
    fitCache = { k, box, D };
    return box;
  }

  function cameraTarget(st) {
    const W = cssW;
    const H = cssH;
    if (!D.ok) return { x: 0, y: 0, logS: Math.log(Math.min(W, H) / (2 * 2.2 * bodyRadius())) };
    if (follow || !(D.L > 0)) {
      const [x, y] = D.L > 0 ? periodAverage(st.s) : [st.X, st.Y];
      const half = followHalfExtent();
      return { x, y, logS: Math.log(Math.min(W, H) / (2 * half)) };
    }
    const b = fitBox(st.k);
    const sc = Math.min(W / (b.xmax - b.xmin), H / (b.ymax - b.ymin));
    return { x: (b.xmin + b.xmax) / 2, y: (b.ymin + b.ymax) / 2, logS: Math.log(sc) };
  }

  // ---- drawing ------------------------------------------------------------------------
  function draw(dtWall) {
    const W = cssW;
    const H = cssH;
    const proj = !!model.get("projector");
    const LW = proj ? 2 : 1; // line-width multiplier
    const FS = proj ? 1.55 : 1; // font multiplier
    const st = D.ok ? stateAt(D, s) : null;

    // camera: target + decaying offset (glides on jumps, no lag while tracking)
    let prevFit = null;
    if (!follow && st && lastFitK !== null && lastFitK !== st.k) {
      prevFit = cameraTarget({ ...st, k: lastFitK }); // whole-path view moves to next loop
    }
    const tgt = cameraTarget(st || { s: 0, k: 0, X: 0, Y: 0 });
    lastFitK = !follow && st ? st.k : null;
    if (!cam.init) {
      cam.x = tgt.x;
      cam.y = tgt.y;
      cam.logS = tgt.logS;
      cam.init = true;
      camOff.x = camOff.y = camOff.logS = 0;
      retarget = false;
    } else if (retarget) {
      camOff.x = cam.x - tgt.x;
      camOff.y = cam.y - tgt.y;
      camOff.logS = cam.logS - tgt.logS;
      const small = Math.hypot(camOff.x, camOff.y) * Math.exp(cam.logS) < 40 &&
        Math.abs(camOff.logS) < 0.1;
      if (retarget === "data" && small) camOff.x = camOff.y = camOff.logS = 0;
      retarget = false;
    } else if (prevFit) {
      camOff.x += prevFit.x - tgt.x;
      camOff.y += prevFit.y - tgt.y;
      camOff.logS += prevFit.logS - tgt.logS;
    }
    const decay = Math.exp(-dtWall / EASE_SECONDS);
    camOff.x *= decay;
    camOff.y *= decay;
    camOff.logS *= decay;
    cam.x = tgt.x + camOff.x;
    cam.y = tgt.y + camOff.y;
    cam.logS = tgt.logS + camOff.logS;
    const S = Math.exp(cam.logS);
    const moving = Math.hypot(camOff.x, camOff.y) * S > 0.3 || Math.abs(camOff.logS) > 1e-3;
    const sx = (x) => W / 2 + (x - cam.x) * S;
    const sy = (y) => H / 2 - (y - cam.y) * S;

    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = THEME.bg;
    ctx.fillRect(0, 0, W, H);
    ctx.lineCap = "round";
    ctx.lineJoin = "round";

    // the legend grows less than the rest in projector mode, and shrinks in narrow views
    const FSL = (proj ? 1.3 : 1) * (W < 640 ? 0.85 : 1);
    const legend = showLegend ? legendLayout(FSL) : null;
    drawGrid(W, H, S, sx, sy, LW, FS, legend);

    if (st && !follow) drawGhostPath(st, sx, sy, LW);
    if (st) {
      drawInertial(st, sx, sy, S, LW);
      drawBody(st, sx, sy, S, LW, FS);
      drawArrows(st, sx, sy, S, LW);
    } else {
      ctx.fillStyle = THEME.muted;
      ctx.font = `${15 * FS}px ${FONT}`;
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.fillText("No trajectory yet", W / 2, H / 2);
    }
    drawScaleBar(W, H, S, LW, FS);
    if (legend) drawLegend(legend, LW, FSL);
    if (st) drawPhaseDial(W, st, LW, FS);

    // readouts
    const frameIdx = st ? st.j : 0;
    root.dataset.frame = String(frameIdx);
    root.dataset.simTime = st ? String(s) : "0";
    root.dataset.loop = st ? String(st.k) : "0";
    if (!scrubbing && String(frameIdx) !== scrubber.value) scrubber.value = String(frameIdx);
    const text = timeText(st);
    if (text !== lastTimeText) {
      timeOut.textContent = text;
      lastTimeText = text;
    }
    return moving;
  }

  function timeUnit() {
    return model.get("units") ? " s" : "";
  }

  function timeText(st) {
    if (!st) return "t = \u2013";
    const P = model.get("period");
    const t = D.t0 + st.s;
    const per = P > 0 ? `  (${fmt(st.s / P, 2)} T)` : "";
    return `t = ${fmt(t, 2)}${timeUnit()}${per}`;
  }

  function drawGrid(W, H, S, sx, sy, LW, FS, legend) {
    const units = model.get("units") || "";
    const major = niceStep(95 / S);
    const minor = major / 5;
    const x0 = cam.x - W / 2 / S;
    const x1 = cam.x + W / 2 / S;
    const y0 = cam.y - H / 2 / S;
    const y1 = cam.y + H / 2 / S;
    ctx.lineWidth = 1;
    if (minor * S >= 9) {
      ctx.strokeStyle = THEME.gridMinor;
      ctx.beginPath();
      for (let x = Math.ceil(x0 / minor) * minor; x <= x1; x += minor) {
        const X = Math.round(sx(x)) + 0.5;
        ctx.moveTo(X, 0);
        ctx.lineTo(X, H);
      }
      for (let y = Math.ceil(y0 / minor) * minor; y <= y1; y += minor) {
        const Y = Math.round(sy(y)) + 0.5;
        ctx.moveTo(0, Y);
        ctx.lineTo(W, Y);
      }
      ctx.stroke();
    }
    ctx.strokeStyle = THEME.gridMajor;
    ctx.beginPath();
    for (let x = Math.ceil(x0 / major) * major; x <= x1; x += major) {
      const X = Math.round(sx(x)) + 0.5;
      ctx.moveTo(X, 0);
      ctx.lineTo(X, H);
    }
    for (let y = Math.ceil(y0 / major) * major; y <= y1; y += major) {
      const Y = Math.round(sy(y)) + 0.5;
      ctx.moveTo(0, Y);
      ctx.lineTo(W, Y);
    }
    ctx.stroke();
    // tick labels along the bottom and left edges
    const dec = decimalsFor(major);
    const fs = 11 * FS;
    ctx.font = `${fs}px ${FONT}`;
    ctx.fillStyle = THEME.muted;
    ctx.textBaseline = "bottom";
    ctx.textAlign = "center";
    for (let x = Math.ceil(x0 / major) * major; x <= x1; x += major) {
      const X = sx(x);
      if (X < 40 * FS || X > W - 30 * FS) continue;
      ctx.fillText(fmt(x, dec), X, H - 4);
    }
    ctx.textAlign = "left";
    ctx.textBaseline = "middle";
    for (let y = Math.ceil(y0 / major) * major; y <= y1; y += major) {
      const Y = sy(y);
      if (Y < 16 * FS || Y > H - 22 * FS) continue;
      if (legend && Y > legend.y0 - 8 && Y < legend.y0 + legend.h + 8) continue;
      ctx.fillText(fmt(y, dec), 5, Y);
    }
    const u = units ? ` [${units}]` : "";
    ctx.font = `italic ${fs}px ${FONT}`;
    ctx.textAlign = "right";
    ctx.textBaseline = "bottom";
    ctx.fillText(`x${u}`, W - 6, H - 4);
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    ctx.fillText(`y${u}`, 5, H - 4 - fs * 1.3);
    void LW;
  }

  function drawScaleBar(W, H, S, LW, FS) {
    const units = model.get("units") || "";
    const len = niceStep(110 / S);
    const px = len * S;
    const fs = 12 * FS;
    const label = `${fmtSig(len, 2)}${units ? ` ${units}` : ""}`;
    ctx.font = `${fs}px ${FONT}`;
    const tw = ctx.measureText(label).width;
    const bw = Math.max(px, tw) + 20;
    const bh = fs + 22 * Math.max(1, FS * 0.8);
    const x1 = W - 14;
    const y1 = H - 22 * FS;
    roundRect(x1 - bw, y1 - bh, bw, bh, 6, THEME.panel, THEME.panelStroke);
    const barY = y1 - 8 * FS;
    const bx0 = x1 - 10 - px;
    ctx.strokeStyle = THEME.text;
    ctx.lineWidth = 2 * LW;
    ctx.lineCap = "butt";
    ctx.beginPath();
    ctx.moveTo(bx0, barY);
    ctx.lineTo(bx0 + px, barY);
    ctx.moveTo(bx0, barY - 5 * FS);
    ctx.lineTo(bx0, barY + 1);
    ctx.moveTo(bx0 + px, barY - 5 * FS);
    ctx.lineTo(bx0 + px, barY + 1);
    ctx.stroke();
    ctx.lineCap = "round";
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "center";
    ctx.textBaseline = "bottom";
    ctx.fillText(label, bx0 + px / 2, barY - 6 * FS);
  }

  function roundRect(x, y, w, h, r, fill, stroke) {
    ctx.beginPath();
    ctx.moveTo(x + r, y);
    ctx.arcTo(x + w, y, x + w, y + h, r);
    ctx.arcTo(x + w, y + h, x, y + h, r);
    ctx.arcTo(x, y + h, x, y, r);
    ctx.arcTo(x, y, x + w, y, r);
    ctx.closePath();
    ctx.fillStyle = fill;
    ctx.fill();
    if (stroke) {
      ctx.strokeStyle = stroke;
      ctx.lineWidth = 1;
      ctx.stroke();
    }
  }

  function drawTrail(st, sx, sy, LW) {
    const trail = Math.max(0, model.get("trail_time") || 0);
    if (!(trail > 0) || !(D.L > 0)) return;
    const pts = [];
    pts.push([sx(st.X), sy(st.Y)]);
    const sMin = Math.max(0, st.s - trail);
    let k = st.k;
    let j = st.j;
    // skip the sample we are sitting on if it is (almost) the current point
    const stride = Math.max(1, Math.ceil(trail / D.dt / 1500));
    let count = 0;
    for (;;) {
      const sj = k * D.L + (D.t[j] - D.t0);
      if (sj < sMin - 1e-12 || k < 0) break;
      if (count % stride === 0) {
        const T = loopTransform(D, k);
        const x = D.X[j];
        const y = D.Y[j];
        pts.push([sx(T.c * x - T.s * y + T.tx), sy(T.s * x + T.c * y + T.ty)]);
      }
      count++;
      j--;
      if (j < 0) {
        k--;
        j = D.m - 1;
      }
      if (count > 200000) break;
    }
    if (sMin > 0) {
      const e = stateAt(D, sMin);
      pts.push([sx(e.X), sy(e.Y)]);
    }
    if (pts.length < 2) return;
    // fade from transparent (old) to strong (new) in chunks
    const chunks = 8;
    const per = Math.ceil((pts.length - 1) / chunks);
    ctx.strokeStyle = THEME.trail;
    ctx.lineWidth = 2.5 * LW;
    for (let c = 0; c < chunks; c++) {
      const a = c * per;
      const b = Math.min(pts.length - 1, a + per);
      if (b <= a) break;
      ctx.globalAlpha = 0.9 - (0.8 * c) / chunks;
      ctx.beginPath();
      ctx.moveTo(pts[a][0], pts[a][1]);
      for (let q = a + 1; q <= b; q++) ctx.lineTo(pts[q][0], pts[q][1]);
      ctx.stroke();
    }
    ctx.globalAlpha = 1;
  }

  function drawGhostPath(st, sx, sy, LW) {
    // whole-path view: the centroid path of the current loop, faint, so the trail can be
    // read against where the saucer is going
    if (!(D.L > 0)) return;
    const T = loopTransform(D, st.k);
    const stride = Math.max(1, Math.ceil(D.m / 2000));
    ctx.strokeStyle = THEME.trail;
    ctx.globalAlpha = 0.28;
    ctx.lineWidth = 1.5 * LW;
    ctx.setLineDash([2 * LW, 4 * LW]);
    ctx.beginPath();
    for (let i = 0; i < D.m; i += stride) {
      const x = sx(T.c * D.X[i] - T.s * D.Y[i] + T.tx);
      const y = sy(T.s * D.X[i] + T.c * D.Y[i] + T.ty);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    const e = stateAt(D, (st.k + 1) * D.L);
    ctx.lineTo(sx(e.X), sy(e.Y));
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.globalAlpha = 1;
  }

  function drawInertial(st, sx, sy, S, LW) {
    if (!D.hasX0) return;
    const r = model.get("inertial_radius") || 0;
    const ax = st.X - st.X0x;
    const ay = st.Y - st.X0y;
    const cx = sx(ax);
    const cy = sy(ay);
    ctx.strokeStyle = THEME.inertial;
    ctx.lineWidth = 1.6 * LW;
    if (r > 0) {
      ctx.setLineDash([6 * LW, 5 * LW]);
      ctx.beginPath();
      ctx.arc(cx, cy, Math.max(2, r * S), 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    // the "active" point X - X0: a small cross, joined to the centroid by a thin line
    const c = 5 * LW;
    ctx.lineWidth = 1.8 * LW;
    ctx.beginPath();
    ctx.moveTo(cx - c, cy - c);
    ctx.lineTo(cx + c, cy + c);
    ctx.moveTo(cx - c, cy + c);
    ctx.lineTo(cx + c, cy - c);
    ctx.stroke();
    ctx.globalAlpha = 0.6;
    ctx.lineWidth = 1 * LW;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(sx(st.X), sy(st.Y));
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  function drawBody(st, sx, sy, S, LW, FS) {
    const [a, b] = model.get("semi_axes") || [1, 0.6];
    const cx = sx(st.X);
    const cy = sy(st.Y);
    const c = Math.cos(st.phi);
    const s_ = Math.sin(st.phi);
    // body
    ctx.beginPath();
    ctx.ellipse(cx, cy, Math.max(1, a * S), Math.max(1, b * S), -st.phi, 0, 2 * Math.PI);
    ctx.fillStyle = THEME.bodyFill;
    ctx.fill();
    drawTrail(st, sx, sy, LW); // over the translucent fill, under the outline
    ctx.beginPath();
    ctx.ellipse(cx, cy, Math.max(1, a * S), Math.max(1, b * S), -st.phi, 0, 2 * Math.PI);
    ctx.strokeStyle = THEME.bodyStroke;
    ctx.lineWidth = 2.5 * LW;
    ctx.stroke();
    // symmetry axes xi, eta (thin), slightly beyond the rim, with labels
    const ext = 1.12;
    ctx.strokeStyle = THEME.bodyAxes;
    ctx.lineWidth = 1 * LW;
    ctx.setLineDash([4 * LW, 3 * LW]);
    ctx.beginPath();
    ctx.moveTo(cx - c * a * ext * S, cy + s_ * a * ext * S);
    ctx.lineTo(cx + c * a * ext * S, cy - s_ * a * ext * S);
    ctx.moveTo(cx + s_ * b * ext * S, cy + c * b * ext * S);
    ctx.lineTo(cx - s_ * b * ext * S, cy - c * b * ext * S);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = THEME.bodyAxes;
    ctx.font = `italic ${13 * FS}px ${FONT}`;
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    const lab = 10 * FS;
    ctx.fillText("\u03be", cx + c * (a * ext * S + lab), cy - s_ * (a * ext * S + lab));
    ctx.fillText("\u03b7", cx - s_ * (b * ext * S + lab), cy - c * (b * ext * S + lab));

    // rail (psi) or circular orbit of the actuator
    const psi = model.get("rail_angle");
    const ra = model.get("actuator_radius") || 0;
    ctx.strokeStyle = THEME.rail;
    if (psi !== null && psi !== undefined && Number.isFinite(psi)) {
      const cp = Math.cos(psi);
      const sp = Math.sin(psi);
      const r = 1 / Math.sqrt((cp * cp) / (a * a) + (sp * sp) / (b * b));
      const half = Math.max(0, r * 0.94) * S;
      const ang = st.phi + psi;
      const ux = Math.cos(ang);
      const uy = -Math.sin(ang);
      ctx.lineCap = "butt";
      ctx.lineWidth = 5 * LW;
      ctx.globalAlpha = 0.35;
      ctx.beginPath();
      ctx.moveTo(cx - ux * half, cy - uy * half);
      ctx.lineTo(cx + ux * half, cy + uy * half);
      ctx.stroke();
      ctx.globalAlpha = 1;
      ctx.lineWidth = 1.2 * LW;
      ctx.beginPath();
      ctx.moveTo(cx - ux * half, cy - uy * half);
      ctx.lineTo(cx + ux * half, cy + uy * half);
      ctx.stroke();
      // end stops
      const nx = -uy * 4 * LW;
      const ny = ux * 4 * LW;
      ctx.lineWidth = 2 * LW;
      ctx.beginPath();
      for (const sgn of [-1, 1]) {
        ctx.moveTo(cx + sgn * ux * half - nx, cy + sgn * uy * half - ny);
        ctx.lineTo(cx + sgn * ux * half + nx, cy + sgn * uy * half + ny);
      }
      ctx.stroke();
      ctx.lineCap = "round";
    } else if (D.rmax > 0) {
      ctx.lineWidth = 1.4 * LW;
      ctx.setLineDash([3 * LW, 4 * LW]);
      ctx.beginPath();
      ctx.arc(cx, cy, D.rmax * S, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }

    // actuator disc with a radial line showing its own spin (phi + spin)
    if (D.hasActuator) {
      const px = st.X + c * st.xi - s_ * st.eta;
      const py = st.Y + s_ * st.xi + c * st.eta;
      const ax = sx(px);
      const ay = sy(py);
      const rr = Math.max(4 * LW, ra * S);
      ctx.beginPath();
      ctx.arc(ax, ay, rr, 0, 2 * Math.PI);
      ctx.fillStyle = THEME.actuator;
      ctx.fill();
      ctx.strokeStyle = THEME.actuatorStroke;
      ctx.lineWidth = 1.5 * LW;
      ctx.stroke();
      const sa = st.phi + st.spin;
      const ex = ax + Math.cos(sa) * rr;
      const ey = ay - Math.sin(sa) * rr;
      ctx.strokeStyle = THEME.text;
      ctx.lineWidth = 2 * LW;
      ctx.beginPath();
      ctx.moveTo(ax, ay);
      ctx.lineTo(ex, ey);
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(ax, ay, 1.8 * LW, 0, 2 * Math.PI);
      ctx.fillStyle = THEME.text;
      ctx.fill();
    }

    // centroid
    ctx.beginPath();
    ctx.arc(cx, cy, 3.5 * LW, 0, 2 * Math.PI);
    ctx.fillStyle = THEME.text;
    ctx.fill();
    ctx.strokeStyle = "#FFFFFF";
    ctx.lineWidth = 1.2 * LW;
    ctx.stroke();
  }

  function arrow(x0, y0, x1, y1, color, width, dash) {
    const dx = x1 - x0;
    const dy = y1 - y0;
    const len = Math.hypot(dx, dy);
    if (len < 1) return;
    const head = Math.min(len * 0.45, 7 + 3.5 * width);
    const ux = dx / len;
    const uy = dy / len;
    const bx = x1 - ux * head;
    const by = y1 - uy * head;
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = width;
    ctx.lineCap = "butt";
    if (dash) ctx.setLineDash(dash);
    ctx.beginPath();
    ctx.moveTo(x0, y0);
    ctx.lineTo(bx + ux * 1, by + uy * 1);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.lineCap = "round";
    const w = head * 0.5;
    ctx.beginPath();
    ctx.moveTo(x1, y1);
    ctx.lineTo(bx - uy * w, by + ux * w);
    ctx.lineTo(bx + uy * w, by - ux * w);
    ctx.closePath();
    ctx.fill();
  }

  function drawArrows(st, sx, sy, S, LW) {
    const tA = arrowTime();
    if (!(tA > 0)) return;
    const cx = sx(st.X);
    const cy = sy(st.Y);
    const T = st.k !== 0 ? loopTransform(D, st.k) : { c: 1, s: 0 };
    const [mvx, mvy] = model.get("mean_velocity") || [0, 0];
    const mx = T.c * mvx - T.s * mvy;
    const my = T.s * mvx + T.c * mvy;
    if (D.hasVs) {
      arrow(cx, cy, cx + st.Vsx * tA * S, cy - st.Vsy * tA * S, THEME.vstar, 2.5 * LW, [
        7 * LW,
        4 * LW,
      ]);
    }
    if (Math.hypot(mx, my) > 0) {
      arrow(cx, cy, cx + mx * tA * S, cy - my * tA * S, THEME.mean, 3.5 * LW, null);
    }
  }

  function legendLayout(FS) {
    const items = [];
    const trail = model.get("trail_time") || 0;
    const P = model.get("period");
    const psi = model.get("rail_angle");
    items.push(["body", "saucer (axes \u03be, \u03b7)"]);
    if (D.ok && D.hasActuator) {
      items.push(["actuator", "actuator (line = its spin)"]);
      if (psi !== null && psi !== undefined) items.push(["rail", "rail"]);
      else if (D.rmax > 0) items.push(["orbit", "actuator orbit"]);
    }
    if (D.ok && trail > 0) {
      const nper = P > 0 ? trail / P : 0;
      const perText =
        nper > 0 ? `${fmtSig(nper, 2)} period${Math.abs(nper - 1) < 1e-6 ? "" : "s"}` : "";
      const what = timeUnit()
        ? `last ${fmtSig(trail, 2)}${timeUnit()}${perText ? ` = ${perText}` : ""}`
        : `last ${perText || fmtSig(trail, 2)}`;
      items.push(["trail", `centroid trail (${what})`]);
    }
    const mv = model.get("mean_velocity") || [0, 0];
    if (D.ok && Math.hypot(mv[0], mv[1]) > 0) items.push(["mean", "mean velocity"]);
    if (D.ok && D.hasVs) items.push(["vstar", "active velocity V*"]);
    if (D.ok && D.hasX0) items.push(["inertial", "inertial circle |X\u2080| \u2264 r, \u00d7 = X \u2212 X\u2080"]);
    const tA = D.ok ? arrowTime() : 0;
    const foot = tA > 0 ? `arrows: length = velocity \u00d7 ${fmtSig(tA, 2)}${timeUnit()}` : "";
    const fs = 12 * FS;
    const lh = fs * 1.55;
    const icon = 30 * FS;
    ctx.font = `${fs}px ${FONT}`;
    let tw = 0;
    for (const [, label] of items) tw = Math.max(tw, ctx.measureText(label).width);
    ctx.font = `${fs * 0.9}px ${FONT}`;
    const fw = foot ? ctx.measureText(foot).width : 0;
    const w = Math.max(icon + 8 + tw, fw) + 18;
    const h = items.length * lh + (foot ? lh * 0.95 : 0) + 10;
    return { items, foot, fs, lh, icon, x0: 10, y0: 10, w, h };
  }

  function drawLegend(lay, LW, FS) {
    const { items, foot, fs, lh, icon, x0, y0, w, h } = lay;
    roundRect(x0, y0, w, h, 7, THEME.panel, THEME.panelStroke);
    let y = y0 + 5 + lh / 2;
    for (const [kind, label] of items) {
      const ix = x0 + 9;
      const icx = ix + icon / 2;
      ctx.save();
      switch (kind) {
        case "body":
          ctx.beginPath();
          ctx.ellipse(icx, y, icon / 2 - 1, fs * 0.42, 0, 0, 2 * Math.PI);
          ctx.fillStyle = THEME.bodyFill;
          ctx.fill();
          ctx.strokeStyle = THEME.bodyStroke;
          ctx.lineWidth = 2 * LW;
          ctx.stroke();
          break;
        case "actuator":
          ctx.beginPath();
          ctx.arc(icx, y, fs * 0.45, 0, 2 * Math.PI);
          ctx.fillStyle = THEME.actuator;
          ctx.fill();
          ctx.strokeStyle = THEME.actuatorStroke;
          ctx.lineWidth = 1.2 * LW;
          ctx.stroke();
          ctx.strokeStyle = THEME.text;
          ctx.lineWidth = 1.6 * LW;
          ctx.beginPath();
          ctx.moveTo(icx, y);
          ctx.lineTo(icx + fs * 0.32, y - fs * 0.32);
          ctx.stroke();
          break;
        case "rail":
          ctx.strokeStyle = THEME.rail;
          ctx.lineWidth = 1.4 * LW;
          ctx.beginPath();
          ctx.moveTo(ix + 2, y);
          ctx.lineTo(ix + icon - 2, y);
          ctx.moveTo(ix + 2, y - 4);
          ctx.lineTo(ix + 2, y + 4);
          ctx.moveTo(ix + icon - 2, y - 4);
          ctx.lineTo(ix + icon - 2, y + 4);
          ctx.stroke();
          break;
        case "orbit":
          ctx.strokeStyle = THEME.orbit;
          ctx.lineWidth = 1.4 * LW;
          ctx.setLineDash([3 * LW, 3 * LW]);
          ctx.beginPath();
          ctx.arc(icx, y, fs * 0.5, 0, 2 * Math.PI);
          ctx.stroke();
          break;
        case "trail":
          ctx.strokeStyle = THEME.trail;
          ctx.lineWidth = 2.5 * LW;
          ctx.beginPath();
          ctx.moveTo(ix + 2, y + 3);
          ctx.quadraticCurveTo(icx, y - 6, ix + icon - 2, y + 1);
          ctx.stroke();
          break;
        case "mean":
          arrow(ix + 1, y, ix + icon, y, THEME.mean, 3 * LW, null);
          break;
        case "vstar":
          arrow(ix + 1, y, ix + icon, y, THEME.vstar, 2.5 * LW, [5 * LW, 3 * LW]);
          break;
        case "inertial":
          ctx.strokeStyle = THEME.inertial;
          ctx.lineWidth = 1.5 * LW;
          ctx.setLineDash([4 * LW, 3 * LW]);
          ctx.beginPath();
          ctx.arc(icx, y, fs * 0.5, 0, 2 * Math.PI);
          ctx.stroke();
          ctx.setLineDash([]);
          ctx.beginPath();
          ctx.moveTo(icx - 3, y - 3);
          ctx.lineTo(icx + 3, y + 3);
          ctx.moveTo(icx - 3, y + 3);
          ctx.lineTo(icx + 3, y - 3);
          ctx.stroke();
          break;
        default:
          break;
      }
      ctx.restore();
      ctx.fillStyle = THEME.text;
      ctx.font = `${fs}px ${FONT}`;
      ctx.textAlign = "left";
      ctx.textBaseline = "middle";
      ctx.fillText(label, ix + icon + 8, y);
      y += lh;
    }
    if (foot) {
      ctx.fillStyle = THEME.muted;
      ctx.font = `${fs * 0.9}px ${FONT}`;
      ctx.fillText(foot, x0 + 9, y - lh * 0.1);
    }
  }

  function drawPhaseDial(W, st, LW, FS) {
    const P = model.get("period");
    if (!(P > 0)) return;
    const frac = (((st.s / P) % 1) + 1) % 1;
    const r = 17 * FS;
    const cx = W - 16 - r;
    const cy = 14 + r;
    const lab = `period ${Math.floor(st.s / P + 1e-9) + 1}`;
    ctx.font = `${12 * FS}px ${FONT}`;
    const tw = ctx.measureText(lab).width;
    roundRect(cx - r - tw - 20, cy - r - 6, 2 * r + tw + 28, 2 * r + 12, 7, THEME.panel, THEME.panelStroke);
    ctx.beginPath();
    ctx.arc(cx, cy, r, 0, 2 * Math.PI);
    ctx.fillStyle = "#FFFFFF";
    ctx.fill();
    ctx.strokeStyle = THEME.muted;
    ctx.lineWidth = 1.2 * LW;
    ctx.stroke();
    if (frac > 0) {
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.arc(cx, cy, r - 2, -Math.PI / 2, -Math.PI / 2 + frac * 2 * Math.PI);
      ctx.closePath();
      ctx.fillStyle = "rgba(0, 114, 178, 0.25)";
      ctx.fill();
    }
    const ang = -Math.PI / 2 + frac * 2 * Math.PI;
    ctx.strokeStyle = THEME.text;
    ctx.lineWidth = 2 * LW;
    ctx.beginPath();
    ctx.moveTo(cx, cy);
    ctx.lineTo(cx + Math.cos(ang) * (r - 3), cy + Math.sin(ang) * (r - 3));
    ctx.stroke();
    ctx.fillStyle = THEME.text;
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    ctx.fillText(lab, cx - r - 8, cy);
  }

  // test/debug hook: lab-frame state at simulated time s (null without data)
  root.saucerStateAt = (sim) => (D.ok ? { ...stateAt(D, sim), L: D.L, m: D.m } : null);

  // ---- start --------------------------------------------------------------------------
  root.classList.toggle("saucer-projector", !!model.get("projector"));
  setSpeed(model.get("speed") || 1);
  setFollow(follow);
  resize();
  if (model.get("playing")) setPlaying(true);
  requestDraw();

  return () => {
    destroyed = true;
    if (rafId) cancelAnimationFrame(rafId);
    rafId = 0;
    if (ro) ro.disconnect();
    for (const [ev, cb] of listeners) model.off(ev, cb);
  };
}

export default { render };
