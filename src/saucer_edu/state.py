"""The app's state: every parameter a student can set, validated, and its URL form.

Pure Python on top of :mod:`saucer_edu.core` (no widgets): the dashboards, the URL query
string and the tests all go through :class:`AppState`. Values arriving from a browser are
untrusted; :meth:`AppState.from_mapping` and :meth:`AppState.replace` check every one
(type, finiteness, bounds) and raise ``ValueError`` with a plain message.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING
from urllib.parse import parse_qsl, urlencode

import numpy as np

from . import core
from .core import examples

HARMONICS = 6  #: Fourier coefficients a_1..a_6, b_1..b_6 exposed in the app
K_CHOICES = tuple(range(3, 16, 2))  #: odd k of the smooth start
GAITS = ("zigzag", "tumbling", "smooth")
ROBOT_MODES = ("lambdas", "ellipse", "physical")
UNITS = ("dimensionless", "SI")
MAX_TEXT = 64  #: longest accepted text of one value from a URL or a text box


@dataclass(frozen=True)
class Param:
    """One numeric parameter a student can set: everything the app needs to know about it.

    Validation (:meth:`AppState.replace`), the URL form (:meth:`AppState.to_query`), the
    dashboard's slider and text box and the readouts all derive from :data:`PARAMS`; adding
    a parameter is adding one entry there (:func:`register`).

    Parameters
    ----------
    name : str
        Attribute of :class:`AppState` (``state.phi_hat``).
    label : str
        What the student reads beside the control (``"φ̂"``).
    default : float
        Value of the default state.
    bounds : tuple of float
        ``(min, max)`` accepted from any source (URL, text box, slider, code).
    step : float
        Step of the slider.
    groups : tuple of str
        Where the control is shown: ``"robot:<mode>"``, ``"gait:<gait>"``, ``"common"``
        (always) or ``"fourier"`` (the Fourier tabs).
    unit : str
        Unit in SI mode (``"m"``), "" for a dimensionless number.
    url : str
        Key in the URL query string ("" = ``name``).
    fmt : str
        Format of the value in text boxes, links and readouts (``".6g"``).
    slider : tuple of float, optional
        Range of the slider when narrower than ``bounds`` (values beyond it are typed).
    readout : bool
        Show the value among the readouts (``saucer-<name>-value``).
    """

    name: str
    label: str
    default: float
    bounds: tuple[float, float]
    step: float = 0.01
    groups: tuple[str, ...] = ()
    unit: str = ""
    url: str = ""
    fmt: str = ".6g"
    slider: tuple[float, float] | None = None
    readout: bool = False

    @property
    def key(self) -> str:
        """The URL key."""
        return self.url or self.name

    @property
    def slider_range(self) -> tuple[float, float]:
        """``(min, max)`` of the slider."""
        return self.slider or self.bounds

    def format(self, value: float) -> str:
        """The value as the app writes it (text box, link, readout)."""
        return format(value, self.fmt)


_SUB = "₀₁₂₃₄₅₆₇₈₉"
_BIG = (0.0, 1e4)
#: Every numeric parameter, in the order of the controls and of links.
PARAMS: dict[str, Param] = {p.name: p for p in (
    Param("lambda1", "λ₁", 2 / 9, (0.01, 0.98), groups=("robot:lambdas",)),
    Param("lambda2", "λ₂", 1 / 9, (0.01, 0.98), groups=("robot:lambdas",)),
    Param("mass_ratio", "g = m/M", 0.5, (0.05, 5.0), groups=("robot:ellipse",)),
    Param("aspect", "h = α/β", 2.0, (0.2, 5.0), groups=("robot:ellipse",)),
    Param("alpha", "α [m]", 1.5, (0.1, 10.0), groups=("robot:ellipse",), unit="m"),
    Param("M", "M", 1.0, (0.01, 1e4), groups=("robot:physical",), unit="kg", slider=(0.01, 10.0)),
    Param("m", "m", 0.5, (0.01, 1e4), groups=("robot:physical",), unit="kg", slider=(0.01, 10.0)),
    Param("mu1", "μ₁", 0.3, _BIG, groups=("robot:physical",), unit="kg", slider=(0.0, 10.0)),
    Param("mu2", "μ₂", 1.2, _BIG, groups=("robot:physical",), unit="kg", slider=(0.0, 10.0)),
    Param("J_body", "Jᵇ", 0.2, _BIG, groups=("robot:physical",), unit="kg m²", slider=(0.0, 10.0)),
    Param("J_fluid", "Jᶠ", 0.1, _BIG, groups=("robot:physical",), unit="kg m²",
          slider=(0.0, 10.0)),
    Param("j", "j", 0.05, (1e-4, 1e4), groups=("robot:physical",), unit="kg m²",
          slider=(1e-4, 10.0)),
    Param("omega", "ω", 1.0, (0.1, 20.0), step=0.05, groups=("common",), unit="rad/s"),
    Param("psi", "ψ", 0.3, (-math.pi, math.pi), groups=("gait:zigzag", "gait:smooth"), unit="rad"),
    Param("phi_hat", "φ̂", 1.84, (-5.0, 5.0), groups=("gait:zigzag", "gait:smooth"), unit="rad"),
    Param("xi0", "ξ₀", 0.4, (-2.0, 2.0), groups=("gait:tumbling",), unit="m"),
    Param("eta0", "η₀", -0.25, (-2.0, 2.0), groups=("gait:tumbling",), unit="m"),
    Param("zeta_hat", "ζ̂", 0.5, (-2.0, 2.0), groups=("gait:smooth",), unit="m"),
    *(Param(f"{c}{n}", f"{c}{_SUB[n]}", 1.0 if (c, n) == ("b", 1) else 0.0, (-2.0, 2.0),
            groups=("fourier",), unit="m")
      for c in "ab" for n in range(1, HARMONICS + 1)),
    # beyond the paper: a linear drag on the hull (0 = the ideal fluid, the default)
    Param("drag_xi", "drag c_ξ", 0.0, (0.0, 100.0), groups=("drag",), unit="kg/(m s)",
          slider=(0.0, 0.5)),
    Param("drag_eta", "drag c_η", 0.0, (0.0, 100.0), groups=("drag",), unit="kg/(m s)",
          slider=(0.0, 0.5)),
)}

#: The choices (not numbers) of a state: name -> accepted values.
CHOICES: dict[str, tuple] = {"gait": GAITS, "robot": ROBOT_MODES, "k": K_CHOICES, "units": UNITS}


def register(param: Param) -> None:
    """Add a numeric parameter (``ValueError`` if the name is taken or the entry is wrong).

    It is validated, linked, given a control in its groups and, with ``readout=True``, shown
    among the readouts at once; what it does to the physics is up to
    :meth:`AppState.build_robot` / :meth:`AppState.build_gait`.
    """
    if param.name in PARAMS or param.name in CHOICES or not param.name.isidentifier() \
            or param.name in _STATE_NAMES:
        raise ValueError(f"parameter name {param.name!r} is taken or not an identifier")
    lo, hi = param.bounds
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi and lo <= param.default <= hi):
        raise ValueError(f"{param.name}: bounds {param.bounds!r} must hold the default "
                         f"{param.default!r}")
    if any(p.key == param.key for p in PARAMS.values()):
        raise ValueError(f"URL key {param.key!r} is taken")
    PARAMS[param.name] = param


def unregister(name: str) -> None:
    """Remove a parameter added by :func:`register` (the built-in ones stay)."""
    if name in _BUILTIN:
        raise ValueError(f"{name!r} is a built-in parameter")
    PARAMS.pop(name, None)


def params_in(group: str) -> tuple[str, ...]:
    """Names of the parameters shown in ``group`` (e.g. ``"gait:zigzag"``), in order."""
    return tuple(p.name for p in PARAMS.values() if group in p.groups)


def label(name: str) -> str:
    """The label of parameter ``name`` (the name itself for choices)."""
    p = PARAMS.get(name)
    return p.label if p else name


class _Derived(Mapping):
    """A read-only view of one field of every :class:`Param` (kept for older callers)."""

    def __init__(self, get) -> None:
        self._get = get

    def __getitem__(self, key: str):
        return self._get(PARAMS[key])

    def __iter__(self):
        return iter(PARAMS)

    def __len__(self) -> int:
        return len(PARAMS)


#: ``{name: (min, max)}`` of every numeric parameter (derived from :data:`PARAMS`).
BOUNDS: Mapping[str, tuple[float, float]] = _Derived(lambda p: p.bounds)
#: ``{name: label}`` of every numeric parameter (derived from :data:`PARAMS`).
LABELS: Mapping[str, str] = _Derived(lambda p: p.label)


def _num(name: str, value: object) -> float:
    """Parse one untrusted numeric value and check it against its :class:`Param` bounds."""
    lab = label(name)
    if isinstance(value, bool) or value is None:
        raise ValueError(f"{lab}: {value!r} is not a number")
    if isinstance(value, str):
        if len(value) > MAX_TEXT:
            raise ValueError(f"{lab}: the text is too long to be a number")
        try:
            x = float(value.strip().replace("−", "-"))
        except ValueError:
            raise ValueError(f"{lab}: {value!r} is not a number") from None
    elif isinstance(value, int | float | np.integer | np.floating):
        x = float(value)
    else:
        raise ValueError(f"{lab}: {type(value).__name__} is not a number")
    if not math.isfinite(x):
        raise ValueError(f"{lab} must be a finite number, got {value!r}")
    lo, hi = PARAMS[name].bounds
    if not lo <= x <= hi:
        raise ValueError(f"{lab} must be between {lo:g} and {hi:g}, got {x:g}")
    return x


def _choice(name: str, value: object, choices: tuple) -> object:
    if isinstance(value, str) and len(value) > MAX_TEXT:
        raise ValueError(f"{name}: the text is too long")
    if name == "k":
        try:
            value = int(float(value))  # type: ignore[arg-type]
        except (TypeError, ValueError):
            raise ValueError(f"k must be an odd integer from 3 to 15, got {value!r}") from None
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(str, choices))}, got {value!r}")
    return value


def _bool(name: str, value: object) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.lower() in ("1", "true", "yes", "on"):
        return True
    if isinstance(value, str) and value.lower() in ("0", "false", "no", "off", ""):
        return False
    raise ValueError(f"{name} must be true or false, got {value!r}")


_STATE_NAMES = frozenset({"gait", "robot", "k", "units", "projector", "preset", "values", "a", "b"})
_BUILTIN = frozenset(PARAMS)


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

    def __init__(self, gait: str = "zigzag", robot: str = "lambdas", k: int = 3,
                 units: str = "dimensionless", projector: bool = False, preset: str = "",
                 values: Mapping[str, float] | tuple[tuple[str, float], ...] = ()) -> None:
        # no validation here (code that builds states goes through ``replace``)
        items = dict(values)
        kept = tuple(sorted((n, float(x)) for n, x in items.items()
                            if n not in PARAMS or float(x) != PARAMS[n].default))
        for name, value in (("gait", gait), ("robot", robot), ("k", k), ("units", units),
                            ("projector", projector), ("preset", preset), ("values", kept)):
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
        return (f"AppState(gait={self.gait!r}, robot={self.robot!r}, k={self.k!r}, "
                f"units={self.units!r}, projector={self.projector!r}, {nums})")

    def __getitem__(self, name: str) -> object:
        """Any parameter or choice by name (``state["b3"]``)."""
        if name in PARAMS:
            return getattr(self, name)
        if name in _STATE_NAMES and name not in ("values",):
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
        pairs = [(by_key.get(k, k) if k not in PARAMS else k, v)
                 for k, v in parse_qsl(q, keep_blank_values=True)]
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
                    nums[f"{key}{n}"] = _num(f"{key}{n}", c)
            elif key in PARAMS:
                nums[key] = _num(key, value)
            elif key in CHOICES:
                clean[key] = _choice(key, value, CHOICES[key])
            elif key == "projector":
                clean[key] = _bool(key, value)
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
            return (core.Robot.from_lambdas(self.lambda1, self.lambda2, actuator_mass=m),
                    f"λ₁ + λ₂ ≥ 1: no neutrally buoyant ellipse has these λ; showing a "
                    f"heavier body with actuator mass {m:.3g} of the total.")
        if self.robot == "ellipse":
            return core.Robot.from_ellipse(self.mass_ratio, self.aspect, alpha=self.alpha), ""
        return core.Robot(M=self.M, m=self.m, mu1=self.mu1, mu2=self.mu2, J_body=self.J_body,
                          J_fluid=self.J_fluid, j=self.j), ""

    def build_gait(self) -> core.ExactGait:
        """The gait these parameters describe (``ValueError`` for an empty gait)."""
        if self.gait == "tumbling":
            return core.Tumbling(xi0=self.xi0, eta0=self.eta0)
        if self.gait == "smooth":
            return core.SmoothStart(psi=self.psi, phi_hat=self.phi_hat, zeta_hat=self.zeta_hat,
                                    k=self.k)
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
        s.update(gait="zigzag", psi=g.psi, phi_hat=g.phi_hat,
                 a=tuple(g.a.get(n, 0.0) for n in range(1, HARMONICS + 1)),
                 b=tuple(g.b.get(n, 0.0) for n in range(1, HARMONICS + 1)))
    else:
        raise TypeError(f"preset {name!r} has a gait the app cannot show: {type(g).__name__}")
    return dataclasses.replace(AppState().replace(**s), preset=name)


@dataclass(frozen=True, eq=False)
class Summary:
    """Everything the dashboard shows for one state, computed by :mod:`saucer_edu.core`."""

    state: AppState
    robot: core.Robot
    gait: core.ExactGait
    trajectory: core.Trajectory  #: exact gait over ``periods`` periods (closed forms + quadrature)
    mean_velocity: np.ndarray  #: closed form [length/time]
    speed: float
    direction_deg: float  #: angle of the mean velocity from the X axis [deg]
    energy_ratio: float  #: <|V~*|^2> / |V*|^2
    simulated_mean_velocity: np.ndarray  #: from integrating the equations of motion
    agreement: float  #: |closed form - simulation| / |closed form|
    inertial_radius: float  #: max |X0| over the period
    note: str = ""
    #: displacement of the centroid over one period (:func:`core.shape_space.displacement_per_period`)
    displacement: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(2))
    #: the whole kinetic-energy budget (:func:`core.energy.energy_budget`); None if it failed
    budget: core.energy.EnergyBudget | None = None
    #: with drag (beyond the paper): the speed over each of :data:`DRAG_PERIODS` periods from
    #: rest, body angle held (:func:`core.drag.mean_velocity_per_period`); None without drag
    drag_speeds: np.ndarray | None = None
    #: with drag: the speed after long times (:func:`core.steady_mean_velocity`); None if none
    drag_steady: float | None = None

    @property
    def drag(self) -> core.LinearDrag | None:
        """The drag of the state (None for the ideal fluid)."""
        return _drag_of(self.state)

    @property
    def displacement_length(self) -> float:
        """:math:`|\\Delta\\mathbf X|` over one period [length]."""
        return float(np.hypot(*self.displacement))

    @property
    def displacement_deg(self) -> float:
        """Direction of the displacement, counter-clockwise from the lab X axis [deg]
        (0 when there is none)."""
        d = self.displacement + 0.0  # no "-0": a displacement along -X is at 180°
        return float(np.degrees(np.arctan2(d[1], d[0]))) if self.displacement_length > 0 else 0.0

    @property
    def kinetic_energy_ratio(self) -> float:
        """:attr:`core.energy.EnergyBudget.kinetic_energy_ratio`, dimensionless (nan if unknown)."""
        return self.budget.kinetic_energy_ratio if self.budget is not None else math.nan

    @property
    def length_unit(self) -> str:
        return "m" if self.state.units == "SI" else ""

    @property
    def velocity_unit(self) -> str:
        return "m/s" if self.state.units == "SI" else ""


DRAG_PERIODS = 60  #: periods from rest the drag readout and chart follow


def _drag_of(state: AppState) -> core.LinearDrag | None:
    if state.drag_xi == 0.0 and state.drag_eta == 0.0:
        return None
    return core.LinearDrag(xi=state.drag_xi, eta=state.drag_eta)


def _with_drag(robot: core.Robot, gait: core.ExactGait, omega: float,
               drag: core.LinearDrag | None) -> tuple[np.ndarray | None, float | None]:
    if drag is None:
        return None, None
    per = core.mean_velocity_per_period(robot, gait, omega, drag, DRAG_PERIODS)
    try:
        steady: float | None = float(np.hypot(*core.steady_mean_velocity(robot, gait, omega,
                                                                          drag)))
    except ValueError:  # the drag does not damp every direction along this gait
        steady = None
    return np.hypot(per[:, 0], per[:, 1]), steady


def evaluate(state: AppState, periods: int = 1, samples: int = 501) -> Summary:
    """Compute what the dashboard shows for ``state`` (``ValueError`` for bad input).

    The view gets one period (it continues the motion over later periods by the rigid
    motion of the body over one period), sampled on a period-aligned grid so that the
    quadrature is one inverse FFT.
    """
    robot, note = state.build_robot()
    gait = state.build_gait()
    w = state.omega
    traj = core.exact_trajectory(robot, gait, w, periods=periods, samples=samples)
    v = gait.mean_velocity(robot, w)
    sim = core.simulate(robot, gait, w, periods=1, samples=3)
    vs = sim.mean_velocity()
    speed = float(np.hypot(*v))
    scale = max(speed, 1e-300)
    agreement = float(np.hypot(*(vs - v))) / scale if speed > 0 else float(np.hypot(*vs))
    try:
        budget: core.energy.EnergyBudget | None = core.energy.energy_budget(robot, gait, w)
    except ValueError:  # a quadrature that does not converge: the readout says "not known"
        budget = None
    drag_speeds, drag_steady = _with_drag(robot, gait, w, _drag_of(state))
    return Summary(
        state=state, robot=robot, gait=gait, trajectory=traj, mean_velocity=v, speed=speed,
        direction_deg=float(np.degrees(np.arctan2(v[1], v[0]))) if speed > 0 else 0.0,
        energy_ratio=gait.energy_ratio(robot), simulated_mean_velocity=vs, agreement=agreement,
        inertial_radius=float(np.max(np.hypot(traj.X0, traj.Y0))), note=note,
        displacement=np.asarray(core.shape_space.displacement_per_period(robot, gait, w),
                                dtype=float),
        budget=budget, drag_speeds=drag_speeds, drag_steady=drag_steady,
    )


# ---- readouts ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Readout:
    """One line of the readouts: its CSS key (``saucer-<key>``), label and text.

    ``text(summary)`` gives the number as shown; ``unit(summary)`` the unit after it ("" for
    none). ``when(summary)`` says whether the line is shown at all.
    """

    key: str
    label: str
    text: Callable[[Summary], str]
    unit: Callable[[Summary], str] = lambda s: ""
    when: Callable[[Summary], bool] = lambda s: True


def _energy_text(s: Summary) -> str:
    return "∞ (no mean motion)" if not math.isfinite(s.energy_ratio) else f"{s.energy_ratio:.5g}"


def _displacement_text(s: Summary) -> str:
    unit = f" {s.length_unit}" if s.length_unit else ""
    if s.speed == 0.0:  # the closed form has no mean motion; the quadrature's is round-off
        return f"0{unit} (no mean motion)"
    deg = s.displacement_deg + 0.0
    return f"{s.displacement_length:.6g}{unit} at {deg:.4g}°"


def _ke_ratio_text(s: Summary) -> str:
    c = s.kinetic_energy_ratio
    if s.speed == 0.0:  # the closed form has no mean motion (the quadrature's is round-off)
        return "∞ (no mean motion)"
    if math.isnan(c):
        return "not known (quadrature did not converge)"
    return "∞ (no mean motion)" if math.isinf(c) else f"{c:.5g}"


def _drag_text(s: Summary) -> str:
    v = s.drag_speeds
    if v is None:
        return ""
    n = v.size
    near = s.drag_steady is not None and abs(v[-1] - s.drag_steady) <= 1e-3 * max(
        s.drag_steady, 1e-12 * float(v[0]))
    trend = "settled" if near else "decaying" if v[-1] < v[-2] else "growing"
    if s.drag_steady is None:
        steady = "none"
    elif s.drag_steady <= 1e-12 * max(float(v[0]), s.speed):  # isotropic drag: round-off
        steady = "0"
    else:
        steady = f"{s.drag_steady:.4g}"
    return (f"{v[0]:.4g} (period 1) → {v[9]:.4g} (10) → {v[-1]:.4g} ({n}), {trend}; "
            f"after long times {steady}")


def _velocity_text(s: Summary) -> str:
    v = s.mean_velocity + 0.0  # no "-0" on screen
    return f"({v[0]:.6g}, {v[1]:.6g})"


#: The readouts, in the order shown. Parameters with ``readout=True`` follow them.
READOUTS: tuple[Readout, ...] = (
    Readout("mean-speed", "mean speed |V̄*|", lambda s: f"{s.speed:.6g}", lambda s: s.velocity_unit),
    Readout("mean-velocity", "mean velocity", _velocity_text, lambda s: s.velocity_unit),
    Readout("mean-direction", "direction", lambda s: f"{s.direction_deg:.5g}", lambda s: "°"),
    Readout("energy-ratio", "energy ratio ⟨|Ṽ*|²⟩/|V̄*|²", _energy_text),
    Readout("displacement", "displacement per period", _displacement_text),
    # the key (and so the CSS hook saucer-cost-of-transport) is kept for links and tests; the
    # quantity is a kinetic-energy ratio, not an engineer's cost of transport (core.energy)
    Readout("cost-of-transport", "kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²)", _ke_ratio_text),
    Readout("lambda1-value", "λ₁", lambda s: f"{s.robot.lambda1:.6g}"),
    Readout("lambda2-value", "λ₂", lambda s: f"{s.robot.lambda2:.6g}"),
    Readout("Lambda", "Λ = λ₂ − λ₁", lambda s: f"{s.robot.Lambda:.6g}"),
    Readout("agreement", "closed form vs simulation", lambda s: f"{s.agreement:.2e}",
            lambda s: "relative"),
    Readout("frequency", "frequency f = ω/2π", lambda s: f"{s.state.omega / (2 * math.pi):.5g}",
            lambda s: "Hz", lambda s: s.state.units == "SI"),
    Readout("drag-speed", "with drag: speed over each period", _drag_text,
            lambda s: s.velocity_unit, lambda s: s.drag_speeds is not None),
)


def readouts(summary: Summary) -> list[tuple[str, str, str, str]]:
    """``[(key, label, text, unit), ...]`` of what the readouts show for ``summary``: the
    lines of :data:`READOUTS`, then the parameters registered with ``readout=True``."""
    rows = [(r.key, r.label, r.text(summary), r.unit(summary)) for r in READOUTS if r.when(summary)]
    si = summary.state.units == "SI"
    rows += [(f"{p.name}-value", p.label, p.format(getattr(summary.state, p.name)),
              p.unit if si else "") for p in PARAMS.values() if p.readout]
    return rows


def readout_texts(summary: Summary) -> dict[str, str]:
    """``{key: text}`` of :func:`readouts` (what a test or a client compares with)."""
    return {key: text for key, _, text, _ in readouts(summary)}


# ---- data of the browser-drawn panels -----------------------------------------------------
SHAPE_GRID = 64  #: cells of the shape-space panel's region along each axis
SHAPE_SAMPLES = 257  #: vertices of the loop sent to the shape-space panel


@dataclass(frozen=True)
class ShapePanel:
    """What the shape-space panel draws for one state (all from :mod:`saucer_edu.core`).

    ``loop`` is one period of :func:`core.shape_space.shape_loop`, uniform in τ from 0 to 2π
    (the panel's dot is at τ = 2π × the animation's fraction of a period); ``region`` is
    :func:`core.shape_space.shape_space_field` on a :data:`SHAPE_GRID` grid. ``message``
    is set instead when the gait has no loop (tumbling).
    """

    loop: core.shape_space.ShapeLoop | None
    region: core.shape_space.ShapeField | None
    psi: float
    displacement: np.ndarray  #: over one period, lab axes [length]
    displacement_text: str
    length_unit: str
    message: str = ""


def shape_panel(summary: Summary) -> ShapePanel:
    """The shape-space panel's data for ``summary`` (a message for gaits without a loop)."""
    s = summary
    disp = _displacement_text(s)
    if not isinstance(s.gait, core.Zigzag):
        return ShapePanel(None, None, 0.0, s.displacement, disp, s.length_unit, message=(
            "Tumbling has no loop in shape space: the body angle φ = −τ winds by −2π every "
            "period and the actuator circles instead of sliding on a rail."))
    loop = core.shape_space.shape_loop(s.gait, SHAPE_SAMPLES)
    region = core.shape_space.shape_space_field(s.robot, s.gait, n_phi=SHAPE_GRID,
                                                n_zeta=SHAPE_GRID, samples=SHAPE_SAMPLES)
    return ShapePanel(loop, region, float(s.gait.psi), s.displacement, disp, s.length_unit)


@dataclass(frozen=True)
class Series:
    """One series of a browser-drawn chart: ``y`` against ``x`` (bars: ``x`` unused)."""

    name: str  #: legend text
    x: np.ndarray
    y: np.ndarray
    style: str = "line"  #: "line", "point" or "bar"
    color: str = "blue"  #: an Okabe-Ito colour name (js/shared/theme.js ``OI``)


@dataclass(frozen=True)
class Chart:
    """One chart of the plots panel, drawn in the browser (:class:`saucer_edu.charts.ChartsView`).

    ``kind`` is "xy" (lines and points), "bars" (vertical bars, one per category) or
    "hbars" (horizontal bars, one per category, value axis logarithmic when ``log``).
    """

    key: str
    title: str
    xlabel: str
    ylabel: str
    series: tuple[Series, ...]
    kind: str = "xy"
    categories: tuple[str, ...] = ()
    xticks: tuple[tuple[float, str], ...] = ()
    equal: bool = False
    log: bool = False
    note: str = ""


_TAU_TICKS = tuple((k * math.pi / 2, t) for k, t in enumerate(("0", "π/2", "π", "3π/2", "2π")))


def _unit(u: str) -> str:
    return f" [{u}]" if u else " (dimensionless)"


def charts(summary: Summary, samples: int = 240) -> list[Chart]:
    """The plots panel for ``summary``: speed vs φ̂ (zigzag; the path over 4 periods for
    other gaits), the energy split of the active motion, σ(τ) and the whole energy budget.
    Every number comes from :mod:`saucer_edu.core`."""
    s = summary
    si = s.state.units == "SI"
    out: list[Chart] = []
    g = s.gait
    if isinstance(g, core.Zigzag) and not isinstance(g, core.SmoothStart):
        ph = np.linspace(0.0, max(4.0, 1.25 * abs(g.phi_hat)), samples)
        V = core.zigzag_mean_velocity(s.robot.Lambda, s.state.omega, g.psi, ph, g.a, g.b)
        out.append(Chart(
            "speed", "mean speed vs φ̂ (eq. V-final)", "φ̂ [rad]",
            "mean speed |V̄*|" + _unit(s.velocity_unit),
            (Series("|V̄*| (Bessel series)", ph, np.hypot(V[0], V[1])),
             Series("this gait", np.array([abs(g.phi_hat)]), np.array([s.speed]), "point",
                    "vermillion"))))
    else:
        path = core.exact_trajectory(s.robot, g, s.state.omega, periods=PATH_PERIODS,
                                     samples=4 * samples + 1)
        out.append(Chart(
            "path", f"path of the centroid over {PATH_PERIODS} periods",
            "X" + _unit(s.length_unit), "Y" + _unit(s.length_unit),
            (Series("centroid path", path.X, path.Y, color="green"),
             Series("start", path.X[:1], path.Y[:1], "point", "vermillion")), equal=True))
    tr = s.trajectory
    v = tr.mean_velocity()
    mean2 = float(v @ v)
    ratio = s.energy_ratio
    osc2 = (mean2 * ratio if math.isfinite(ratio)
            else float(np.mean(tr.U_star[:-1] ** 2 + tr.V_star[:-1] ** 2)))
    vu = "m²/s²" if si else ""
    out.append(Chart(
        "energy-split", "active motion: mean and oscillating", "",
        "|V*|² per unit mass" + _unit(vu),
        (Series("", np.arange(2.0), np.array([mean2, osc2]), "bar", "green"),),
        kind="bars", categories=("mean |V̄*|²", "oscillating ⟨|Ṽ*|²⟩"),
        note=f"energy ratio {_energy_text(s)}"))
    tau = np.linspace(0.0, 2 * math.pi, samples)
    out.append(Chart(
        "sigma", "actuator spin σ(τ) the gait needs", "τ = ωt [rad]",
        "σ" + (" [rad/s]" if si else " [rad per time unit]"),
        (Series("σ(τ)", tau, np.asarray(g.sigma(s.robot, tau, s.state.omega), dtype=float),
                color="vermillion"),), xticks=_TAU_TICKS))
    if s.drag_speeds is not None:
        k = np.arange(1.0, s.drag_speeds.size + 1)
        ends = np.array([1.0, float(s.drag_speeds.size)])
        lines = [Series("with drag", k, s.drag_speeds, color="vermillion"),
                 Series("ideal fluid", ends, np.full(2, s.speed), color="blue")]
        if s.drag_steady is not None:
            lines.append(Series("after long times", ends, np.full(2, s.drag_steady),
                                color="green"))
        out.append(Chart(
            "drag", "with drag (beyond the paper): speed over each period from rest",
            "period number [dimensionless]",
            "speed over the period" + _unit(s.velocity_unit), tuple(lines),
            note=f"c_ξ = {s.state.drag_xi:g}, c_η = {s.state.drag_eta:g}; body angle held"))
    if s.budget is not None:
        parts = s.budget.parts()
        out.append(Chart(
            "energy-budget", "whole energy budget: mean kinetic energy",
            "mean kinetic energy" + _unit("J/m" if si else ""), "",
            (Series("", np.arange(float(len(parts))), np.array(list(parts.values())), "bar",
                    "blue"),),
            kind="hbars", categories=tuple(core.energy.ENERGY_PARTS.values()), log=True,
            note=f"kinetic-energy ratio ⟨T⟩/(½(M+m)|V̄|²) {_ke_ratio_text(s)}"))
    return out


PATH_PERIODS = 4  #: periods of the path chart and of the "path PNG" export


def most_efficient_state(state: AppState) -> AppState:
    """``state`` with the zigzag of :meth:`core.Zigzag.most_efficient` for its ψ and φ̂
    (harmonics up to :data:`HARMONICS`, effort Σ(aₙ² + bₙ²) = 1); ``ValueError`` for φ̂ = 0."""
    g = core.Zigzag.most_efficient(state.psi, state.phi_hat, terms=HARMONICS)
    return dataclasses.replace(state.replace(
        gait="zigzag", a=tuple(g.a.get(n, 0.0) for n in range(1, HARMONICS + 1)),
        b=tuple(g.b.get(n, 0.0) for n in range(1, HARMONICS + 1))), preset="")
