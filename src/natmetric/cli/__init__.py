"""The ``natmetric`` command line (see :mod:`.main`)."""

from natmetric.cli.main import build_parser, main

__all__ = ["build_parser", "main"]
