"""Speed of mission mode's kernel work: what a click on Sail or "Plan it for me" costs.

Run:  .venv/bin/python benchmarks/bench_missions.py

Prints, for each level, the median wall time of sailing the planner's route written as legs
(``missions.sail``: the controls, ``simulate`` at 64 samples a period, the energy score at 1024
samples a period, the judge), of planning and sailing it ("plan it for me":
``planner_route`` + ``sail_route``), and of the whole click in the panel
(``MissionMode.sail``, packing the path for the browser included), with the route's length in
periods and the bytes sent. Nothing here is asserted.
"""

from __future__ import annotations

import platform
import statistics
import time

from saucer_edu.core import missions as ms
from saucer_edu.mission import MissionMode


def median_time(fn, repeat: int = 5) -> float:
    runs = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        runs.append(time.perf_counter() - t0)
    return statistics.median(runs)


if __name__ == "__main__":
    print(f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}")
    panel = MissionMode()
    for lvl in ms.LEVELS:
        route = ms.planner_route(lvl)
        legs = ms.planned_legs(route)
        t_sail = median_time(lambda lvl=lvl, legs=legs: ms.sail(lvl, legs))

        def plan(lvl=lvl):
            r = ms.planner_route(lvl)
            return ms.sail_route(lvl, ms.planned_legs(r), r.controls, r.periods)

        t_plan = median_time(plan)
        panel.open_level(lvl.number, list(legs))
        t_click = median_time(panel.sail)
        print(
            f"[missions] level {lvl.number}: {route.periods:3d} periods; sail {t_sail * 1e3:7.1f} ms, "
            f"plan it for me {t_plan * 1e3:7.1f} ms, Sail click {t_click * 1e3:7.1f} ms "
            f"({len(panel.view.path)} bytes to the browser)"
        )
