"""Time `bash run.sh setup` on a fresh clone, against pip's way in the same run.

    .venv/bin/python benchmarks/bench_setup.py [--runs 2] [--cold]

Each run clones the committed HEAD of this repository into a temporary folder and times
``bash run.sh setup`` there (uv installs exactly uv.lock; the uv bootstrap into build/uv is
included). The baseline, in the same process: a plain ``python -m venv`` plus
``pip install -e ".[lab,test]"`` of the same clone (pip resolves from the index, with its cache).
``--cold`` also times a run with an empty uv cache (everything downloaded).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _clone(dest: Path) -> None:
    subprocess.run(["git", "clone", "--quiet", str(ROOT), str(dest)], check=True)


def _timed(cmd: list[str], cwd: Path, env: dict[str, str]) -> float:
    t0 = time.perf_counter()
    res = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if res.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed:\n{res.stdout[-2000:]}\n{res.stderr[-2000:]}")
    return dt


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=2)
    ap.add_argument("--cold", action="store_true", help="also time a run with an empty uv cache")
    a = ap.parse_args()
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    python = os.environ.get("PYTHON", "python3")
    uv_s, pip_s, cold_s = [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(a.runs):
            repo = Path(tmp) / f"uv-{i}"
            _clone(repo)
            uv_s.append(_timed(["bash", "run.sh", "setup"], repo, env))
            base = Path(tmp) / f"pip-{i}"
            _clone(base)
            pip_s.append(
                _timed([python, "-m", "venv", ".venv"], base, env)
                + _timed(
                    [".venv/bin/python", "-m", "pip", "install", "--quiet", "-e", ".[lab,test]"], base, env
                )
            )
            print(f"run {i + 1}: run.sh setup {uv_s[-1]:.1f} s, pip baseline {pip_s[-1]:.1f} s", flush=True)
        if a.cold:
            repo = Path(tmp) / "uv-cold"
            _clone(repo)
            cold_env = dict(env, UV_CACHE_DIR=str(Path(tmp) / "empty-uv-cache"), PIP_NO_CACHE_DIR="1")
            cold_s.append(_timed(["bash", "run.sh", "setup"], repo, cold_env))
    load = os.getloadavg()[0]
    print(f"\nPython {sys.version.split()[0]}, {os.cpu_count()} cores, load average {load:.1f}")
    print(
        f"bash run.sh setup, fresh clone, warm uv cache: median {statistics.median(uv_s):.1f} s "
        f"({', '.join(f'{s:.1f}' for s in uv_s)})"
    )
    print(
        f"baseline venv + pip install -e .[lab,test], warm pip cache: median "
        f"{statistics.median(pip_s):.1f} s ({', '.join(f'{s:.1f}' for s in pip_s)})"
    )
    print(f"ratio run.sh setup / pip baseline: {statistics.median(uv_s) / statistics.median(pip_s):.2f}")
    if cold_s:
        print(f"bash run.sh setup, fresh clone, empty uv cache: {cold_s[0]:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
