"""``python -m orchestrator`` is the ``slfm`` command."""

import sys

from orchestrator.cli import main

sys.exit(main())
