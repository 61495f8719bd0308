"""``python -m flighttest``: the same as the ``flighttest`` command."""

import sys

from .cli import main

sys.exit(main())
