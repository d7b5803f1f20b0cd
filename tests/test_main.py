"""The `tom` command's entry point: it runs the command, with the garbage collector on again."""

from __future__ import annotations

import subprocess
import sys

from tomcli import __version__


def test_the_command_runs_with_the_collector_on_and_what_importing_made_frozen():
    program = (
        "import gc, sys\n"
        "sys.argv = ['tom', '--version']\n"
        "from tomcli.__main__ import main\n"
        "try:\n    main()\n"
        "finally:\n    print(gc.isenabled(), gc.get_freeze_count() > 0)\n"
    )
    result = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, timeout=60)
    assert result.stdout.splitlines()[-1] == "True True", result.stderr


def test_python_m_tomcli_runs_the_command_and_exits_with_its_status():
    result = subprocess.run([sys.executable, "-m", "tomcli", "--version"], capture_output=True, text=True)
    assert (result.returncode, result.stdout) == (0, f"tom {__version__}\n"), result.stderr
    unknown = subprocess.run([sys.executable, "-m", "tomcli", "nonsense"], capture_output=True, text=True)
    assert unknown.returncode == 2 and "No such command 'nonsense'" in unknown.stderr
