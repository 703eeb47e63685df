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
commands, cont returns to the teletype, q quits); Ctrl-C ends the session (exit 130).
Lines piped into standard input are typed like --keys.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from assembler.cli import parse_words
from dap_src import source
from emulator import isa
from emulator.devices.tape import TapeError, TapeImage, read_tape_file
from emulator.machine import Machine
from emulator.monitor import Monitor
from tools.outfiles import UserError, open_stream, read_text

ROOT = Path(__file__).resolve().parents[1]
#: The whole control program, in load order: the TTY Exec first (its start address is
#: the program's), then the files in the order that needs the fewest intersector links
#: (each file's references that cross a sector boundary cost a sector-0 link word:
#: dap_src/README.md, "Layout and the sector-0 map"; found by trying orders).  The
#: teletype demo stays available as dap_src/demo/hello.dap.  Package data of dap_src,
#: so that an installed ddp116 finds it.
DEFAULT_PROGRAM = [source(p) for p in (
    "exec/ttyx.dap", "cmds/move.dap", "lib/arith.dap", "cmds/iref.dap",
    "cmds/modes.dap", "manip/manio.dap", "manip/hand.dap", "tables/install.dap",
    "cmds/punch.dap", "exec/autox.dap", "cmds/grip.dap", "lib/tty.dap", "cmds/hvar.dap",
    "cmds/type.dap", "manip/obst.dap", "tables/grid.dap")]

SOURCE_TYPES = (".dap", ".asm", ".src")
OBJECT_TYPES = (".obj",)
TAPE_TYPES = (".ptp", ".slst")
IMAGE_TYPES = (".img",)

# The TTY Exec's prompt: scripted lines for the default program wait for it
EXEC_PROMPT = "> "


class BootError(UserError):
    pass


#: Scripted lines wait for the prompt; a program that is quiet this long in input mode
#: without showing it waits for something else (a retyped value, say): boot says so
#: instead of idling to the time limit with the lines untyped.  Machine seconds; no
#: command of the default program is silent this long (choice, README "Files, errors").
STALL_S = 60.0
DEFAULT_TIME_S = 3600.0         # a scripted run without --time stops after this
#: --speed bounds: below this a machine second takes hours of wall time
SPEED_RANGE = (1e-3, 1e6)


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
    p.add_argument("--time", help="stop after this many seconds of machine time "
                   f"(scripted runs: default {DEFAULT_TIME_S:.0f})")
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
        if p.is_dir():
            raise BootError(f"{p} is a directory, not a program")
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
        image = read_image_file(path, len(machine.memory))
        deposit_image(machine, image)
        return Loaded(image.start, image.symbols, image.labels)
    try:
        data = read_tape_file(path)
    except TapeError as e:
        raise BootError(str(e)) from None
    if mode == "direct":
        from assembler.slst import read_slst, SlstError
        try:
            words = read_slst(data)
        except SlstError as e:
            raise BootError(f"{path}: not a readable self-loading tape: {e}") from None
        for a, w in words.items():
            machine.memory[a] = w
        return Loaded(None)
    started = boot_tape(machine, data, str(path))
    return Loaded(machine.cpu.p if started else None, started=started)


def read_image_file(path: Path, memory_words: int):
    """A .img file, checked against the machine it goes into."""
    from assembler.linker import read_image
    try:
        image = read_image(read_text(path, "image"))
    except ValueError as e:
        raise BootError(f"{path}: {e}") from None
    if image.memory_words > memory_words:
        raise BootError(f"{path}: made for {image.memory_words} words of memory; this "
                        f"machine has {memory_words} (give --memory)")
    if image.start is not None and not 0 <= image.start < memory_words:
        raise BootError(f"{path}: START '{image.start:o} is outside memory")
    return image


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


#: the run's stop reason when the reader stopped with only the trailer left
READER_DONE = "reader stopped at the trailer"


def _run_until_reader_done(machine: Machine, limit: int) -> str:
    """Run to ``limit``, a halt, or the first instruction boundary after an OCP that
    stops the reader with only the trailer left (one run, not slices: the stop is
    the reader's to report)."""
    ptr, cpu = machine.ptr, machine.cpu

    def stopped():
        if _only_trailer(ptr.tape):
            cpu.request_stop(READER_DONE)
    ptr.on_stop = stopped
    try:
        return cpu.run(limit)
    finally:
        ptr.on_stop = None


def boot_tape(machine: Machine, tape: bytes, name: str = "boot tape") -> bool:
    """Key-in loader at '1, tape in the high-speed reader, START.  Returns False when
    the loader halted at the end (then master clear), True when the tape started its
    program: the reader has passed the whole tape and the machine still runs.

    A halt is a finished load only if the loader read the tape to its end mark with
    A = 0 and memory holds what the tape's blocks say: a checksum error in block 0
    also halts with A = 0, and a loader overwritten by a bad block halts on any zero
    word.  A tape whose blocks do not read well is not loaded at all."""
    from assembler.slst import SlstError, parse_slst
    try:
        parsed = parse_slst(tape)
    except SlstError as e:
        raise BootError(f"{name}: not a loadable self-loading tape: {e}") from None
    expected = parsed.memory
    outside = [a for a in expected if a >= len(machine.memory)]
    if outside:
        raise BootError(f"{name}: loads address '{min(outside):o}, outside the "
                        f"{len(machine.memory)} words of memory")
    machine.keyin_loader("ptr")
    ptr = machine.ptr
    ptr.mount(TapeImage(tape, "boot tape"))
    machine.cpu.p = 1
    # the reader's time for the whole tape, and a margin for the loader's own work
    seconds = len(tape) / ptr.rate + 10.0
    limit = machine.cpu.cycles + machine.clock.us(seconds * 1e6)
    reason = _run_until_reader_done(machine, limit)
    if reason == READER_DONE:
        # the reader stopped with nothing but end codes and trailer left: a loader
        # halts within a few instructions, a tape that starts its program does not
        reason = machine.cpu.step(SETTLE_INSTRUCTIONS)
        if reason != "HLT":
            ptr.mount(None)
            return True
    cpu = machine.cpu
    if reason != "HLT":
        raise BootError(f"{name}: loading did not finish ({reason or 'still running'}) "
                        f"at '{cpu.p:06o}")
    where = f"at '{(cpu.p - 1) & 0o77777:06o}"
    read = ptr.tape.pos if ptr.tape is not None else 0
    if read < parsed.end_offset:
        raise BootError(f"{name}: the loader halted {where} with A = '{cpu.a:06o} after "
                        f"{read} of {len(tape)} frames, before the end of the tape")
    if cpu.a != 0:
        raise BootError(f"{name}: the loader halted {where} with A = '{cpu.a:06o} "
                        "(checksum error in that block?)")
    wrong = next((a for a in sorted(expected) if machine.memory[a] != expected[a]), None)
    if wrong is not None:
        raise BootError(f"{name}: the loader halted {where}, but memory at '{wrong:06o} "
                        f"holds '{machine.memory[wrong]:06o}, not the tape's "
                        f"'{expected[wrong]:06o} (the load overwrote the loader?)")
    machine.master_clear()
    ptr.mount(None)
    return False


def parse_speed(text: str) -> float | None:
    if text.lower() == "max":
        return None
    lo, hi = SPEED_RANGE
    try:
        v = float(text)
    except ValueError:
        raise BootError(f"--speed takes a number or max, not {text!r}") from None
    if not lo <= v <= hi:                  # also refuses nan and inf
        raise BootError(f"--speed {text}: give {lo:g} to {hi:g} (1 = real time) or max")
    return v


def parse_time(text: str | None) -> float | None:
    if text is None:
        return None
    try:
        v = float(text)
    except ValueError:
        raise BootError(f"--time takes seconds of machine time, not {text!r}") from None
    if not 0 < v < 1e9:                    # also refuses nan and inf
        raise BootError(f"--time {text}: give a number of seconds above 0 (and below 1e9)")
    return v


def parse_keys(text: str) -> list[str]:
    """--keys: the lines to type; \\n separates them, Python escapes (\\r, \\x03)."""
    try:
        return text.encode("latin-1", "backslashreplace").decode("unicode_escape") \
            .split("\n")
    except UnicodeDecodeError as e:
        raise BootError(f"--keys: bad escape in {text!r} ({e.reason})") from None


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
        text = sys.stdin.read(PIPED_LIMIT + 1)
    except UnicodeDecodeError:
        raise BootError("standard input: not text") from None
    except (OSError, ValueError):
        return None       # no readable standard input (closed, or a test harness)
    if len(text) > PIPED_LIMIT:
        raise BootError(f"standard input: more than {PIPED_LIMIT:,} characters to type")
    return text.splitlines()


#: piped standard input is read whole before the run: bounded (< /dev/zero)
PIPED_LIMIT = 1_000_000


class Setup:
    """A machine built, loaded and wired as the command line asked."""

    def __init__(self, args, *, interactive_allowed=True):
        # every option is checked and every input read before an output is opened, so
        # a refused run leaves the files it would have written as they were
        from tools.teletype import Session
        self.speed = parse_speed(args.speed)
        max_s = parse_time(args.time)
        try:
            self.machine = machine = Machine(args.machine, memory_words=args.memory)
        except ValueError as e:
            raise BootError(str(e)) from None
        self.monitor = Monitor(machine, echo=False)
        self.gpi = self.plant = None
        self.transcript = self.trajectory = None
        if not args.no_arm:
            from tools.arm import add_arm_commands, attach_arm
            self.gpi, self.plant = attach_arm(machine)
            add_arm_commands(self.monitor, self.gpi, self.plant)
        for n in args.ss:
            if n not in ("1", "2", "3", "4"):
                raise BootError(f"sense switch {n!r}: 1-4")
            machine.cpu.set_sense(int(n), True)
        if args.ptr:
            try:
                read_tape_file(args.ptr)            # refused now, not when the program reads
            except TapeError as e:
                raise BootError(f"--ptr: {e}") from None
        lines = None
        if args.keys is not None:
            lines = parse_keys(args.keys)
        if args.script:
            lines = (lines or []) + read_text(args.script, "script").splitlines()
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
        if args.ptr:
            machine.ptr.mount_file(args.ptr)
        if lines is None:
            lines = piped_lines()
        tty = _stdin_is_terminal()
        self.interactive = interactive_allowed and tty and (lines is None or args.stay)
        self.time_given = max_s is not None
        if max_s is None and not self.interactive:
            max_s = DEFAULT_TIME_S
        prompt = args.prompt
        if prompt is None and not args.program:
            prompt = EXEC_PROMPT
        # the outputs, last: none may be an input
        inputs = [*paths, args.ptr, args.script]
        try:
            if args.transcript:
                self.transcript = open_stream(args.transcript, inputs, "--transcript")
            if args.trajectory and self.plant is None:
                raise BootError("--trajectory records the arm: not with --no-arm")
            if args.trajectory:
                self.trajectory = open_stream(args.trajectory, inputs, "--trajectory",
                                              newline="")
                self.plant.record(self.trajectory)
            if args.ptp:
                machine.ptp.attach_stream(open_stream(args.ptp, inputs, "--ptp", binary=True))
        except UserError:
            self.close()
            raise
        self.session = Session(machine, self.monitor, speed=self.speed, lines=lines or [],
                               prompt=prompt, transcript=self.transcript,
                               interactive=self.interactive, max_seconds=max_s,
                               stall_seconds=STALL_S, start=start)

    def close(self):
        self.monitor.finish()
        self.machine.ptp.detach()
        if self.transcript:
            self.transcript.close()
        if self.plant is not None and self.trajectory:
            from tools.arm import sync
            sync(self.machine, self.gpi)      # the rows up to the machine's last instant
            self.plant.stop_recording()

    def outcome(self) -> tuple[int, str]:
        """The exit status and what to say (nothing: '') once the session ended."""
        s = self.session
        notes = []
        if self.plant is not None and self.plant.trip_count:
            notes.append(f"the arm's breaker tripped {self.plant.trip_count} time(s), first at "
                         f"{self.plant.trip_time:.3f} s of machine time (drive current over "
                         "the limit): the motors stopped")
        if s.lines and not self.interactive:
            what = (f"the program waited for input {s.stall_seconds:g} s without printing "
                    f"the prompt {s.prompt!r}" if s.reason == "stalled" else
                    f"the time limit ({s.max_seconds:g} s of machine time) was reached")
            tail = bytes(self.machine.asr.printed[-40:]).decode("ascii", "replace")
            tail = tail.replace("\r", "").strip().splitlines()[-1:] or [""]
            notes.append(f"{what}; {len(s.lines)} scripted line(s) not typed, the first "
                         f"{s.lines[0]!r} (last printed: {tail[0]!r})")
            return 3, "; ".join(notes)
        if s.reason == "limit" and not self.time_given and not self.interactive:
            notes.append(f"stopped after {s.max_seconds:g} s of machine time, the default "
                         "limit (give --time)")
            return 3, "; ".join(notes)
        return 0, "; ".join(notes)


def boot(args) -> int:
    """Ctrl-C ends the session (choice, README): the outputs are closed complete and
    the exit status is 130; the program's own interrupt key is any other key."""
    from tools.teletype import raw_keyboard
    setup = Setup(args)
    machine = setup.machine
    if setup.interactive:
        print(f"[{machine.model.name}, {len(machine.memory)} words; Ctrl-E for the console "
              "monitor, Ctrl-C ends]")
    try:
        # the console monitor's breakpoints (Ctrl-E, break LABEL) stop the run
        breaks = setup.monitor.breakpoints
        if setup.interactive:
            with raw_keyboard():
                setup.session.run(breakpoints=breaks)
        else:
            setup.session.run(breakpoints=breaks)
    finally:
        setup.close()
    print()
    status, note = setup.outcome()
    if note:
        print(f"ddp116 boot: {note}", file=sys.stderr)
    return status
