#!/usr/bin/env python
"""Build the student and instructor homework notebooks from one source each.

    python homework/build.py           # write homework/student/hwN.ipynb, homework/instructor/hwN.ipynb
                                       # and the checker's hashed table src/saucer_edu/homework/_table.py
    python homework/build.py --check   # exit with status 1 if a committed build is out of date
    python homework/build.py --nbgrader COURSE   # an nbgrader course folder: COURSE/source/hwN/hwN.ipynb

Sources live in ``homework/source/hwN.ipynb``; edit only those, then rebuild. Cell tags:

``solution``
    Code cell: the instructor version keeps it; the student version gets a stub instead — the
    cell metadata ``saucer_edu.stub`` if present, otherwise one line
    ``answer_x = None  # YOUR CODE HERE`` for every ``answer_x`` the cell assigns (so that the
    student notebook runs, and ``check`` answers "not answered yet").
    Markdown cell: replaced by an answer prompt in the student version.
``instructor``
    Only in the instructor version (notes, expected difficulties).
``student``
    Only in the student version.

Both builds are written without outputs, so that they can be committed and diffed.
"""

from __future__ import annotations

import argparse
import copy
import re
import sys
from pathlib import Path

import nbformat

HERE = Path(__file__).resolve().parent
SOURCES = HERE / "source"
TABLE = HERE.parent / "src" / "saucer_edu" / "homework" / "_table.py"
VARIANTS = ("student", "instructor")
BUILD_TAGS = {"solution", "instructor", "student"}
STUB_MARK = "# YOUR CODE HERE"
MARKDOWN_PROMPT = "**Your answer.** *Double-click to write your derivation or explanation here.*"
_ANSWER = re.compile(r"^(answer_\w+)\s*=", re.MULTILINE)


def stub_for(cell: nbformat.NotebookNode) -> str:
    """The student's version of a solution code cell."""
    meta = cell.get("metadata", {}).get("saucer_edu", {})
    if "stub" in meta:
        return meta["stub"]
    names = list(dict.fromkeys(_ANSWER.findall(cell.source)))
    if not names:
        return STUB_MARK
    return "\n".join(f"{name} = None  {STUB_MARK}" for name in names)


def _banner(source_name: str) -> nbformat.NotebookNode:
    cell = nbformat.v4.new_markdown_cell(
        "> **Instructor version — contains the solutions.** Generated from "
        f"`homework/source/{source_name}` by `homework/build.py`; edit the source, not this file."
    )
    cell.id = "instructor-banner"
    return cell


def build(source: Path, variant: str) -> nbformat.NotebookNode:
    """The ``variant`` ("student" or "instructor") of one source notebook, without outputs."""
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    src = nbformat.read(source, as_version=4)
    out = nbformat.v4.new_notebook()
    out.metadata = copy.deepcopy(src.metadata)
    out.metadata["saucer_edu"] = {"generated_from": f"homework/source/{source.name}", "variant": variant}
    if variant == "instructor":
        out.cells.append(_banner(source.name))
    for cell in src.cells:
        tags = set(cell.get("metadata", {}).get("tags", []))
        if "instructor" in tags and variant != "instructor":
            continue
        if "student" in tags and variant != "student":
            continue
        new = copy.deepcopy(cell)
        new.metadata.pop("saucer_edu", None)
        if variant == "student":
            if "solution" in tags:
                new.source = stub_for(cell) if cell.cell_type == "code" else MARKDOWN_PROMPT
            kept = [t for t in new.metadata.get("tags", []) if t not in BUILD_TAGS]
            if kept:
                new.metadata["tags"] = kept
            else:
                new.metadata.pop("tags", None)
        if new.cell_type == "code":
            new.outputs = []
            new.execution_count = None
        out.cells.append(new)
    nbformat.validate(out)
    return out


def render(nb: nbformat.NotebookNode) -> str:
    return nbformat.writes(nb) + "\n"


def targets() -> list[tuple[Path, str, Path]]:
    """(source, variant, output path) for every homework source."""
    return [
        (src, variant, HERE / variant / src.name)
        for src in sorted(SOURCES.glob("hw*.ipynb"))
        for variant in VARIANTS
    ]


def table_text() -> str:
    """The checker's hashed table, computed from ``answers.py`` (the equations of motion)."""
    sys.path.insert(0, str(HERE))
    try:
        import answers
    finally:
        sys.path.remove(str(HERE))
    return answers.render_table()


def stale(table: bool = True) -> list[Path]:
    """Built notebooks (and the hashed table) that are missing or differ from a fresh build."""
    out = []
    for src, variant, path in targets():
        if not path.exists() or path.read_text(encoding="utf-8") != render(build(src, variant)):
            out.append(path)
    if table and (not TABLE.exists() or TABLE.read_text(encoding="utf-8") != table_text()):
        out.append(TABLE)
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--check", action="store_true", help="only check that the committed builds are up to date"
    )
    parser.add_argument(
        "--nbgrader",
        metavar="COURSE",
        type=Path,
        help="write an nbgrader course folder (source/ and nbgrader_config.py)",
    )
    args = parser.parse_args(argv)
    if args.nbgrader:
        sys.path.insert(0, str(HERE))
        import nbgrader_course

        for path in nbgrader_course.write_course(args.nbgrader):
            print(f"wrote {path}")
        return 0
    if args.check:
        bad = stale()
        for path in bad:
            print(f"out of date: {path.relative_to(HERE.parent)}")
        if bad:
            print("run: python homework/build.py")
        return 1 if bad else 0
    for src, variant, path in targets():
        path.parent.mkdir(exist_ok=True)
        path.write_text(render(build(src, variant)), encoding="utf-8")
        print(f"wrote {path.relative_to(HERE.parent)}")
    TABLE.write_text(table_text(), encoding="utf-8")
    print(f"wrote {TABLE.relative_to(HERE.parent)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
