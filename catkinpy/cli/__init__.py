"""The command-line layer: the only code that prints, reads arguments or exits."""
