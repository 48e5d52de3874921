"""``python -m saucer_edu app``: the same as the ``saucer-edu`` console command."""

from .cli import main

raise SystemExit(main())
