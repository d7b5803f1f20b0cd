"""`tom eval`'s work below the command: answering benchmark examples, scoring them, in parallel."""
