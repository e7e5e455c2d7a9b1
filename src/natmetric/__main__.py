"""``python -m natmetric``: the command line."""

from natmetric.cli import main

raise SystemExit(main())
