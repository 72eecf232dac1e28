"""The `jist` command of the Python package: the C++ command line, run in this process."""

import sys


def main() -> int:
    """Runs `jist` with sys.argv and exits with its status (0, 1, or 2 for bad input)."""
    from jist import _core  # after jist's __init__, which sets the data directory

    sys.exit(_core.cli(["jist", *sys.argv[1:]]))
