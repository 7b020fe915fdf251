"""`auvplan batch` speed-up: missions 0..N-1 of Scenario.paper(0) on one worker and on two.

Usage: python benchmarks/batch.py [--missions 8,40] [--out benchmarks/results/batch.md]

Run it on an otherwise idle machine: it measures wall time. The missions fly the library's default
policy (robust), whose way home plans local paths, so a mission takes a few seconds.
"""

from __future__ import annotations

import argparse
import os
import platform
import tempfile
import time
from pathlib import Path

import auvplan as ap
from auvplan.experiment import batch


def batch_seconds(n: int, workers: int) -> float:
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        batch(ap.Scenario.paper(0), n, Path(d), workers=workers, progress=False)
        return time.perf_counter() - t0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--missions", default="8,40", help="comma-separated batch sizes")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "batch.md")
    args = parser.parse_args()
    lines = ["# Batch", "",
             f"Produced by `python benchmarks/batch.py --missions {args.missions}` (auvplan {ap.__version__}, Python "
             f"{platform.python_version()}, {platform.machine()}, {os.cpu_count()} cores). `auvplan batch` of "
             f"Scenario.paper(0), missions 0..N-1, policy {ap.Scenario().policy} (the default); wall time of the whole "
             "batch, the workers' start-up included, after a warm-up batch of one mission.", "",
             "| missions | 1 worker (s) | 2 workers (s) | speed-up |", "|---|---|---|---|"]
    batch_seconds(1, 1)  # warm-up: the first batch of a process pays for its imports and caches
    for n in (int(m) for m in args.missions.split(",")):
        one, two = batch_seconds(n, 1), batch_seconds(n, 2)
        lines.append(f"| {n} | {one:.1f} | {two:.1f} | {one / two:.2f}x |")
    lines.append("")
    text = "\n".join(lines)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)


if __name__ == "__main__":
    main()
