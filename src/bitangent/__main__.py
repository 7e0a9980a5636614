"""`python -m bitangent`: the same as the `bitangent` command."""

import sys

from .cli import main

sys.exit(main())
