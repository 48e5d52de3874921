// The static edition's page: the app's main screen with js/engine behind the model interface
// the kernel serves in the Voila app. The view, the shape-space panel, the charts and the
// sliders are the very modules of the Voila app (js/view, js/shape, js/charts, js/slider);
// this module only lays out the page and wires the controls to the engine, as
// saucer_edu.dashboards.app does in Python.

import robotSvg from "../../src/saucer_edu/static/robot.svg";
import chartsWidget from "../charts/widget.js";
import * as E from "../engine/index.js";
import { splitQuery } from "../engine/missions.js";
import sliderWidget from "../slider/widget.js";
import viewWidget from "../view/widget.js";
import { escapeHtml, h } from "./dom.js";
import { missionMode, missionQuery } from "./mission.js";
import { LocalModel, makeHost } from "./model.js";

/** The robot's drawing in words (the Voila app's "What the picture shows"). */
const DRAWING_WORDS =
  "Drawing of the robot. The lab axes x, y are fixed; the body axes ξ, η turn with the elliptic body, at angle φ to the lab axes. The rail is a straight line through the body's centre at angle ψ to the ξ axis; the actuator disc sits on it at distance ζ from the centre and spins at σ relative to the body. The fluid adds masses μ₁ along ξ and μ₂ along η, and moment of inertia Jᶠ.";

const GAIT_OPTIONS = [
  ["zigzag", "zigzag"],
  ["tumbling", "tumbling"],
  ["smooth start", "smooth"],
];
const ROBOT_OPTIONS = [
  ["λ₁, λ₂", "lambdas"],
  ["ellipse (SI)", "ellipse"],
  ["masses", "physical"],
];
const UNIT_OPTIONS = [
  ["dimensionless", "dimensionless"],
  ["SI", "SI"],
];

/** A readout label that wraps between its words but never inside its formula (app._label_html). */
export function labelHtml(label) {
  const words = label.split(" ");
  const plain = (w) => /^[\x20-\x7e]*$/.test(w) && /^[A-Za-z]+$/.test(w.replaceAll("-", ""));
  let i = words.findIndex((w) => !plain(w));
  if (i < 0) i = words.length;
  const head = escapeHtml(words.slice(0, i).join(" "));
  if (i === words.length) return head;
  const formula = escapeHtml(words.slice(i).join("\u00a0"));
  return `${head} <span class='saucer-formula'>${formula}</span>`.trimStart();
}

function toggles(cls, label, options, onPick) {
  const group = h("div", { class: `widget-toggle-buttons ${cls}`, role: "group", "aria-label": label });
  const buttons = options.map(([text, value]) => {
    const b = h("button", {
      type: "button",
      class: "widget-toggle-button",
      "data-value": value,
      "aria-pressed": "false",
      text,
    });
    b.addEventListener("click", () => onPick(value));
    group.append(b);
    return b;
  });
  return {
    el: group,
    show(value) {
      for (const b of buttons) {
        const on = b.dataset.value === value;
        b.setAttribute("aria-pressed", on ? "true" : "false");
        b.classList.toggle("mod-active", on);
      }
    },
  };
}

function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = h("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

/** The CSV export of the Voila app (four periods, 2001 samples, %.10g). */
export function csvText(summary, query) {
  const s = summary;
  const tr = E.exactTrajectory(s.robot, s.gait, s.state.values.omega, 4, 2001);
  const cols = ["t", "tau", "X", "Y", "phi", "xi", "eta", "sigma", "spin", "X0", "Y0", "U_star", "V_star"];
  const lines = [`# saucer_edu trajectory; state: ${query}`, cols.join(",")];
  for (let i = 0; i < tr.t.length; i++) lines.push(cols.map((c) => E.formatG(tr[c][i], 10)).join(","));
  return `${lines.join("\n")}\n`;
}

/** Build the page into `root` and start it from the link `search` (location.search). */
export function start(root, search = "") {
  let state = E.defaultState();
  let summary = null;
  let showPlots = false;
  const sliders = {};

  // ---- the view and the charts: the Voila app's widgets, on local models ------------------
  const viewModel = new LocalModel({
    frames: new Float64Array(0),
    fields: [],
    n_samples: 0,
    semi_axes: [1.0, 0.6],
    actuator_radius: 0.1,
    rail_angle: 0.0,
    mean_velocity: [0, 0],
    inertial_radius: 0,
    period: 2 * Math.PI,
    playing: false,
    speed: 1.0,
    trail_time: 2 * Math.PI,
    seconds_per_period: 4.0,
    follow: true,
    projector: false,
    units: "",
    message: "",
    announce: "",
    strip: [],
    height: 440,
    shape_frames: new Float64Array(0),
    shape_info: {},
    flow_hull: {}, // the fluid layer's hull (issue 21): set with each state, as the kernel does
  });
  // the charts own their data (ChartsView: traits data and spec, one message a change)
  const chartsModel = new LocalModel({ data: new Float64Array(0), spec: [], projector: false });
  const host = makeHost({ view: viewModel, charts: chartsModel });

  // ---- controls -----------------------------------------------------------------------------
  const message = h("div", { class: "saucer-message", role: "status", "aria-live": "polite" });
  const error = (text) => {
    message.textContent = `⚠ ${text}`;
  };

  function sliderFor(name) {
    if (sliders[name]) return sliders[name];
    const p = E.PARAMS[name];
    const [slo, shi] = p.slider || p.bounds;
    const spoken = p.label.split(" [")[0];
    const value = state.values[name];
    const model = new LocalModel(
      {
        value: Math.min(Math.max(value, slo), shi),
        min: slo,
        max: shi,
        step: p.step,
        label: spoken,
        unit: p.unit,
        decimals: 3,
        tooltip: "",
        box_label: `${spoken}, typed value`,
        box_class: `saucer-${name}-text`,
        text: E.formatG(value, 6),
        immediate: true,
      },
      (changed, m) => moved(name, changed, m),
    );
    const slot = h("div", { class: `saucer-${name} widget-slider-host` });
    const row = h(
      "div",
      { class: "saucer-param" },
      h("span", { class: "widget-label", text: p.label }),
      slot,
    );
    sliderWidget.render({ model, el: slot });
    sliders[name] = { model, row };
    return sliders[name];
  }

  function showValue(name, value) {
    const { model } = sliderFor(name);
    const lo = model.get("min");
    const hi = model.get("max");
    model.update({ value: Math.min(Math.max(value, lo), hi), text: E.formatG(value, 6) });
  }

  /** A move of a slider or a typed text (ParamControl in the Voila app). */
  function moved(name, changed, m) {
    const typed = !changed.includes("value");
    const raw = typed ? m.get("text") : m.get("value");
    let next;
    try {
      next = E.replace(state, { [name]: raw });
    } catch (e) {
      error(e.message);
      showValue(name, state.values[name]);
      return;
    }
    const keep = state.preset && E.sameState(next, E.presetState(state.preset)) ? state.preset : "";
    state = { ...next, preset: keep };
    if (typed || m.get("text") !== E.formatG(state.values[name], 6)) showValue(name, state.values[name]);
    update();
  }

  const robotToggle = toggles("saucer-robot", "robot", ROBOT_OPTIONS, (v) => choose({ robot: v }));
  const gaitToggle = toggles("saucer-gait", "gait", GAIT_OPTIONS, (v) => choose({ gait: v }));
  const unitsToggle = toggles("saucer-units", "units", UNIT_OPTIONS, (v) => choose({ units: v }));
  const kSelect = h("select", { "aria-label": "k" });
  for (const k of E.K_CHOICES) kSelect.append(h("option", { value: String(k), text: String(k) }));
  kSelect.addEventListener("change", () => choose({ k: kSelect.value }));
  const kBox = h(
    "div",
    { class: "widget-dropdown saucer-k" },
    h("label", { class: "widget-label", text: "k" }),
    kSelect,
  );
  const projectorBox = h("input", { type: "checkbox", id: "saucer-projector-box" });
  projectorBox.addEventListener("change", () => choose({ projector: projectorBox.checked }));
  const projectorToggle = h(
    "div",
    { class: "widget-checkbox saucer-projector-toggle" },
    projectorBox,
    h("label", { for: "saucer-projector-box", text: "projector mode" }),
  );

  function choose(changes) {
    apply(() => {
      const next = E.replace(state, changes);
      const keep = state.preset && E.sameState(next, E.presetState(state.preset)) ? state.preset : "";
      return { ...next, preset: keep };
    });
  }

  const robotBox = h("div", { class: "saucer-robot-params" });
  const gaitBox = h("div", { class: "saucer-gait-params" });
  const fourierTitle = h("div", {
    class: "saucer-fourier-title",
    text: "Fourier coefficients of ζ_τ = Σ aₙ cos nτ + bₙ sin nτ",
  });
  const tabButtons = [];
  const tabPages = [];
  const tabBar = h("div", { class: "lm-TabBar", role: "tablist", "aria-label": "Fourier coefficients" });
  const fourier = h("div", { class: "saucer-fourier" }, tabBar);
  ["aₙ  (cos nτ)", "bₙ  (sin nτ)"].forEach((title, i) => {
    const b = h("button", {
      type: "button",
      role: "tab",
      class: "lm-TabBar-tab",
      id: `saucer-tab-${i}`,
      "aria-controls": `saucer-tabpage-${i}`,
      text: title,
    });
    const page = h("div", {
      role: "tabpanel",
      id: `saucer-tabpage-${i}`,
      "aria-labelledby": `saucer-tab-${i}`,
    });
    b.addEventListener("click", () => selectTab(i));
    b.addEventListener("keydown", (ev) => {
      if (ev.key === "ArrowRight" || ev.key === "ArrowLeft") {
        selectTab(1 - i);
        tabButtons[1 - i].focus();
        ev.preventDefault();
      }
    });
    tabButtons.push(b);
    tabPages.push(page);
    tabBar.append(b);
    fourier.append(page);
  });
  function selectTab(i) {
    tabButtons.forEach((b, j) => {
      b.setAttribute("aria-selected", j === i ? "true" : "false");
      b.tabIndex = j === i ? 0 : -1;
      b.classList.toggle("lm-mod-current", j === i);
      tabPages[j].hidden = j !== i;
    });
    const c = "ab"[i];
    if (!tabPages[i].children.length) {
      for (const n of E.paramsIn("fourier")) if (n[0] === c) tabPages[i].append(sliderFor(n).row);
    }
  }
  const best = h("button", {
    type: "button",
    class: "widget-button saucer-most-efficient",
    title:
      "set the Fourier coefficients to the zigzag that swims fastest for the same effort Σ(aₙ² + bₙ²) = 1 at this ψ and φ̂",
    text: "most efficient gait",
  });
  best.addEventListener("click", () => apply(() => E.mostEfficientState(state), "Most efficient gait: "));

  function relayout() {
    robotBox.replaceChildren(...E.paramsIn(`robot:${state.robot}`).map((n) => sliderFor(n).row));
    const kids = E.paramsIn(`gait:${state.gait}`).map((n) => sliderFor(n).row);
    if (state.gait === "zigzag") kids.push(fourierTitle, fourier, best);
    else if (state.gait === "smooth") kids.push(kBox);
    gaitBox.replaceChildren(...kids);
  }

  // ---- presets, caption, drawing -----------------------------------------------------------
  const presets = E.presets();
  const caption = h("div", { class: "saucer-caption" });
  const presetRow = h("div", { class: "saucer-presets" });
  for (const name of Object.keys(presets)) {
    const b = h("button", {
      type: "button",
      class: `widget-button saucer-preset-${name}`,
      title: presets[name].title,
      text: E.PRESET_LABELS[name] || name,
    });
    b.addEventListener("click", () => apply(() => E.presetState(name)));
    presetRow.append(b);
  }

  const drawing = h("div", { class: "saucer-drawing" });
  const drawingToggle = h("button", {
    type: "button",
    class: "widget-toggle-button saucer-drawing-toggle",
    "aria-pressed": "false",
    title: "the robot's drawing: frames, rail, ζ, φ, ψ, σ and the added masses",
    text: "What the picture shows",
  });
  drawingToggle.addEventListener("click", () => {
    const open = drawingToggle.getAttribute("aria-pressed") !== "true";
    drawingToggle.setAttribute("aria-pressed", open ? "true" : "false");
    drawing.innerHTML = open
      ? `<figure style="margin:0"><img src="data:image/svg+xml;base64,${robotSvg}" alt="${escapeHtml(DRAWING_WORDS)}" style="max-width:100%;height:auto;max-height:60vh"><figcaption>${escapeHtml(DRAWING_WORDS)}</figcaption></figure>`
      : "";
  });

  // ---- readouts and share link ----------------------------------------------------------------
  const readoutsBox = h("div", { class: "saucer-readouts" });
  const exportsBox = h("div", { class: "saucer-exports" });
  const csvButton = h("button", {
    type: "button",
    class: "widget-button saucer-export-csv",
    title: "trajectory as CSV",
    text: "CSV",
  });
  const pngButton = h("button", {
    type: "button",
    class: "widget-button saucer-export-png",
    title: "the picture on screen as PNG",
    text: "PNG",
  });
  csvButton.addEventListener("click", () => {
    if (!summary) return;
    download("saucer_trajectory.csv", new Blob([csvText(summary, E.toQuery(state))], { type: "text/csv" }));
    exportsBox.textContent = "saucer_trajectory.csv saved";
  });
  pngButton.addEventListener("click", () => {
    const canvas = viewHost.querySelector("canvas.saucer-canvas");
    if (!canvas) return;
    canvas.toBlob((blob) => {
      if (blob) download("saucer_view.png", blob);
      exportsBox.textContent = "saucer_view.png saved";
    });
  });

  function showReadouts(s, rows) {
    const cells = rows.map(
      ([key, label, text, unit]) =>
        `<tr><td>${labelHtml(label)}</td><td class='v'><span class="saucer-${escapeHtml(key)}">${escapeHtml(text)}</span>${escapeHtml(E.after(unit))}</td></tr>`,
    );
    const note = s.note ? `<p class="saucer-note">${escapeHtml(s.note)}</p>` : "";
    const q = escapeHtml(E.toQuery(state));
    readoutsBox.innerHTML =
      `<table>${cells.join("")}</table>${note}` +
      `<p class="saucer-share-title"><b>Share and export</b></p>` +
      `<div class="saucer-share"><a class="saucer-share-link" href="?${q}" target="_blank" rel="noopener">Link to this state</a><br>` +
      `<code class="saucer-share-query" style="font-size:0.8em;word-break:break-all">?${q}</code></div>`;
  }

  // ---- plots -------------------------------------------------------------------------------
  const plotsToggle = h("button", {
    type: "button",
    class: "widget-toggle-button saucer-plots-toggle",
    "aria-pressed": "false",
    title: "show or hide the plots (drawn in the browser)",
    text: "Plots: speed vs φ̂, energy split, σ(τ), energy budget",
  });
  const plotsHost = h("div", { class: "saucer-plots" });
  plotsHost.hidden = true;
  let chartsRendered = false;
  plotsToggle.addEventListener("click", () => {
    showPlots = !showPlots;
    plotsToggle.setAttribute("aria-pressed", showPlots ? "true" : "false");
    plotsToggle.classList.toggle("mod-active", showPlots);
    plotsHost.hidden = !showPlots;
    if (showPlots) {
      const plots = pushCharts(); // at once: the student asked for them
      if (plots) chartsModel.update(plots);
      if (!chartsRendered) {
        chartsRendered = true;
        chartsWidget.render({ model: chartsModel, el: plotsHost, host });
      }
    }
  });

  function pushCharts() {
    if (!summary || !showPlots) return null;
    try {
      const [data, spec] = E.packCharts(E.charts(summary));
      return { data, spec };
    } catch (e) {
      error(`The plots cannot be drawn for this state: ${String(e.message).replace(/\.$/, "")}.`);
      return null;
    }
  }

  // ---- state changes ---------------------------------------------------------------------------
  function load(s) {
    for (const name of Object.keys(sliders)) showValue(name, s.values[name]);
    robotToggle.show(s.robot);
    gaitToggle.show(s.gait);
    unitsToggle.show(s.units);
    kSelect.value = String(s.k);
    projectorBox.checked = s.projector;
    app.classList.toggle("saucer-projector", s.projector);
    relayout();
    for (const name of Object.keys(sliders)) showValue(name, s.values[name]);
    const p = presets[s.preset];
    caption.innerHTML = p ? `<b>${escapeHtml(p.title)}.</b> ${escapeHtml(p.description)}` : "";
  }

  function apply(make, prefix = "") {
    let s;
    try {
      s = make();
    } catch (e) {
      error(`${prefix}${e.message}`);
      return;
    }
    state = s;
    load(s);
    update();
  }

  function update() {
    let s;
    try {
      s = E.evaluate(state);
    } catch (e) {
      error(
        e.name === "ValueError" ? e.message : `Could not compute this state (${e.name}). Try other values.`,
      );
      return;
    }
    summary = s;
    message.textContent = "";
    const rows = E.readouts(s);
    const plots = pushCharts();
    // as the kernel sends them: the view's message, then the charts' right after
    viewModel.update({ ...E.viewTraits(s, rows), projector: state.projector });
    chartsModel.update({ projector: state.projector, ...(plots || {}) });
    showReadouts(s, rows);
    app.classList.toggle("saucer-projector", state.projector);
    const q = E.toQuery(state);
    app.dataset.query = q;
    // the address bar follows once the changes pause (a new URL costs milliseconds; the
    // share link above shows the state at once)
    if (!urlTimer) urlTimer = setTimeout(writeUrl, 200);
  }

  let urlTimer = 0;
  let missionLink = null; // the ?mission= value of the link the page was opened with
  function writeUrl() {
    urlTimer = 0;
    // a challenge the page was opened with stays in the address (as in the Voila app, whose
    // address does not change): a reload opens it again
    const q = `?${E.toQuery(state)}${missionLink ? `&${missionQuery(missionLink)}` : ""}`;
    try {
      if (window.location.search !== q) history.replaceState(null, "", q);
    } catch (_e) {
      /* a page may refuse a new URL: the share link still shows it */
    }
    app.dataset.url = q;
  }

  // ---- the page ---------------------------------------------------------------------------------
  const viewHost = h("div", { class: "saucer-view-widget" });
  const left = h(
    "div",
    { class: "saucer-box saucer-left" },
    h("div", { html: "<b>Robot</b>" }),
    robotToggle.el,
    robotBox,
    ...E.paramsIn("common").map((n) => sliderFor(n).row),
    h("div", { html: "<b>Gait</b>" }),
    gaitToggle.el,
    gaitBox,
  );
  const right = h(
    "div",
    { class: "saucer-box saucer-right" },
    h("div", { html: "<b>Readouts</b>" }),
    unitsToggle.el,
    projectorToggle,
    readoutsBox,
    h("div", { class: "saucer-export-row" }, csvButton, pngButton),
    exportsBox,
  );
  const centre = h("div", { class: "saucer-centre" }, viewHost, message);
  // mission mode (saucer_edu.mission): its toggle under the app, its screens once opened
  const mission = missionMode(() => state);
  const app = h(
    "main",
    { class: "saucer-app saucer-static" },
    h(
      "div",
      { class: "saucer-title-box" },
      h("h1", { class: "saucer-title", text: "Flying/swimming saucer — locomotion with zero momentum" }),
    ),
    h(
      "div",
      { class: "saucer-header" },
      presetRow,
      caption,
      h("div", { class: "saucer-drawing-box" }, drawingToggle, drawing),
    ),
    h("div", { class: "saucer-body" }, left, centre, right),
    mission.el,
    h("div", { class: "saucer-plots-box" }, plotsToggle, plotsHost),
    h("footer", {
      class: "saucer-static-note",
      html: "Everything on this page is computed in your browser (no server, works offline). The Python library <code>saucer_edu</code> is the reference; its notebooks and the Voila app add scripting, the GIF export and the drag extension.",
    }),
  );
  root.append(app);
  viewWidget.render({ model: viewModel, el: viewHost });
  selectTab(0);

  // start: the link's state, else the default ("Link not applied: " for a bad link)
  const [q, missionText] = splitQuery(search.startsWith("?") ? search.slice(1) : search);
  if (missionText !== null) mission.applyLink(missionText); // a challenge: opens mission mode
  missionLink = missionText;
  let linkError = "";
  if (q) {
    try {
      state = E.fromQuery(q, state);
    } catch (e) {
      linkError = `Link not applied: ${e.message}`;
    }
  }
  if (state.values.drag_xi !== 0 || state.values.drag_eta !== 0) {
    // this page has no drag controls: the rest of the link is shown, in the ideal fluid
    state = { ...state, values: { ...state.values, drag_xi: 0, drag_eta: 0 } };
    linkError =
      "The link's drag was left out: the drag extension (beyond the paper) is computed by the Python app only; this page shows the ideal fluid.";
  }
  load(state);
  update();
  if (linkError) error(linkError);
  return {
    get state() {
      return state;
    },
    get summary() {
      return summary;
    },
    viewModel,
    chartsModel,
    mission,
  };
}

if (typeof document !== "undefined" && document.getElementById("saucer-static")) {
  window.saucerStatic = start(document.getElementById("saucer-static"), window.location.search);
}
