"""ddp116 boot: load a program the way the real machine was loaded and run it on this
terminal as the ASR-33, with the GPI and the simulated arm attached.

PROGRAM: DAP-16 sources (.dap, each file its own program, assembled and linked here),
object tapes (.obj, from ddp116 asm or the original DAP-16; linked here, sources and
tapes may be mixed), a self-loading paper tape (.ptp/.slst) or a memory image (.img).
Without PROGRAM the bundled control program (the TTY Exec) runs.  The tape goes into
the high-speed reader and the key-in loader at '1 reads it (fast-forwarded: the pacing
starts with the program); --load direct deposits the words instead.  A tape that
starts its program itself (asm --format slst with an END address) just runs.

On the terminal: Ctrl-E leaves the teletype for the console monitor (help lists its
commands, cont returns to the teletype, q quits).  Lines piped into standard input are
typed like --keys.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from assembler.cli import parse_words
from dap_src import source
from emulator import isa
from emulator.devices.tape import TapeImage
from emulator.machine import Machine
from emulator.monitor import Monitor

ROOT = Path(__file__).resolve().parents[1]
#: The whole control program, in load order: the TTY Exec (its start address is the
#: program's), the commands, the manipulator routines, the library, the tables.  The
#: teletype demo stays available as dap_src/demo/hello.dap.  Package data of dap_src,
#: so that an installed ddp116 finds it.
DEFAULT_PROGRAM = [source(p) for p in (
    "exec/ttyx.dap", "cmds/modes.dap", "cmds/grip.dap", "cmds/type.dap", "cmds/move.dap",
    "manip/manio.dap", "manip/hand.dap", "lib/arith.dap", "lib/tty.dap",
    "tables/install.dap", "tables/grid.dap")]

SOURCE_TYPES = (".dap", ".asm", ".src")
OBJECT_TYPES = (".obj",)
TAPE_TYPES = (".ptp", ".slst")
IMAGE_TYPES = (".img",)

# The TTY Exec's prompt: scripted lines for the default program wait for it
EXEC_PROMPT = "> "


class BootError(Exception):
    pass


def memory_words(text: str) -> int:
    """--memory: 8192, '20000 or 8K / 32K as SIMH and h16 users write it."""
    try:
        return parse_words(text)
    except ValueError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def build_parser():
    p = argparse.ArgumentParser(prog="ddp116 boot", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", nargs="*",
                   help=".dap sources and .obj object tapes, or one .ptp/.slst tape or .img image")
    p.add_argument("--machine", choices=sorted(isa.MODELS), default="ddp116")
    p.add_argument("--memory", type=memory_words,
                   help="memory size: words or K (8K, 32K; default: the machine's)")
    p.add_argument("--speed", default="1",
                   help="machine time per wall second: a number (1 = real time) or max")
    p.add_argument("--load", choices=("keyin", "direct"), default="keyin",
                   help="keyin: through the key-in loader and the reader (default); "
                        "direct: deposit the words")
    p.add_argument("--start", help="start address, a number or a label (default: the "
                                   "program's own)")
    p.add_argument("--ptr", help="tape to mount in the reader once the program runs")
    p.add_argument("--ptp", help="file that receives what the program punches")
    p.add_argument("--keys", help="type these lines (\\n separates) when the program waits for input")
    p.add_argument("--script", help="file of lines to type, one each time the program waits")
    p.add_argument("--stay", action="store_true",
                   help="after the --keys/--script lines the terminal stays the teletype's "
                        "keyboard (default: the run ends when the program waits again)")
    p.add_argument("--prompt", help="wait for this printed text before each scripted line "
                   "(default: the TTY Exec's '> ' for the default program; for others, "
                   "input mode and a quarter second of silence)")
    p.add_argument("--transcript", help="copy everything the teletype prints to this file")
    p.add_argument("--trajectory", help="record the arm (machine time, axes, hand) to this "
                   "CSV while it moves (ddp116 plot draws it)")
    p.add_argument("--ss", action="append", default=[], metavar="N",
                   help="set sense switch N (1-4); may be repeated")
    p.add_argument("--time", type=float, help="stop after this many seconds of machine time")
    p.add_argument("--no-arm", action="store_true", help="no GPI and arm")
    return p


class Loaded:
    """What loading told us: the start address (None: unknown), the entry symbols of
    the program (name -> address; empty for a bare tape), every label known (entries
    included), and whether the tape started the program itself."""

    def __init__(self, start: int | None, symbols: dict | None = None, labels=None,
                 started: bool = False):
        self.start = start
        self.symbols = dict(symbols or {})
        self.labels = dict(labels or self.symbols)
        self.started = started


def load_program(machine: Machine, paths: list[Path], mode: str) -> Loaded:
    """Put the program into memory."""
    for p in paths:
        if not p.exists():
            raise BootError(f"no such file: {p}")
        if p.suffix.lower() not in SOURCE_TYPES + OBJECT_TYPES + TAPE_TYPES + IMAGE_TYPES:
            raise BootError(f"{p}: unknown file type {p.suffix or '(none)'!r}; boot takes "
                            ".dap sources, .obj object tapes, a .ptp/.slst tape or an .img image")
    suffixes = {p.suffix.lower() for p in paths}
    if suffixes <= set(SOURCE_TYPES + OBJECT_TYPES):
        image = build_image(paths, machine)
        if mode == "direct":
            deposit_image(machine, image)
        else:
            from assembler.slst import write_slst
            boot_tape(machine, write_slst(image, memory_words=len(machine.memory)))
        return Loaded(image.start, image.symbols, image.labels)
    if len(paths) != 1:
        raise BootError("give one tape or image, or any number of .dap sources and .obj tapes")
    path = paths[0]
    if path.suffix.lower() in IMAGE_TYPES:
        from assembler.linker import read_image
        try:
            image = read_image(path.read_text())
        except (ValueError, UnicodeDecodeError) as e:
            raise BootError(f"{path}: {e}") from None
        deposit_image(machine, image)
        return Loaded(image.start, image.symbols, image.labels)
    data = path.read_bytes()
    if mode == "direct":
        from assembler.slst import read_slst, SlstError
        try:
            words = read_slst(data)
        except SlstError as e:
            raise BootError(f"{path}: not a readable self-loading tape: {e}") from None
        for a, w in words.items():
            machine.memory[a] = w
        return Loaded(None)
    started = boot_tape(machine, data)
    return Loaded(machine.cpu.p if started else None, started=started)


def build_image(paths, machine):
    """Assemble the sources (each its own program), read the object tapes, link them
    all in the order given; the image knows every label of the sources."""
    from assembler.build import assemble_each, link_parts
    from assembler.linker import LinkError
    from assembler.objtape_read import ObjectTapeError
    parts = []
    sources = [(str(p), p.read_text(encoding="latin-1")) for p in paths
               if p.suffix.lower() in SOURCE_TYPES]
    assembled = iter(assemble_each(sources, machine.model.name))
    errors = []
    for p in paths:
        if p.suffix.lower() in SOURCE_TYPES:
            r = next(assembled)
            errors += r.errors
            parts.append(r)
        else:
            parts.append(p.read_bytes())
    if errors:
        msgs = "\n".join(str(d) for d in errors[:20])
        raise BootError(f"assembly failed:\n{msgs}")
    try:
        return link_parts(parts, memory_words=len(machine.memory))
    except (LinkError, ObjectTapeError) as e:
        raise BootError(f"link failed: {e}") from None


def assemble_sources(paths, machine):
    """Assemble and link; returns the image and every label's loaded address."""
    image = build_image(paths, machine)
    return image, image.labels


def deposit_image(machine, image):
    for a, w in image.words.items():
        machine.memory[a] = w & 0xFFFF


#: instructions a loader may take from stopping the reader to its halt
SETTLE_INSTRUCTIONS = 200


def _only_trailer(tape) -> bool:
    return tape is not None and not tape.frames[tape.pos:].strip(TRAILER_FRAMES)


#: what may follow the last block of a self-loading tape: NUL, DC3 (X-OFF), DEL
TRAILER_FRAMES = bytes((0o000, 0o223, 0o377))


def boot_tape(machine: Machine, tape: bytes) -> bool:
    """Key-in loader at '1, tape in the high-speed reader, START.  Returns False when
    the loader halted at the end (then master clear), True when the tape started its
    program: the reader has passed the whole tape and the machine still runs."""
    machine.keyin_loader("ptr")
    ptr = machine.ptr
    ptr.mount(TapeImage(tape, "boot tape"))
    machine.cpu.p = 1
    # the reader's time for the whole tape, and a margin for the loader's own work
    seconds = len(tape) / ptr.rate + 10.0
    limit = machine.cpu.cycles + machine.clock.us(seconds * 1e6)
    step = machine.clock.us(1000.0)
    reason = ""
    while machine.cpu.cycles < limit:
        reason = machine.cpu.run(min(limit, machine.cpu.cycles + step))
        if reason not in ("limit", ""):
            break
        if not ptr.moving and _only_trailer(ptr.tape):
            # the reader stopped with nothing but end codes and trailer left: a loader
            # halts within a few instructions, a tape that starts its program does not
            reason = machine.cpu.step(SETTLE_INSTRUCTIONS)
            if reason != "HLT":
                ptr.mount(None)
                return True
            break
    if reason != "HLT":
        raise BootError(f"loading did not finish ({reason or 'still running'}) at "
                        f"'{machine.cpu.p:06o}")
    if machine.cpu.a != 0:
        raise BootError(f"the loader stopped with A = '{machine.cpu.a:06o} (checksum error "
                        "in a block?)")
    machine.master_clear()
    ptr.mount(None)
    return False


def parse_speed(text: str) -> float | None:
    if text.lower() == "max":
        return None
    try:
        v = float(text)
    except ValueError:
        raise BootError(f"--speed takes a number or max, not {text!r}") from None
    if v <= 0:
        raise BootError("--speed must be positive")
    return v


def main(argv) -> int:
    args = build_parser().parse_args(argv)
    try:
        return boot(args)
    except BootError as e:
        print(f"ddp116 boot: {e}", file=sys.stderr)
        return 2


def _stdin_is_terminal() -> bool:
    try:
        return sys.stdin.isatty()
    except (AttributeError, ValueError, OSError):
        return False


def piped_lines() -> list[str] | None:
    """Lines piped into standard input, typed like --keys; None on a terminal."""
    if sys.stdin is None or _stdin_is_terminal():
        return None
    try:
        return sys.stdin.read().splitlines()
    except (OSError, ValueError, UnicodeDecodeError):
        return None       # no readable standard input (closed, or a test harness)


class Setup:
    """A machine built, loaded and wired as the command line asked."""

    def __init__(self, args, *, interactive_allowed=True):
        from tools.teletype import Session
        self.speed = parse_speed(args.speed)
        try:
            self.machine = machine = Machine(args.machine, memory_words=args.memory)
        except ValueError as e:
            raise BootError(str(e)) from None
        self.monitor = Monitor(machine, echo=False)
        self.gpi = self.plant = None
        self.trajectory = args.trajectory
        if not args.no_arm:
            from tools.arm import add_arm_commands, attach_arm
            self.gpi, self.plant = attach_arm(machine)
            add_arm_commands(self.monitor, self.gpi, self.plant)
            if args.trajectory:
                self.plant.record(args.trajectory)
        paths = [Path(p) for p in args.program] or DEFAULT_PROGRAM
        self.loaded = load_program(machine, paths, args.load)
        self.monitor.symbols.update(self.loaded.labels)
        start = self.loaded.start
        if args.start:
            from emulator.monitor import MonitorError
            try:
                start = self.monitor.address(args.start)
            except MonitorError as e:
                raise BootError(f"--start: {e}") from None
        if start is None:
            raise BootError("the program has no start address: give --start")
        machine.cpu.p = start
        for n in args.ss:
            if n not in ("1", "2", "3", "4"):
                raise BootError(f"sense switch {n!r}: 1-4")
            machine.cpu.set_sense(int(n), True)
        if args.ptr:
            if not Path(args.ptr).exists():
                raise BootError(f"no such file: {args.ptr}")
            machine.ptr.mount_file(args.ptr)
        if args.ptp:
            machine.ptp.attach_file(args.ptp)
        lines = None
        if args.keys is not None:
            lines = args.keys.encode().decode("unicode_escape").split("\n")
        if args.script:
            lines = (lines or []) + Path(args.script).read_text().splitlines()
        if lines is None:
            lines = piped_lines()
        tty = _stdin_is_terminal()
        self.interactive = interactive_allowed and tty and (lines is None or args.stay)
        self.transcript = open(args.transcript, "w") if args.transcript else None
        max_s = args.time if (args.time or self.interactive) else (args.time or 3600.0)
        prompt = args.prompt
        if prompt is None and not args.program:
            prompt = EXEC_PROMPT
        self.session = Session(machine, self.monitor, speed=self.speed, lines=lines or [],
                               prompt=prompt, transcript=self.transcript,
                               interactive=self.interactive, max_seconds=max_s)

    def close(self):
        self.monitor.finish()
        if self.transcript:
            self.transcript.close()
        if self.plant is not None and self.trajectory:
            from tools.arm import sync
            sync(self.machine, self.gpi)      # the rows up to the machine's last instant
            self.plant.stop_recording()


def boot(args) -> int:
    from tools.teletype import raw_keyboard
    setup = Setup(args)
    machine = setup.machine
    if setup.interactive:
        print(f"[{machine.model.name}, {len(machine.memory)} words; Ctrl-E for the console "
              "monitor]")
    try:
        if setup.interactive:
            with raw_keyboard():
                setup.session.run()
        else:
            setup.session.run()
    finally:
        setup.close()
    print()
    return 0
