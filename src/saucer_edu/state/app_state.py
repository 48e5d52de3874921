"""The app's state: every parameter a student can set, validated, and its URL form.

Pure Python on top of :mod:`saucer_edu.core` (no widgets): the dashboards, the URL query
string and the tests all go through :class:`AppState`. Values arriving from a browser are
untrusted; :meth:`AppState.from_mapping` and :meth:`AppState.replace` check every one
(type, finiteness, bounds) and raise ``ValueError`` with a plain message. The paper's
presets (:func:`preset_state`) are states too.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING
from urllib.parse import parse_qsl, urlencode

from .. import core
from ..core import examples
from .registry import CHOICES, HARMONICS, MAX_TEXT, PARAMS, STATE_NAMES, parse_bool, parse_choice


@dataclass(frozen=True, init=False)
class AppState:
    """Every parameter of the app (dimensionless unless ``units == "SI"``).

    The choices are fields; the numbers are those of :data:`PARAMS`, read as attributes
    (``state.phi_hat``; ``state.a``/``state.b`` are the Fourier coefficients as tuples).
    Build states with :meth:`replace` (validated); ``AppState()`` is the default state.
    """

    gait: str = "zigzag"
    robot: str = "lambdas"
    k: int = 3
    units: str = "dimensionless"
    projector: bool = False
    preset: str = field(default="", compare=False)
    #: ``((name, value), ...)`` of the numbers that differ from their defaults, sorted.
    values: tuple[tuple[str, float], ...] = ()

    def __init__(
        self,
        gait: str = "zigzag",
        robot: str = "lambdas",
        k: int = 3,
        units: str = "dimensionless",
        projector: bool = False,
        preset: str = "",
        values: Mapping[str, float] | tuple[tuple[str, float], ...] = (),
    ) -> None:
        # no validation here (code that builds states goes through ``replace``)
        items = dict(values)
        kept = tuple(
            sorted(
                (n, float(x)) for n, x in items.items() if n not in PARAMS or float(x) != PARAMS[n].default
            )
        )
        for name, value in (
            ("gait", gait),
            ("robot", robot),
            ("k", k),
            ("units", units),
            ("projector", projector),
            ("preset", preset),
            ("values", kept),
        ):
            object.__setattr__(self, name, value)

    if TYPE_CHECKING:  # every parameter of PARAMS is an attribute

        def __getattr__(self, name: str) -> float: ...
    else:

        def __getattr__(self, name: str) -> float:
            p = PARAMS.get(name)
            if p is None:
                raise AttributeError(name)
            for n, x in self.__dict__["values"]:
                if n == name:
                    return x
            return p.default

    def __repr__(self) -> str:
        nums = ", ".join(f"{n}={getattr(self, n)!r}" for n in PARAMS)
        return (
            f"AppState(gait={self.gait!r}, robot={self.robot!r}, k={self.k!r}, "
            f"units={self.units!r}, projector={self.projector!r}, {nums})"
        )

    def __getitem__(self, name: str) -> object:
        """Any parameter or choice by name (``state["b3"]``)."""
        if name in PARAMS:
            return getattr(self, name)
        if name in STATE_NAMES and name not in ("values",):
            return getattr(self, name)
        raise KeyError(name)

    @property
    def numbers(self) -> dict[str, float]:
        """``{name: value}`` of every numeric parameter."""
        return {n: getattr(self, n) for n in PARAMS}

    @property
    def a(self) -> tuple[float, ...]:
        """Fourier coefficients :math:`a_1 .. a_6` of :math:`\\zeta_\\tau` (cos terms) [m]."""
        return tuple(getattr(self, f"a{n}") for n in range(1, HARMONICS + 1))

    @property
    def b(self) -> tuple[float, ...]:
        """Fourier coefficients :math:`b_1 .. b_6` of :math:`\\zeta_\\tau` (sin terms) [m]."""
        return tuple(getattr(self, f"b{n}") for n in range(1, HARMONICS + 1))

    # ---- parsing ----------------------------------------------------------------------
    @classmethod
    def from_mapping(cls, values: Mapping[str, object], base: AppState | None = None) -> AppState:
        """Build a state from untrusted ``{name: value}`` (URL query, widget values).

        ``preset=NAME`` is applied first, other keys override it. Unknown keys are
        rejected with a message naming them.
        """
        state = base or cls()
        values = dict(values)
        if "preset" in values:
            state = preset_state(str(values.pop("preset")))
        return state.replace(**values)

    @classmethod
    def from_query(cls, query: str, base: AppState | None = None) -> AppState:
        """Parse a URL query string such as ``gait=zigzag&lambda1=0.3&b1=1``; parameters
        not in it keep their values in ``base`` (the defaults if None)."""
        if len(query) > 4096:
            raise ValueError("the link is too long")
        q = query[1:] if query.startswith("?") else query
        by_key = {p.key: p.name for p in PARAMS.values()}
        pairs = [
            (by_key.get(k, k) if k not in PARAMS else k, v) for k, v in parse_qsl(q, keep_blank_values=True)
        ]
        return cls.from_mapping(dict(pairs), base)

    def replace(self, **changes: object) -> AppState:
        """Validated copy with some parameters changed (values may be untrusted)."""
        clean: dict[str, object] = {}
        nums = dict(self.values)
        for key, value in changes.items():
            if not isinstance(key, str) or len(key) > MAX_TEXT:
                raise ValueError("unknown parameter")
            if key in ("a", "b"):
                seq = list(value) if isinstance(value, list | tuple) else None
                if seq is None or len(seq) != HARMONICS:
                    raise ValueError(f"{key} must hold {HARMONICS} coefficients")
                for n, c in enumerate(seq, start=1):
                    nums[f"{key}{n}"] = PARAMS[f"{key}{n}"].parse(c)
            elif key in PARAMS:
                nums[key] = PARAMS[key].parse(value)
            elif key in CHOICES:
                clean[key] = parse_choice(key, value, CHOICES[key])
            elif key == "projector":
                clean[key] = parse_bool(key, value)
            elif key == "preset":
                clean[key] = str(value)[:MAX_TEXT]
            else:
                shown = key if key.isidentifier() else repr(key)
                raise ValueError(f"unknown parameter {shown!r}")
        return dataclasses.replace(self, values=tuple(nums.items()), **clean)  # type: ignore[arg-type]

    # ---- URL ----------------------------------------------------------------------------
    def to_query(self) -> str:
        """The URL query string that reproduces this state (only what differs from defaults
        plus the gait), e.g. ``gait=zigzag&psi=0.3&b1=1``."""
        d = AppState()
        items: list[tuple[str, str]] = [("gait", self.gait)]
        if self.robot != d.robot:
            items.append(("robot", self.robot))
        for p in PARAMS.values():
            val = getattr(self, p.name)
            if not _same(val, p.default):
                items.append((p.key, _exact(val)))
        for name in ("k", "units", "projector"):
            val = getattr(self, name)
            if val != getattr(d, name):
                items.append((name, _fmt(val)))
        return urlencode(items)

    # ---- physics objects -------------------------------------------------------------------
    def build_robot(self) -> tuple[core.Robot, str]:
        """The robot, and a note for the student ("" when there is nothing to say)."""
        if self.robot == "lambdas":
            if self.lambda1 + self.lambda2 < 1.0:
                return core.Robot.from_lambdas(self.lambda1, self.lambda2), ""
            m = 0.5 * (max(self.lambda1, self.lambda2) + 1.0)
            return (
                core.Robot.from_lambdas(self.lambda1, self.lambda2, actuator_mass=m),
                f"λ₁ + λ₂ ≥ 1: no neutrally buoyant ellipse has these λ; showing a "
                f"heavier body with actuator mass {m:.3g} of the total.",
            )
        if self.robot == "ellipse":
            return core.Robot.from_ellipse(self.mass_ratio, self.aspect, alpha=self.alpha), ""
        return core.Robot(
            M=self.M, m=self.m, mu1=self.mu1, mu2=self.mu2, J_body=self.J_body, J_fluid=self.J_fluid, j=self.j
        ), ""

    def build_gait(self) -> core.ExactGait:
        """The gait these parameters describe (``ValueError`` for an empty gait)."""
        if self.gait == "tumbling":
            return core.Tumbling(xi0=self.xi0, eta0=self.eta0)
        if self.gait == "smooth":
            return core.SmoothStart(psi=self.psi, phi_hat=self.phi_hat, zeta_hat=self.zeta_hat, k=self.k)
        a = {n: c for n, c in enumerate(self.a, start=1) if c}
        b = {n: c for n, c in enumerate(self.b, start=1) if c}
        if not a and not b:
            raise ValueError("all Fourier coefficients are zero: the actuator does not move")
        return core.Zigzag(psi=self.psi, phi_hat=self.phi_hat, a=a, b=b)


def _same(x: object, y: object) -> bool:
    if isinstance(x, float) and isinstance(y, float):
        return math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-12)
    return x == y


def _exact(x: float) -> str:
    """The shortest text that reads back as exactly ``x`` (a link reproduces what is shown)."""
    return repr(float(x) + 0.0)  # + 0.0: no "-0.0"


def _fmt(x: object) -> str:
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def preset_names() -> list[str]:
    """Names of the paper's presets, in lecture order."""
    return list(examples.presets())


#: What the preset buttons say: the names a lecturer uses for the paper's examples.
PRESET_LABELS: dict[str, str] = {
    "ex1-rail-xi": "Ex. 1 · rail along ξ",
    "ex1-rail-eta": "Ex. 1 · rail along η",
    "ex1-sine": "Ex. 1 · sine terms only",
    "ex1-cosine": "Ex. 1 · cosine terms only",
    "ex2-simplest": "Ex. 2 · simplest zigzag",
    "ex3-smooth": "Ex. 3 · smooth start",
    "ex4-small-angle": "Ex. 4 · small body angle",
    "ex5-small-all": "Ex. 5 · small angle and stroke",
    "ex6-engineering": "Ex. 6 · robot in water",
    "tumbling": "Tumbling",
}


def preset_label(name: str) -> str:
    """The button text of a preset (:data:`PRESET_LABELS`; its URL name if it has none)."""
    return PRESET_LABELS.get(name, name)


def preset_tooltip(name: str) -> str:
    """One line shown on hover over a preset button: the example's full title."""
    p = examples.presets().get(name)
    return p.title if p else name


def preset_caption(name: str) -> tuple[str, str] | None:
    """``(title, description)`` of a preset, shown under the preset buttons; None for a name
    that is no preset (``""``: the state is no preset's)."""
    p = examples.presets().get(name)
    return (p.title, p.description) if p else None


def preset_state(name: str) -> AppState:
    """The state of one of :func:`saucer_edu.core.examples.presets`."""
    ps = examples.presets()
    if name not in ps:
        shown = name if len(name) <= MAX_TEXT else name[:MAX_TEXT] + "…"
        raise ValueError(f"unknown preset {shown!r}; choose one of {', '.join(ps)}")
    p = ps[name]
    r, g = p.robot, p.gait
    s: dict[str, object] = {"omega": p.omega, "units": "SI" if p.units == "SI" else "dimensionless"}
    if p.units == "SI":
        a_xi, a_eta = r.semi_axes or (1.0, 0.5)
        s.update(robot="ellipse", mass_ratio=r.m / r.M, aspect=a_xi / a_eta, alpha=a_xi)
    else:
        s.update(robot="lambdas", lambda1=r.lambda1, lambda2=r.lambda2)
    if isinstance(g, core.Tumbling):
        s.update(gait="tumbling", xi0=g.xi0, eta0=g.eta0)
    elif isinstance(g, core.SmoothStart):
        s.update(gait="smooth", psi=g.psi, phi_hat=g.phi_hat, zeta_hat=g.zeta_hat, k=g.k)
    elif isinstance(g, core.Zigzag):
        s.update(
            gait="zigzag",
            psi=g.psi,
            phi_hat=g.phi_hat,
            a=tuple(g.a.get(n, 0.0) for n in range(1, HARMONICS + 1)),
            b=tuple(g.b.get(n, 0.0) for n in range(1, HARMONICS + 1)),
        )
    else:
        raise TypeError(f"preset {name!r} has a gait the app cannot show: {type(g).__name__}")
    return dataclasses.replace(AppState().replace(**s), preset=name)


def most_efficient_state(state: AppState) -> AppState:
    """``state`` with the zigzag of :meth:`core.Zigzag.most_efficient` for its ψ and φ̂
    (harmonics up to :data:`HARMONICS`, effort Σ(aₙ² + bₙ²) = 1); ``ValueError`` for φ̂ = 0."""
    g = core.Zigzag.most_efficient(state.psi, state.phi_hat, terms=HARMONICS)
    return dataclasses.replace(
        state.replace(
            gait="zigzag",
            a=tuple(g.a.get(n, 0.0) for n in range(1, HARMONICS + 1)),
            b=tuple(g.b.get(n, 0.0) for n in range(1, HARMONICS + 1)),
        ),
        preset="",
    )
