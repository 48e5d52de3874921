"""The browser engine's missions (``js/engine/missions.js``, ``routes.js``) equal the core's.

``saucer_edu.core.missions`` and ``core.routes`` are the reference. The data are made by the
core **in this test run**: many random routes of legs per level (edges of every field: turns of
±180°, 0 and 100 periods, the largest amplitude the hull allows, every k, φ̂ = ±π; buoys of a
lecturer's own), legs and routes the core refuses, the planner's route of every level, and
``?mission=`` values good, edged and forged. The engine runs them all in one Node.js process
(``js/tools/mission_batch.mjs``, JSON in and out) and must give:

* the levels: titles, goals, tasks, lessons the same characters; courses, stroke limits and
  energy targets to ``RTOL``;
* each sailed route: the verdict, every check's name, verdict and text character for
  character, the score (time, energy, peak kinetic energy) and the path (X, Y, φ) to ``RTOL``
  (relative to the size of the quantity), the share link the same characters;
* the planner ("plan it for me"): its legs (kind, periods, turn, poses), its route sailed and
  judged, its legs as a student's legs, as above;
* every refused leg, route and link: the core's message word for word.

The judge's texts print rounded numbers (``reached after 35 s``, ``0.42 m``): a number on a
rounding edge could print differently from two results equal to 1e-12; the seeded data hold
none (a failure would name the text).
"""

from __future__ import annotations

import json
import math
import random
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from saucer_edu.core import missions as ms

pytestmark = pytest.mark.slow  # Node.js in a subprocess; a few hundred routes in both

ROOT = Path(__file__).resolve().parents[1]
BATCH = ROOT / "js" / "tools" / "mission_batch.mjs"
RTOL = 1e-9
EVERY = 16  # the engine sends every 16th sample of a path (and the last)
SEED = 20261225
ROUTES_PER_LEVEL = 24


def _json(x):
    """JSON has no NaN or infinity: a leg's non-finite field goes as "nan", "inf", "-inf"."""
    if isinstance(x, float) and not math.isfinite(x):
        return repr(x)
    if isinstance(x, dict):
        return {k: _json(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_json(v) for v in x]
    return x


def run(node: str, items: list[dict]) -> list[dict]:
    items = _json(items)
    r = subprocess.run(
        [node, str(BATCH)], input=json.dumps(items), capture_output=True, text=True, cwd=ROOT, timeout=1800
    )
    assert r.returncode == 0, r.stderr[-4000:]
    out = json.loads(r.stdout)["results"]
    assert len(out) == len(items)
    assert not [x for x in out if x.get("crash")], [x for x in out if x.get("crash")][:3]
    return out


def close(got, want, scale: float = 0.0) -> bool:
    a, b = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    if a.size == b.size == 0:
        return True
    if a.shape != b.shape:
        return False
    ref = max(float(np.max(np.abs(b))), scale, 1e-300)
    return bool(np.max(np.abs(a - b)) <= RTOL * ref)


def sub(a) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    idx = list(range(0, a.size, EVERY))
    if a.size and (a.size - 1) % EVERY:
        idx.append(a.size - 1)
    return a[idx]


# ---- the data --------------------------------------------------------------------------------
def random_leg(rng: random.Random) -> dict:
    """A leg's fields as a student or a link gives them: mostly good, with the edges."""
    k = rng.choice((3, 3, 3, 5, 7, 9))
    lim = ms.stroke_limit(k)
    r = rng.random()
    turn = 0.0 if r < 0.35 else rng.choice((180.0, -180.0)) if r < 0.42 else round(rng.uniform(-180, 180), 2)
    periods = rng.choice((0, 1, 1, 2, 3, 5, 8)) if rng.random() < 0.95 else 100
    z = rng.choice((lim, -lim)) if rng.random() < 0.1 else round(rng.uniform(-lim, lim), 3) or 0.25
    ph = rng.choice((math.pi, -math.pi)) if rng.random() < 0.05 else rng.choice((1.2, 0.6, 1.8, 0.9))
    if periods == 0 and turn == 0.0:
        turn = 30.0
    return {"turn": turn, "periods": periods, "zeta_hat": z, "phi_hat": ph, "k": k}


def bad_legs() -> list[dict]:
    lim = ms.stroke_limit(3)
    return [
        {"turn": 181.0},
        {"turn": -180.5, "periods": 1},
        {"turn": math.nan},
        {"turn": 0.0, "periods": 0},
        {"periods": 101},
        {"periods": -1},
        {"periods": 2.5},
        {"periods": 3, "zeta_hat": 0.0},
        {"periods": 3, "zeta_hat": lim * 1.01},
        {"periods": 3, "zeta_hat": -lim * 1.5, "k": 5},
        {"periods": 3, "k": 4},
        {"periods": 3, "k": 11},
        {"periods": 3, "k": 0},
        {"periods": 3, "phi_hat": 3.2},
        {"periods": 3, "phi_hat": math.inf},
        {"turn": 10.0, "zeta_hat": 99.0, "k": 4},  # a turn alone: the gait fields are still checked
    ]


def routes(rng: random.Random) -> list[dict]:
    out = []
    for number in range(1, 6):
        for i in range(ROUTES_PER_LEVEL):
            n = rng.choice((1, 1, 2, 2, 3, 4))
            legs = [random_leg(rng) for _ in range(n)]
            item = {"kind": "sail", "level": number, "legs": legs}
            if number in (1, 2, 5) and i % 6 == 5:  # a lecturer's own buoy
                item["buoy"] = [
                    round(rng.uniform(-3, 3), 2),
                    round(rng.choice((-1, 1)) * rng.uniform(0.8, 3), 2),
                ]
            out.append(item)
    # routes that pass: the planner's legs as a student's, and the worked answers
    for number in range(1, 6):
        planned = ms.planned_legs(ms.planner_route(ms.level(number)))
        fields = ("turn", "periods", "zeta_hat", "phi_hat", "k")
        out.append(
            {"kind": "sail", "level": number, "legs": [{f: getattr(x, f) for f in fields} for x in planned]}
        )
    out += [
        {"kind": "sail", "level": 2, "legs": [{"turn": 90.0, "periods": 5, "zeta_hat": 0.5}]},
        {"kind": "sail", "level": 1, "legs": [{"periods": 5, "zeta_hat": 0.5}]},
    ]
    # routes the core refuses as a whole
    many = [{"turn": 10.0}] * (ms.MAX_LEGS + 1)
    long = [{"periods": 100, "zeta_hat": 0.3}] * 3 + [{"periods": 1, "zeta_hat": 0.3}]
    out += [
        {"kind": "sail", "level": 1, "legs": []},
        {"kind": "sail", "level": 1, "legs": many},
        {"kind": "sail", "level": 3, "legs": long},
    ]
    return out


def links(rng: random.Random) -> list[str]:
    good = [
        "1",
        "2/t90,n5,z0.5",
        "5,x1.5,y-1/n7,z0.4,f0.6",
        "1,x2,y0.7/t-45/n3,z-0.61,k5",
        "3/n6,z0.54/n4,z0.54/t45,n9,z0.59/t45,n4,z0.54",
        "4/t-180,n1,z0.1,f-3.14,k9",
        "2/t1e1,n5.0,z.5",
        "2/n5,z0.5\n",  # a newline at the end, as Python's $ allows
        "\u0663/n2,z0.3",  # Arabic-Indic digit three: Python's \\d and int()
        "1/n\u0665,z0.\u0664",
    ]
    bad = [
        "",
        "0",
        "6",
        "007",
        "1234",
        "x",
        "-1",
        "1.0",
        "2/",
        "2/t",
        "2/q5",
        "2/t90,t45",
        "2/n5",
        "2/n5,z0",
        "2/n5,znan",
        "2/n5,zinf",
        "2/n5,z1e999",
        "2/n5,z1e-9999",
        "2/n5,z0x1",
        "2/n5,z1_0",
        "2/n1e7,z0.1",
        "2/n5.5,z0.1",
        "2/n-3,z0.1",
        "2/n5,z0.9",
        "2/n5,z0.5,k4",
        "2/n5,z0.5,k1.5",
        "2/n5,z0.5,f4",
        "2/t200",
        "2/t90,n101,z0.5",
        "3,x1,y1",
        "1,x1",
        "1,x1,x2",
        "1,y1,x0.1",
        "1,x0.2,y0.1",
        "1,x20,y0",
        "1,z1,y1",
        "1,",
        "2/" + "/".join(["t10"] * 21),
        "2/" + "/".join(["n100,z0.3"] * 3) + "/n1,z0.3",
        "1/" + "t1," * 400,
        "1/\U0001f600",
        "1,\U0001f600",
        "1/t90,n5,z0.5,\u00e9",
        "1/n5,z\u221210",
    ]
    rnd = []
    chars = "0123456789tnzfkxy.,/-+e"
    for _ in range(60):
        rnd.append(rng.choice("12345") + "".join(rng.choice(chars) for _ in range(rng.randint(0, 14))))
    return good + bad + rnd


# ---- the reference ---------------------------------------------------------------------------
def leg_of(kw: dict) -> ms.MissionLeg:
    return ms.MissionLeg(**kw)


def ref_voyage(v: ms.Voyage) -> dict:
    tr = v.trajectory
    return {
        "periods": v.periods,
        "passed": v.passed,
        "checks": [[c.name, c.passed, c.text] for c in v.checks],
        "score": [v.score.time, v.score.energy, v.score.peak_kinetic_energy],
        "legs": [[x.turn, x.periods, x.zeta_hat, x.phi_hat, x.k] for x in v.legs],
        "X": sub(tr.X),
        "Y": sub(tr.Y),
        "phi": sub(tr.phi),
        "n": tr.t.size,
    }


def compare_voyage(where: str, eng: dict, ref: dict) -> list[str]:
    bad = []
    for key in ("periods", "passed", "checks", "n"):
        if eng[key] != ref[key]:
            bad.append(f"{where} {key}: engine {eng[key]!r} != core {ref[key]!r}")
    if not close(eng["score"], ref["score"]):
        bad.append(f"{where} score: engine {eng['score']} != core {ref['score']}")
    got = [[x["turn"], x["periods"], x["zeta_hat"], x["phi_hat"], x["k"]] for x in eng["legs"]]
    if [g[1::3] for g in got] != [r[1::3] for r in ref["legs"]] or not close(got, ref["legs"], 1.0):
        bad.append(f"{where} legs: engine {got} != core {ref['legs']}")
    xy = max(float(np.max(np.abs(ref["X"]))), float(np.max(np.abs(ref["Y"]))), 1.0)
    for key, scale in (("X", xy), ("Y", xy), ("phi", math.pi)):
        if not close(eng[key], ref[key], scale):
            err = float(np.max(np.abs(np.asarray(eng[key]) - ref[key])))
            bad.append(f"{where} path {key}: |engine - core| = {err:.3g}")
    return bad


def reference_sail(item: dict) -> dict:
    try:
        lvl = ms.level(item["level"])
        if "buoy" in item:
            lvl = lvl.with_buoy(*item["buoy"])
        legs = [leg_of(kw) for kw in item["legs"]]
        v = ms.sail(lvl, legs)
        link = ms.to_link(item["level"], legs, tuple(item["buoy"]) if "buoy" in item else None)
    except ValueError as e:
        return {"error": str(e)}
    return {**ref_voyage(v), "link": link}


# ---- the tests -------------------------------------------------------------------------------
def test_levels_and_their_courses(node):
    distances = [0.6, 1.2, 3.3, 7.5, 9.99]
    eng = run(node, [{"kind": "levels", "distances": distances}])[0]
    assert close(eng["ahead"], ms.ahead(), math.pi)
    assert close(eng["stroke_limits"], [ms.stroke_limit(k) for k in (3, 5, 7, 9)])
    for e, lvl in zip(eng["levels"], ms.LEVELS, strict=True):
        for f in ("number", "title", "goal", "task", "lesson", "least_energy"):
            assert e[f] == getattr(lvl, f), (lvl.number, f)
        c = lvl.course
        assert close(e["buoys"], [[b.x, b.y, b.radius] for b in c.buoys], 1.0)
        for eg, g in zip(e["gates"], c.gates, strict=True):
            assert close(eg[:4], [g.x, g.y, g.direction, g.half_width], math.pi)
            assert close(eg[4], g.posts, 1.0)
        if c.dock is None:
            assert e["dock"] is None
        else:
            d = c.dock
            assert close(e["dock"], [d.x, d.y, d.heading, d.radius, d.tolerance], math.pi)
        if lvl.energy_target is None:
            assert e["energy_target"] is None
        else:
            assert close(e["energy_target"], lvl.energy_target)
    for d, got in zip(distances, eng["least_energy"], strict=True):
        ph, k, n, energy = ms.least_energy_gait(d)
        assert got[:3] == [ph, k, n] and close(got[3], energy), (d, got)


def test_legs_the_core_refuses_get_its_message(node):
    kws = bad_legs()
    eng = run(node, [{"kind": "leg", "leg": kw} for kw in kws])
    for kw, e in zip(kws, eng, strict=True):
        try:
            leg_of(kw)
        except ValueError as err:
            assert e.get("error") == str(err), (kw, e)
        else:
            pytest.fail(f"the core accepts {kw}")


def test_sailed_routes_equal_the_core(node):
    rng = random.Random(SEED)
    items = routes(rng)
    eng = run(node, items)
    failures, sailed, passed = [], 0, 0
    for item, e in zip(items, eng, strict=True):
        ref = reference_sail(item)
        where = f"level {item['level']} {item.get('buoy', '')} {item['legs'][:3]}"
        if "error" in ref:
            if e.get("error") != ref["error"]:
                failures.append(f"{where}: engine {e.get('error')!r} != core {ref['error']!r}")
            continue
        if "error" in e:
            failures.append(f"{where}: engine refused: {e['error']}")
            continue
        sailed += 1
        passed += ref["passed"]
        failures += compare_voyage(where, e, ref)
        if e["link"] != ref["link"]:
            failures.append(f"{where} link: engine {e['link']!r} != core {ref['link']!r}")
    assert not failures, f"{len(failures)} differences:\n" + "\n".join(failures[:20])
    assert sailed >= 0.8 * len(items) and passed >= 7, (sailed, passed)  # the planner's legs pass


def test_the_planner_equals_the_core(node):
    """ "Plan it for me" on every level (and on a lecturer's buoys): the planner's legs, its
    route sailed and judged, its legs as a student's."""
    items = [{"kind": "plan", "level": n} for n in range(1, 6)]
    items += [
        {"kind": "plan", "level": 1, "buoy": [2.5, -1.5]},
        {"kind": "plan", "level": 5, "buoy": [-4.0, 3.0]},
        {"kind": "plan", "level": 2, "buoy": [0.3, 1.2]},
    ]
    eng = run(node, items)
    for item, e in zip(items, eng, strict=True):
        lvl = ms.level(item["level"])
        if "buoy" in item:
            lvl = lvl.with_buoy(*item["buoy"])
        route = ms.planner_route(lvl)
        legs = ms.planned_legs(route)
        v = ms.sail_route(lvl, legs, route.controls, route.periods)
        assert "error" not in e, (item, e)
        bad = compare_voyage(f"plan {item}", e, ref_voyage(v))
        assert not bad, "\n".join(bad)
        assert v.passed  # the planner's route passes its own level
        assert e["route_periods"] == route.periods
        assert [x[:2] for x in e["route_legs"]] == [[leg.kind, leg.periods] for leg in route.legs]
        assert close([x[2] for x in e["route_legs"]], [leg.turn for leg in route.legs], math.pi)
        assert close(
            [x[3] + x[4] for x in e["route_legs"]], [[*leg.start, *leg.end] for leg in route.legs], 1.0
        )
        assert close(e["arrivals"], route.arrivals)


def test_mission_links_parse_as_in_the_core(node):
    texts = links(random.Random(SEED + 1))
    eng = run(node, [{"kind": "link", "text": t} for t in texts])
    failures, accepted = [], 0
    for t, e in zip(texts, eng, strict=True):
        try:
            r = ms.parse_link(t)
        except ValueError as err:
            if e.get("error") != str(err):
                failures.append(f"{t!r}: engine {e.get('error')!r} != core {str(err)!r}")
            continue
        accepted += 1
        if "error" in e:
            failures.append(f"{t!r}: the core accepts it, the engine says {e['error']!r}")
            continue
        want = {
            "level": r.level.number,
            "legs": [[x.turn, x.periods, x.zeta_hat, x.phi_hat, x.k] for x in r.legs],
            "buoy": list(r.buoy) if r.buoy else None,
            "link": ms.to_link(r.level.number, r.legs, r.buoy),
        }
        got = {
            "level": e["level"],
            "legs": [[x["turn"], x["periods"], x["zeta_hat"], x["phi_hat"], x["k"]] for x in e["legs"]],
            "buoy": e["buoy"],
            "link": e["link"],
        }
        if got != want:
            failures.append(f"{t!r}: engine {got} != core {want}")
        if not close(e["buoys"], [[b.x, b.y, b.radius] for b in r.level.course.buoys], 1):
            failures.append(f"{t!r}: buoys differ")
    assert not failures, f"{len(failures)} of {len(texts)} links differ:\n" + "\n".join(failures[:20])
    assert accepted >= 10 and len(texts) - accepted >= 40, accepted


def test_split_query_as_the_app():
    """The page reads ``?mission=`` out of its address as the Voila app does (mission.split_query)."""
    from saucer_edu.mission import split_query

    node = shutil.which("node")
    if node is None:
        pytest.skip("Node.js is not installed")
    queries = [
        "mission=2/t90,n5,z0.5",
        "preset=ex3-smooth&mission=2%2Ft90%2Cn5%2Cz0.5",
        "?phi_hat=1.5&mission=1&mission=2",
        "gait=zigzag&b1=1",
        "mission=",
        "missionx=3&psi=0.2",
        "mission=1%2Cx1.5%2Cy%2D1&units=SI",
    ]
    eng = run(node, [{"kind": "split", "text": q} for q in queries])
    for q, e in zip(queries, eng, strict=True):
        rest, mission = split_query(q)
        got_rest, got_mission = e["split"]
        assert got_mission == mission, q
        from urllib.parse import parse_qsl

        assert parse_qsl(got_rest.lstrip("?"), keep_blank_values=True) == parse_qsl(
            rest.lstrip("?"), keep_blank_values=True
        ), q
