"""The `tom` command's entry point (also `python -m tomcli`).

The garbage collector is off while the command's modules are imported: importing makes objects
that live as long as the command, never garbage, and collecting them anyway is a tenth of `tom
run`'s start-up (`benchmarks/startup.py`).  Frozen afterwards, they are skipped by the collections
of the command's run.
"""

from __future__ import annotations

import gc


def main() -> None:
    gc.disable()
    try:
        from tomcli.interfaces.cli import main as run_command
    finally:
        gc.freeze()
        gc.enable()
    run_command()


if __name__ == "__main__":
    main()
