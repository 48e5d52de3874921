// Colours and type shared by every browser panel of saucer_edu (pure data, no DOM).

/** Okabe-Ito colour-blind-safe palette. */
export const OI = {
  black: "#000000",
  orange: "#E69F00",
  sky: "#56B4E9",
  green: "#009E73",
  yellow: "#F0E442",
  blue: "#0072B2",
  vermillion: "#D55E00",
  purple: "#CC79A7",
};

/** Canvas colours of the saucer view (and of any panel that should look like it). */
export const THEME = {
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
  // Okabe-Ito's purple darkened to reach 3:1 against the background (WCAG 1.4.11)
  inertial: "#B8659A",
};

/** Font stack of canvas text. */
export const FONT = '"Helvetica Neue", Arial, "Liberation Sans", "DejaVu Sans", sans-serif';
