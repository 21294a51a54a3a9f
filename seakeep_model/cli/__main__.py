import sys

from seakeep_model.cli import main

sys.exit(main())
