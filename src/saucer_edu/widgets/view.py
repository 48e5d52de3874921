"""In-browser animated view of a swimming saucer (an anywidget).

The kernel sends the sampled trajectory **once** per parameter change, as one binary
buffer; everything else -- interpolation, looping over several periods, the camera,
drawing on a ``<canvas>`` and the playback controls -- runs client-side in
``static/view.js``. During playback the browser sends no messages to the kernel.

Typical use::

    view = SaucerView(semi_axes=[1.0, 0.6], actuator_radius=0.12, rail_angle=0.3)
    view.set_trajectory(t, X, Y, phi, xi, eta, spin, X0x, X0y, Vsx, Vsy, period=2 * np.pi,
                        mean_velocity=[0.05, 0.0], inertial_radius=0.08)
    view  # display it

Data layout of :attr:`SaucerView.frames`: float64, little-endian, row-major array of shape
``(len(fields), n_samples)``; row ``r`` is the time series named ``fields[r]``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import anywidget
import numpy as np
import traitlets

__all__ = ["FIELDS", "FLOW_FIELDS", "SaucerView", "pack_frames", "pack_shape", "unpack_frames"]

_STATIC = Path(__file__).resolve().parents[1] / "static"

#: Rows sent by :meth:`SaucerView.set_trajectory`, in this order.
FIELDS: tuple[str, ...] = (
    "t",  # time (s, or dimensionless)
    "X",  # body centroid, lab frame
    "Y",
    "phi",  # body angle (rad)
    "xi",  # actuator centre in body axes
    "eta",
    "spin",  # actuator's own rotation angle relative to the body (rad)
    "X0x",  # inertial displacement X0 (lab frame)
    "X0y",
    "Vsx",  # active velocity V* (lab frame)
    "Vsy",
)

#: Optional rows of the fluid layer (issue 21), after :data:`FIELDS` when sent: the body's
#: velocity in body axes and its angular velocity (``core.flow.body_velocity``); the browser
#: computes the flow round the hull ``flow_hull["semi_axes"]`` from them (``js/engine/flow.js``).
FLOW_FIELDS: tuple[str, ...] = ("Ub", "Vb", "Omega")

SPEEDS: tuple[float, ...] = (0.25, 0.5, 1.0, 2.0, 4.0)


def pack_frames(rows: Sequence[np.ndarray]) -> bytes:
    """Pack equal-length 1-D series into the little-endian float64 row-major wire format."""
    arr = np.vstack([np.asarray(r, dtype=float).ravel() for r in rows])
    return np.ascontiguousarray(arr, dtype="<f8").tobytes()


def unpack_frames(data: bytes, fields: Sequence[str], n: int) -> dict[str, np.ndarray]:
    """Inverse of :func:`pack_frames`: return ``{field: row}``."""
    arr = np.frombuffer(data, dtype="<f8")
    if arr.size != len(fields) * n:
        raise ValueError(f"frames holds {arr.size} numbers, expected {len(fields)} x {n} = {len(fields) * n}")
    arr = arr.reshape(len(fields), n)
    return {name: arr[i] for i, name in enumerate(fields)}


def pack_shape(
    loop_phi,
    loop_zeta,
    grid_phi,
    grid_zeta,
    winding,
    field,
    displacement,
    text: str = "",
    units: str = "",
    message: str = "",
) -> tuple[bytes, dict]:
    """Pack the shape-space panel's data: ``(shape_frames, shape_info)``.

    ``shape_frames`` is float64 LE: the loop's ``phi`` and ``zeta`` (``n_loop`` each, uniform
    in τ over one period, both ends included), the winding numbers (``n_zeta`` rows of
    ``n_phi``), and the field's lab components ``field[0]``, ``field[1]`` (``n_phi`` each).
    ``grid_phi``, ``grid_zeta`` are the (uniform) cell centres; ``shape_info`` carries the
    sizes, the grid's extent ``[phi0, phi1, zeta0, zeta1]``, the displacement per period
    ``[dX, dY]`` and its readout ``text``. With ``message`` (a gait without a loop) the
    arrays may be empty and the panel shows the message.
    """
    lp, lz = (np.asarray(a, dtype=float).ravel() for a in (loop_phi, loop_zeta))
    gp, gz = (np.asarray(a, dtype=float).ravel() for a in (grid_phi, grid_zeta))
    w = np.asarray(winding, dtype=float)
    f = np.asarray(field, dtype=float).reshape(2, -1) if np.size(field) else np.zeros((2, 0))
    if lp.size != lz.size or w.shape != (gz.size, gp.size) or f.shape[1] != gp.size:
        raise ValueError("shape panel arrays have inconsistent sizes")
    if not message and (lp.size < 3 or gp.size < 2 or gz.size < 2):
        raise ValueError("shape panel needs a loop of 3 or more points and a 2 x 2 grid or more")
    parts = [lp, lz, w.ravel(), f[0], f[1]]
    if not all(np.all(np.isfinite(a)) for a in parts):
        raise ValueError("shape panel arrays contain NaN or infinite values")
    extent: list[float] = []
    if gp.size >= 2 and gz.size >= 2:
        hx, hy = (gp[-1] - gp[0]) / (gp.size - 1), (gz[-1] - gz[0]) / (gz.size - 1)
        extent = [
            float(gp[0] - hx / 2),
            float(gp[-1] + hx / 2),
            float(gz[0] - hy / 2),
            float(gz[-1] + hy / 2),
        ]
    info = {
        "n_loop": int(lp.size),
        "n_phi": int(gp.size),
        "n_zeta": int(gz.size),
        "extent": extent,
        "displacement": [float(x) for x in np.ravel(displacement)[:2]],
        "text": text,
        "units": units,
        "message": message,
    }
    return np.concatenate(parts).astype("<f8").tobytes(), info


class SaucerView(anywidget.AnyWidget):
    """Animated, client-side view of the saucer, its actuator and its trajectory.

    All traits are synced to the browser. Apart from :attr:`frames` (sent as a binary
    buffer) they are small. Playback state changed by the student in the browser (Play,
    Step, speed, scrubber, Follow) stays in the browser and is *not* written back to the
    kernel; setting :attr:`playing`, :attr:`speed` or :attr:`follow` from Python drives
    the view.
    """

    _esm = _STATIC / "view.js"
    _css = _STATIC / "view.css"

    # --- trajectory (one binary message per parameter change) -------------------------
    frames = traitlets.Bytes(b"", help="float64 LE row-major array (len(fields), n)").tag(sync=True)
    fields = traitlets.List(traitlets.Unicode(), default_value=[], help="row names").tag(sync=True)
    n_samples = traitlets.Int(0, help="number of time samples (columns)").tag(sync=True)

    # --- geometry ----------------------------------------------------------------------
    semi_axes = traitlets.List(
        traitlets.Float(),
        default_value=[1.0, 0.6],
        minlen=2,
        maxlen=2,
        help="[a_xi, a_eta]: ellipse semi-axes along the body xi and eta axes",
    ).tag(sync=True)
    actuator_radius = traitlets.Float(0.1, help="radius of the actuator disc").tag(sync=True)
    rail_angle = traitlets.Float(
        0.0,
        allow_none=True,
        help="slope psi of the internal rail in body axes (rad); None = orbit mode",
    ).tag(sync=True)

    # --- derived physics shown as overlays --------------------------------------------
    mean_velocity = traitlets.List(
        traitlets.Float(),
        default_value=[0.0, 0.0],
        minlen=2,
        maxlen=2,
        help="[Vx, Vy]: period-mean velocity of the centroid (lab frame)",
    ).tag(sync=True)
    inertial_radius = traitlets.Float(
        0.0, help="bound on |X0|: radius of the inertial-oscillation circle"
    ).tag(sync=True)
    period = traitlets.Float(2 * math.pi, help="duration of one period").tag(sync=True)

    # --- playback / presentation --------------------------------------------------------
    playing = traitlets.Bool(False, help="start/stop playback from the kernel").tag(sync=True)
    speed = traitlets.Float(1.0, help="playback-rate multiplier, 0.25..4").tag(sync=True)
    trail_time = traitlets.Float(
        2 * math.pi, help="length of the centroid trail in simulated time units"
    ).tag(sync=True)
    seconds_per_period = traitlets.Float(4.0, help="wall-clock seconds one period takes at 1x speed").tag(
        sync=True
    )
    follow = traitlets.Bool(True, help="camera follows the robot (True) or fits the whole path (False)").tag(
        sync=True
    )
    projector = traitlets.Bool(False, help="large type and thick lines").tag(sync=True)
    units = traitlets.Unicode("", help='length unit for labels, e.g. "m" ("" = none)').tag(sync=True)
    message = traitlets.Unicode("", help="if non-empty, shown as a banner over the canvas").tag(sync=True)
    announce = traitlets.Unicode(
        "", help="readouts in words, read by screen readers once they settle (polite live region)"
    ).tag(sync=True)
    strip = traitlets.List(
        traitlets.List(traitlets.Unicode(), minlen=2, maxlen=2),
        default_value=[],
        help="[[label, value], ...]: a compact line of readouts over the picture (the app "
        "shows it on narrow screens); [] = none",
    ).tag(sync=True)
    height = traitlets.Int(420, help="canvas height in CSS pixels").tag(sync=True)
    # --- fluid layer (issue 21): with the rows FLOW_FIELDS, {"semi_axes": [a, b], "text":
    # which hull}; without them, {"text": why no flow is drawn}; {} = the layer is not offered
    flow_hull = traitlets.Dict(
        {},
        help="the hull of the fluid layer's flow and a sentence saying which it is (or why there is no flow)",
    ).tag(sync=True)

    # --- shape-space panel (drawn beside the view, same clock; see pack_shape) ---------
    shape_frames = traitlets.Bytes(b"", help="float64 LE arrays of the shape-space panel").tag(sync=True)
    shape_info = traitlets.Dict({}, help="sizes, extent, displacement, message ({} = no panel)").tag(
        sync=True
    )

    # --- validation ----------------------------------------------------------------------
    @traitlets.validate("speed")
    def _valid_speed(self, proposal):
        v = float(proposal["value"])
        if not math.isfinite(v):
            raise traitlets.TraitError(f"speed must be finite, got {v!r}")
        return min(max(v, SPEEDS[0]), SPEEDS[-1])

    @traitlets.validate("semi_axes")
    def _valid_axes(self, proposal):
        a = [float(x) for x in proposal["value"]]
        if not all(math.isfinite(x) and x > 0 for x in a):
            raise traitlets.TraitError(f"semi_axes must be two positive numbers, got {a!r}")
        return a

    @traitlets.validate("actuator_radius", "inertial_radius", "trail_time")
    def _valid_nonneg(self, proposal):
        v = float(proposal["value"])
        if not (math.isfinite(v) and v >= 0):
            name = proposal["trait"].name
            raise traitlets.TraitError(f"{name} must be finite and >= 0, got {v!r}")
        return v

    @traitlets.validate("period", "seconds_per_period")
    def _valid_positive(self, proposal):
        v = float(proposal["value"])
        if not (math.isfinite(v) and v > 0):
            name = proposal["trait"].name
            raise traitlets.TraitError(f"{name} must be finite and > 0, got {v!r}")
        return v

    @traitlets.validate("height")
    def _valid_height(self, proposal):
        return min(max(int(proposal["value"]), 160), 2000)

    # --- API ----------------------------------------------------------------------------
    def set_trajectory(
        self,
        t,
        X,
        Y,
        phi,
        xi,
        eta,
        spin,
        X0x,
        X0y,
        Vsx,
        Vsy,
        period: float,
        body_velocity=None,
        **traits,
    ) -> None:
        """Send a sampled trajectory to the browser in one message.

        All series are 1-D and of equal length ``n >= 2``; ``t`` must be strictly
        increasing. Angles may be wrapped or unwrapped (the browser unwraps them).
        Extra keyword arguments set other traits (e.g. ``mean_velocity=``,
        ``inertial_radius=``, ``rail_angle=``, ``semi_axes=``, ``message=``) in the same
        message, so the browser never draws a half-updated state. ``body_velocity``, three
        series ``(U, V, Omega)`` in body axes (:func:`saucer_edu.core.flow.body_velocity`),
        adds the rows :data:`FLOW_FIELDS` for the fluid layer.
        """
        series = {
            "t": t,
            "X": X,
            "Y": Y,
            "phi": phi,
            "xi": xi,
            "eta": eta,
            "spin": spin,
            "X0x": X0x,
            "X0y": X0y,
            "Vsx": Vsx,
            "Vsy": Vsy,
        }
        rows = []
        n = None
        for name in FIELDS:
            arr = np.asarray(series[name], dtype=float)
            if arr.ndim != 1:
                raise ValueError(f"{name} must be one-dimensional, got shape {arr.shape}")
            if n is None:
                n = arr.size
            elif arr.size != n:
                raise ValueError(f"{name} has {arr.size} samples but t has {n}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"{name} contains NaN or infinite values")
            rows.append(arr)
        names = list(FIELDS)
        if body_velocity is not None:  # fluid layer (issue 21)
            for name, row in zip(FLOW_FIELDS, body_velocity, strict=True):
                arr = np.asarray(row, dtype=float)
                if arr.shape != (n,) or not np.all(np.isfinite(arr)):
                    raise ValueError(f"body_velocity {name} must be {n} finite samples")
                rows.append(arr)
            names += FLOW_FIELDS
        if n is None or n < 2:
            raise ValueError(f"need at least 2 samples, got {n}")
        if not np.all(np.diff(rows[0]) > 0):
            raise ValueError("t must be strictly increasing")
        unknown = [k for k in traits if not self.has_trait(k) or k in _PRIVATE]
        if unknown:
            raise TypeError(f"set_trajectory() got unknown trait(s): {', '.join(unknown)}")
        payload = pack_frames(rows)
        with self.hold_sync():
            for k, v in traits.items():
                setattr(self, k, v)
            self.period = period
            self.fields = names
            self.n_samples = int(n)
            self.frames = payload

    def trajectory(self) -> dict[str, np.ndarray]:
        """Return the currently stored trajectory as ``{field: 1-D array}`` (read-only)."""
        if not self.n_samples:
            return {}
        return unpack_frames(self.frames, self.fields, self.n_samples)

    def clear(self) -> None:
        """Remove the trajectory (the browser shows an empty lab)."""
        with self.hold_sync():
            self.n_samples = 0
            self.fields = []
            self.frames = b""


_PRIVATE = frozenset({"frames", "fields", "n_samples", "period"})
