"""``python -m tiago_ftc.cli``."""

from tiago_ftc.cli.entry import main

main()
