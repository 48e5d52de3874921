// Run the lecture widgets of the engine on a batch of slider values: JSON in on stdin, JSON
// out on stdout (one process for the whole batch; tests/test_engine_lectures.py compares the
// answers with saucer_edu.lecture_widgets' compute_* functions and readouts).
//
//   input:  [{key: "bessel", sliders: [{name, label, min, max}, ...], values: {phi_hat: 1.0}}, ...]
//   output: [{error: "message"} | {readout: "...", numbers: {name: number | number[]}}, ...]

import { lectureUpdate } from "../engine/lectures.js";

/** Every number of a result the widget shows or draws, by name (arrays every `step`-th). */
function numbers(key, r) {
  const sub = (a, step = 7) => {
    const out = [];
    for (let i = 0; i < a.length; i += step) out.push(a[i]);
    if (a.length && (a.length - 1) % step) out.push(a[a.length - 1]);
    return out;
  };
  switch (key) {
    case "flow":
      return {
        energy: r.energy,
        energy_added_masses: r.energy_added_masses,
        impulse: r.impulse,
        angular_impulse: r.angular_impulse,
        mu: [r.robot.mu1, r.robot.mu2, r.robot.J_fluid],
        semi_axes: r.robot.semi_axes,
      };
    case "added_mass":
      return { lambdas: [r.lambda1, r.lambda2, r.Lambda], hull: r.hull };
    case "tumbling":
      return { V: r.V, X: sub(r.path.X), Y: sub(r.path.Y), Lambda: r.robot.Lambda };
    case "rail":
      return { V: r.V, V_sim: r.V_sim, psi: r.gait.psi };
    case "bessel":
      return {
        V: r.V,
        along: r.along,
        speed: r.speed,
        energy_ratio: Number.isFinite(r.energy_ratio) ? r.energy_ratio : "inf",
        optimum: r.optimum,
        curve_phi: sub(r.curve[0]),
        curve: sub(r.curve[1]),
      };
    case "epsilon":
      return { eps: r.eps, speed_sim: r.speed_sim, speed_linear: r.speed_linear, exact: r.exact };
    case "engineering":
      return {
        omega: r.omega,
        A: r.A,
        r: r.r,
        semi_axes: [r.alpha, r.beta],
        speed: r.speed,
        fits: r.fits ? 1 : 0,
        tip_speed: r.tip_speed,
      };
    case "smooth_start_k":
      return { k: r.k, corrected: r.corrected, printed: r.printed, simulated: r.simulated };
    case "drag":
      return {
        speeds: Array.from(r.speeds),
        steady: r.steady,
        ideal: r.ideal,
        drag: [r.drag.xi, r.drag.eta],
      };
    default:
      throw new RangeError(`no numbers for ${key}`);
  }
}

let text = "";
process.stdin.setEncoding("utf8");
process.stdin.on("data", (chunk) => {
  text += chunk;
});
process.stdin.on("end", () => {
  const items = JSON.parse(text, (_k, v) =>
    v === "nan" ? Number.NaN : v === "inf" ? Infinity : v === "-inf" ? -Infinity : v,
  );
  const results = items.map((item) => {
    try {
      const out = lectureUpdate(item.key, item.sliders, item.values);
      if (out.error) return { error: out.error };
      return { readout: out.readout, numbers: numbers(item.key, out.result) };
    } catch (e) {
      return { crash: `${e.name}: ${e.message}` };
    }
  });
  process.stdout.write(JSON.stringify(results));
});
