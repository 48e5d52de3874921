"""Regenerate the figures that the repository ships (run from the repository root).

    python docs/make_figures.py          # writes them
    python docs/make_figures.py --check  # fails if a committed figure is stale

- ``src/saucer_edu/static/robot.svg``: the labelled robot (``saucer_edu.plots.robot_svg``),
  for the app's help overlay; checked byte for byte by ``tests/test_robot_diagram.py``.
- ``docs/img/robot.png``: the same drawing for the README.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from saucer_edu import plots  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SVG = ROOT / "src" / "saucer_edu" / "static" / "robot.svg"
PNG = ROOT / "docs" / "img" / "robot.png"


def main(argv: list[str]) -> int:
    svg = plots.robot_svg()
    if "--check" in argv:
        if not SVG.exists() or SVG.read_text(encoding="utf-8") != svg:
            print(f"{SVG.relative_to(ROOT)} is stale: run python docs/make_figures.py")
            return 1
        return 0
    SVG.write_text(svg, encoding="utf-8")
    fig = plots.robot_diagram()
    fig.savefig(PNG, dpi=110, metadata={"Software": None})
    print("wrote", SVG.relative_to(ROOT), "and", PNG.relative_to(ROOT))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
