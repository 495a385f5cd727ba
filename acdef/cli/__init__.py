"""The ``acdef`` command line: one thin layer over the library (see :mod:`acdef.cli.main`)."""

from acdef.cli.main import main

__all__ = ["main"]
