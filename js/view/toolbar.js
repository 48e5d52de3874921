// Playback bar of the saucer view (DOM): Reset, Step back, Play/Pause, Step, speed menu,
// time scrubber and readout, Follow, Legend and PNG; and the keyboard map of the canvas.
// The bar only shows state and reports the student's actions; widget.js owns the state.

import { el } from "../shared/dom.js";
import { SPEEDS } from "./playback.js";

const ICONS = {
  play: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M4 2.5v11l9-5.5z"/></svg>',
  pause: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z"/></svg>',
  step: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M3 2.5v11l7-5.5z"/><path d="M11 2.5h2.5v11H11z"/></svg>',
  back: '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M13 2.5v11L6 8z"/><path d="M2.5 2.5H5v11H2.5z"/></svg>',
  reset:
    '<svg viewBox="0 0 16 16" aria-hidden="true"><path d="M2.5 2.5H5v11H2.5z"/><path d="M14 2.5v11L6 8z"/></svg>',
};

/**
 * Keys of the focused canvas: each entry names an action of the widget (see the
 * `actions` of widget.js) and says what it does, for help texts.
 */
export const KEYS = [
  { keys: [" ", "k"], action: "togglePlay", help: "play or pause" },
  { keys: ["ArrowRight", "."], action: "stepForward", help: "step forward one frame" },
  { keys: ["ArrowLeft", ","], action: "stepBack", help: "step back one frame" },
  { keys: ["Home", "0"], action: "reset", help: "back to t = 0" },
  { keys: ["f"], action: "toggleFollow", help: "camera follows the saucer or shows the whole path" },
  { keys: ["l"], action: "toggleLegend", help: "show or hide the legend" },
  { keys: ["w"], action: "toggleFlow", help: "show or hide the fluid: streamlines and tracer particles" },
  { keys: ["?"], action: "help", help: "show this list of keys" },
];

/** Name of the action bound to a KeyboardEvent.key, or null. */
export function keyAction(key) {
  for (const k of KEYS) if (k.keys.includes(key)) return k.action;
  return null;
}

/**
 * Build the playback bar. `actions` holds the widget's callbacks: togglePlay, stepForward,
 * stepBack, reset, toggleFollow, toggleLegend, toggleFlow, setFlowFrame(frame), snapshot,
 * help, setSpeed(v), scrubTo(i).
 * Returns the element and the methods that show the widget's state on it.
 */
export function createControls(actions) {
  const bar = el("div", { class: "saucer-controls", role: "group", "aria-label": "Playback" });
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
    {
      type: "button",
      class: "saucer-btn saucer-play saucer-primary",
      "aria-pressed": "false",
      title: "Play / pause (space)",
    },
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
  // the fluid layer: its toggle, the frame its streamlines are seen from, and a note saying
  // which hull the flow is round and why the frames differ (shown while the layer is on)
  const btnFlow = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-toggle saucer-flow-toggle",
      "aria-pressed": "false",
      title: "Show the fluid round the saucer: streamlines coloured by speed and tracer particles (w)",
    },
    "<span>Fluid</span>",
  );
  btnFlow.hidden = true;
  const flowLabel = el("label", { class: "saucer-flow-frame-label" });
  const flowText = el("span", {}, "seen from");
  const flowSel = el("select", { class: "saucer-flow-frame", "aria-label": "Streamlines seen from" });
  for (const [v, text] of [
    ["lab", "the lab"],
    ["body", "the body"],
  ]) {
    const o = el("option", { value: v });
    o.textContent = text;
    flowSel.append(o);
  }
  flowLabel.append(flowText, flowSel);
  flowLabel.hidden = true;
  const flowNote = el("p", { class: "saucer-flow-note" });
  flowNote.hidden = true;
  const btnSnapshot = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-snapshot",
      title: "Save the picture as a PNG file",
    },
    "<span>PNG</span>",
  );
  const btnHelp = el(
    "button",
    {
      type: "button",
      class: "saucer-btn saucer-help-button",
      title: "Keyboard help (?)",
      "aria-label": "Keyboard help",
      "aria-haspopup": "dialog",
    },
    "<span>?</span>",
  );
  bar.append(
    btnReset,
    btnBack,
    btnPlay,
    btnStep,
    speedLabel,
    scrubber,
    timeOut,
    btnFollow,
    btnLegend,
    btnFlow,
    flowLabel,
    btnSnapshot,
    btnHelp,
  );

  btnPlay.addEventListener("click", () => actions.togglePlay());
  btnStep.addEventListener("click", () => actions.stepForward());
  btnBack.addEventListener("click", () => actions.stepBack());
  btnReset.addEventListener("click", () => actions.reset());
  btnFollow.addEventListener("click", () => actions.toggleFollow());
  btnLegend.addEventListener("click", () => actions.toggleLegend());
  btnSnapshot.addEventListener("click", () => actions.snapshot());
  btnFlow.addEventListener("click", () => actions.toggleFlow());
  flowSel.addEventListener("change", () => actions.setFlowFrame(flowSel.value));
  btnHelp.addEventListener("click", () => actions.help());
  speedSel.addEventListener("change", () => actions.setSpeed(parseFloat(speedSel.value)));
  scrubber.addEventListener("input", () => actions.scrubTo(parseInt(scrubber.value, 10) || 0));
  let scrubbing = false; // the pointer holds the scrubber: the frame loop must not move it
  scrubber.addEventListener("pointerdown", () => {
    scrubbing = true;
  });
  const endScrub = () => {
    scrubbing = false;
  };
  scrubber.addEventListener("pointerup", endScrub);
  scrubber.addEventListener("pointercancel", endScrub);
  scrubber.addEventListener("blur", endScrub);

  let lastTimeText = "";
  return {
    element: bar,
    flowNote,
    /** The fluid layer: offered (a toggle at all), on, frame and the note's text. */
    showFlow({ offered, on, frame, note }) {
      btnFlow.hidden = !offered;
      btnFlow.setAttribute("aria-pressed", on ? "true" : "false");
      flowLabel.hidden = !(offered && on);
      flowSel.value = frame;
      flowNote.hidden = !(offered && on && note);
      if (flowNote.textContent !== note) flowNote.textContent = note;
    },
    showPlaying(playing) {
      btnPlay.setAttribute("aria-pressed", playing ? "true" : "false");
      btnPlay.innerHTML = playing ? `${ICONS.pause}<span>Pause</span>` : `${ICONS.play}<span>Play</span>`;
    },
    showSpeed(choice) {
      speedSel.value = String(choice);
    },
    showFollow(follow) {
      btnFollow.setAttribute("aria-pressed", follow ? "true" : "false");
    },
    showLegend(shown) {
      btnLegend.setAttribute("aria-pressed", shown ? "true" : "false");
    },
    /** Number of frames the scrubber spans (its max is count - 1). */
    setFrameCount(count) {
      scrubber.max = String(Math.max(0, count - 1));
    },
    /** Frame index and time readout of what is drawn. */
    showFrame(index, text) {
      if (!scrubbing && String(index) !== scrubber.value) scrubber.value = String(index);
      if (text !== lastTimeText) {
        timeOut.textContent = text;
        lastTimeText = text;
      }
    },
  };
}
