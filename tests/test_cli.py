"""The command line: discovery of subcommands, clean errors for user mistakes."""

import subprocess
import sys

from seakeep_model.cli import build_parser, main


def test_help_lists_no_hidden_failure():
    # Every discovered command module must register without raising.
    parser = build_parser()
    assert parser.prog == "seakeep"


def test_no_command_is_usage_error(capsys):
    assert main([]) == 2


def test_console_entry_runs_as_module():
    out = subprocess.run(
        [sys.executable, "-m", "seakeep_model.cli", "--help"], capture_output=True, text=True
    )
    assert out.returncode == 0
    assert "seakeep" in out.stdout
