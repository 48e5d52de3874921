// Every colour that draws a line or a marker of the view reaches 3:1 against the canvas
// background (WCAG 1.4.11, non-text contrast); text colours reach 4.5:1 (1.4.3).
import assert from "node:assert/strict";
import { test } from "node:test";

import { THEME } from "../shared/theme.js";

function luminance(hex) {
  const [r, g, b] = [1, 3, 5].map((i) => {
    const v = Number.parseInt(hex.slice(i, i + 2), 16) / 255;
    return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

function contrast(a, b) {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}

const GRAPHICS = ["bodyStroke", "rail", "orbit", "actuatorStroke", "trail", "mean", "vstar", "inertial"];
const TEXT = ["text", "muted"];

test("contrast of the contrast helper: black on white is 21:1", () => {
  assert.equal(Math.round(contrast("#000000", "#FFFFFF")), 21);
});

test("lines and markers reach 3:1 against the canvas background", () => {
  for (const name of GRAPHICS) {
    const c = contrast(THEME[name], THEME.bg);
    assert.ok(c >= 3, `${name} ${THEME[name]}: ${c.toFixed(2)}:1`);
  }
});

test("canvas text reaches 4.5:1 against the canvas background", () => {
  for (const name of TEXT) {
    const c = contrast(THEME[name], THEME.bg);
    assert.ok(c >= 4.5, `${name} ${THEME[name]}: ${c.toFixed(2)}:1`);
  }
});
