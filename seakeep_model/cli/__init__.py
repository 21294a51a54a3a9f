"""The `seakeep` command line.

Each subcommand lives in its own module `seakeep_model/cli/cmd_<name>.py`, which defines

    NAME: str                                  # the subcommand, e.g. "hull"
    HELP: str                                  # one line for `seakeep --help`
    def register(parser: argparse.ArgumentParser) -> None   # add its options
    def run(args: argparse.Namespace) -> int                # do the work; return exit code

Modules are discovered here, so adding a command touches no shared file. Heavy imports
belong inside `run`, so `seakeep --help` stays fast. A `SeakeepError` raised anywhere is a
user mistake: it is printed to stderr as one line, with exit code 2 and no traceback.
"""

from __future__ import annotations

import argparse
import importlib
import pkgutil
import sys
from collections.abc import Sequence

from seakeep_model.errors import SeakeepError


def _command_modules() -> list:
    modules = []
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name.startswith("cmd_"):
            modules.append(importlib.import_module(f"{__name__}.{info.name}"))
    return modules


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every discovered subcommand."""
    parser = argparse.ArgumentParser(
        prog="seakeep",
        description="Ship seakeeping by strip theory, as an FMI co-simulation unit.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for module in _command_modules():
        p = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.register(p)
        p.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the `seakeep` console command."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "_run"):
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(args._run(args) or 0)
    except SeakeepError as exc:
        print(f"seakeep {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("seakeep: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
