import os
import sys

# python -m puts the current folder first on sys.path: a model module there (or a file that
# shadows one tripgen imports later) would run as if installed; the console script has no such
# entry, and neither does this
if sys.path and os.path.realpath(sys.path[0] or os.curdir) == os.path.realpath(os.getcwd()):
    del sys.path[0]

from .cli import main  # noqa: E402  (after the path is cleaned)

sys.exit(main())
