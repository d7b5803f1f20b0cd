"""The `tom` commands, one module each, named after the command: the only modules that know typer."""
