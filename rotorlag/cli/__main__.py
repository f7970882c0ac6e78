"""``python -m rotorlag.cli``: the ``rotorlag`` command."""
import sys

from rotorlag.cli import main

if __name__ == "__main__":
    sys.exit(main())
