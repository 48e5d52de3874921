"""Where the server's memory grew between two tracemalloc snapshots of a soak.

Run:  .venv/bin/python benchmarks/tracemalloc_diff.py FIRST.tracemalloc LAST.tracemalloc [--top 15]

The snapshots come from ``benchmarks/bench_soak.py --tracemalloc DIR`` (the server process
writes one every ``--snapshot-every`` seconds). Prints the traced total of each snapshot and
the allocation sites (grouped by source line, and by traceback for the largest) whose memory
grew most between them, as Markdown.
"""

from __future__ import annotations

import argparse
import tracemalloc

KiB = 1024


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("first")
    ap.add_argument("last")
    ap.add_argument("--top", type=int, default=15)
    a = ap.parse_args()
    filters = [tracemalloc.Filter(False, tracemalloc.__file__), tracemalloc.Filter(False, "<frozen *>")]
    s0 = tracemalloc.Snapshot.load(a.first).filter_traces(filters)
    s1 = tracemalloc.Snapshot.load(a.last).filter_traces(filters)
    t0 = sum(s.size for s in s0.statistics("filename"))
    t1 = sum(s.size for s in s1.statistics("filename"))
    print(f"traced: {t0 / KiB**2:.1f} MiB -> {t1 / KiB**2:.1f} MiB ({(t1 - t0) / KiB:+.0f} KiB)\n")
    print("| growth [KiB] | blocks | where (file:line) |\n|---|---|---|")
    for d in s1.compare_to(s0, "lineno")[: a.top]:
        f = d.traceback[0]
        where = f.filename.split("site-packages/")[-1]
        print(f"| {d.size_diff / KiB:+.0f} | {d.count_diff:+d} | {where}:{f.lineno} |")
    print("\nLargest growth by traceback:\n")
    for d in s1.compare_to(s0, "traceback")[:3]:
        print(f"{d.size_diff / KiB:+.0f} KiB, {d.count_diff:+d} blocks:")
        for line in d.traceback.format()[-12:]:
            print("    " + line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
