"""``python -m cosim``: the same command line as ``cosim`` (:func:`cosim.cli.main`), for an interpreter without the script on its path."""

from .cli import main

if __name__ == "__main__":
    raise SystemExit(main())
