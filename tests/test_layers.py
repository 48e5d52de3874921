"""The physics layer imports numpy and scipy only."""

import subprocess
import sys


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
