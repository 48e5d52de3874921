"""Speed of route planning and of integrating a planned route.

Run:  .venv/bin/python benchmarks/bench_routes.py

Prints, for routes through 2, 10 and 50 seeded random waypoints on the app's dimensionless
robot, the median wall time of ``plan_route`` and of ``route.trajectory()`` (simulate with its
default 200 samples per period), with the route's length in periods and the integrator's panel
count. Nothing here is asserted.
"""

from __future__ import annotations

import platform
import statistics
import time

import numpy as np

import saucer_edu as se


def median_time(fn, repeat: int = 5) -> float:
    runs = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t0)
    return statistics.median(runs)


if __name__ == "__main__":
    print(f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    robot = se.examples.default_robot()
    rng = np.random.default_rng(0)
    for n in (2, 10, 50):
        pts = rng.uniform(-6, 6, size=(n, 2))
        route = se.plan_route(robot, pts)
        t_plan = median_time(lambda pts=pts: se.plan_route(robot, pts))
        traj = route.trajectory()
        t_sim = median_time(route.trajectory, repeat=3)
        print(
            f"[routes] {n:3d} waypoints: {len(route.legs):3d} legs, {route.periods:5d} periods; "
            f"plan_route {t_plan * 1e3:8.1f} ms, trajectory() {t_sim * 1e3:8.1f} ms "
            f"({traj.info['panels']} panels)"
        )
