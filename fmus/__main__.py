"""``python -m fmus``: build the FMUs (:func:`fmus.build.main`)."""

import sys

from fmus.build import main

if __name__ == "__main__":
    sys.exit(main())
