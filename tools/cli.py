"""The ``ddp116`` command: one entry point, a subcommand per job."""
from __future__ import annotations

import sys


def _monitor(argv):
    from tools.monitor_cmd import main
    return main(argv)


def _asm(argv):
    try:
        from assembler.cli import main
    except ImportError as e:
        print(f"ddp116 asm: assembler not available ({e})", file=sys.stderr)
        return 2
    return main(argv)


def _link(argv):
    from assembler.cli import link_main
    return link_main(argv)


def _plot(argv):
    from tools.plot import main
    return main(argv)


def _boot(argv):
    from tools.boot import main
    return main(argv)


def _profile(argv):
    from tools.profile import main
    return main(argv)


def _tape(argv):
    from tools.tape_cmd import main
    return main(argv)


def _bench(argv):
    from tools.bench import main
    return main(argv)


SUBCOMMANDS = {
    "boot": (_boot, "load a program and run it on this terminal as the teletype, arm attached"),
    "monitor": (_monitor, "the console monitor: run scripts, examine and deposit, debug"),
    "asm": (_asm, "assemble DAP-16 sources (each file its own program)"),
    "link": (_link, "link object tapes into a self-loading tape or image, with a load map"),
    "plot": (_plot, "draw a --trajectory CSV: side and top views of the arm's path"),
    "profile": (_profile, "machine time and cycles per DAP subroutine for a run"),
    "tape": (_tape, "make, list and edit task tapes for the AUTO Exec (docs/tape.md)"),
    "bench": (_bench, "measure the emulator's speed"),
}


def version() -> str:
    from importlib.metadata import PackageNotFoundError, version as installed
    try:
        return installed("ddp116")
    except PackageNotFoundError:
        return "(not installed)"


def usage(out) -> None:
    print("usage: ddp116 SUBCOMMAND [options]   (ddp116 --version: the version)\n\n"
          "subcommands:", file=out)
    for name, (_, text) in SUBCOMMANDS.items():
        print(f"  {name:<10} {text}", file=out)
    print("\n'ddp116 SUBCOMMAND --help' describes each.  In boot, Ctrl-E reaches the "
          "console monitor\n(cont returns to the teletype, q quits).", file=out)


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv:
        usage(sys.stderr)
        return 2
    if argv[0] in ("-h", "--help", "help"):
        usage(sys.stdout)
        return 0
    if argv[0] in ("-V", "--version"):
        print(f"ddp116 {version()}")
        return 0
    entry = SUBCOMMANDS.get(argv[0])
    if entry is None:
        print(f"ddp116: unknown subcommand {argv[0]!r}; try 'ddp116 --help'", file=sys.stderr)
        return 2
    from tools.outfiles import run_command
    return run_command(f"ddp116 {argv[0]}", entry[0], argv[1:])


if __name__ == "__main__":
    sys.exit(main())
