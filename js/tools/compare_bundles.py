"""Do two builds of the saucer view paint the same? A refactoring check, not a test.

Loads both bundles in one headless Chromium page, each rendering into its own element with a fake
anywidget model and a hand-driven requestAnimationFrame clock, drives both through the same
scripted session (play, step, scrub, follow/whole path, legend, projector, speeds, kernel traits,
geometry and data changes, orbit mode, keys, banners, no data, resizing) and compares, after each
step, the canvas (PNG data URL) and the widget's DOM (outerHTML). Exit status 1 if any differ.

    git show main:src/saucer_edu/static/view.js > /tmp/old_view.js
    npm run build
    .venv/bin/python js/tools/compare_bundles.py /tmp/old_view.js src/saucer_edu/static/view.js

Chromium: SAUCER_CHROMIUM or /usr/bin/chromium (as tests/conftest.py).
"""

import difflib
import json
import os
import re
import sys

import numpy as np
from playwright.sync_api import sync_playwright

import saucer_edu as se
from saucer_edu.widgets.view import FIELDS, pack_frames

#: ids the view makes unique with a random suffix (two views on a page); not a difference
RANDOM_ID = re.compile(r"(saucer-help-title|saucer-keys)-[a-z0-9]+")
CHROMIUM = os.environ.get("SAUCER_CHROMIUM", "/usr/bin/chromium")


def real_traj(periods=3, n=600):
    robot = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
    gait = se.Zigzag(psi=0.3, phi_hat=1.84, a={2: 0.1}, b={1: 0.5})
    tr = se.simulate(robot, gait, omega=1.0, periods=periods)
    t = np.linspace(tr.t[0], tr.t[-1], n)
    rows = {f: np.interp(t, tr.t, getattr(tr, f)) for f in ("X", "Y", "phi", "xi", "eta", "sigma")}
    spin = np.cumsum(np.r_[0, np.diff(t) * rows["sigma"][1:]])
    X0x = 0.03 * np.cos(t)
    X0y = 0.03 * np.sin(t)
    Vsx = np.gradient(rows["X"], t)
    Vsy = np.gradient(rows["Y"], t)
    mv = list(map(float, gait.mean_velocity(robot, omega=1.0)))
    data = [t, rows["X"], rows["Y"], rows["phi"], rows["xi"], rows["eta"], spin, X0x, X0y, Vsx, Vsy]
    return list(np.frombuffer(pack_frames(data), "<f8")), n, mv


def orbit_traj(n=400):
    t = np.linspace(0, 4 * np.pi, n)
    xi = 0.3 * np.cos(t)
    eta = 0.3 * np.sin(t)
    phi = -0.2 * t + 0.1 * np.sin(t)
    X = 0.05 * t + 0.1 * np.sin(t)
    Y = 0.1 * np.cos(t) - 0.1
    data = [t, X, Y, phi, xi, eta, -t, 0 * t, 0 * t, 0 * t + 0.01, 0 * t]
    return list(np.frombuffer(pack_frames(data), "<f8")), n


HARNESS = r"""
async ([srcs, traj, orbit]) => {
  window.ResizeObserver = undefined;
  const queue = [];
  window.requestAnimationFrame = (cb) => { queue.push(cb); return queue.length; };
  window.cancelAnimationFrame = () => {};
  window.__tick = (now) => { let guard = 0; const q = queue.splice(0); for (const cb of q) cb(now); };
  const mods = [];
  for (const src of srcs) {
    const url = URL.createObjectURL(new Blob([src], { type: "text/javascript" }));
    mods.push((await import(url)).default);
  }
  function fakeModel(traits) {
    const handlers = {};
    const m = {
      traits,
      get: (k) => traits[k],
      on: (ev, cb) => { (handlers[ev] ||= []).push(cb); },
      off: (ev, cb) => { handlers[ev] = (handlers[ev] || []).filter((c) => c !== cb); },
      save_changes: () => {},
      set(k, v) { traits[k] = v; for (const cb of handlers[`change:${k}`] || []) cb(); },
    };
    return m;
  }
  function dv(list) {
    const b = new ArrayBuffer(8 * list.length); const d = new DataView(b);
    list.forEach((v, i) => d.setFloat64(8 * i, v, true)); return d;
  }
  window.__frames = { traj: dv(traj[0]), n: traj[1], mv: traj[2], orbit: dv(orbit[0]), on: orbit[1] };
  const base = () => ({
    frames: window.__frames.traj, fields: %FIELDS%, n_samples: window.__frames.n,
    semi_axes: [1.0, 0.6], actuator_radius: 0.12, rail_angle: 0.3,
    mean_velocity: window.__frames.mv, inertial_radius: 0.08, period: 2 * Math.PI,
    playing: false, speed: 1, trail_time: 2 * Math.PI, seconds_per_period: 4, follow: true,
    projector: false, units: "m", message: "", height: 420,
  });
  window.__models = []; window.__roots = [];
  for (const mod of mods) {
    const host = document.createElement("div"); host.style.width = "900px";
    document.body.append(host);
    const model = fakeModel(base());
    mod.render({ model, el: host });
    window.__models.push(model); window.__roots.push(host);
  }
  return mods.length;
}
""".replace("%FIELDS%", json.dumps(list(FIELDS)))

SNAP = """() => window.__roots.map((h) => {
  const c = h.querySelector("canvas");
  const root = h.firstElementChild;
  const copy = root.cloneNode(true);
  return { png: c.toDataURL("image/png"), html: copy.outerHTML, w: c.width, h: c.height };
})"""


def main(old_path, new_path):
    OLD = open(old_path).read()
    NEW = open(new_path).read()
    traj = real_traj()
    orbit = orbit_traj()
    with sync_playwright() as pw:
        b = pw.chromium.launch(
            executable_path=CHROMIUM,
            args=[
                "--no-sandbox",
                "--disable-gpu",
                "--disable-background-networking",
                "--disable-component-update",
                "--no-first-run",
            ],
        )
        pg = b.new_page(viewport={"width": 1000, "height": 1200}, device_scale_factor=1)
        errors = []
        pg.on("pageerror", lambda e: errors.append(str(e)))
        pg.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        pg.goto("about:blank")
        assert pg.evaluate(HARNESS, [[OLD, NEW], traj, orbit]) == 2
        now = [1000.0]
        nsnap = [0]
        ndiff = []

        def tick(k=1, dt=16.0):
            for _ in range(k):
                now[0] += dt
                pg.evaluate(f"() => window.__tick({now[0]})")

        def both(js):
            pg.evaluate(
                f"() => window.__models.forEach((model, i) => {{ const root = window.__roots[i]; {js} }})"
            )

        def check(label):
            a, bb = pg.evaluate(SNAP)
            for snap in (a, bb):  # element ids are random per view (aria-labelledby targets)
                snap["html"] = RANDOM_ID.sub(r"\1-ID", snap["html"])
            nsnap[0] += 1
            same = a["png"] == bb["png"] and a["html"] == bb["html"]
            if not same:
                ndiff.append(label)
                print(
                    "DIFF",
                    label,
                    "png" if a["png"] != bb["png"] else "",
                    "html" if a["html"] != bb["html"] else "",
                )
                if a["html"] != bb["html"]:
                    for line in difflib.unified_diff(
                        a["html"].split("><"), bb["html"].split("><"), lineterm="", n=0
                    ):
                        print("   ", line[:200])

        tick()
        check("initial")
        both("root.querySelector('.saucer-play').click()")
        tick()
        check("play 1")
        for i in range(40):
            tick(1, 16.7 + (i % 3))
        check("playing 40 frames")
        tick(200, 33.0)
        check("playing many loops")
        both("root.querySelector('.saucer-play').click()")
        tick()
        check("paused")
        both("root.querySelector('.saucer-step').click()")
        tick()
        check("step fwd")
        for _ in range(3):
            both("root.querySelector('.saucer-step-back').click()")
        tick()
        check("step back x3")
        both("root.querySelector('.saucer-follow').click()")
        tick()
        check("whole path start glide")
        tick(5, 50)
        check("whole path gliding")
        tick(60, 50)
        check("whole path settled")
        both("root.querySelector('.saucer-play').click()")
        tick(150, 33)
        check("whole path playing into next loops")
        both("root.querySelector('.saucer-play').click()")
        tick(30, 50)
        check("whole path paused")
        both("root.querySelector('.saucer-legend-toggle').click()")
        tick()
        check("no legend")
        both("root.querySelector('.saucer-legend-toggle').click()")
        both("model.set('projector', true)")
        tick()
        check("projector")
        both("model.set('units', '')")
        tick()
        check("no units")
        both(
            "const s = root.querySelector('.saucer-speed'); s.value = '4';"
            " s.dispatchEvent(new Event('change'))"
        )
        both("root.querySelector('.saucer-play').click()")
        tick(20, 20)
        check("4x speed")
        both("model.set('speed', 0.3)")
        tick(20, 20)
        check("kernel speed 0.3")
        both("model.set('playing', false)")
        tick()
        check("kernel stop")
        both(
            "const r = root.querySelector('.saucer-scrubber'); r.value = '123';"
            " r.dispatchEvent(new Event('input'))"
        )
        tick()
        check("scrub 123")
        both("root.querySelector('.saucer-follow').click()")
        tick(3, 40)
        check("follow again gliding")
        tick(60, 50)
        check("follow settled")
        both("model.set('semi_axes', [1.4, 0.4]); model.set('actuator_radius', 0.2)")
        tick()
        check("geometry change")
        tick(40, 50)
        check("geometry settled")
        both(
            "model.set('rail_angle', null); model.set('frames', window.__frames.orbit);"
            " model.set('n_samples', window.__frames.on); model.set('mean_velocity', [0.05, 0]);"
            " model.set('inertial_radius', 0)"
        )
        tick()
        check("orbit data arrives")
        tick(40, 50)
        check("orbit settled")
        for key in [" ", "ArrowRight", "ArrowLeft", ",", ".", "f", "l", "0", "k"]:
            both(
                "root.querySelector('canvas').dispatchEvent(new KeyboardEvent('keydown',"
                f" {{key: {json.dumps(key)}, cancelable: true}}))"
            )
            tick(3, 30)
            check(f"key {key!r}")
        both("model.set('message', 'Parameter out of range')")
        tick()
        check("banner")
        both("model.set('message', ''); model.set('n_samples', 7)")
        tick()
        check("inconsistent data banner")
        both("model.set('n_samples', 0); model.set('fields', [])")
        tick()
        check("no data")
        both("model.set('height', 300)")
        tick()
        check("height 300")
        both(
            f"model.set('fields', {json.dumps(list(FIELDS))}); model.set('n_samples', window.__frames.n);"
            " model.set('frames', window.__frames.traj); model.set('rail_angle', 0.3);"
            " model.set('period', 3.0)"
        )
        tick()
        check("odd period")
        tick(40, 50)
        check("odd period settled")
        pg.set_viewport_size({"width": 500, "height": 900})
        both("root.parentElement.style.width = '520px'")
        tick()
        check("narrow")
        print(f"{nsnap[0]} snapshots compared, {len(ndiff)} differ; page errors: {errors}")
        b.close()
        sys.exit(1 if ndiff or errors else 0)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
