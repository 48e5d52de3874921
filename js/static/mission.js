// Mission mode of the static edition: the Voila app's panel (saucer_edu.mission.MissionMode)
// built in the page, with js/engine/missions.js behind it instead of the kernel. The course and
// the sailed routes are drawn by the very module the Voila app uses (js/mission/widget.js), on
// a LocalModel holding the traits the kernel's MissionView holds (course, path, plan, status).
// The same classes (saucer-mission, saucer-mission-score, ...), texts, link form and messages.

import * as M from "../engine/missions.js";
import { formatF, formatG, parseFloatPy, reprStr } from "../engine/pyformat.js";
import missionWidget from "../mission/widget.js";
import { escapeHtml, h } from "./dom.js";
import { LocalModel } from "./model.js";

/** Most samples of a path sent to the drawing (saucer_edu.widgets.mission.MAX_SENT). */
export const MAX_SENT = 4000;

function valueError(message) {
  const e = new Error(message);
  e.name = "ValueError";
  return e;
}

/** What the course drawing needs of a level (saucer_edu.mission.course_json). */
export function courseJson(lvl) {
  const robot = M.missionRobot();
  const c = lvl.course;
  const [a, b] = robot.semi_axes;
  return {
    title: `Level ${lvl.number}: ${lvl.title}`,
    buoys: c.buoys.map((q) => ({ x: q.x, y: q.y, radius: q.radius })),
    gates: c.gates.map((g) => ({ x: g.x, y: g.y, direction: g.direction, posts: M.gatePosts(g) })),
    dock: c.dock ? { x: c.dock.x, y: c.dock.y, heading: c.dock.heading, radius: c.dock.radius } : null,
    hull: [a, b],
    actuator_radius: M.actuatorRadius(robot),
    post_radius: M.POST_RADIUS,
  };
}

/** A sailed route's rows t, X, Y, phi, xi, eta (saucer_edu.widgets.mission.pack_path):
 * [Float64Array row-major, samples], thinned to MAX_SENT samples (the last one kept). */
export function packPath(v) {
  const tr = v.trajectory;
  const n = tr.t.length;
  const step = Math.max(1, Math.ceil(n / MAX_SENT));
  const idx = [];
  for (let i = 0; i < n; i += step) idx.push(i);
  if (idx[idx.length - 1] !== n - 1) idx.push(n - 1);
  const m = idx.length;
  const out = new Float64Array(6 * m);
  const c = v.controls;
  idx.forEach((i, j) => {
    const tau = M.OMEGA * tr.t[i];
    out[j] = tr.t[i];
    out[m + j] = tr.X[i];
    out[2 * m + j] = tr.Y[i];
    out[3 * m + j] = tr.phi[i];
    out[4 * m + j] = c.xi(tau);
    out[5 * m + j] = c.eta(tau);
  });
  return [out, m];
}

function number(name, text) {
  const x = parseFloatPy(String(text));
  if (x === null) throw valueError(`${name} must be a number, got ${reprStr(String(text))}`);
  if (!Number.isFinite(x)) throw valueError(`${name} must be finite, got ${reprStr(String(text))}`);
  return x;
}

function whole(name, text) {
  const x = number(name, text);
  if (!Number.isInteger(x)) throw valueError(`${name} must be a whole number, got ${reprStr(String(text))}`);
  return x;
}

const plainName = (text) => text.replaceAll("zeta_hat", "ζ̂").replaceAll("phi_hat", "φ̂");

/** A leg in words (mission._leg_text). */
export function legText(leg) {
  const parts = [];
  if (leg.turn)
    parts.push(`turn ${leg.turn >= 0 ? "+" : "-"}${formatF(Math.abs(leg.turn), 1)}°`.replaceAll("-", "−"));
  if (leg.periods) {
    parts.push(
      `${leg.periods} period${leg.periods !== 1 ? "s" : ""} at ζ̂ = ${formatG(leg.zeta_hat, 3)} m (φ̂ = ${formatG(leg.phi_hat, 3)} rad, k = ${leg.k})`.replaceAll(
        "-",
        "−",
      ),
    );
  }
  return parts.join(", then ");
}

/** The verdict in words (mission._verdict_words). */
export function verdictWords(v) {
  return `${v.passed ? "Passed" : "Not yet"}. ${v.checks.map((c) => c.text).join(" ")} Time ${formatF(v.score.time, 0)} s, energy ${formatF(v.score.energy / 1e3, 0)} kJ/m.`;
}

/** mission._show_link's query: urlencode({"mission": text}, safe="/,"). */
export function missionQuery(text) {
  const enc = encodeURIComponent(text).replace(/%2F/g, "/").replace(/%2C/g, ",").replaceAll("%20", "+");
  return `mission=${enc.replace(/[!'()*]/g, (c) => `%${c.charCodeAt(0).toString(16).toUpperCase()}`)}`;
}

function textBox(cls, label, value, name) {
  const id = `saucer-m-${cls}`;
  const input = h("input", { type: "text", id, value, "aria-label": name });
  input.value = value;
  const box = h(
    "div",
    { class: `widget-inline-hbox widget-text ${cls}` },
    h("label", { class: "widget-label", for: id, text: label }),
    input,
  );
  return { box, input };
}

function button(text, cls, tip) {
  return h("button", { type: "button", class: `widget-button ${cls}`, title: tip, text });
}

/**
 * The mission panel. `currentState()` gives the app's state (its smooth start may be a leg's
 * gait). Returns {el, applyLink(text), openLevel(n), get level, get voyage, get planned}.
 */
export function missionMode(currentState = null) {
  let lvl = null;
  let legs = [];
  let voyage = null;
  let planned = null;
  let buoyAt = null;
  let built = false;

  const toggle = h("button", {
    type: "button",
    class: "widget-toggle-button saucer-mission",
    "aria-pressed": "false",
    title: "games: reach buoys, pass gates, dock, with routes you build",
    text: "Mission mode",
  });
  const screen = h("div", { class: "saucer-mission-screen" });
  const panel = h("div", { class: "saucer-mission-panel" }, toggle, screen);

  // ---- level select
  const levelButtons = [];
  const selectScreen = h("div", { class: "saucer-mission-select" });
  // ---- level screen
  const goal = h("div", { class: "saucer-mission-goal" });
  const viewHost = h("div", { class: "saucer-mission-view-widget" });
  const model = new LocalModel({
    course: {},
    path: new Float64Array(0),
    path_samples: 0,
    plan: new Float64Array(0),
    plan_samples: 0,
    period: (2 * Math.PI) / M.OMEGA,
    seconds_per_period: 0.6,
    status: "",
  });
  const gaitSelect = h("select", { id: "saucer-m-gait", class: "widget-dropdown" });
  const gaitBox = h(
    "div",
    { class: "widget-inline-hbox widget-dropdown saucer-mission-gait" },
    h("label", { class: "widget-label", for: "saucer-m-gait", text: "gait" }),
    gaitSelect,
  );
  M.GAITS.forEach(([label], i) => {
    gaitSelect.append(h("option", { value: String(i), text: label }));
  });
  if (currentState) {
    gaitSelect.append(
      h("option", { value: String(M.GAITS.length), text: "the app's current gait (a smooth start)" }),
    );
  }
  const zeta = textBox("saucer-mission-zeta", "ζ̂ [m]", "0.5", "amplitude ζ̂");
  const periods = textBox("saucer-mission-periods", "periods", "5", "periods");
  const turn = textBox("saucer-mission-turn", "turn [°]", "0", "turn");
  const addButton = button(
    "Add leg",
    "saucer-mission-add",
    "add a leg: first the turn at rest, then the periods",
  );
  const legsHtml = h("div", { class: "saucer-mission-legs" });
  const removeChoice = h("select", { id: "saucer-m-remove", "aria-label": "leg to remove" });
  const removeBox = h(
    "div",
    { class: "widget-inline-hbox widget-dropdown saucer-mission-remove-choice" },
    h("label", { class: "widget-label", for: "saucer-m-remove", text: "leg" }),
    removeChoice,
  );
  const removeButton = button("Remove leg", "saucer-mission-remove", "remove the chosen leg");
  const clearButton = button("Clear route", "saucer-mission-clear", "remove every leg");
  const sailButton = button("Sail", "saucer-mission-sail", "sail the route on this course and score it");
  const planButton = button(
    "Plan it for me",
    "saucer-mission-plan",
    "the route planner's route for this course, to compare",
  );
  const backButton = button("Levels", "saucer-mission-levels", "back to the level select");
  const score = h("div", { class: "saucer-mission-score" });
  const message = h("div", { class: "saucer-mission-message" });
  const link = h("div", { class: "saucer-mission-link" });
  const row = (...kids) => h("div", { class: "saucer-mission-row" }, ...kids);
  const builder = h(
    "div",
    { class: "saucer-mission-builder" },
    h("div", {
      html: "<b>Your route</b> — a leg turns the body at rest (one period; a positive turn is anticlockwise), then runs whole periods of a smooth start of amplitude ζ̂ (negative: backwards).",
    }),
    row(gaitBox),
    row(zeta.box, periods.box, turn.box, addButton),
    legsHtml,
    row(removeBox, removeButton, clearButton),
    row(sailButton, planButton, backButton),
  );
  const levelScreen = h(
    "div",
    { class: "saucer-mission-level" },
    goal,
    viewHost,
    message,
    score,
    builder,
    link,
  );

  function build() {
    if (built) return;
    built = true;
    const levels = M.levels();
    const items = levels
      .map((l) => `<li><b>${l.number}. ${escapeHtml(l.title)}</b>: ${escapeHtml(l.goal)}</li>`)
      .join("");
    const robot = M.missionRobot();
    const [a, b] = robot.semi_axes;
    const buttons = h("div", { class: "saucer-mission-row" });
    for (const l of levels) {
      const btn = button(`${l.number}. ${l.title}`, `saucer-mission-level-${l.number}`, l.goal);
      btn.addEventListener("click", () => openLevel(l.number));
      levelButtons.push(btn);
      buttons.append(btn);
    }
    selectScreen.append(
      h("div", {
        html:
          `<h2 class='saucer-mission-heading'>Choose a level</h2><ol class='saucer-mission-goals'>${items}</ol>` +
          `<p>Every level sails the same robot: an ellipse of semi-axes ${formatG(a)} m and ${formatG(b)} m, neutrally buoyant in water, its rail along the long axis, at ω = ${formatG(M.OMEGA)} rad/s (one period ${formatF((2 * Math.PI) / M.OMEGA, 2)} s).</p>`,
      }),
      buttons,
    );
    missionWidget.render({ model, el: viewHost });
    showLegs();
  }

  function setOpen(open) {
    toggle.setAttribute("aria-pressed", open ? "true" : "false");
    toggle.classList.toggle("mod-active", open);
  }

  function showScreen(...kids) {
    screen.replaceChildren(...kids);
  }

  toggle.addEventListener("click", () => {
    build();
    const open = toggle.getAttribute("aria-pressed") !== "true";
    setOpen(open);
    if (open) showScreen(lvl ? levelScreen : selectScreen);
    else showScreen();
  });

  function showLevels() {
    build();
    setOpen(true);
    showScreen(selectScreen);
  }

  function openLevel(number, withLegs = []) {
    build();
    let l;
    try {
      l = M.level(number);
    } catch (e) {
      error(e.message);
      return;
    }
    open(l, withLegs, null);
  }

  function open(l, withLegs, buoy) {
    build();
    lvl = l;
    buoyAt = buoy;
    legs = [...withLegs];
    voyage = null;
    planned = null;
    goal.innerHTML = `<h2 class='saucer-mission-heading'>Level ${l.number}: ${escapeHtml(l.title)}</h2><p><b>Goal:</b> ${escapeHtml(l.goal)}</p><p><b>Task:</b> ${escapeHtml(l.task)}</p>`;
    message.innerHTML = "";
    score.innerHTML = "<p>Build a route, then press <b>Sail</b>.</p>";
    model.update({
      course: courseJson(l),
      path: new Float64Array(0),
      path_samples: 0,
      plan: new Float64Array(0),
      plan_samples: 0,
      status: `Level ${l.number}: ${l.title}. ${l.task}`,
    });
    showLegs();
    setOpen(true);
    showScreen(levelScreen);
  }

  function showLegs() {
    removeChoice.replaceChildren();
    if (!legs.length) {
      legsHtml.innerHTML = "<p class='saucer-mission-empty'>No legs yet.</p>";
      removeChoice.append(h("option", { value: "-1", text: "no legs" }));
    } else {
      legsHtml.innerHTML = `<ol>${legs.map((l) => `<li>${escapeHtml(legText(l))}</li>`).join("")}</ol>`;
      legs.forEach((_, i) => {
        removeChoice.append(h("option", { value: String(i), text: `leg ${i + 1}` }));
      });
    }
    removeChoice.value = removeChoice.options[removeChoice.options.length - 1].value;
    showLink();
  }

  function showLink() {
    if (!lvl) {
      link.innerHTML = "";
      return;
    }
    let text;
    try {
      text = M.toLink(lvl.number, legs, buoyAt);
    } catch (e) {
      if (e.name !== "ValueError") throw e;
      text = String(lvl.number);
    }
    const q = escapeHtml(missionQuery(text));
    link.innerHTML = `<a class="saucer-mission-share" href="?${q}" target="_blank" rel="noopener">Link to this challenge</a> <code style="word-break:break-all">?${q}</code>`;
  }

  function gaitParams() {
    const i = Number(gaitSelect.value);
    if (i >= 0 && i < M.GAITS.length) return [M.GAITS[i][1], M.GAITS[i][2]];
    const s = currentState ? currentState() : null;
    const gait = s ? s.gait : null;
    if (gait !== "smooth") {
      throw valueError(
        `the app's gait is ${gait === null ? "None" : reprStr(gait)}: only a smooth start joins legs at rest (a zigzag or tumbling would have to jump into motion); switch the app to smooth start or choose a gait of the list`,
      );
    }
    return [s.values.phi_hat, s.k];
  }

  function addLegFromFields() {
    build();
    let leg;
    try {
      const t = number("turn", turn.input.value);
      const n = whole("periods", periods.input.value);
      const z = number("zeta_hat", zeta.input.value);
      const [ph, k] = gaitParams();
      leg = M.missionLeg({ turn: t, periods: n, zeta_hat: z, phi_hat: ph, k });
      M.checkLegs([...legs, leg]);
    } catch (e) {
      if (e.name !== "ValueError") throw e;
      error(`Leg not added: ${plainName(e.message)}`);
      return;
    }
    legs.push(leg);
    message.innerHTML = "";
    showLegs();
  }

  function removeLeg(index) {
    if (!(index >= 0 && index < legs.length)) {
      error("There is no leg to remove.");
      return;
    }
    legs.splice(index, 1);
    message.innerHTML = "";
    showLegs();
  }

  function sail() {
    if (!lvl) {
      error("Choose a level first.");
      return;
    }
    if (!legs.length) {
      error("The route has no legs: add one, then sail.");
      return;
    }
    let v;
    try {
      v = M.sail(lvl, legs);
    } catch (e) {
      error(
        e.name === "ValueError"
          ? `Cannot sail this route: ${e.message}`
          : `Cannot sail this route (${e.name}).`,
      );
      return;
    }
    voyage = v;
    message.innerHTML = "";
    const [data, n] = packPath(v);
    model.update({ path: data, path_samples: n, status: verdictWords(v) });
    showScore();
  }

  function plan() {
    if (!lvl) {
      error("Choose a level first.");
      return;
    }
    let v;
    try {
      v = M.sailPlanned(lvl);
    } catch (e) {
      if (e.name !== "ValueError") throw e;
      error(`The planner cannot plan this course: ${e.message}`);
      return;
    }
    planned = v;
    const [data, n] = packPath(v);
    model.update({ plan: data, plan_samples: n, status: `The planner's route: ${verdictWords(v)}` });
    showScore();
  }

  function showScore() {
    const rows = [];
    for (const [who, v] of [
      ["Your route", voyage],
      ["Planner's route", planned],
    ]) {
      if (!v) continue;
      const checks = v.checks.map((c) => `<li>${c.passed ? "✓" : "✗"} ${escapeHtml(c.text)}</li>`).join("");
      const its =
        who === "Planner's route" ? `<p>Its legs: ${escapeHtml(v.legs.map(legText).join("; "))}</p>` : "";
      rows.push(
        `<div class='saucer-mission-result' data-passed='${v.passed}'><p><b>${who}: ${v.passed ? "passed" : "not yet"}.</b> Time <span class='saucer-mission-time'>${formatF(v.score.time, 1)}</span> s, energy <span class='saucer-mission-energy'>${formatF(v.score.energy / 1e3, 1)}</span> kJ/m (the kinetic energy the actuator supplies and takes back; nothing is lost in the ideal fluid).</p><ul>${checks}</ul>${its}</div>`,
      );
    }
    if (lvl?.lesson && voyage?.passed) {
      // the lesson answers the task's question: said once the student's own route passed
      rows.push(
        `<p class='saucer-mission-lesson'><b>What this level shows:</b> ${escapeHtml(lvl.lesson)}</p>`,
      );
    }
    score.innerHTML = rows.join("");
  }

  function error(text) {
    build();
    message.innerHTML = `<p role='alert'>⚠ ${escapeHtml(text)}</p>`;
  }

  function applyLink(text) {
    build();
    let r;
    try {
      r = M.parseLink(text);
    } catch (e) {
      if (e.name !== "ValueError") throw e;
      setOpen(true);
      if (!lvl) showScreen(selectScreen, message);
      error(`Mission link not applied: ${e.message}`);
      return;
    }
    open(r.level, r.legs, r.buoy);
    if (r.legs.length) sail();
  }

  addButton.addEventListener("click", addLegFromFields);
  removeButton.addEventListener("click", () => removeLeg(Number(removeChoice.value)));
  clearButton.addEventListener("click", () => {
    legs = [];
    showLegs();
  });
  sailButton.addEventListener("click", sail);
  planButton.addEventListener("click", plan);
  backButton.addEventListener("click", showLevels);

  return {
    el: panel,
    applyLink,
    openLevel,
    model,
    get level() {
      return lvl;
    },
    get legs() {
      return [...legs];
    },
    get voyage() {
      return voyage;
    },
    get planned() {
      return planned;
    },
  };
}
