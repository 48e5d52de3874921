"""Mission mode: the game screens of the app (widgets and wiring only).

The physics, the levels, the judge and the link form are in :mod:`saucer_edu.core.missions`;
this module builds the controls a student uses and wires them to the browser-drawn course
(:class:`~saucer_edu.widgets.mission.MissionView`, ``static/mission.js``): a toggle (CSS class
``saucer-mission``) opens a level-select screen; a level shows its goal, its course, a route
builder (add a leg: gait, periods, turn; remove; sail), the score (``saucer-mission-score``)
and "plan it for me", which draws the planner's route beside the student's to compare. A
``?mission=`` link (:func:`saucer_edu.core.missions.parse_link`) opens a level with a route.

Bad input (a number that is not one, a leg the hull does not allow, a forged link) shows a
plain sentence in the panel's message (``saucer-mission-message``) and the panel keeps its
last good state.
"""

from __future__ import annotations

import html
import math
from collections.abc import Callable
from urllib.parse import parse_qsl, urlencode

import ipywidgets as W

from .core import missions as ms
from .widgets.guard import name_for_messages as _named
from .widgets.mission import MissionView, pack_path

__all__ = ["MissionMode", "course_json", "split_query"]


def course_json(lvl: ms.Level) -> dict:
    """What :class:`~saucer_edu.widgets.mission.MissionView` draws of a level: its course,
    the hull and the actuator."""
    robot = ms.mission_robot()
    c = lvl.course
    a, b = robot.semi_axes or (1.0, 1.0)
    return {
        "title": f"Level {lvl.number}: {lvl.title}",
        "buoys": [{"x": q.x, "y": q.y, "radius": q.radius} for q in c.buoys],
        "gates": [{"x": g.x, "y": g.y, "direction": g.direction, "posts": g.posts.tolist()} for g in c.gates],
        "dock": None
        if c.dock is None
        else {"x": c.dock.x, "y": c.dock.y, "heading": c.dock.heading, "radius": c.dock.radius},
        "hull": [float(a), float(b)],
        "actuator_radius": math.sqrt(2.0 * robot.j / robot.m),
        "post_radius": ms.POST_RADIUS,
    }


def split_query(query: str) -> tuple[str, str | None]:
    """``(the query without its mission parameter, the mission value or None)``.

    ``"preset=x&mission=2/t90,n5,z0.5"`` -> ``("preset=x", "2/t90,n5,z0.5")``. A link with
    more than one ``mission`` gives the first; the app refuses none of the rest here. A query
    without ``mission`` comes back unchanged.
    """
    q = query[1:] if query.startswith("?") else query
    if "mission" not in q:
        return query, None  # as it came: the app reads it (and refuses it) as before
    pairs = parse_qsl(q, keep_blank_values=True)
    rest = [(k, v) for k, v in pairs if k != "mission"]
    mission = next((v for k, v in pairs if k == "mission"), None)
    return urlencode(rest, safe="/,:"), mission


def _plain_name(text: str) -> str:
    """Core field names as the panel labels them."""
    return text.replace("zeta_hat", "ζ̂").replace("phi_hat", "φ̂")


CurrentGait = Callable[[], object]


class MissionMode(W.VBox):
    """The mission mode: toggle, level select, course, route builder, score.

    Parameters
    ----------
    current_state : callable, optional
        Returns the app's current state (an object with ``gait``, ``phi_hat``, ``k``); then
        the gait list offers "the app's current gait" (a smooth start only: the other gaits
        do not start from rest).
    """

    def __init__(self, current_state: CurrentGait | None = None) -> None:
        self._current = current_state
        self._level: ms.Level | None = None
        self._legs: list[ms.MissionLeg] = []
        self._voyage: ms.Voyage | None = None
        self._planned: ms.Voyage | None = None
        self._buoy: tuple[float, float] | None = None

        self.toggle = _named(
            W.ToggleButton(
                value=False,
                icon="flag-checkered",
                description="Mission mode",
                tooltip="games: reach buoys, pass gates, dock, with routes you build",
                layout=W.Layout(width="auto"),
            ),
            "mission mode",
        )
        self.toggle.add_class("saucer-mission")
        self.toggle.observe(self._toggled, "value")

        #: the screens are built when mission mode is first opened: until then the panel is
        #: a handful of widget models (the toggle and an empty box), not some eighty
        self._built = False
        self._auto = W.Layout(width="auto")
        self.screen = W.VBox([])
        super().__init__([self.toggle, self.screen], layout=W.Layout(width="100%"))
        self.add_class("saucer-mission-panel")

    def _build(self) -> None:
        """The level-select and level screens (once)."""
        if self._built:
            return
        self._built = True
        # ---- level select
        self.level_buttons = []
        for lvl in ms.LEVELS:
            b = _named(
                W.Button(description=f"{lvl.number}. {lvl.title}", tooltip=lvl.goal, layout=self._auto),
                f"level {lvl.number}",
            )
            b.add_class(f"saucer-mission-level-{lvl.number}")
            b.on_click(lambda _b, n=lvl.number: self.open_level(n))
            self.level_buttons.append(b)
        items = "".join(
            f"<li><b>{lvl.number}. {html.escape(lvl.title)}</b>: {html.escape(lvl.goal)}</li>"
            for lvl in ms.LEVELS
        )
        robot = ms.mission_robot()
        a, b_ = robot.semi_axes or (1.0, 1.0)
        self.select_text = W.HTML(
            "<h2 class='saucer-mission-heading'>Choose a level</h2>"
            f"<ol class='saucer-mission-goals'>{items}</ol>"
            f"<p>Every level sails the same robot: an ellipse of semi-axes {a:g} m and "
            f"{b_:g} m, neutrally buoyant in water, its rail along the long axis, at "
            f"ω = {ms.OMEGA:g} rad/s (one period {2 * math.pi / ms.OMEGA:.2f} s).</p>"
        )
        self.select_screen = W.VBox(
            [self.select_text, W.HBox(self.level_buttons, layout=W.Layout(flex_flow="row wrap"))]
        )
        self.select_screen.add_class("saucer-mission-select")

        # ---- level screen
        self.goal = W.HTML()
        self.goal.add_class("saucer-mission-goal")
        self.view = MissionView(layout=W.Layout(width="100%"), period=2 * math.pi / ms.OMEGA)
        self.view.add_class("saucer-mission-view-widget")
        self.gait = _named(
            W.Dropdown(
                options=self._gait_options(),
                value=0,
                description="gait",
                layout=W.Layout(width="auto", max_width="100%"),
            ),
            "gait",
        )
        self.gait.add_class("saucer-mission-gait")
        self.zeta = _named(
            W.Text(value="0.5", description="ζ̂ [m]", layout=W.Layout(width="11em")), "amplitude ζ̂"
        )
        self.zeta.add_class("saucer-mission-zeta")
        self.periods = _named(
            W.Text(value="5", description="periods", layout=W.Layout(width="11em")), "periods"
        )
        self.periods.add_class("saucer-mission-periods")
        self.turn = _named(W.Text(value="0", description="turn [°]", layout=W.Layout(width="11em")), "turn")
        self.turn.add_class("saucer-mission-turn")
        self.add_button = self._button(
            "Add leg", "saucer-mission-add", "plus", "add a leg: first the turn at rest, then the periods"
        )
        self.add_button.on_click(lambda _b: self.add_leg_from_fields())
        self.legs_html = W.HTML()
        self.legs_html.add_class("saucer-mission-legs")
        self.remove_choice = _named(
            W.Dropdown(options=[("no legs", -1)], value=-1, description="leg", layout=W.Layout(width="auto")),
            "leg to remove",
        )
        self.remove_choice.add_class("saucer-mission-remove-choice")
        self.remove_button = self._button(
            "Remove leg", "saucer-mission-remove", "minus", "remove the chosen leg"
        )
        self.remove_button.on_click(lambda _b: self.remove_leg(self.remove_choice.value))
        self.clear_button = self._button("Clear route", "saucer-mission-clear", "trash", "remove every leg")
        self.clear_button.on_click(lambda _b: self.set_legs([]))
        self.sail_button = self._button(
            "Sail", "saucer-mission-sail", "play", "sail the route on this course and score it"
        )
        self.sail_button.on_click(lambda _b: self.sail())
        self.plan_button = self._button(
            "Plan it for me",
            "saucer-mission-plan",
            "magic",
            "the route planner's route for this course, to compare",
        )
        self.plan_button.on_click(lambda _b: self.plan())
        self.back_button = self._button("Levels", "saucer-mission-levels", "list", "back to the level select")
        self.back_button.on_click(lambda _b: self.show_levels())
        self.score = W.HTML()
        self.score.add_class("saucer-mission-score")
        self.message = W.HTML()
        self.message.add_class("saucer-mission-message")
        self.link = W.HTML()
        self.link.add_class("saucer-mission-link")
        wrap = W.Layout(flex_flow="row wrap", align_items="center")
        builder = W.VBox(
            [
                W.HTML(
                    "<b>Your route</b> — a leg turns the body at rest (one period; a positive "
                    "turn is anticlockwise), then runs whole periods of a smooth start of "
                    "amplitude ζ̂ (negative: backwards)."
                ),
                W.HBox([self.gait], layout=wrap),
                W.HBox([self.zeta, self.periods, self.turn, self.add_button], layout=wrap),
                self.legs_html,
                W.HBox([self.remove_choice, self.remove_button, self.clear_button], layout=wrap),
                W.HBox([self.sail_button, self.plan_button, self.back_button], layout=wrap),
            ]
        )
        builder.add_class("saucer-mission-builder")
        self.level_screen = W.VBox([self.goal, self.view, self.message, self.score, builder, self.link])
        self.level_screen.add_class("saucer-mission-level")
        self._show_legs()

    # ------------------------------------------------------------------ building
    def _button(self, text: str, cls: str, icon: str, tip: str) -> W.Button:
        b = _named(W.Button(description=text, icon=icon, tooltip=tip, layout=self._auto), text)
        b.add_class(cls)
        return b

    def _gait_options(self) -> list[tuple[str, int]]:
        opts = [(label, i) for i, (label, _ph, _k) in enumerate(ms.GAITS)]
        if self._current is not None:
            opts.append(("the app's current gait (a smooth start)", len(ms.GAITS)))
        return opts

    def _gait_params(self) -> tuple[float, int]:
        """(phi_hat, k) of the chosen gait; ``ValueError`` for an app gait that cannot be a leg."""
        i = self.gait.value
        if 0 <= i < len(ms.GAITS):
            return ms.GAITS[i][1], ms.GAITS[i][2]
        s = self._current() if self._current is not None else None
        gait = getattr(s, "gait", None)
        if gait != "smooth":
            raise ValueError(
                f"the app's gait is {gait!r}: only a smooth start joins legs at rest (a zigzag "
                "or tumbling would have to jump into motion); switch the app to smooth start "
                "or choose a gait of the list"
            )
        return float(s.phi_hat), int(s.k)  # type: ignore[attr-defined]

    # ------------------------------------------------------------------ screens
    def _toggled(self, change) -> None:
        self._build()
        if change["new"]:
            self.screen.children = [self.level_screen if self._level else self.select_screen]
        else:
            self.screen.children = []

    def show_levels(self) -> None:
        """The level-select screen."""
        self._build()
        self.toggle.value = True
        self.screen.children = [self.select_screen]

    def open_level(self, number: int, legs: list[ms.MissionLeg] | None = None) -> None:
        """Open level ``number`` with a route (default: none)."""
        self._build()
        try:
            lvl = ms.level(number)
        except ValueError as e:
            self._error(str(e))
            return
        self._open(lvl, legs or [], None)

    def _open(self, lvl: ms.Level, legs: list[ms.MissionLeg], buoy) -> None:
        self._build()
        self._level, self._buoy = lvl, buoy
        self._legs = list(legs)
        self._voyage = self._planned = None
        self.goal.value = (
            f"<h2 class='saucer-mission-heading'>Level {lvl.number}: "
            f"{html.escape(lvl.title)}</h2><p><b>Goal:</b> {html.escape(lvl.goal)}"
            f"</p><p><b>Task:</b> {html.escape(lvl.task)}</p>"
        )
        self.message.value = ""
        self.score.value = "<p>Build a route, then press <b>Sail</b>.</p>"
        with self.view.hold_sync():
            self.view.course = course_json(lvl)
            self.view.path, self.view.path_samples = b"", 0
            self.view.plan, self.view.plan_samples = b"", 0
            self.view.status = f"Level {lvl.number}: {lvl.title}. {lvl.task}"
        self._show_legs()
        self.toggle.value = True
        self.screen.children = [self.level_screen]

    # ------------------------------------------------------------------ the route
    def _show_legs(self) -> None:
        if not self._legs:
            self.legs_html.value = "<p class='saucer-mission-empty'>No legs yet.</p>"
            self.remove_choice.options = [("no legs", -1)]
        else:
            items = "".join(f"<li>{html.escape(_leg_text(leg))}</li>" for leg in self._legs)
            self.legs_html.value = f"<ol>{items}</ol>"
            self.remove_choice.options = [(f"leg {i + 1}", i) for i in range(len(self._legs))]
        self.remove_choice.value = self.remove_choice.options[-1][1]
        self._show_link()

    def _show_link(self) -> None:
        if self._level is None:
            self.link.value = ""
            return
        try:
            text = ms.to_link(self._level.number, self._legs, self._buoy)
        except ValueError:
            text = str(self._level.number)
        q = html.escape(urlencode({"mission": text}, safe="/,"), quote=True)
        self.link.value = (
            f'<a class="saucer-mission-share" href="?{q}" target="_blank" '
            f'rel="noopener">Link to this challenge</a> '
            f'<code style="word-break:break-all">?{q}</code>'
        )

    def add_leg_from_fields(self) -> None:
        """Read the builder's fields into a new leg (a message if they are bad)."""
        self._build()
        try:
            leg = ms.MissionLeg(
                turn=_number("turn", self.turn.value),
                periods=_whole("periods", self.periods.value),
                zeta_hat=_number("zeta_hat", self.zeta.value),
                **dict(zip(("phi_hat", "k"), self._gait_params(), strict=True)),
            )
            ms._legs([*self._legs, leg])
        except ValueError as e:
            self._error(f"Leg not added: {_plain_name(str(e))}")
            return
        self._legs.append(leg)
        self.message.value = ""
        self._show_legs()

    def add_leg(self, leg: ms.MissionLeg) -> None:
        """Add a leg from code."""
        self._build()
        try:
            ms._legs([*self._legs, leg])
        except ValueError as e:
            self._error(f"Leg not added: {e}")
            return
        self._legs.append(leg)
        self._show_legs()

    def remove_leg(self, index: int) -> None:
        """Remove leg ``index`` (0-based)."""
        self._build()
        if not 0 <= index < len(self._legs):
            self._error("There is no leg to remove.")
            return
        del self._legs[index]
        self.message.value = ""
        self._show_legs()

    def set_legs(self, legs: list[ms.MissionLeg]) -> None:
        """Replace the route."""
        self._build()
        self._legs = list(legs)
        self._show_legs()

    @property
    def legs(self) -> tuple[ms.MissionLeg, ...]:
        """The student's route."""
        return tuple(self._legs)

    @property
    def voyage(self) -> ms.Voyage | None:
        """The last sailed route (:class:`~saucer_edu.core.missions.Voyage`)."""
        return self._voyage

    @property
    def planned(self) -> ms.Voyage | None:
        """The planner's route, sailed, after "plan it for me"."""
        return self._planned

    @property
    def level(self) -> ms.Level | None:
        """The open level."""
        return self._level

    # ------------------------------------------------------------------ sailing
    def sail(self) -> None:
        """Sail the route on the level's course: simulate, judge, score, draw."""
        self._build()
        if self._level is None:
            self._error("Choose a level first.")
            return
        if not self._legs:
            self._error("The route has no legs: add one, then sail.")
            return
        try:
            v = ms.sail(self._level, self._legs)
        except ValueError as e:
            self._error(f"Cannot sail this route: {e}")
            return
        except Exception as e:  # noqa: BLE001 - the app must keep working
            self._error(f"Cannot sail this route ({type(e).__name__}).")
            return
        self._voyage = v
        self.message.value = ""
        data, n = pack_path(v.trajectory)
        with self.view.hold_sync():
            self.view.path, self.view.path_samples = data, n
            self.view.status = _verdict_words(v)
        self._show_score()

    def plan(self) -> None:
        """Sail the planner's route on this level and draw it beside the student's."""
        self._build()
        if self._level is None:
            self._error("Choose a level first.")
            return
        try:
            route = ms.planner_route(self._level)
            legs = ms.planned_legs(route)
            v = ms.sail_route(self._level, legs, route.controls, route.periods)
        except ValueError as e:
            self._error(f"The planner cannot plan this course: {e}")
            return
        self._planned = v
        data, n = pack_path(v.trajectory)
        with self.view.hold_sync():
            self.view.plan, self.view.plan_samples = data, n
            self.view.status = "The planner's route: " + _verdict_words(v)
        self._show_score()

    def _show_score(self) -> None:
        rows = []
        for who, v in (("Your route", self._voyage), ("Planner's route", self._planned)):
            if v is None:
                continue
            verdict = "passed" if v.passed else "not yet"
            checks = "".join(f"<li>{'✓' if c.passed else '✗'} {html.escape(c.text)}</li>" for c in v.checks)
            legs = ""
            if who == "Planner's route":
                legs = "<p>Its legs: " + html.escape("; ".join(_leg_text(x) for x in v.legs)) + "</p>"
            rows.append(
                f"<div class='saucer-mission-result' data-passed='{str(v.passed).lower()}'>"
                f"<p><b>{who}: {verdict}.</b> Time <span class='saucer-mission-time'>"
                f"{v.score.time:.1f}</span> s, energy <span class='saucer-mission-energy'>"
                f"{v.score.energy / 1e3:.1f}</span> kJ/m (the kinetic energy the actuator "
                f"supplies and takes back; nothing is lost in the ideal fluid).</p>"
                f"<ul>{checks}</ul>{legs}</div>"
            )
        lvl = self._level
        if lvl is not None and lvl.lesson and self._voyage is not None and self._voyage.passed:
            # the lesson answers the task's question: said once the student's own route passed
            rows.append(
                "<p class='saucer-mission-lesson'><b>What this level shows:</b> "
                f"{html.escape(lvl.lesson)}</p>"
            )
        self.score.value = "".join(rows)

    # ------------------------------------------------------------------ links and errors
    def apply_link(self, text: str) -> None:
        """Open the level and the route a ``?mission=`` value names (and sail the route);
        a bad value shows a message and changes nothing."""
        self._build()
        try:
            link = ms.parse_link(text)
        except ValueError as e:
            self.toggle.value = True
            if self._level is None:
                self.screen.children = [self.select_screen, self.message]
            self._error(f"Mission link not applied: {e}")
            return
        self._open(link.level, list(link.legs), link.buoy)
        if link.legs:
            self.sail()

    def _error(self, text: str) -> None:
        self._build()
        self.message.value = f"<p role='alert'>⚠ {html.escape(text)}</p>"


def _number(name: str, text: str) -> float:
    try:
        x = float(str(text).strip())
    except ValueError:
        raise ValueError(f"{name} must be a number, got {text!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{name} must be finite, got {text!r}")
    return x


def _whole(name: str, text: str) -> int:
    x = _number(name, text)
    if not x.is_integer():
        raise ValueError(f"{name} must be a whole number, got {text!r}")
    return int(x)


def _leg_text(leg: ms.MissionLeg) -> str:
    parts = []
    if leg.turn:
        parts.append(f"turn {leg.turn:+.1f}°".replace("-", "−"))
    if leg.periods:
        parts.append(
            f"{leg.periods} period{'s' if leg.periods != 1 else ''} at ζ̂ = "
            f"{leg.zeta_hat:.3g} m (φ̂ = {leg.phi_hat:.3g} rad, k = {leg.k})".replace("-", "−")
        )
    return ", then ".join(parts)


def _verdict_words(v: ms.Voyage) -> str:
    head = "Passed" if v.passed else "Not yet"
    return (
        f"{head}. "
        + " ".join(c.text for c in v.checks)
        + f" Time {v.score.time:.0f} s, energy {v.score.energy / 1e3:.0f} kJ/m."
    )
