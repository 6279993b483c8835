"""Imported before every test module: roverscan first, so its BLAS thread setting precedes numpy."""

import roverscan  # noqa: F401
