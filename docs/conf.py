# Sphinx configuration of auvplan's documentation: `make docs` builds it into build/docs with
# warnings as errors. The pages are the docs/*.md files (MyST); the API reference is autodoc over
# the installed package (the bound classes' docstrings and signatures, and the Python modules').
project = "auvplan"
author = "the auvplan developers"
extensions = ["myst_parser", "sphinx.ext.autodoc"]
highlight_language = "none"  # literal blocks are plain text (the docstrings) unless a page says otherwise
source_suffix = {".md": "markdown"}
exclude_patterns = []
root_doc = "index"
html_theme = "alabaster"
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True}
autodoc_typehints = "signature"
myst_heading_anchors = 3
# The pages link to files of the repository (benchmarks/results/*.md, sources): they are not pages of
# this site, so a link that names one is not a broken cross-reference.
suppress_warnings = ["myst.xref_missing"]


def _verbatim(app, what, name, obj, options, lines):
    """The docstrings are plain text (argument: meaning), not reStructuredText: shown as written."""
    if any(line.strip() for line in lines):
        lines[:] = ["::", ""] + ["    " + line for line in lines] + [""]


def setup(app):
    app.connect("autodoc-process-docstring", _verbatim)
