"""Command-line interface; the only layer that reads files, prints or chooses exit codes."""
