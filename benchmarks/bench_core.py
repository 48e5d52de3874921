"""Speed of the core library, against naive baselines measured in the same run.

Run:  .venv/bin/python benchmarks/bench_core.py

Prints, for each target of the core-library issue, the median wall time of the library and
of a naive implementation, and their ratio. Nothing here is asserted: figures go to
docs/performance.md.
"""

from __future__ import annotations

import importlib
import math
import os
import platform
import statistics
import time

import numpy as np
from scipy.integrate import solve_ivp

import saucer_edu as se


def timeit(fn, repeat: int = 20, min_time: float = 0.2) -> float:
    """Median seconds per call over ``repeat`` batches."""
    fn()
    n = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        if time.perf_counter() - t0 > min_time / repeat or n > 1 << 16:
            break
        n *= 2
    runs = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        runs.append((time.perf_counter() - t0) / n)
    return statistics.median(runs)


def machine() -> str:
    return (
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}, numpy {np.__version__}"
    )


ROBOT = se.Robot(M=1.0, m=0.5, mu1=0.3, mu2=1.2, J_body=0.2, J_fluid=0.1, j=0.05)
A, B = {2: 0.3}, {1: 1.0, 3: 0.2}


def bench_grid() -> None:
    ph1 = np.linspace(0, 4, 200)[None, :]
    psi1 = np.linspace(-np.pi, np.pi, 200)[:, None]
    ph, psi = np.broadcast_arrays(ph1, psi1)
    ph, psi = ph.copy(), psi.copy()

    def fast():  # open grid: psi as a column, phi_hat as a row
        return se.zigzag_mean_velocity(ROBOT.Lambda, 1.0, psi1, ph1, A, B)

    def dense():  # full meshgrid arrays: one Bessel evaluation per grid point
        return se.zigzag_mean_velocity(ROBOT.Lambda, 1.0, psi, ph, A, B)

    assert np.allclose(fast(), dense(), rtol=0, atol=1e-15)

    def naive():  # one gait object per grid point
        out = np.empty((2, 200, 200))
        for i in range(200):
            for k in range(0, 200, 10):  # a 20th of the grid, scaled below
                g = se.Zigzag(psi=float(psi[i, k]), phi_hat=float(ph[i, k]), a=A, b=B)
                out[:, i, k] = g.mean_velocity(ROBOT, 1.0)
        return out

    t_fast = timeit(fast)
    t_dense = timeit(dense)
    t_naive = timeit(naive, repeat=3) * 10
    print(
        f"[grid] closed-form mean velocity, 200x200 (phi_hat, psi), 3 Fourier terms: "
        f"open grid {t_fast * 1e3:.2f} ms, dense meshgrid {t_dense * 1e3:.2f} ms "
        f"(target <= 10 ms); per-point loop {t_naive * 1e3:.0f} ms; "
        f"ratio {t_naive / t_fast:.0f}x (open), {t_naive / t_dense:.0f}x (dense)"
    )


def bench_exact_trajectory() -> None:
    gaits = {
        "zigzag": se.Zigzag(psi=0.3, phi_hat=1.84, a=A, b=B),
        "tumbling": se.Tumbling(xi0=0.4, eta0=-0.25),
        "smooth k=3": se.SmoothStart(psi=0.3, phi_hat=1.2, zeta_hat=0.5, k=3),
    }
    for name, g in gaits.items():
        t = timeit(lambda g=g: se.exact_trajectory(ROBOT, g, 1.0, periods=4, samples=2000))
        t_sim = timeit(lambda g=g: se.simulate(ROBOT, g, 1.0, periods=4, samples=2000), repeat=5)
        tr = se.exact_trajectory(ROBOT, g, 1.0, periods=4, samples=2000)
        ref = se.simulate(ROBOT, g, 1.0, periods=4, samples=2000)
        err = max(np.max(np.abs(tr.X - ref.X)), np.max(np.abs(tr.Y - ref.Y)))
        print(
            f"[trajectory] {name:10s} 4 periods x 2000 samples (X, X0, V*, sigma, spin): "
            f"{t * 1e3:.2f} ms (target <= 5 ms); simulate() {t_sim * 1e3:.2f} ms; "
            f"max |X - X_sim| = {err:.1e}"
        )


def naive_rhs_factory(robot: se.Robot, g: se.Zigzag, omega: float):
    """Pure-Python right-hand side (math module, scalars) of eqs. dotphi and uv."""
    d1, d2, j, J, l1, l2 = robot.delta1, robot.delta2, robot.j, robot.J, robot.lambda1, robot.lambda2
    k1, k2 = g.kappas(robot)
    cpsi, spsi = math.cos(g.psi), math.sin(g.psi)
    a, b = dict(g.a), dict(g.b)
    ph = g.phi_hat

    def rhs(t, y):
        tau = omega * t
        z = sum(c / n * math.sin(n * tau) for n, c in a.items()) - sum(
            c / n * math.cos(n * tau) for n, c in b.items()
        )
        zt = sum(c * math.cos(n * tau) for n, c in a.items()) + sum(
            c * math.sin(n * tau) for n, c in b.items()
        )
        phit = ph * math.cos(tau)
        sigma = omega / j * (k1 * z * zt - phit * (J + k2 * z * z))
        xi, eta, xit, etat = z * cpsi, z * spsi, omega * zt * cpsi, omega * zt * spsi
        Om = (d1 * xit * eta - d2 * xi * etat - j * sigma) / (J + d1 * eta * eta + d2 * xi * xi)
        u = l1 * (eta * Om - xit)
        v = -l2 * (xi * Om + etat)
        c, s = math.cos(y[0]), math.sin(y[0])
        return [Om, c * u - s * v, s * u + c * v]

    return rhs


def bench_simulate() -> None:
    g = se.Zigzag(psi=0.3, phi_hat=1.84, a=A, b=B)
    omega = 1.0
    T = 2 * math.pi / omega
    exact = g.mean_velocity(ROBOT, omega) * T  # displacement over one period
    scale = float(np.hypot(*exact))

    def err_of(tr):
        return float(np.hypot(tr.X[-1] - exact[0], tr.Y[-1] - exact[1])) / scale

    print("[simulate] one period, relative error of the displacement vs cost:")
    sm = importlib.import_module("saucer_edu.core.simulate")
    for deg in (8, 12, 16, 24, 32):
        # fixed-degree runs (4 panels, no refinement) for the error/cost table
        def run(deg=deg):
            return sm._simulate_chebyshev(ROBOT, g, omega, T, np.array([0.0, T]), 1.0, degree=deg)

        res = run()
        e = float(np.hypot(res["X"][-1] - exact[0], res["Y"][-1] - exact[1])) / scale
        print(
            f"    chebyshev degree {deg:2d} x {res['info']['panels']} panels "
            f"({res['info']['evaluations']:4d} evaluations): error {e:.1e}, "
            f"{timeit(run) * 1e3:.2f} ms"
        )
    t_lib = timeit(lambda: se.simulate(ROBOT, g, omega, periods=1, rtol=1e-12))
    e_lib = err_of(se.simulate(ROBOT, g, omega, periods=1, rtol=1e-12))
    print(
        f"    simulate() default (rtol 1e-12, 201 output samples): error {e_lib:.1e}, "
        f"{t_lib * 1e3:.2f} ms (target <= 50 ms at 1e-9)"
    )
    rhs = naive_rhs_factory(ROBOT, g, omega)
    for method, rtol in (("RK45", 1e-10), ("RK45", 1e-11), ("DOP853", 1e-11)):

        def naive(method=method, rtol=rtol):
            return solve_ivp(rhs, (0, T), [g.phi0, 0.0, 0.0], method=method, rtol=rtol, atol=rtol * 1e-2)

        sol = naive()
        e = float(np.hypot(sol.y[1, -1] - exact[0], sol.y[2, -1] - exact[1])) / scale
        t = timeit(naive, repeat=5)
        print(
            f"    naive solve_ivp {method} pure-Python RHS rtol={rtol:g}: error {e:.1e}, "
            f"{sol.nfev} evaluations, {t * 1e3:.1f} ms; ratio to simulate() {t / t_lib:.0f}x"
        )


if __name__ == "__main__":
    print(f"machine: {machine()}")
    bench_grid()
    bench_exact_trajectory()
    bench_simulate()
