"""The browser engine (``js/engine``) computes what the Python app computes.

``saucer_edu.core`` and ``saucer_edu.state`` are the reference. This test draws 2,000 states
at random (seeded) across every gait family, every robot mode, every preset and the edges of
every parameter range, computes everything the app shows for them with the core **in this test
run**, runs the engine on the same link texts in one Node.js process (``js/tools/
engine_batch.mjs``, JSON in and out) and compares:

* the readout lines (key, label, text, unit), the robot's note, the share link, the view's
  spoken sentence and phone strip: the same characters;
* every number behind them, the trajectory the view animates, the shape-space loop, grid and
  field, and every chart series: equal to ``RTOL = 1e-9`` relative;
* the winding numbers of the shape-space region: the same integers;
* the fluid layer (``Summary.flow_layer``): which hull and its sentence (or why no flow is
  drawn), the same characters; its semi-axes and the body's velocity rows ``Ub, Vb, Omega`` the
  view draws the flow from, equal to ``RTOL``;
* the most efficient gait of every rail state: the same coefficients;
* states the app rejects: the engine rejects them with the same message.

"Relative" is relative to the size of the quantity, not of each component: a component of a
vector, a sample of a time series or a bar of a chart is compared against ``RTOL`` times the
largest value of its vector, series (or pair of series drawn together, X with Y) or chart, and a
velocity against the gait's velocity scale ``omega |Lambda| A`` (A the actuator's amplitude)
when the mean velocity itself is zero (quantities the core finds from the body's velocity --
the simulated mean velocity, the energy budget's, the energy-split bars -- against
``omega max(lambda_1, lambda_2) A`` or its square): a value that cancels to round-off (the Y component of
a motion along X, a mean of exactly zero) has no relative accuracy in either implementation.

The displacement per period's direction is printed with four digits (``0.347871 at -180°``):
along 0° or ±180° its other component is round-off of the quadrature (1e-17), so the printed
angle may be a round-off number (``at 3.397e-15°``) or ±180 with either sign. Its length text
must be the same; the angle must agree to ``RTOL`` x 180° (modulo 360°).

Another readout needs another tolerance: ``agreement`` ("closed form vs simulation") is the
relative difference between the closed-form and the simulated mean velocity, which is
round-off (about 1e-15) in both implementations; its digits are round-off too, so the test
asks that both texts say less than 1e-9 instead of asking for the same digits.

The engine leaves out the drag extension (beyond the paper; it needs the core's DOP853
integration): states with drag are not drawn here, and a unit test in ``js/test`` checks that the
engine declines them with a message.
"""

from __future__ import annotations

import json
import math
import random
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from saucer_edu import core
from saucer_edu import state as st
from saucer_edu.widgets.view import FLOW_FIELDS

pytestmark = pytest.mark.slow  # Node.js in a subprocess; 2,000 states in both implementations

ROOT = Path(__file__).resolve().parents[1]
BATCH = ROOT / "js" / "tools" / "engine_batch.mjs"
RTOL = 1e-9
N_STATES = 2000
FULL_EVERY = 20  #: every 20th state sends its arrays whole, the others every 25th sample
STEP = 25
SEED = 20261220


def run_engine(node: str, items: list[dict]) -> list[dict]:
    """One Node.js process for the whole batch."""
    r = subprocess.run(
        [node, str(BATCH)], input=json.dumps(items), capture_output=True, text=True, cwd=ROOT, timeout=1800
    )
    assert r.returncode == 0, r.stderr[-4000:]
    out = json.loads(r.stdout)
    assert len(out["results"]) == len(items)
    return out["results"]


# ---- the states ------------------------------------------------------------------------
_IDEAL = [p for p in st.PARAMS.values() if "drag" not in p.groups]


def _value(rng: random.Random, p: st.Param) -> float:
    lo, hi = p.bounds
    r = rng.random()
    if r < 0.08:
        return lo
    if r < 0.16:
        return hi
    if r < 0.5 and p.slider:  # mostly where the sliders are
        lo, hi = p.slider
    return rng.uniform(lo, hi)


def _text(rng: random.Random, x: float, bounds: tuple[float, float] = (-math.inf, math.inf)) -> str:
    """A number as a link or a student writes it: exact, rounded (if that stays in
    ``bounds``), or with a true minus."""
    r = rng.random()
    if not bounds[0] <= float(f"{x:.3f}") <= bounds[1] or not bounds[0] <= float(f"{x:.4g}") <= bounds[1]:
        r = 0.0
    if r < 0.6:
        text = repr(float(x))
    elif r < 0.8:
        text = f"{x:.4g}"
    elif r < 0.9:
        text = f"{x:.3f}".replace("-", "\u2212")
    else:
        text = f"{x:.6e}"
    return text.replace("+", "%2B")  # a "+" in a link is a space


def random_states(n: int, seed: int = SEED) -> list[str]:
    """Link queries across every gait, robot mode, preset and range edge."""
    rng = random.Random(seed)
    presets = st.preset_names()
    out: list[str] = []
    # every preset as it is, and with the range edges of a parameter
    for name in presets:
        out.append(f"preset={name}")
    for name in presets:
        for p in _IDEAL:
            if len(out) >= n // 4:
                break
            if rng.random() < 0.3:
                lo, hi = p.bounds
                out.append(f"preset={name}&{p.key}={_text(rng, rng.choice((lo, hi)), p.bounds)}")
    while len(out) < n:
        gait = st.GAITS[len(out) % 3]
        robot = rng.choice(st.ROBOT_MODES)
        items = [("gait", gait), ("robot", robot)]
        groups = {f"robot:{robot}", "common", f"gait:{gait}"}
        if gait == "zigzag":
            groups.add("fourier")
        for p in _IDEAL:
            if not groups.intersection(p.groups):
                continue
            if "fourier" in p.groups and rng.random() < 0.55:
                continue  # sparse Fourier series: some terms only
            items.append((p.key, _text(rng, _value(rng, p), p.bounds)))
        if gait == "smooth":
            items.append(("k", str(rng.choice(st.K_CHOICES))))
        if rng.random() < 0.3:
            items.append(("units", "SI"))
        if rng.random() < 0.1:
            items.append(("projector", "1"))
        rng.shuffle(items)
        out.append("&".join(f"{k}={v}" for k, v in items))
    return out[:n]


def bad_states() -> list[str]:
    """Links the app rejects (each parameter's bad texts, bad choices, empty gaits)."""
    out = []
    for p in st.PARAMS.values():
        lo, hi = p.bounds
        for text in (
            "abc",
            "",
            "nan",
            "inf",
            "-1e999",
            "1" * 65,
            f"{lo - 1:.6g}",
            f"{hi * 2 + 1:.6g}",
            "1_0",
            "0x10",
            "1e",
            ".",
            "True",
        ):
            if text == "1_0" and "drag" in p.groups:
                continue  # 10 to Python: a drag, which the engine leaves out
            out.append(f"{p.key}={text}")
    out += [
        "gait=crawl",
        "robot=rocket",
        "units=furlongs",
        "k=4",
        "k=x",
        "k=nan",
        "k=17",
        "k=3.5",
        "projector=maybe",
        "a=1",
        "b=1,2",
        "colour=red",
        "a-b=1",
        "%CF%88=1",
        "preset=ex9",
        "preset=" + "x" * 80,
        "psi=%FF",
        "psi=%E2%88%92" + "9",
        "gait=smooth&zeta_hat=0",
        "gait=tumbling&xi0=0&eta0=0",
        "b1=0",
        "gait=zigzag&b1=0&a2=0",
        "psi=0.3&" + "x" * 4100,
        "Gait=zigzag",
        "lambda1=0.5&lambda1=1.5",
        "lambda1=1.5&lambda1=0.5",
        "robot=physical&M=-1",
        "omega=0",
        "k=5&gait=smooth&k=2",
    ]
    return out


# ---- the reference ---------------------------------------------------------------------
def reference(query: str) -> dict:
    """What the app computes for ``query`` with saucer_edu.core (or its message)."""
    try:
        state = st.AppState.from_query(query)
        s = st.evaluate(state)
    except ValueError as e:
        return {"error": str(e)}
    return {
        "state": state,
        "summary": s,
        "rows": st.readouts(s),
        "panel": st.shape_panel(s),
        "charts": st.charts(s),
    }


def amplitude(s: st.Summary) -> float:
    g = s.gait
    if isinstance(g, core.Tumbling):
        return math.hypot(g.xi0, g.eta0)
    return sum(abs(c) for c in g.a.values()) + sum(abs(c) for c in g.b.values())


class Mismatch(list):
    def check(self, what: str, got, want, scale: float = 0.0) -> None:
        a = np.asarray(got, dtype=float)
        b = np.asarray(want, dtype=float)
        if a.shape != b.shape:
            self.append(f"{what}: shape {a.shape} != {b.shape}")
            return
        if a.size == 0:
            return
        ref = max(float(np.max(np.abs(b))), scale, 1e-300)
        err = float(np.max(np.abs(a - b)))
        if not err <= RTOL * ref:
            self.append(f"{what}: |engine - core| = {err:.3g} > {RTOL:g} x {ref:.3g}")

    def same(self, what: str, got, want) -> None:
        if got != want:
            self.append(f"{what}: engine {got!r} != core {want!r}")


def sub(a, step: int) -> np.ndarray:
    a = np.asarray(a, dtype=float).ravel()
    idx = list(range(0, a.size, step))
    if a.size and (a.size - 1) % step:
        idx.append(a.size - 1)
    return a[idx]


_ANGLE = re.compile(r" at (\S+)°")


def split_angle(text: str) -> tuple[str, float | None]:
    """``"0.347871 at -180°"`` -> ``("0.347871 at °", -180.0)`` (the angle taken out)."""
    m = _ANGLE.search(text)
    if m is None:
        return text, None
    return text[: m.start(1)] + text[m.end(1) :], float(m.group(1).replace("\u2212", "-"))


def same_angle(a: float | None, b: float | None) -> bool:
    if a is None or b is None:
        return a is b
    d = (a - b + 180.0) % 360.0 - 180.0
    return abs(d) <= RTOL * 180.0


def _ratio(x) -> float:
    return math.inf if x == "inf" else float(x)


def compare(query: str, ref: dict, eng: dict, step: int) -> list[str]:
    m = Mismatch()
    if "error" in ref:
        m.same("message", eng.get("error"), ref["error"])
        return m
    if "error" in eng:
        return [f"engine refused: {eng['error']}"]
    s: st.Summary = ref["summary"]
    w = s.state.omega
    vscale = w * abs(s.robot.Lambda) * amplitude(s)  # velocity scale of the gait
    # the simulation and the budget's quadrature find the mean velocity from the body's
    # velocity, whose parts are of size omega lambda_i A: their round-off is relative to that
    uscale = w * max(s.robot.lambda1, s.robot.lambda2) * amplitude(s)
    # readouts: the same characters (agreement: round-off in both, see the module docstring)
    rows = [list(r) for r in ref["rows"]]
    erows = eng["readouts"]
    m.same("readout keys", [r[0] for r in erows], [r[0] for r in rows])
    for er, r in zip(erows, rows, strict=False):
        if r[0] == "agreement":
            m.same("agreement label/unit", (er[1], er[3]), (r[1], r[3]))
            if not (float(er[2]) < RTOL and float(r[2]) < RTOL):
                m.append(f"agreement: engine {er[2]}, core {r[2]} (both must be below {RTOL:g})")
        elif r[0] == "displacement":
            (et, ea), (rt, ra) = split_angle(er[2]), split_angle(r[2])
            m.same("readout displacement", (er[:2], et, er[3]), (r[:2], rt, r[3]))
            if not same_angle(ea, ra):
                m.append(f"readout displacement: engine {er[2]!r}, core {r[2]!r}")
        else:
            m.same(f"readout {r[0]}", er, r)
    m.same("note", eng["note"], s.note)
    m.same("link", eng["query"], s.state.to_query())
    n = eng["numbers"]
    m.check("mean velocity", n["mean_velocity"], s.mean_velocity, vscale)
    m.check("speed", n["speed"], s.speed, vscale)
    m.check("direction [deg]", n["direction_deg"], s.direction_deg, 180.0)
    er = _ratio(n["energy_ratio"])
    if math.isinf(s.energy_ratio) or math.isinf(er):
        m.same("energy ratio", er, s.energy_ratio)
    else:
        m.check("energy ratio", er, s.energy_ratio, 0.0)
    m.check("simulated mean velocity", n["simulated_mean_velocity"], s.simulated_mean_velocity, uscale)
    m.check("inertial radius", n["inertial_radius"], s.inertial_radius)
    m.check("displacement", n["displacement"], s.displacement, 2 * math.pi * vscale / w)
    for k in ("lambda1", "lambda2", "Lambda", "J", "delta1", "delta2"):
        m.check(f"robot {k}", n[k], getattr(s.robot, k))
    if s.budget is None:
        m.same("energy budget", n["budget"], None)
    elif n["budget"] is None:
        m.append("energy budget: the engine has none")
    else:
        parts = s.budget.parts()
        m.same("budget parts", list(n["budget"]), list(parts))
        m.check("budget", list(n["budget"].values()), list(parts.values()), s.budget.total)
        m.check("budget mean velocity", n["budget_mean_velocity"], s.budget.mean_velocity, uscale)
        ke, want = _ratio(n["kinetic_energy_ratio"]), s.budget.kinetic_energy_ratio
        if s.speed == 0.0:
            pass  # no mean motion: <T> over a round-off speed squared (the readout says "∞")
        elif math.isinf(want) or math.isinf(ke):
            m.same("kinetic-energy ratio", ke, want)
        else:
            m.check("kinetic-energy ratio", ke, want)
    # the trajectory the view animates
    tr = s.trajectory
    groups = {
        "X": ("X", "Y"),
        "Y": ("X", "Y"),
        "X0": ("X0", "Y0"),
        "Y0": ("X0", "Y0"),
        "U_star": ("U_star", "V_star"),
        "V_star": ("U_star", "V_star"),
        "xi": ("xi", "eta"),
        "eta": ("xi", "eta"),
    }
    for k, got in eng["arrays"].items():
        scale = max(float(np.max(np.abs(getattr(tr, g)))) for g in groups.get(k, (k,)))
        m.check(f"trajectory {k}", got, sub(getattr(tr, k), step), scale)
    # the view's traits that Dashboard sends with the trajectory
    v = eng["view"]
    axes = list(s.robot.semi_axes) if s.robot.semi_axes else None
    if axes is not None:
        m.check("semi axes", v["semi_axes"], axes)
        m.check("actuator radius", v["actuator_radius"], min(axes) / 5)
    rail = None if isinstance(s.gait, core.Tumbling) else float(s.gait.psi)
    if rail is None:
        m.same("rail angle", v["rail_angle"], None)
    else:
        m.check("rail angle", v["rail_angle"], rail, math.pi)
    m.check("period", v["period"], 2 * math.pi / w)
    m.check("trail time", v["trail_time"], 2 * tr.duration)
    m.same("units", v["units"], s.length_unit)
    strip_keys = ("mean-speed", "mean-direction", "energy-ratio")
    after = lambda u: u if u == "°" else f" {u}" if u else ""  # noqa: E731
    m.same(
        "strip",
        v["strip"],
        [[lab, f"{text}{after(u)}"] for k, lab, text, u in ref["rows"] if k in strip_keys],
    )
    spoken = "; ".join(
        f"{lab} {text}{after(u)}" for k, lab, text, u in ref["rows"] if k != "agreement"
    ).replace("-", "\u2212")
    eng_spoken = "; ".join(
        p for p in v["announce"].rstrip(".").split("; ") if not p.startswith("closed form vs simulation")
    )
    (es, ea), (rs, ra) = split_angle(eng_spoken), split_angle(spoken.rstrip("."))
    m.same("spoken readouts", es, rs)
    if not same_angle(ea, ra):
        m.append(f"spoken displacement angle: engine {ea}, core {ra}")
    # shape space
    p = ref["panel"]
    sh = eng["shape"]
    info = sh["info"]
    m.same("shape message", info["message"], p.message)
    (et, ea), (rt, ra) = split_angle(info["text"]), split_angle(p.displacement_text)
    m.same("shape text", et, rt)
    if not same_angle(ea, ra):
        m.append(f"shape text: engine {info['text']!r}, core {p.displacement_text!r}")
    m.same("shape units", info["units"], p.length_unit)
    m.check("shape displacement", info["displacement"], p.displacement, 2 * math.pi * vscale / w)
    if p.loop is not None and p.region is not None:
        r = p.region
        m.check("loop phi", sh["loop_phi"], sub(p.loop.phi, step))
        m.check("loop zeta", sh["loop_zeta"], sub(p.loop.zeta, step))
        m.check("grid phi", sh["grid_phi"], r.phi)
        m.check("grid zeta", sh["grid_zeta"], r.zeta)
        m.check("field", sh["field"], r.field, abs(s.robot.Lambda))
        m.same("winding numbers", sh["winding"], ",".join(str(int(x)) for x in r.winding.ravel()))
        m.same(
            "grid size",
            (info["n_loop"], info["n_phi"], info["n_zeta"]),
            (p.loop.phi.size, r.phi.size, r.zeta.size),
        )
        hx, hy = (r.phi[-1] - r.phi[0]) / (r.phi.size - 1), (r.zeta[-1] - r.zeta[0]) / (r.zeta.size - 1)
        m.check(
            "extent",
            info["extent"],
            [r.phi[0] - hx / 2, r.phi[-1] + hx / 2, r.zeta[0] - hy / 2, r.zeta[-1] + hy / 2],
        )
    # charts
    charts = ref["charts"]
    m.same("charts", [c["key"] for c in eng["charts"]], [c.key for c in charts])
    for ec, c in zip(eng["charts"], charts, strict=False):
        for f in ("title", "xlabel", "ylabel", "kind", "equal", "log", "note"):
            m.same(f"chart {c.key} {f}", ec[f], getattr(c, f))
        m.same(f"chart {c.key} categories", ec["categories"], list(c.categories))
        m.same(f"chart {c.key} tick labels", [t for _, t in ec["xticks"]], [t for _, t in c.xticks])
        m.check(f"chart {c.key} ticks", [x for x, _ in ec["xticks"]], [x for x, _ in c.xticks])
        m.same(
            f"chart {c.key} series",
            [(q["name"], q["style"], q["color"]) for q in ec["series"]],
            [(q.name, q.style, q.color) for q in c.series],
        )
        xs = max(float(np.max(np.abs(q.x))) if np.size(q.x) else 0.0 for q in c.series)
        ys = max(float(np.max(np.abs(q.y))) if np.size(q.y) else 0.0 for q in c.series)
        if c.equal:  # a path: X and Y share one scale
            xs = ys = max(xs, ys)
        if c.key == "energy-split":  # squares of the trajectory's mean velocity (round-off
            ys = max(ys, uscale**2)  # relative to omega lambda_i A, as the simulation's)
        for eq, q in zip(ec["series"], c.series, strict=False):
            m.check(f"chart {c.key} {q.name!r} x", eq["x"], sub(q.x, step), xs)
            m.check(f"chart {c.key} {q.name!r} y", eq["y"], sub(q.y, step), ys)
    # the fluid layer (Summary.flow_layer): which hull, its text, the body's velocity
    flow_hull, body_velocity = s.flow_layer
    f = eng["flow"]
    m.same("flow hull text", f["hull"].get("text"), flow_hull["text"])
    m.same("flow hull keys", sorted(f["hull"]), sorted(flow_hull))
    if "semi_axes" in flow_hull:
        m.check("flow hull semi axes", f["hull"].get("semi_axes", []), flow_hull["semi_axes"])
    if body_velocity is None:
        m.same("flow rows", (f["fields"], f["Ub"], f["Vb"], f["Omega"]), ([], None, None, None))
    else:
        m.same("flow rows", f["fields"], list(FLOW_FIELDS))
        Ub, Vb, Om = body_velocity
        uv = max(float(np.max(np.abs(Ub))), float(np.max(np.abs(Vb))), uscale)
        m.check("flow Ub", f["Ub"], sub(Ub, step), uv)
        m.check("flow Vb", f["Vb"], sub(Vb, step), uv)
        m.check("flow Omega", f["Omega"], sub(Om, step), w * abs(getattr(s.gait, "phi_hat", 1.0)))
    # the most efficient gait of rail states
    if "most_efficient" in eng:
        me = eng["most_efficient"]
        try:
            best = st.most_efficient_state(s.state)
        except ValueError as e:
            m.same("most efficient: message", me.get("error"), str(e))
        else:
            if "error" in me:
                m.append(f"most efficient: engine refused: {me['error']}")
            else:
                m.check("most efficient a", me["a"], best.a, 1.0)
                m.check("most efficient b", me["b"], best.b, 1.0)
                back = st.AppState.from_query(me["query"])
                m.same("most efficient link: gait", back.gait, best.gait)
                m.check(
                    "most efficient link", [back[k] for k in st.PARAMS], [best[k] for k in st.PARAMS], 1.0
                )
    return m


@pytest.fixture(scope="module")
def batch(node):
    queries = random_states(N_STATES)
    items = [
        {"query": q, "full": i % FULL_EVERY == 0, "step": STEP, "most_efficient": "gait=tumbling" not in q}
        for i, q in enumerate(queries)
    ]
    return queries, items, run_engine(node, items)


def test_states_cover_every_family_preset_and_edge():
    queries = random_states(N_STATES)
    assert len(queries) >= 2000
    states = [st.AppState.from_query(q) for q in queries]
    assert {s.gait for s in states} == set(st.GAITS)
    assert {s.robot for s in states} == set(st.ROBOT_MODES)
    assert {s.units for s in states} == set(st.UNITS)
    assert {s.k for s in states if s.gait == "smooth"} == set(st.K_CHOICES)
    assert set(st.preset_names()) <= {
        q.split("&")[0][len("preset=") :] for q in queries if q.startswith("preset=")
    }
    for p in _IDEAL:  # both ends of every range are drawn
        lo, hi = p.bounds
        vals = [s[p.name] for s in states]
        assert lo in vals and hi in vals, p.name


def test_engine_equals_core(batch):
    queries, items, results = batch
    failures = []
    for q, item, eng in zip(queries, items, results, strict=True):
        bad = compare(q, reference(q), eng, 1 if item["full"] else STEP)
        if bad:
            failures.append(f"?{q[:200]}\n    " + "\n    ".join(bad[:6]))
    assert not failures, f"{len(failures)} of {len(queries)} states differ:\n" + "\n".join(failures[:20])
    computed = sum("error" not in r for r in results)
    assert computed >= 0.95 * len(queries), f"only {computed} states computed"


def test_engine_rejects_what_the_app_rejects(node):
    """Bad texts for every parameter, bad choices, empty gaits: the app's message, word for
    word. (A few of the texts are numbers to Python, "1_0" is 10: then both accept them.)"""
    queries = bad_states()
    results = run_engine(node, [{"query": q} for q in queries])
    failures = []
    rejected = 0
    for q, eng in zip(queries, results, strict=True):
        ref = reference(q)
        if "error" not in ref:
            if "error" in eng or eng["query"] != ref["state"].to_query():
                failures.append(f"?{q[:80]}: the app accepts it, the engine says {eng.get('error')!r}")
            continue
        rejected += 1
        if eng.get("error") != ref["error"]:
            failures.append(f"?{q[:80]}: engine {eng.get('error')!r} != app {ref['error']!r}")
    assert not failures, "\n".join(failures)
    assert rejected >= 0.9 * len(queries)


def test_engine_flow_layer_every_hull_message(node):
    """Every way a robot given by its masses can have or lack a hull (``core.flow.hull_of``):
    the engine's fluid layer says the same, character for character, for each."""
    base = "robot=physical&gait=smooth&M=1&m=0.5"
    queries = [
        f"{base}&mu1=0&mu2=1.2&J_fluid=0.1",  # a flat plate
        f"{base}&mu1=0.3&mu2=0&J_fluid=0.1",
        f"{base}&mu1=0.7&mu2=0.7&J_fluid=0",  # a circle of unknown radius
        f"{base}&mu1=0.7&mu2=0.7&J_fluid=0.2",  # a circle that moves fluid when it turns
        f"{base}&mu1=0.3&mu2=1.2&J_fluid=0",  # not a circle, yet J_fluid = 0
        f"{base}&mu1=0.3&mu2=1.2&J_fluid=0.1",  # the ellipse of these added masses
        "robot=physical&gait=tumbling&mu1=2&mu2=0.5&J_fluid=3",
        "robot=ellipse&gait=zigzag&aspect=3.5&units=SI",
        "preset=ex6-engineering",
    ]
    results = run_engine(node, [{"query": q, "full": True, "step": 1} for q in queries])
    texts = set()
    for q, eng in zip(queries, results, strict=True):
        ref = reference(q)
        assert "error" not in ref, (q, ref)
        bad = compare(q, ref, eng, 1)
        assert not bad, f"?{q}\n" + "\n".join(bad)
        texts.add(re.sub(r"[\d.]+", "#", ref["summary"].flow_layer[0]["text"]))
    assert len(texts) == 6, texts  # four reasons for no flow, two hulls: each branch was taken
