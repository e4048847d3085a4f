"""The ``cosim`` command line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["main"]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="cosim", description="Musculoskeletal co-simulation with FMUs.")
    commands = parser.add_subparsers(dest="command", required=True)
    build = commands.add_parser("build", help="build all FMUs (same as python -m fmus)")
    build.add_argument("--out", default="build/fmus", help="destination folder (default: build/fmus)")
    demo = commands.add_parser("demo", help="run the Plant FMU under a voltage profile and plot it")
    demo.add_argument("--out", default="results/demo", help="output folder (default: results/demo)")
    demo.add_argument("--stop-time", type=float, default=3.0, help="simulated time (s)")
    args = parser.parse_args(argv)

    if args.command == "build":
        from fmus.build import build_all

        for path in build_all(Path(args.out)):
            print(path)
    elif args.command == "demo":
        from cosim.demo import plant_demo

        if not args.stop_time > 2.0:
            parser.error(f"--stop-time must be > 2 s (the profile ends at 1.5 s), got {args.stop_time}")
        plant_demo(args.out, args.stop_time)
    return 0


if __name__ == "__main__":
    sys.exit(main())
