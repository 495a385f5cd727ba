import sys

from acdef.cli.main import main

sys.exit(main())
