"""``python -m cosim``: the same command line as ``cosim`` (:func:`cosim.cli.main`), for an interpreter without the script on its path."""

from .cli import main

raise SystemExit(main())
