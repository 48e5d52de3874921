"""The parameter registry: every number and choice a student can set, with its label, unit,
bounds, step, URL key and format (:data:`PARAMS`, :data:`CHOICES`).

Validation (:meth:`Param.parse`), links, the dashboard's controls and the readouts all derive
from it. Pure Python (numpy for number types), no widgets.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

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
    a parameter is adding one entry there.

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

    def parse(self, value: object) -> float:
        """One untrusted value (a number, or a text from a URL or a text box) as a float
        within :attr:`bounds` [unit of the parameter]; ``ValueError`` naming the parameter
        by its :attr:`label` and saying what is wrong."""
        lab = self.label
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
        lo, hi = self.bounds
        if not lo <= x <= hi:
            raise ValueError(f"{lab} must be between {lo:g} and {hi:g}, got {x:g}")
        return x


_SUB = "₀₁₂₃₄₅₆₇₈₉"
_BIG = (0.0, 1e4)
#: Every numeric parameter, in the order of the controls and of links.
PARAMS: dict[str, Param] = {
    p.name: p
    for p in (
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
        Param("J_fluid", "Jᶠ", 0.1, _BIG, groups=("robot:physical",), unit="kg m²", slider=(0.0, 10.0)),
        Param("j", "j", 0.05, (1e-4, 1e4), groups=("robot:physical",), unit="kg m²", slider=(1e-4, 10.0)),
        Param("omega", "ω", 1.0, (0.1, 20.0), step=0.05, groups=("common",), unit="rad/s"),
        Param("psi", "ψ", 0.3, (-math.pi, math.pi), groups=("gait:zigzag", "gait:smooth"), unit="rad"),
        Param("phi_hat", "φ̂", 1.84, (-5.0, 5.0), groups=("gait:zigzag", "gait:smooth"), unit="rad"),
        Param("xi0", "ξ₀", 0.4, (-2.0, 2.0), groups=("gait:tumbling",), unit="m"),
        Param("eta0", "η₀", -0.25, (-2.0, 2.0), groups=("gait:tumbling",), unit="m"),
        Param("zeta_hat", "ζ̂", 0.5, (-2.0, 2.0), groups=("gait:smooth",), unit="m"),
        *(
            Param(
                f"{c}{n}",
                f"{c}{_SUB[n]}",
                1.0 if (c, n) == ("b", 1) else 0.0,
                (-2.0, 2.0),
                groups=("fourier",),
                unit="m",
            )
            for c in "ab"
            for n in range(1, HARMONICS + 1)
        ),
        # beyond the paper: a linear drag on the hull (0 = the ideal fluid, the default)
        Param("drag_xi", "drag c_ξ", 0.0, (0.0, 100.0), groups=("drag",), unit="kg/(m s)", slider=(0.0, 0.5)),
        Param(
            "drag_eta", "drag c_η", 0.0, (0.0, 100.0), groups=("drag",), unit="kg/(m s)", slider=(0.0, 0.5)
        ),
    )
}

#: The choices (not numbers) of a state: name -> accepted values.
CHOICES: dict[str, tuple] = {"gait": GAITS, "robot": ROBOT_MODES, "k": K_CHOICES, "units": UNITS}


def params_in(group: str) -> tuple[str, ...]:
    """Names of the parameters shown in ``group`` (e.g. ``"gait:zigzag"``), in order."""
    return tuple(p.name for p in PARAMS.values() if group in p.groups)


def label(name: str) -> str:
    """The label of parameter ``name`` (the name itself for choices)."""
    p = PARAMS.get(name)
    return p.label if p else name


def parse_choice(name: str, value: object, choices: tuple) -> object:
    if isinstance(value, str) and len(value) > MAX_TEXT:
        raise ValueError(f"{name}: the text is too long")
    if name == "k":
        try:
            f = float(value)  # type: ignore[arg-type]
        except (TypeError, ValueError):
            f = math.nan
        if isinstance(value, bool) or not f.is_integer():  # NaN, ±inf, 3.5: never truncated
            raise ValueError(f"k must be an odd integer from 3 to 15, got {value!r}")
        value = int(f)
    if value not in choices:
        raise ValueError(f"{name} must be one of {', '.join(map(str, choices))}, got {value!r}")
    return value


def parse_bool(name: str, value: object) -> bool:
    if isinstance(value, bool):
        return value
    if isinstance(value, str) and value.lower() in ("1", "true", "yes", "on"):
        return True
    if isinstance(value, str) and value.lower() in ("0", "false", "no", "off", ""):
        return False
    raise ValueError(f"{name} must be true or false, got {value!r}")


#: Names of :class:`AppState` that are not numeric parameters.
STATE_NAMES = frozenset({"gait", "robot", "k", "units", "projector", "preset", "values", "a", "b"})
