"""``python -m replicate``: see :mod:`replicate.cli`."""
import sys

from replicate.cli import main

sys.exit(main())
