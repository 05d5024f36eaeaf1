"""Sphinx configuration of railbridge's documentation.

Build (from the repository's root, after ``python -m pip install -e '.[docs]'``)::

    python -m sphinx -W --keep-going -b html docs docs/_build/html

``-D plot_gallery=0`` skips running the gallery's examples (the quick build). The build runs the
code of the checkout it lives in (the repository's root comes first on ``sys.path``).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(DOCS / "_ext"))
# the build's subprocesses (the paper's scenario, the gallery's pools) import this checkout too
os.environ["PYTHONPATH"] = os.pathsep.join(
    [str(ROOT), *([os.environ["PYTHONPATH"]] if os.environ.get("PYTHONPATH") else [])]
)
os.environ.setdefault("MPLBACKEND", "Agg")

import railbridge  # noqa: E402

project = "railbridge"
author = "railbridge developers"
copyright = "railbridge developers, MIT License"
version = release = railbridge.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx-mathjax-offline",  # MathJax copied into the site: equations without a network
    "sphinx.ext.viewcode",
    "numpydoc",
    "myst_parser",
    "sphinxarg.ext",
    "sphinx_gallery.gen_gallery",
    "sphinx_copybutton",
    # docs/_ext: generated from the code at build time
    "parameter_reference",
    "api_pages",
    "architecture_layers",
    "paper_results",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = [
    "_build",
    "_generated",
    "gallery/README.rst",
    "auto_gallery/*.ipynb",
    "auto_gallery/*.py",
    "auto_gallery/*.zip",
    "auto_gallery/*.md5",
    "auto_gallery/*.json",
    "auto_gallery/*.codeobj.json",
    "sg_execution_times.rst",
    "**/sg_execution_times.rst",
]
templates_path = ["_templates"]
suppress_warnings = ["myst.header"]  # the changelog and the manual start their levels at ##/###

# MyST: Markdown pages with math and definition lists
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3

# autodoc and numpydoc: the docstrings are numpydoc; a class's members are listed by autodoc
autodoc_default_options = {"members": True, "member-order": "bysource"}
autodoc_typehints = "none"  # the docstrings give the types, with units
autodoc_class_signature = "mixed"
autosummary_generate = False  # api_pages writes the module pages itself
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks: set[str] = set()
numpydoc_xref_param_type = False

# the gallery: short examples executed at build time
sphinx_gallery_conf = {
    "examples_dirs": ["gallery"],
    "gallery_dirs": ["auto_gallery"],
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "matplotlib_animations": False,
    "reset_modules": ("matplotlib",),
    "show_memory": False,
    "write_computation_times": True,
    "min_reported_time": 1,
}

html_theme = "pydata_sphinx_theme"
html_title = f"railbridge {release}"
html_static_path = ["_static"]
html_css_files = ["railbridge.css"]
html_theme_options = {
    "navbar_align": "left",
    "show_toc_level": 2,
    "navigation_with_keys": False,
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version"],
    "secondary_sidebar_items": ["page-toc"],
}
html_show_sourcelink = False
html_copy_source = False
# pages without children: no empty navigation column
html_sidebars = {
    page: []
    for page in ("getting-started", "architecture", "performance", "changelog", "VERIFICATION")
}
html_context = {"default_mode": "light"}
