"""``python -m antisway.cli``: the ``antisway`` command."""

import sys

from antisway.cli import main

sys.exit(main())
