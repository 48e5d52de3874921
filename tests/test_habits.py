"""Habits the repository keeps: notebooks without outputs, hooks pinned like the lock."""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def _locked(name: str) -> str:
    text = (ROOT / "uv.lock").read_text()
    m = re.search(rf'^\[\[package\]\]\nname = "{re.escape(name)}"\nversion = "([^"]+)"', text, re.M)
    assert m, f"{name} is not in uv.lock"
    return m.group(1)


def test_pre_commit_hooks_pin_the_locked_ruff_and_strip_notebooks():
    cfg = yaml.safe_load((ROOT / ".pre-commit-config.yaml").read_text())
    hooks = {h["id"]: h for repo in cfg["repos"] for h in repo["hooks"]}
    assert {"ruff", "ruff-format", "nbstripout"} <= set(hooks)
    for hid in ("ruff", "ruff-format"):
        assert hooks[hid]["additional_dependencies"] == [f"ruff=={_locked('ruff')}"], hid
    # the JS/CSS formatter is the Biome of package-lock.json, and the bundle follows js/
    assert hooks["biome"]["entry"].startswith("node_modules/.bin/biome check --write")
    assert re.search(hooks["biome"]["files"], "js/view/widget.js")
    assert re.search(hooks["biome"]["files"], "src/saucer_edu/static/view.css")
    assert hooks["view-bundle"]["entry"] == "npm run --silent build"


def test_notebooks_are_committed_without_outputs():
    bad = []
    for nb_path in ROOT.glob("**/*.ipynb"):
        rel = nb_path.relative_to(ROOT)
        if rel.parts[0] in (".venv", "build") or ".ipynb_checkpoints" in rel.parts or "output" in rel.parts:
            continue
        nb = json.loads(nb_path.read_text())
        for cell in nb["cells"]:
            if cell["cell_type"] == "code" and (cell.get("outputs") or cell.get("execution_count")):
                bad.append(str(rel))
                break
    assert not bad, bad
