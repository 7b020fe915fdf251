"""The ``auvplan`` command line."""

from __future__ import annotations

import argparse
import sys
from typing import Optional, Sequence

from . import __version__, solver_names


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="auvplan",
        description="Plan and time long-range AUV missions (route planner, local path planner, mission supervisor).",
    )
    p.add_argument("--version", action="version", version=f"auvplan {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    sub.add_parser("solvers", help="list the solver names accepted by every planner", description="List solver names.")
    return p


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command == "solvers":
        for name in solver_names():
            print(name)
        return 0
    parser.print_help()
    return 0


if __name__ == "__main__":
    sys.exit(main())
