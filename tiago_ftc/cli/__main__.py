"""``python -m tiago_ftc.cli``."""

from tiago_ftc.cli.app import main

main()
