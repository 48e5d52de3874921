"""The browser's flow (js/engine/flow.js) equals the library's (saucer_edu.core.flow.hull_flow).

Node.js evaluates the module at the same hulls, body motions and points as
:func:`saucer_edu.hull_flow`: potential, stream function and velocity, in the lab frame and
seen from the body, to 1e-9 relative to the size of each field at that point; NaN inside the
hull in both. Skipped, with the reason, where ``node`` is missing (CI has it).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

import saucer_edu as se
from support import run_node

ROOT = Path(__file__).resolve().parents[1]
MODULE = ROOT / "js" / "engine" / "flow.js"
RTOL = 1e-9

# reads {cases: [{a, b, U, V, Om, xi: [...], eta: [...]}]} on stdin, prints the fields
SCRIPT = """
import { hullFlow } from MODULE;
let text = "";
process.stdin.setEncoding("utf8");
for await (const chunk of process.stdin) text += chunk;
const out = [];
for (const c of JSON.parse(text).cases) {
  const f = hullFlow(c.a, c.b, c.U, c.V, c.Om);
  const r = {phi: [], psi: [], psiB: [], u: [], v: [], uB: [], vB: []};
  c.xi.forEach((x, i) => {
    const y = c.eta[i];
    r.phi.push(f.potential(x, y));
    r.psi.push(f.stream(x, y));
    r.psiB.push(f.stream(x, y, "body"));
    const [u, v] = f.velocity(x, y);
    const [uB, vB] = f.velocity(x, y, "body");
    r.u.push(u); r.v.push(v); r.uB.push(uB); r.vB.push(vB);
  });
  out.push(r);
}
process.stdout.write(JSON.stringify(out));
"""


def run_js(node: str, cases: list[dict]) -> list[dict]:
    script = SCRIPT.replace("MODULE", json.dumps(MODULE.as_uri()))
    return [
        {k: np.array([np.nan if x is None else x for x in v], dtype=float) for k, v in c.items()}
        for c in run_node(node, script, stdin=json.dumps({"cases": cases}))
    ]


def robots(rng: np.random.Generator) -> list[se.Robot]:
    out = [
        se.Robot.from_ellipse(aspect=1.0),
        se.Robot.from_ellipse(aspect=12.0, alpha=0.3),
        se.Robot.from_ellipse(aspect=1 / 8, alpha=2.0),
        se.Robot.from_lambdas(0.3, 0.45),
    ]
    for _ in range(8):
        out.append(
            se.Robot.from_ellipse(
                mass_ratio=float(rng.uniform(0.1, 0.9)),
                aspect=float(np.exp(rng.uniform(-2.5, 2.5))),
                alpha=float(np.exp(rng.uniform(-2, 2))),
            )
        )
        l1, l2 = rng.uniform(0.05, 0.45, size=2)
        out.append(se.Robot.from_lambdas(float(l1), float(l2)))
    return out


def points(rng: np.random.Generator, a: float, b: float, n: int = 60) -> tuple[np.ndarray, np.ndarray]:
    """Points inside, on and near the hull, and far from it, in body axes [m]."""
    th = rng.uniform(0, 2 * np.pi, n)
    r = np.concatenate(
        [
            rng.uniform(0.2, 0.99, n // 6),  # inside the hull
            np.ones(n // 6),  # on it
            1 + rng.exponential(0.3, n // 3),  # near it
            np.exp(rng.uniform(1, 6, n - 2 * (n // 6) - n // 3)),
        ]
    )  # far
    xi, eta = a * r * np.cos(th), b * r * np.sin(th)
    return np.append(xi, [3 * a, 0.0, -a]), np.append(eta, [0.0, 2 * b + a, 0.0])


@pytest.mark.slow  # node in a subprocess
def test_the_browser_flow_equals_the_library_flow(node):
    rng = np.random.default_rng(21)
    cases, expected = [], []
    for robot in robots(rng):
        for _ in range(4):
            U, V, Om = rng.normal(size=3) * rng.choice([1e-3, 1.0, 50.0])
            U, V, Om = (rng.choice([0.0, x], p=[0.15, 0.85]) for x in (U, V, Om))
            flow = se.hull_flow(robot, U, V, Om)
            a, b = flow.semi_axes
            xi, eta = points(rng, a, b)
            cases.append(
                {
                    "a": a,
                    "b": b,
                    "U": float(U),
                    "V": float(V),
                    "Om": float(Om),
                    "xi": xi.tolist(),
                    "eta": eta.tolist(),
                }
            )
            u, v = flow.velocity(xi, eta)
            uB, vB = flow.velocity(xi, eta, frame="body")
            r = np.hypot(xi / a, eta / b)
            q = abs(U) + abs(V) + abs(Om) * max(a, b)  # a speed scale [m/s]
            rigid = np.hypot(U, V) + abs(Om) * np.hypot(xi, eta)
            expected.append(
                {
                    "phi": (flow.potential(xi, eta), q * max(a, b) / r),
                    "psi": (flow.stream(xi, eta), q * max(a, b) / r),
                    "psiB": (
                        flow.stream(xi, eta, frame="body"),
                        q * max(a, b) / r + rigid * np.hypot(xi, eta),
                    ),
                    "u": (u, q / r**2),
                    "v": (v, q / r**2),
                    "uB": (uB, q / r**2 + rigid),
                    "vB": (vB, q / r**2 + rigid),
                }
            )
    got = run_js(node, cases)
    assert len(got) == len(expected) >= 80
    compared = 0
    for case, js, py in zip(cases, got, expected, strict=True):
        for key, (want, size) in py.items():
            nan = np.isnan(want)
            assert np.array_equal(np.isnan(js[key]), nan), (key, case["a"], case["b"])
            assert nan.sum() >= 10  # the points inside the hull
            scale = np.maximum(np.abs(want[~nan]), size[~nan])
            err = np.abs(js[key][~nan] - want[~nan])
            worst = int(np.argmax(err / scale))
            assert np.all(err <= RTOL * scale), (key, case, worst, js[key][~nan][worst], want[~nan][worst])
            compared += err.size
    assert compared > 20_000


@pytest.mark.slow  # node in a subprocess
def test_a_translating_circle_has_the_textbook_flow(node):
    """No library in between: phi = -U R^2 cos(theta) / r for a circle of radius R."""
    R, U = 0.7, 1.3
    th = np.linspace(0, 2 * np.pi, 13)
    rr = np.array([1.0, 1.5, 4.0])[:, None]
    xi, eta = (R * rr * np.cos(th)).ravel(), (R * rr * np.sin(th)).ravel()
    js = run_js(
        node, [{"a": R, "b": R, "U": U, "V": 0.0, "Om": 0.0, "xi": xi.tolist(), "eta": eta.tolist()}]
    )[0]
    r2 = xi**2 + eta**2
    np.testing.assert_allclose(js["phi"], -U * R**2 * xi / r2, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(js["psi"], U * R**2 * eta / r2, rtol=1e-12, atol=1e-15)


@pytest.mark.slow  # node in a subprocess
def test_bad_input_is_a_range_error_naming_it(node):
    script = (
        f"import {{ hullFlow }} from {json.dumps(MODULE.as_uri())};\n"
        "const msgs = [];\n"
        "for (const args of [[0, 1, 0, 0, 0], [1, 1, NaN, 0, 0], [1, 1, 0, 0, Infinity]]) {\n"
        "  try { hullFlow(...args); msgs.push('no error'); } catch (e) {"
        " msgs.push(`${e.name}: ${e.message}`); }\n}\n"
        "try { hullFlow(1, 1, 0, 0, 0).stream(2, 0, 'wind'); } catch (e) { msgs.push(e.message); }\n"
        "console.log(JSON.stringify(msgs));"
    )
    msgs = run_node(node, script, timeout=60)
    assert msgs[0].startswith("RangeError: semi-axes")
    assert msgs[1].startswith("RangeError: U must be finite")
    assert msgs[2].startswith("RangeError: Omega must be finite")
    assert "frame must be" in msgs[3] and "wind" in msgs[3]


def test_the_engine_module_is_pure():
    """One file, no imports, no DOM: it runs in node, in a worker and in the page alike."""
    text = MODULE.read_text(encoding="utf8")
    assert not re.search(r"^\s*import\b", text, re.M)
    for word in ("document", "window", "requestAnimationFrame", "canvas", "ctx."):
        assert word not in text, word
