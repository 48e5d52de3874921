"""The app's state: every parameter a student can set, validated, and its URL form.

Pure Python on top of :mod:`saucer_edu.core` (no widgets): the dashboards, the URL query
string and the tests all go through :class:`AppState`. Values arriving from a browser are
untrusted; :meth:`AppState.from_mapping` and :meth:`AppState.replace` check every one
(type, finiteness, bounds) and raise ``ValueError`` with a plain message.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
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

#: (min, max) of every numeric parameter: the sliders' ranges and the validation bounds.
BOUNDS: dict[str, tuple[float, float]] = {
    "lambda1": (0.01, 0.98), "lambda2": (0.01, 0.98),
    "mass_ratio": (0.05, 5.0), "aspect": (0.2, 5.0), "alpha": (0.1, 10.0),
    "M": (0.01, 1e4), "m": (0.01, 1e4), "mu1": (0.0, 1e4), "mu2": (0.0, 1e4),
    "J_body": (0.0, 1e4), "J_fluid": (0.0, 1e4), "j": (1e-4, 1e4),
    "omega": (0.1, 20.0), "psi": (-math.pi, math.pi), "phi_hat": (-5.0, 5.0),
    "xi0": (-2.0, 2.0), "eta0": (-2.0, 2.0), "zeta_hat": (-2.0, 2.0),
    **{f"{c}{n}": (-2.0, 2.0) for c in "ab" for n in range(1, HARMONICS + 1)},
}
LABELS: dict[str, str] = {
    "lambda1": "λ₁", "lambda2": "λ₂", "mass_ratio": "g = m/M", "aspect": "h = α/β",
    "alpha": "α [m]", "M": "M", "m": "m", "mu1": "μ₁", "mu2": "μ₂", "J_body": "Jᵇ",
    "J_fluid": "Jᶠ", "j": "j", "omega": "ω", "psi": "ψ", "phi_hat": "φ̂", "xi0": "ξ₀",
    "eta0": "η₀", "zeta_hat": "ζ̂", "k": "k",
    **{f"a{n}": f"a{chr(0x2080 + n)}" for n in range(1, HARMONICS + 1)},
    **{f"b{n}": f"b{chr(0x2080 + n)}" for n in range(1, HARMONICS + 1)},
}


def _num(name: str, value: object) -> float:
    """Parse one untrusted numeric value and check it against :data:`BOUNDS`."""
    if isinstance(value, bool) or value is None:
        raise ValueError(f"{LABELS.get(name, name)}: {value!r} is not a number")
    if isinstance(value, str):
        if len(value) > MAX_TEXT:
            raise ValueError(f"{LABELS.get(name, name)}: the text is too long to be a number")
        try:
            x = float(value.strip().replace("−", "-"))
        except ValueError:
            raise ValueError(f"{LABELS.get(name, name)}: {value!r} is not a number") from None
    elif isinstance(value, int | float | np.integer | np.floating):
        x = float(value)
    else:
        raise ValueError(f"{LABELS.get(name, name)}: {type(value).__name__} is not a number")
    if not math.isfinite(x):
        raise ValueError(f"{LABELS.get(name, name)} must be a finite number, got {value!r}")
    lo, hi = BOUNDS[name]
    if not lo <= x <= hi:
        raise ValueError(f"{LABELS.get(name, name)} must be between {lo:g} and {hi:g}, got {x:g}")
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


@dataclass(frozen=True)
class AppState:
    """Every parameter of the app (dimensionless unless ``units == "SI"``)."""

    gait: str = "zigzag"
    robot: str = "lambdas"
    lambda1: float = 2 / 9
    lambda2: float = 1 / 9
    mass_ratio: float = 0.5
    aspect: float = 2.0
    alpha: float = 1.5
    M: float = 1.0
    m: float = 0.5
    mu1: float = 0.3
    mu2: float = 1.2
    J_body: float = 0.2
    J_fluid: float = 0.1
    j: float = 0.05
    omega: float = 1.0
    psi: float = 0.3
    phi_hat: float = 1.84
    a: tuple[float, ...] = (0.0,) * HARMONICS
    b: tuple[float, ...] = (1.0,) + (0.0,) * (HARMONICS - 1)
    xi0: float = 0.4
    eta0: float = -0.25
    zeta_hat: float = 0.5
    k: int = 3
    units: str = "dimensionless"
    projector: bool = False
    preset: str = field(default="", compare=False)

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
        return cls.from_mapping(dict(parse_qsl(q, keep_blank_values=True)), base)

    def replace(self, **changes: object) -> AppState:
        """Validated copy with some parameters changed (values may be untrusted)."""
        clean: dict[str, object] = {}
        a, b = list(self.a), list(self.b)
        for key, value in changes.items():
            if not isinstance(key, str) or len(key) > MAX_TEXT:
                raise ValueError("unknown parameter")
            if key in ("a", "b"):
                seq = list(value) if isinstance(value, list | tuple) else None
                if seq is None or len(seq) != HARMONICS:
                    raise ValueError(f"{key} must hold {HARMONICS} coefficients")
                target = a if key == "a" else b
                for n, c in enumerate(seq, start=1):
                    target[n - 1] = _num(f"{key}{n}", c)
            elif len(key) == 2 and key[0] in "ab" and key[1].isdigit() and 1 <= int(key[1]) <= HARMONICS:
                (a if key[0] == "a" else b)[int(key[1]) - 1] = _num(key, value)
            elif key == "gait":
                clean[key] = _choice(key, value, GAITS)
            elif key == "robot":
                clean[key] = _choice(key, value, ROBOT_MODES)
            elif key == "units":
                clean[key] = _choice(key, value, UNITS)
            elif key == "k":
                clean[key] = _choice(key, value, K_CHOICES)
            elif key == "projector":
                clean[key] = _bool(key, value)
            elif key == "preset":
                clean[key] = str(value)[:MAX_TEXT]
            elif key in BOUNDS:
                clean[key] = _num(key, value)
            else:
                shown = key if key.isidentifier() else repr(key)
                raise ValueError(f"unknown parameter {shown!r}")
        return dataclasses.replace(self, a=tuple(a), b=tuple(b), **clean)

    # ---- URL ----------------------------------------------------------------------------
    def to_query(self) -> str:
        """The URL query string that reproduces this state (only what differs from defaults
        plus the gait), e.g. ``gait=zigzag&psi=0.3&b1=1``."""
        d = AppState()
        items: list[tuple[str, str]] = [("gait", self.gait)]
        for f in dataclasses.fields(self):
            name = f.name
            if name in ("gait", "preset", "a", "b"):
                continue
            val = getattr(self, name)
            if not _same(val, getattr(d, name)):
                items.append((name, _fmt(val)))
        for c in "ab":
            for n, (x, x0) in enumerate(zip(getattr(self, c), getattr(d, c), strict=True), start=1):
                if not _same(x, x0):
                    items.append((f"{c}{n}", _fmt(x)))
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


def _fmt(x: object) -> str:
    if isinstance(x, bool):
        return "1" if x else "0"
    if isinstance(x, float):
        return f"{x:.6g}"
    return str(x)


def preset_names() -> list[str]:
    """Names of the paper's presets, in lecture order."""
    return list(examples.presets())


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
    else:
        s.update(gait="zigzag", psi=g.psi, phi_hat=g.phi_hat,
                 a=tuple(g.a.get(n, 0.0) for n in range(1, HARMONICS + 1)),
                 b=tuple(g.b.get(n, 0.0) for n in range(1, HARMONICS + 1)))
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

    @property
    def length_unit(self) -> str:
        return "m" if self.state.units == "SI" else ""

    @property
    def velocity_unit(self) -> str:
        return "m/s" if self.state.units == "SI" else ""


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
    return Summary(
        state=state, robot=robot, gait=gait, trajectory=traj, mean_velocity=v, speed=speed,
        direction_deg=float(np.degrees(np.arctan2(v[1], v[0]))) if speed > 0 else 0.0,
        energy_ratio=gait.energy_ratio(robot), simulated_mean_velocity=vs, agreement=agreement,
        inertial_radius=float(np.max(np.hypot(traj.X0, traj.Y0))), note=note,
    )
