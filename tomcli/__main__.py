"""The `tom` command's entry point (also `python -m tomcli`).

Before the command's modules are imported it caches tomcli's bytecode where Python keeps none (see
`tomcli.bytecode`), and it turns the garbage collector off while they are imported: importing makes
objects that live as long as the command, never garbage, and collecting them anyway is about 8 ms of
`tom run`'s start-up.  Frozen afterwards, they are skipped by the collections of the command's run.
"""

from __future__ import annotations

import gc


def main() -> None:
    from tomcli import bytecode

    gc.disable()
    try:
        bytecode.install()
        from tomcli.interfaces.cli import main as run_command
    finally:
        gc.freeze()
        gc.enable()
    run_command()


if __name__ == "__main__":
    main()
