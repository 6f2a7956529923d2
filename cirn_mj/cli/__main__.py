"""`python -m cirn_mj.cli`: the same as the `cirn-mj` command."""

import sys

from cirn_mj.cli import main

sys.exit(main())
