"""ddp116 monitor: build a machine and drive it from a script or the keyboard.

At the MON> prompt, q (or exit) quits; while a program runs on the terminal, Ctrl-E
stops it and comes back to the prompt, cont goes on."""
from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

from emulator import isa
from emulator.machine import Machine
from emulator.monitor import HELP, Monitor
from tools.boot import memory_words
from tools.outfiles import read_text


def build_parser():
    p = argparse.ArgumentParser(prog="ddp116 monitor", description=__doc__,
                                epilog=HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("script", nargs="?", help="monitor script (relative file names "
                   "resolve against its folder); without it, an interactive prompt")
    p.add_argument("--machine", choices=sorted(isa.MODELS), default="ddp116")
    p.add_argument("--memory", type=memory_words,
                   help="memory size: 4096-32768 words, or 4K, 8K, 16K, 32K")
    p.add_argument("--illegal", choices=("stop", "nop"), default="stop",
                   help="what an instruction the machine lacks does (default: stop)")
    p.add_argument("--no-idle-skip", action="store_true",
                   help="execute device wait loops instead of skipping to the next event")
    p.add_argument("--quiet", action="store_true", help="do not echo script lines")
    p.add_argument("--manipulator", action="store_true",
                   help="attach the GPI on '40 with the servo arm at rest behind it, "
                   "and the commands arm, lever, breaker, trajectory, rules")
    return p


def make_machine(args) -> Machine:
    return Machine(args.machine, memory_words=args.memory, illegal=args.illegal,
                   idle_skip=not args.no_idle_skip)


def main(argv) -> int:
    args = build_parser().parse_args(argv)
    try:
        machine = make_machine(args)
    except ValueError as e:
        print(f"ddp116 monitor: {e}", file=sys.stderr)
        return 2
    mon = Monitor(machine, echo=not args.quiet)
    if args.manipulator:
        from tools.arm import add_arm_commands, attach_arm
        gpi, plant = attach_arm(machine)
        add_arm_commands(mon, gpi, plant)
    if args.script:
        path = Path(args.script)
        if not path.exists():
            print(f"ddp116 monitor: no such script: {path}", file=sys.stderr)
            return 2
        # Ctrl-C or SIGTERM: the outputs are finished, then tools.outfiles says so
        mon.run_script(path, read_text(path, "script"))
        return 0
    return interactive(mon)


def interactive(mon: Monitor) -> int:
    """A prompt.  While a program runs the terminal is its teletype; Ctrl-E (or
    Ctrl-C) stops it and returns here."""
    from tools.teletype import Session, raw_keyboard
    mon.echo = False
    print(f"DDP-116 monitor ({mon.m.model.name}, {len(mon.m.memory)} words). "
          "Type help; while a program runs, Ctrl-E stops it.")
    session = Session(mon.m, mon, speed=None, interactive=sys.stdin.isatty(),
                      escape_stops=True)
    mon.m.asr.on_print = mon._tty_print

    def runner(limit, breakpoints, tracer):
        mon.m.asr.on_print = session._print
        try:
            with raw_keyboard():
                return session.run(limit, breakpoints, tracer)
        finally:
            mon.m.asr.on_print = mon._tty_print
            mon.tty_column = 1 if session.mid_line else 0
    if sys.stdin.isatty():
        mon.runner = runner

    def on_sigint(signum, frame):
        mon.m.cpu.request_stop("stopped from the console")
    old = signal.signal(signal.SIGINT, on_sigint)
    try:
        while not mon.quit:
            try:
                line = input("MON> ")
            except EOFError:
                break
            mon.execute(line)
    finally:
        signal.signal(signal.SIGINT, old)
        mon.finish()
    return 0
