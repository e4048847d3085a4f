"""Sphinx configuration of the API reference: built from the packages' NumPy-style docstrings.

Build (warnings are errors; ``tests/test_tooling.py`` runs the same command)::

    python -m sphinx -W --keep-going -b html docs/api build/api
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

project = "msk-cosim"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.autosummary", "numpydoc"]
autosummary_generate = True
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": True}
autodoc_typehints = "none"  # the signatures show the names; the docstrings give the units
numpydoc_show_class_members = False
numpydoc_validation_checks: set[str] = set()
templates_path = ["_templates"]
exclude_patterns = ["_build"]
html_theme = "alabaster"
