// The engine's missions without a browser: links read back, a forged link's message, the
// worked answer of level 2 passes and the planner's route passes every level
// (tests/test_engine_missions.py compares all of it with saucer_edu.core.missions).

import assert from "node:assert/strict";
import test from "node:test";
import * as M from "../engine/missions.js";
import { legText, missionQuery, verdictWords } from "../static/mission.js";

test("a link reads back as the same level and route", () => {
  for (const text of ["2/t90,n5,z0.5", "5,x1.5,y-1/n7,z0.4,f0.6", "1/t-45/n3,z-0.61,k5"]) {
    const r = M.parseLink(text);
    assert.equal(M.toLink(r.level.number, r.legs, r.buoy), text);
  }
  assert.throws(() => M.parseLink("9"), /level 9 does not exist: levels are 1 to 5/);
  assert.throws(() => M.parseLink("1/n5,znan"), /mission leg 1 zeta_hat must be a number, got 'nan'/);
  assert.throws(() => M.parseLink("1,x0.2,y0"), /lies inside the hull at the start/);
});

test("the worked answer of level 2 passes; a route too short misses", () => {
  const v = M.sail(M.level(2), [M.missionLeg({ turn: 90, periods: 5, zeta_hat: 0.54 })]);
  assert.equal(v.passed, true);
  assert.match(verdictWords(v), /^Passed\. Buoy 1 reached after \d+ s\. Time 38 s, energy \d+ kJ\/m\.$/);
  assert.equal(legText(v.legs[0]), "turn +90.0°, then 5 periods at ζ̂ = 0.54 m (φ̂ = 1.2 rad, k = 3)");
  const short = M.sail(M.level(1), [M.missionLeg({ periods: 2, zeta_hat: 0.5 })]);
  assert.equal(short.passed, false);
  assert.match(short.checks[0].text, /^Buoy 1 missed/);
  assert.equal(missionQuery("2/t90,n5,z0.5"), "mission=2/t90,n5,z0.5");
});

test("the planner's route passes every level, and its legs sail as a student's", () => {
  for (const lvl of M.levels()) {
    const v = M.sailPlanned(lvl);
    assert.equal(v.passed, true, `level ${lvl.number}: ${v.checks.map((c) => c.text).join(" ")}`);
    assert.equal(M.sail(lvl, v.legs).passed, true, `level ${lvl.number} as legs`);
  }
});
