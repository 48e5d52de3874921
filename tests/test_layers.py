"""Layers: the physics imports numpy and scipy only and its modules import each other in one
order; the app's view model (``state``) is pure; widgets know no app module; the dashboards
reach the physics through ``state`` only; framework internals only in ``adapters``."""

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest


@pytest.mark.slow  # a subprocess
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
CORE_ORDER = (
    "_validate",
    "robot",
    "kinematics",
    "optimal",
    "gaits",
    "trajectory",
    "drag",
    "simulate",
    "controls",
    "shape_space",
    "energy",
    "examples",
    "routes",
    "flow",
    "missions",
)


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
                out.add(node.module[len(package) + 1 :].split(".")[0])
        elif isinstance(node, ast.Import):
            out.update(
                a.name[len(package) + 1 :].split(".")[0]
                for a in node.names
                if a.name.startswith(package + ".")
            )
    return out


def test_core_modules_import_each_other_in_one_order():
    modules = {p.stem for p in (SRC / "core").glob("*.py")} - {"__init__"}
    assert modules == set(CORE_ORDER), (
        f"add a new core module to CORE_ORDER, after what it imports: {sorted(modules ^ set(CORE_ORDER))}"
    )
    problems = []
    for i, name in enumerate(CORE_ORDER):
        later = set(CORE_ORDER[i:])
        bad = _relative_imports(SRC / "core" / f"{name}.py", "saucer_edu.core") & later
        if bad:
            problems.append(f"core.{name} imports {sorted(bad)}, which come at or after it")
    assert not problems, "\n".join(problems)


def test_the_order_check_sees_imports_inside_functions(tmp_path):
    f = tmp_path / "m.py"
    f.write_text(
        "from . import kinematics as kin\n\ndef g():\n    from .simulate import simulate\n"
        "    import saucer_edu.core.examples\n"
    )
    assert _relative_imports(f, "saucer_edu.core") == {"kinematics", "simulate", "examples"}


@pytest.mark.slow  # a subprocess
def test_dashboards_import_nothing_from_serving():
    """Serving sits at the edge: the app notebook wires it; the widget layer does not know it."""
    for path in (SRC / "dashboards").glob("*.py"):
        mods = _relative_imports(path, "saucer_edu") | _relative_imports(path, "saucer_edu.dashboards")
        tree = ast.parse(path.read_text(encoding="utf8"))
        parents = {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.level == 2}
        assert "serving" not in mods and not any(m and m.startswith("serving") for m in parents), path
    code = (
        "import sys\nfrom saucer_edu.dashboards import Dashboard\nDashboard()\n"
        "print([m for m in sys.modules if m.startswith('saucer_edu.serving')])\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "[]", res.stdout


def _imports_of_package(folder: Path) -> dict[Path, set[str]]:
    """``{file: top-level saucer_edu modules it imports}`` for every file of ``folder``
    (``from .. import x`` / ``from ..x import y`` / ``import saucer_edu.x``)."""
    out = {}
    for path in sorted(folder.glob("*.py")):
        mods = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf8"))):
            if isinstance(node, ast.ImportFrom) and node.level == 2:
                mods.update([node.module.split(".")[0]] if node.module else [a.name for a in node.names])
            elif (
                isinstance(node, ast.ImportFrom)
                and node.level == 0
                and node.module
                and node.module.startswith("saucer_edu.")
            ):
                mods.add(node.module.split(".")[1])
            elif isinstance(node, ast.Import):
                mods.update(a.name.split(".")[1] for a in node.names if a.name.startswith("saucer_edu."))
        out[path] = mods
    return out


def test_the_import_check_sees_parent_package_imports(tmp_path):
    (tmp_path / "m.py").write_text(
        "from .. import state as st\nfrom ..core import x\n"
        "def f():\n    import saucer_edu.plots\n"
        "from .guard import g\n"
    )
    assert _imports_of_package(tmp_path)[tmp_path / "m.py"] == {"state", "core", "plots"}


def test_widgets_import_no_app_module():
    """A widget draws what it is sent: it may use the adapters, nothing else of the package."""
    bad = {
        p.name: m - {"adapters"} for p, m in _imports_of_package(SRC / "widgets").items() if m - {"adapters"}
    }
    assert not bad, bad


def test_dashboards_reach_the_physics_through_state_only():
    """No ``core`` in the dashboards; matplotlib figures (``plots``) only for the exports."""
    bad = {
        p.name: m & {"core", "plots"} - ({"plots"} if p.name == "exports.py" else set())
        for p, m in _imports_of_package(SRC / "dashboards").items()
    }
    assert not any(bad.values()), bad


@pytest.mark.slow  # a subprocess
def test_state_is_pure():
    """The view model imports no widget and no plotting library (a kernel that only
    evaluates states does not load them)."""
    code = (
        "import sys, saucer_edu.state\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in "
        "('matplotlib', 'ipywidgets', 'anywidget', 'traitlets')]\n"
        "print(bad)\n"
        "raise SystemExit(1 if bad else 0)\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stdout + res.stderr
    assert set().union(*_imports_of_package(SRC / "state").values()) <= {"core"}


#: Private attributes of ipywidgets the app needs (adapters/ipywidgets.py wraps them).
IPYWIDGETS_INTERNALS = re.compile(
    r"_property_lock|_lock_property|\._send\(|_widget_construction_callback|_handle_custom_msg"
    r"|_msg_callbacks"
)


#: Private parts of Tornado the app's server needs (adapters/tornado.py wraps them).
TORNADO_INTERNALS = re.compile(r"_DEFAULT_BACKLOG|\._handle_connection\b|\._sockets\b|\._handlers\[")
#: ... of Voila (adapters/voila.py) and of Jupyter Server / jupyter_client (adapters/jupyter_server.py)
VOILA_INTERNALS = re.compile(r"RequestInfoSocketHandler\._|\._pools\b|[\"']_pools[\"']|[\"']_initialize[\"']")
SERVER_INTERNALS = re.compile(r"_pending_kernels|\._kernels\b|jupyter_server\._tz")


def test_framework_internals_only_in_the_adapters():
    found = []
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC)
        if rel.parts[0] == "adapters":
            continue
        for i, line in enumerate(path.read_text(encoding="utf8").splitlines(), start=1):
            for pattern, adapter in (
                (IPYWIDGETS_INTERNALS, "ipywidgets"),
                (TORNADO_INTERNALS, "tornado"),
                (VOILA_INTERNALS, "voila"),
                (SERVER_INTERNALS, "jupyter_server"),
            ):
                if pattern.search(line):
                    found.append(f"{rel}:{i}: {line.strip()} (use saucer_edu.adapters.{adapter})")
    assert not found, "framework internals outside the adapters:\n" + "\n".join(found)


def test_the_internals_check_finds_them():
    for line in (
        "with self._lock_property(text=t):",
        "'value' in w._property_lock",
        "self._send({'method': 'echo_update'})",
        "W.Widget._widget_construction_callback",
    ):
        assert IPYWIDGETS_INTERNALS.search(line), line
    assert not IPYWIDGETS_INTERNALS.search("self._really_send(*args)")
    for line in ("netutil._DEFAULT_BACKLOG", "self._handle_connection", "self._sockets[fd] = sock"):
        assert TORNADO_INTERNALS.search(line), line
    assert not TORNADO_INTERNALS.search("self._socket_count = 0")
    for line in ("RequestInfoSocketHandler._waiters[k] = self", 'getattr(self, "_pools", {})', "self._pools"):
        assert VOILA_INTERNALS.search(line), line
    for line in ("set(self._kernels) | set(self._pending_kernels)", "from jupyter_server._tz import utcnow"):
        assert SERVER_INTERNALS.search(line), line
    assert not SERVER_INTERNALS.search("self._kernels_seen = 0")
