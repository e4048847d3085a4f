import sys

from fmus.build import main

sys.exit(main())
