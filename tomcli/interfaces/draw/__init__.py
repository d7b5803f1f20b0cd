"""Pictures of a story's epistemic state: the graphs, the `--why` highlight, the files and JSON they
are written as, and the shell's `:show`."""
