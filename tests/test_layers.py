"""Layers: the physics imports numpy and scipy only; its modules import each other in one order."""

import ast
import subprocess
import sys
from pathlib import Path


def test_core_imports_no_gui_or_plotting():
    code = (
        "import sys, saucer_edu, saucer_edu.core\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in "
        "('matplotlib', 'ipywidgets', 'anywidget', 'IPython', 'traitlets')]\n"
        "print(bad)\n"
        "raise SystemExit(1 if bad else 0)\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr


# ---- the order of the core modules ------------------------------------------------------
SRC = Path(__file__).resolve().parents[1] / "src" / "saucer_edu"

#: Each core module may import only modules before it (at the top or inside a function).
CORE_ORDER = ("_validate", "robot", "kinematics", "optimal", "gaits", "trajectory", "drag",
              "simulate", "controls", "shape_space", "energy", "examples", "routes", "flow",
              "missions")


def _relative_imports(path: Path, package: str) -> set[str]:
    """Modules of ``package`` that the file imports (``from . import x``, ``from .x import y``,
    ``import saucer_edu.core.x``), wherever in the file the import stands."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1 and node.module:
                out.add(node.module.split(".")[0])
            elif node.level == 1:
                out.update(a.name for a in node.names)
            elif node.level == 0 and node.module and node.module.startswith(package + "."):
                out.add(node.module[len(package) + 1:].split(".")[0])
        elif isinstance(node, ast.Import):
            out.update(a.name[len(package) + 1:].split(".")[0] for a in node.names
                       if a.name.startswith(package + "."))
    return out


def test_core_modules_import_each_other_in_one_order():
    modules = {p.stem for p in (SRC / "core").glob("*.py")} - {"__init__"}
    assert modules == set(CORE_ORDER), ("add a new core module to CORE_ORDER, after what it "
                                        f"imports: {sorted(modules ^ set(CORE_ORDER))}")
    problems = []
    for i, name in enumerate(CORE_ORDER):
        later = set(CORE_ORDER[i:])
        bad = _relative_imports(SRC / "core" / f"{name}.py", "saucer_edu.core") & later
        if bad:
            problems.append(f"core.{name} imports {sorted(bad)}, which come at or after it")
    assert not problems, "\n".join(problems)


def test_the_order_check_sees_imports_inside_functions(tmp_path):
    f = tmp_path / "m.py"
    f.write_text("from . import kinematics as kin\n\ndef g():\n    from .simulate import simulate\n"
                 "    import saucer_edu.core.examples\n")
    assert _relative_imports(f, "saucer_edu.core") == {"kinematics", "simulate", "examples"}


def test_dashboards_import_nothing_from_serving():
    """Serving sits at the edge: the app notebook wires it; the widget layer does not know it."""
    for path in (SRC / "dashboards").glob("*.py"):
        mods = _relative_imports(path, "saucer_edu") | _relative_imports(path, "saucer_edu.dashboards")
        tree = ast.parse(path.read_text(encoding="utf8"))
        parents = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level == 2}
        assert "serving" not in mods and not any(m and m.startswith("serving") for m in parents), path
    code = ("import sys\nfrom saucer_edu.dashboards import Dashboard\nDashboard()\n"
            "print([m for m in sys.modules if m.startswith('saucer_edu.serving')])\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "[]", res.stdout
