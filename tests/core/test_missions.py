"""Missions (core.missions): levels, a student's legs sailed by ``simulate``, the judge, the
score, the planner's route for "plan it for me" and the ``?mission=`` link."""

from __future__ import annotations

import math

import numpy as np
import pytest

import saucer_edu as se
from saucer_edu.core import missions as ms
from saucer_edu.core.missions import MissionLeg


@pytest.fixture(scope="module", params=[1, 2, 3, 4, 5], ids=lambda n: f"level{n}")
def planned(request):
    lvl = ms.level(request.param)
    route = ms.planner_route(lvl)
    return lvl, route, ms.sail(lvl, ms.planned_legs(route))


def test_five_levels_each_with_one_learning_goal_in_a_line():
    assert [lvl.number for lvl in ms.LEVELS] == [1, 2, 3, 4, 5]
    for lvl in ms.LEVELS:
        for text in (lvl.goal, lvl.task, lvl.title):
            assert text and "\n" not in text
        assert lvl.goal.endswith(".") and lvl.goal.count(". ") == 0, lvl.goal
        # the goal names what to find out; the lesson (shown after a pass) is the answer
        assert lvl.lesson and "\n" not in lvl.lesson and lvl.lesson.endswith(".")
        assert lvl.goal.startswith("Find out") and lvl.lesson not in lvl.goal + lvl.task
    c = [lvl.course for lvl in ms.LEVELS]
    assert len(c[0].buoys) == 1 and len(c[1].buoys) == 1 and len(c[2].gates) == 2
    assert c[3].dock is not None and ms.LEVELS[4].least_energy


def test_level_1_is_straight_ahead_and_level_2_at_a_right_angle():
    """'Ahead' is where a leg without a turn goes: checked by simulating one."""
    tr = ms.sail(ms.level(1), [MissionLeg(periods=3, zeta_hat=0.4)]).trajectory
    heading = math.atan2(tr.Y[-1], tr.X[-1])
    b1, b2 = ms.level(1).course.buoys[0], ms.level(2).course.buoys[0]
    assert math.remainder(math.atan2(b1.y, b1.x) - heading, 2 * math.pi) == pytest.approx(0, abs=1e-9)
    assert math.remainder(math.atan2(b2.y, b2.x) - heading, 2 * math.pi) == pytest.approx(
        math.pi / 2, abs=1e-9
    )


def test_every_level_is_solved_by_the_planners_route(planned):
    lvl, route, voyage = planned
    assert voyage.passed, [c.text for c in voyage.checks]
    assert all(c.passed for c in voyage.checks)
    # the planner's own controls, sailed as they are, pass as well and give the same motion
    direct = ms.sail_route(lvl, voyage.legs, route.controls, route.periods)
    assert direct.passed
    assert voyage.periods == route.periods
    scale = max(np.max(np.abs(direct.trajectory.X)), np.max(np.abs(direct.trajectory.Y)))
    assert np.max(np.abs(voyage.trajectory.X - direct.trajectory.X)) < 1e-9 * scale
    assert np.max(np.abs(voyage.trajectory.Y - direct.trajectory.Y)) < 1e-9 * scale
    assert np.max(np.abs(voyage.trajectory.phi - direct.trajectory.phi)) < 1e-9
    assert voyage.score.energy == pytest.approx(direct.score.energy, rel=1e-9)


def test_a_sailed_route_keeps_zero_momentum_and_ends_at_rest(planned):
    _, _, voyage = planned
    tr = voyage.trajectory
    robot = ms.mission_robot()
    Px, Py = tr.momentum()
    ref = robot.total_mass * max(np.max(np.hypot(tr.U, tr.V)), 1e-30)
    assert np.max(np.hypot(Px, Py)) < 1e-10 * ref
    for i in (0, -1):
        assert tr.U[i] == pytest.approx(0, abs=1e-12) and tr.Omega[i] == pytest.approx(0, abs=1e-12)
        assert tr.xi[i] == pytest.approx(0, abs=1e-12) and tr.eta[i] == pytest.approx(0, abs=1e-12)


def test_a_turn_at_rest_turns_the_body_on_the_spot():
    tr = ms.sail(ms.level(4), [MissionLeg(turn=-60.0)]).trajectory
    assert tr.phi[-1] == pytest.approx(math.radians(-60.0), abs=1e-10)
    assert np.max(np.hypot(tr.X, tr.Y)) < 1e-12


@pytest.mark.parametrize(
    "number, legs, failing",
    [
        (1, [MissionLeg(periods=2, zeta_hat=0.5)], "buoy 1"),  # too short
        (2, [MissionLeg(periods=5, zeta_hat=0.54)], "buoy 1"),  # forgot to turn
        (3, [MissionLeg(periods=12, zeta_hat=0.54)], "gate 2"),  # gate 1 only
        (3, [MissionLeg(periods=12, zeta_hat=-0.54)], "gate 1"),  # backwards
        (3, [MissionLeg(turn=45.0, periods=11, zeta_hat=0.54)], "posts"),  # into a post
        (4, [MissionLeg(turn=33.69006752597978, periods=7, zeta_hat=0.5556075400962601)], "heading"),
        (5, [MissionLeg(periods=6, zeta_hat=0.54)], "energy"),  # the default gait
    ],
)
def test_a_route_that_misses_fails(number, legs, failing):
    v = ms.sail(ms.level(number), legs)
    assert not v.passed
    failed = {c.name for c in v.checks if not c.passed}
    assert failing in failed, [c.text for c in v.checks]


def test_level_5_reaches_the_buoy_with_the_default_gait_but_not_cheaply_enough():
    v = ms.sail(ms.level(5), [MissionLeg(periods=6, zeta_hat=0.54)])
    names = {c.name: c.passed for c in v.checks}
    assert names == {"buoy 1": True, "energy": False}


def test_gates_count_only_crossings_the_way_the_arrow_points():
    g = ms.Gate(0.0, 0.0, 0.0, half_width=1.0)
    forward = np.array([[-1.0, 0.2], [1.0, 0.2]])
    assert list(ms._crossings(forward, g)) == [0]
    assert list(ms._crossings(forward[::-1], g)) == []
    outside = np.array([[-1.0, 1.5], [1.0, 1.5]])  # beyond the posts
    assert list(ms._crossings(outside, g)) == []


def test_score_energy_is_the_rise_of_the_kinetic_energy_rebuilt_from_the_simulation():
    """T rebuilt part by part from the simulated velocities (zero momentum), not from
    kinetic_energy: its rises sum to the score's energy; finer sampling barely changes it."""
    legs = [
        MissionLeg(turn=45.0, periods=2, zeta_hat=0.4),
        MissionLeg(periods=1, zeta_hat=-0.3, phi_hat=0.6, k=5),
    ]
    controls, periods = ms.route_controls(legs)
    robot = ms.mission_robot()
    n = ms.ENERGY_SAMPLES * periods + 1
    tr = se.simulate(robot, controls, ms.OMEGA, periods=periods, samples=n)
    c, s = np.cos(tr.phi), np.sin(tr.phi)
    u, w = c * tr.U + s * tr.V, -s * tr.U + c * tr.V  # body axes
    rel_x, rel_y = tr.xi_t - tr.eta * tr.Omega, tr.eta_t + tr.xi * tr.Omega
    ax, ay = tr.U + c * rel_x - s * rel_y, tr.V + s * rel_x + c * rel_y  # actuator, lab
    T = (
        0.5 * robot.M * (tr.U**2 + tr.V**2)
        + 0.5 * robot.J_body * tr.Omega**2
        + 0.5 * (robot.mu1 * u**2 + robot.mu2 * w**2)
        + 0.5 * robot.J_fluid * tr.Omega**2
        + 0.5 * robot.m * (ax**2 + ay**2)
        + 0.5 * robot.j * (tr.Omega + tr.sigma) ** 2
    )
    d = np.diff(T)
    sc = ms.score(controls, periods)
    assert float(np.sum(d[d > 0])) == pytest.approx(sc.energy, rel=1e-9)
    assert float(np.max(T)) == pytest.approx(sc.peak_kinetic_energy, rel=1e-9)
    assert T[0] == pytest.approx(0, abs=1e-9 * sc.peak_kinetic_energy)
    assert T[-1] == pytest.approx(0, abs=1e-9 * sc.peak_kinetic_energy)
    assert sc.time == pytest.approx(periods * 2 * math.pi / ms.OMEGA)
    finer = ms.score.__wrapped__ if hasattr(ms.score, "__wrapped__") else None
    assert finer is None  # score is a plain function (no cache): the next lines refine it
    old = ms.ENERGY_SAMPLES
    try:
        ms.ENERGY_SAMPLES = 4 * old
        fine = ms.score(controls, periods)
    finally:
        ms.ENERGY_SAMPLES = old
    assert fine.energy == pytest.approx(sc.energy, rel=1e-4)


def test_least_energy_lies_between_few_and_many_periods():
    D = math.hypot(ms.level(5).course.buoys[0].x, ms.level(5).course.buoys[0].y)
    for _, ph, k in ms.GAITS:
        n, e = ms.least_energy_periods(D, ph, k)
        step = float(np.hypot(*ms._unit_step(ph, k)))
        for m in (n - 1, n + 1):
            if m * step * ms.stroke_limit(k) < D:
                continue  # fewer periods than the hull allows
            sc = ms.score(se.SmoothStart(psi=ms.PSI, phi_hat=ph, zeta_hat=D / (m * step), k=k), 1)
            assert m * sc.energy > e
    ph, k, n, e = ms.least_energy_gait(D)
    assert ms.level(5).energy_target == pytest.approx(1.1 * e)
    # and the planner's route for level 5 reaches the buoy in that many periods of that gait
    legs = ms.planned_legs(ms.planner_route(ms.level(5)))
    straight = [leg for leg in legs if leg.periods]
    assert len(straight) == 1 and straight[0].periods == n
    assert (straight[0].phi_hat, straight[0].k) == (ph, k)


# ------------------------------------------------------------------------------- links
def test_links_round_trip(planned):
    lvl, _, voyage = planned
    text = ms.to_link(lvl.number, voyage.legs)
    back = ms.parse_link(text)
    assert back.level == lvl and back.legs == voyage.legs and back.buoy is None
    assert ms.to_link(lvl.number, back.legs) == text


def test_links_round_trip_random_routes():
    rng = np.random.default_rng(25)
    for _ in range(30):
        legs = []
        for _ in range(int(rng.integers(1, 6))):
            k = int(rng.choice([3, 5, 7, 9]))
            n = int(rng.integers(0, 8))
            legs.append(
                MissionLeg(
                    turn=float(rng.uniform(-180, 180)) if n == 0 or rng.random() < 0.5 else 0.0,
                    periods=n,
                    zeta_hat=float(rng.uniform(-1, 1) * ms.stroke_limit(k)),
                    phi_hat=float(rng.uniform(-3, 3)),
                    k=k,
                )
            )
        number = int(rng.integers(1, 6))
        buoy = (float(rng.uniform(1.5, 3)), float(rng.uniform(-3, 3))) if number in (1, 2, 5) else None
        text = ms.to_link(number, legs, buoy)
        back = ms.parse_link(text)
        assert back.legs == tuple(legs) and back.buoy == buoy and back.level.number == number
    assert ms.parse_link("1").legs == ()


def test_a_link_can_move_the_buoy_of_a_one_buoy_level():
    link = ms.parse_link("1,x0,y-2.5/n11,z0.5")
    assert (link.level.course.buoys[0].x, link.level.course.buoys[0].y) == (0.0, -2.5)
    assert link.buoy == (0.0, -2.5)


@pytest.mark.parametrize(
    "text, words",
    [
        ("6", "level 6 does not exist"),
        ("0", "level 0 does not exist"),
        ("two", "'two'"),
        ("", "''"),
        ("1/tnan", "'nan'"),
        ("1/n5,znan", "'nan'"),
        ("1/n5,zinf", "'inf'"),
        ("1/n5,z1e999", "'1e999'"),
        ("1/n5,z0.9", "outside the hull"),
        ("1/n5,z0.5,n3", "repeated"),
        ("1/q3", "unknown field 'q3'"),
        ("1/", "unknown field ''"),
        ("1/t200", "200"),
        ("1/n2.5,z0.5", "'2.5'"),
        ("1/n5,z0.5,k4", "k must be an odd integer"),
        ("1/t0", "do nothing"),
        ("1,x0.3,y0.1", "inside the hull"),
        ("1,x100,y0", "farther than"),
        ("1,x2", "needs both x and y"),
        ("3,x2,y2", "no single buoy"),
        ("1/" + "/".join(["n100,z0.5"] * 4), "400 periods"),
        ("1/" + "/".join(["t10"] * 21), "21 legs"),
        ("1/t1" + "0" * 1200, "characters long"),
    ],
)
def test_bad_links_are_refused_with_the_parameter_and_the_value(text, words):
    with pytest.raises(ValueError) as e:
        ms.parse_link(text)
    msg = str(e.value)
    assert words in msg
    assert "mission" in msg or "level" in msg


def test_bad_legs_name_the_field():
    for kw, name in (
        (dict(turn=math.nan), "turn"),
        (dict(periods=-1), "periods"),
        (dict(periods=3, zeta_hat=0.0), "zeta_hat"),
        (dict(periods=1, phi_hat=4.0), "phi_hat"),
        (dict(periods=1, k=11), "k"),
        (dict(periods=True), "periods"),
    ):
        with pytest.raises(ValueError, match=name):
            MissionLeg(**kw)
    with pytest.raises(ValueError, match="legs"):
        ms.sail(ms.level(1), [])
    with pytest.raises(ValueError, match="level"):
        ms.level(2.0)
    with pytest.raises(ValueError, match="mission must be text"):
        ms.parse_link(None)


# ------------------------------------------------------------------ the homework's mission
def test_the_homework_mission_is_judged_by_sailing_it():
    """hw3.q10 (design): level 4, at most three legs, judged by core.missions.sail."""
    from saucer_edu import homework

    homework.reset()
    try:
        good = list(ms.planned_legs(ms.planner_route(ms.level(4))))
        assert len(good) <= 3 and homework.check("hw3.q10", good).correct
        assert homework.check("hw3.q10", ms.to_link(4, good)).correct
        assert homework.check("hw3.q10", good[:-1]).status == "direction"  # no last turn
        assert homework.check("hw3.q10", [MissionLeg(periods=3, zeta_hat=0.5)]).status == "wrong"
        assert homework.check("hw3.q10", [MissionLeg(turn=10.0)] * 4).status == "constraint"
        for bad in ("1/n5,z0.5", "4/n5,znan", 3.0, [1, 2], []):
            assert homework.check("hw3.q10", bad).status == "invalid", bad
    finally:
        homework.reset()


def test_the_docs_say_what_the_code_does():
    """docs/routes.md, "Playing it: mission mode": its snippet runs and says what it shows; its
    numbers are the module's."""
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "docs" / "routes.md").read_text(encoding="utf-8")
    part = text.split("## Playing it: mission mode", 1)[1]
    block = part.split("```python", 1)[1].split("```", 1)[0]
    ns: dict = {}
    exec(compile(block, "docs/routes.md", "exec"), ns)  # noqa: S102 - our own docs
    assert ns["voyage"].passed and isinstance(ns["planned"], se.Route)
    assert '"2/t90,n5,z0.54"' in block and ms.to_link(2, ns["voyage"].legs) == "2/t90,n5,z0.54"
    assert f"more than {ms.MAX_LEGS} legs or {ms.MAX_ROUTE_PERIODS} periods" in " ".join(part.split())
    lvl = ms.level(5)
    b = lvl.course.buoys[0]
    assert lvl.energy_target == pytest.approx(1.1 * ms.least_energy_gait(math.hypot(b.x, b.y))[3])
    assert "within 10 % of the least" in part and len(ms.LEVELS) == 5 and "five levels" in part
