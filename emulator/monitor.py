"""The console monitor: the front panel of a scriptable machine.

The script language is the one of Adrian Wise's h16 monitor, so that the scripts that
ship with Honeywell's verification tapes (../shared/tapes/VT/*.script) run unchanged;
a few commands of our own are added (help lists them).  Typed and scripted commands
behave the same, as in SIMH.  A bad command gets a one-line error and nothing else.
"""
from __future__ import annotations

import sys
from pathlib import Path

from . import isa
from .devices.tape import TapeError, read_tape_file
from .disasm import instruction, target as disasm_target
from .machine import Machine
from .symbols import Symbols

#: (words, usage, what it does): the help text, and ``help WORD`` for one command
COMMANDS = [
    (("ptr",), "ptr [&]FILE", "mount a tape in the high-speed reader (& = host text, ASCII)"),
    (("ptp",), "ptp FILE", "punch to FILE"),
    (("lpt",), "lpt [&]FILE", "line printer to FILE"),
    (("type",), "type TEXT", "queue keys on the teletype keyboard (\\r for RETURN)"),
    (("g", "go"), "g['ADDR]", "set P (if given) and run until HLT, breakpoint or limit"),
    (("cont",), "cont", "continue after a halt"),
    (("s", "step"), "s [N]", "step N instructions"),
    (("cl", "clear"), "cl | clear", "master clear"),
    (("sbi",), "sbi N", "press START N half-cycles from now"),
    (("ss",), "ss N V | ssN V", "set sense switch N (1-4) to V (0/1)"),
    (("a", "b", "x", "p", "c"), "a|b|x|p|c [V]", "show or set a register"),
    (("regs",), "regs", "show all registers"),
    (("m",), "m ADDR[,VALUE]", "examine or deposit memory; m ADDR-ADDR dumps a range"),
    (("e", "examine"), "e [-m] ADDR[-ADDR] | e REG",
     "SIMH: examine memory (-m: disassembled) or a register; numbers octal"),
    (("d", "deposit"), "d ADDR VALUE | d REG VALUE", "SIMH: deposit; numbers octal"),
    (("dis",), "dis ADDR[-ADDR]", "disassembly listing with labels (as e -m)"),
    (("show",), "show [WHAT]", "SIMH: registers, cpu, devices, breaks, time, symbols, version"),
    (("set",), "set WHAT VALUE", "SIMH: set ssN on|off, set limit N|off, set trace FILE|off"),
    (("limit",), "limit N", "stop N half-cycles from now (limit off removes it)"),
    (("break",), "break ADDR", "stop before the instruction at ADDR"),
    (("unbreak",), "unbreak ADDR", "remove a breakpoint"),
    (("breaks",), "breaks", "list the breakpoints"),
    (("trace",), "trace FILE | trace off", "write every instruction executed to FILE"),
    (("time",), "time", "machine time"),
    (("status",), "status", "device states"),
    (("help", "?"), "help [COMMAND]", "this text, or one command's"),
    (("q", "quit", "exit"), "q | quit | exit", "leave"),
    (("#",), "# ...", "comment"),
]

HELP = ("Commands (numbers: 123 decimal, '177 octal, 0x7f hex; an address may also be a "
        "label of the\nprogram, LABEL or LABEL+n; register and memory values are shown as "
        "six-digit octal words):\n"
        + "".join(f"  {usage:<28} {text}\n" for _, usage, text in COMMANDS))


#: machine time run at a time by g/cont without a limit, between looks at the teletype
UNLIMITED_SLICE_S = 1.0
ASR_DEVICE = 0o04


class MonitorError(Exception):
    pass


def parse_number(text: str, radix: int = 10) -> int:
    """123 (in ``radix``: 10, or 8 for the SIMH words), '177 octal, 0x7f or $7f hex."""
    t = text.strip()
    neg = t.startswith("-")
    if neg:
        t = t[1:]
    try:
        if t.startswith("'"):
            v = int(t[1:], 8)
        elif t.lower().startswith("0x"):
            v = int(t, 16)
        elif t.startswith("$"):
            v = int(t[1:], 16)
        else:
            v = int(t, radix)
    except ValueError:
        raise MonitorError(f"not a number: {text!r}") from None
    return -v if neg else v


def parse_word(text: str) -> int:
    """A value for a 16-bit register or memory word: -'100000 to '177777."""
    v = parse_number(text)
    if not -0o100000 <= v <= 0o177777:
        raise MonitorError(f"{text.strip()} does not fit in a 16-bit word")
    return v & 0xFFFF


def octal(word: int) -> str:
    return f"{word & 0xFFFF:06o}"


def word_views(word: int) -> str:
    """A register as h16 shows it: hex, octal and the bits in octal groups
    (1.000.000...), so a transcript of that emulator compares line for line."""
    w = word & 0xFFFF
    bits = f"{w:016b}"
    groups = ".".join([bits[0]] + [bits[i:i + 3] for i in range(1, 16, 3)])
    return f"0x{w:04x} '{w:06o} {groups}"


class Monitor:
    def __init__(self, machine: Machine, out=None, base_dir: Path | None = None,
                 echo: bool = True):
        self.m = machine
        self.out = out or sys.stdout
        self.base = Path(base_dir or ".")
        self.echo = echo
        self.limit: int | None = None
        self.breakpoints: set[int] = set()
        self.trace_file = None
        self.script: Path | None = None     # the script being run: never written over
        self.quit = False
        self.tty_column = 0
        self.extra_help: list[str] = []
        self.symbols = Symbols()            # the program's labels (tools/boot fills it)
        # how g/cont run the machine; tools/ sets a terminal-teletype runner for
        # interactive use: runner(limit, breakpoints, tracer) -> stop reason
        self.runner = None
        machine.asr.on_print = self._tty_print
        self._commands = {
            "ptr": self.c_ptr, "ptp": self.c_ptp, "lpt": self.c_lpt, "type": self.c_type,
            "g": self.c_go, "go": self.c_go, "cont": self.c_cont, "s": self.c_step,
            "step": self.c_step, "cl": self.c_clear, "clear": self.c_clear,
            "sbi": self.c_sbi, "ss": self.c_ss, "regs": self.c_regs, "m": self.c_mem,
            "limit": self.c_limit, "break": self.c_break, "unbreak": self.c_unbreak,
            "breaks": self.c_breaks, "trace": self.c_trace, "time": self.c_time,
            "status": self.c_status, "help": self.c_help, "?": self.c_help,
            "q": self.c_quit, "quit": self.c_quit, "exit": self.c_quit,
            "e": self.c_examine, "examine": self.c_examine, "d": self.c_deposit,
            "deposit": self.c_deposit, "dis": self.c_disassemble, "show": self.c_show,
            "set": self.c_set,
        }

    def add_command(self, name: str, function, help_line: str = "") -> None:
        """Let the layer that wires the machine (tools/) add commands for devices the
        emulator knows nothing of, e.g. ``arm`` for the manipulator.  ``function``
        takes the argument string; it may raise MonitorError for a one-line error."""
        self._commands[name] = function
        if help_line:
            self.extra_help.append(help_line)

    # --- output ------------------------------------------------------------------------
    def say(self, text: str) -> None:
        self._tty_newline()
        self.out.write(text + "\n")
        self.out.flush()

    def _tty_print(self, ch: int) -> None:
        if ch == 0o12:
            self.out.write("\n")
            self.tty_column = 0
        elif ch == 0o15 or ch == 0 or ch == 0o177:
            return
        elif 0o40 <= ch < 0o177 or ch == 0o11:
            self.out.write(chr(ch))
            self.tty_column += 1
        if ch == 0o12:
            self.out.flush()

    def _tty_newline(self):
        if self.tty_column:
            self.out.write("\n")
            self.tty_column = 0

    # --- driver ------------------------------------------------------------------------
    def execute(self, line: str) -> None:
        """Run one command line; errors are reported in one line, never raised."""
        text = line.strip()
        if self.echo:
            self.say(f"MON> {text}")
        if not text or text.startswith("#"):
            return
        try:
            self._dispatch(text)
        except MonitorError as e:
            self.say(f"?{e}")
        except OSError as e:
            self.say(f"?{e.strerror or e}: {getattr(e, 'filename', '') or ''}".rstrip(": "))
        except (ValueError, KeyError, IndexError) as e:
            self.say(f"?{type(e).__name__}: {e}")

    def run_script(self, path, text: str | None = None) -> None:
        """Run the script at ``path`` (``text``: its contents, already read); the
        outputs are finished however it ends (Ctrl-C included)."""
        path = Path(path)
        self.base = path.resolve().parent
        self.script = path
        try:
            for line in (path.read_text() if text is None else text).splitlines():
                if self.quit:
                    break
                self.execute(line)
        finally:
            self.finish()

    def finish(self):
        self._tty_newline()
        for dev in (self.m.ptp, self.m.lpt):
            dev.flush()
        if self.trace_file:
            self.trace_file.close()
            self.trace_file = None

    def _dispatch(self, text: str) -> None:
        word, _, rest = text.partition(" ")
        word = word.lower()
        rest = rest.strip()
        # h16 forms glued to their argument: g'1000, m'1001,'5777, ss1 1
        if word.startswith("g'") or (word.startswith("g") and word[1:2].isdigit()):
            return self.c_go(word[1:])
        if word.startswith("m'") or (word.startswith("m") and word[1:2].isdigit()):
            return self.c_mem((word[1:] + " " + rest).strip())
        if word.startswith("ss") and word[2:].isdigit():
            return self.c_ss(f"{word[2:]} {rest}")
        if word in ("a", "b", "x", "p", "c", "sc", "mask"):
            return self.c_reg(word, rest)
        cmd = self._commands.get(word)
        if cmd is None:
            raise MonitorError(f"unknown command {word!r} (type help)")
        cmd(rest)

    def address(self, text: str, radix: int = 10) -> int:
        """An address as typed: a number, or a label of the program (LABEL, LABEL+n)."""
        number = (lambda t: parse_number(t, radix))
        addr = self.symbols.resolve(text, number)
        if addr is None:
            if text.strip()[:1].isalpha():
                raise MonitorError(f"not a number or label: {text.strip()!r}")
            addr = number(text)
        if not 0 <= addr < len(self.m.memory):
            raise MonitorError(f"address {text.strip()} outside memory")
        return addr

    def where(self, addr: int) -> str:
        """'ADDR, with (LABEL+n) when the program has a label near it."""
        name = self.symbols.describe(addr)
        return f"'{addr:06o}" + (f" ({name})" if name else "")

    def _range(self, arg: str, radix: int = 10) -> tuple[int, int]:
        """ADDR or ADDR-ADDR (labels allowed, so LABEL-n is tried as one address)."""
        try:
            a = self.address(arg, radix)
            return a, a
        except MonitorError as e:
            error = e
        for i, ch in enumerate(arg):
            if ch == "-" and i:
                try:
                    return self.address(arg[:i], radix), self.address(arg[i + 1:], radix)
                except MonitorError:
                    continue
        raise error

    def _file(self, arg: str) -> tuple[Path, bool]:
        if not arg:
            raise MonitorError("file name needed")
        ascii_mode = arg.startswith("&")
        name = arg[1:] if ascii_mode else arg
        path = Path(name)
        if not path.is_absolute():
            path = self.base / path
        return path, ascii_mode

    # --- commands ----------------------------------------------------------------------
    def c_ptr(self, arg):
        path, ascii_mode = self._file(arg)
        if not path.exists():
            raise MonitorError(f"no such file: {path}")
        try:
            read_tape_file(path)            # a directory, /dev/zero: refused now
        except TapeError as e:
            raise MonitorError(str(e)) from None
        self.m.ptr.mount_file(path, ascii_mode)

    def _output(self, arg) -> Path:
        """A file to write: never the script or the tape in the reader."""
        path, _ = self._file(arg)
        inputs = [self.script, self.m.ptr.tape.name if self.m.ptr.tape else None,
                  self.m.ptr.pending_mount[0] if self.m.ptr.pending_mount else None]
        for name in inputs:
            if name and path.exists() and Path(name).exists() and path.samefile(name):
                raise MonitorError(f"{path} is an input of this run; not written over")
        if path.is_dir():
            raise MonitorError(f"{path} is a directory")
        return path

    def c_ptp(self, arg):
        self.m.ptp.attach_file(self._output(arg))

    def c_lpt(self, arg):
        self.m.lpt.attach_file(self._output(arg))

    def c_type(self, arg):
        self.m.asr.type(arg.encode().decode("unicode_escape"))

    def c_go(self, arg):
        if arg:
            self.m.cpu.p = self.address(arg)
        self._run()

    def c_cont(self, arg):
        self._run()

    def _run(self, steps: int | None = None):
        cpu = self.m.cpu
        if self.limit is not None and cpu.cycles >= self.limit:
            self.say(f"{cpu.cycles:010d}: limit reached")
            return
        tracer = self.tracer() if self.trace_file else None
        if steps is not None:
            reason = cpu.step(steps, tracer=tracer)
            self.c_regs("")
            return
        if self.runner is not None:
            reason = self.runner(self.limit, self.breakpoints, tracer)
        elif self.limit is not None:
            reason = cpu.run(self.limit, breakpoints=self.breakpoints, tracer=tracer)
        else:
            reason = self._run_unlimited(tracer)
        for w in self.m.bus.warnings:
            self.say(f"warning: {w}")
        self.m.bus.warnings.clear()
        if reason == "limit":
            self.say(f"{cpu.cycles:010d}: limit reached")
        elif reason == "HLT":
            pass
        elif reason:
            self.say(f"stopped: {reason}")

    def _run_unlimited(self, tracer) -> str:
        """Run without a limit, in slices: a program that waits for a key no one can
        type (a script has no keyboard) stops instead of running the clock out."""
        cpu = self.m.cpu
        slice_ = self.m.clock.us(UNLIMITED_SLICE_S * 1e6)
        while True:
            reason = cpu.run(cpu.cycles + slice_, breakpoints=self.breakpoints, tracer=tracer)
            if reason != "limit":
                return reason
            where = self._waiting_for_keys()
            if where is not None:
                return f"waiting for input at '{where:06o}"

    def _waiting_for_keys(self) -> int | None:
        """The address of the teletype input wait loop the program sits in when no key
        is queued and nothing is scheduled that could bring one; else None."""
        asr, cpu, mem = self.m.asr, self.m.cpu, self.m.memory
        if asr.keys or asr.ready or asr.output_mode or self.m.clock.pending():
            return None
        p = cpu.p
        for io in (p, (p - 1) % len(mem)):
            w, nxt = mem[io], mem[(io + 1) % len(mem)]
            is_wait = ((nxt & 0o176000) == 0o002000 and not nxt & 0o100000 and
                       disasm_target(nxt, io + 1) == io)
            if (w >> 10) & 0o17 == 0o14 and (w & 0o77) == ASR_DEVICE and is_wait:
                return io
        return None

    def tracer(self):
        """The function that writes the trace file's lines (one per instruction)."""
        f = self.trace_file
        describe = self.symbols.describe
        def tracer(cyc, p, w, a, b, x, c):
            name = describe(p)
            f.write(f"{cyc:010d} {p:06o} {w:06o} {instruction(w, p):<16} "
                    f"A={a:06o} B={b:06o} X={x:06o} C={c}{'  ' + name if name else ''}\n")
        return tracer

    def c_step(self, arg):
        self._run(steps=parse_number(arg) if arg else 1)

    def c_clear(self, arg):
        self.m.master_clear()

    def c_sbi(self, arg):
        delay = parse_number(arg) if arg else 0
        if delay < 0:
            raise MonitorError("sbi N: N half-cycles from now, not a negative number")
        clock = self.m.clock
        clock.at(self.m.cpu.cycles + delay, self.m.cpu.press_start, "START button")

    def c_ss(self, arg):
        parts = arg.replace(",", " ").split()
        if len(parts) != 2:
            raise MonitorError("usage: ss N V")
        n, v = parse_number(parts[0]), parse_number(parts[1])
        if n not in (1, 2, 3, 4) or v not in (0, 1):
            raise MonitorError("sense switch 1-4, value 0 or 1")
        self.m.cpu.set_sense(n, bool(v))

    def c_reg(self, name, arg):
        cpu = self.m.cpu
        if arg:
            value = parse_word(arg)
            if name == "p":
                value = self.address(arg)
            elif name == "c":
                value = parse_number(arg)
                if value not in (0, 1):
                    raise MonitorError("C is 0 or 1")
            setattr(cpu, name, value)
            return
        v = getattr(cpu, name)
        self.say(f"{name.upper()}: {word_views(v)}")

    def c_regs(self, arg):
        cpu = self.m.cpu
        r = cpu.registers()
        sw = "".join(str(n) if cpu.sense & isa.SENSE_SWITCH_BITS[n] else "-" for n in (1, 2, 3, 4))
        w = self.m.memory[r["P"]]
        self.say(f"P '{octal(r['P'])}  A '{octal(r['A'])}  B '{octal(r['B'])}  "
                 f"X '{octal(r['X'])}  C {r['C']}  PI {int(r['PI'])}  MASK '{octal(r['MASK'])}  "
                 f"SS {sw}  next {octal(w)} {instruction(w, r['P'])}")

    def c_mem(self, arg):
        if not arg:
            raise MonitorError("usage: m ADDR[,VALUE] or m ADDR-ADDR")
        size = len(self.m.memory)
        if "," in arg:
            a, v = arg.split(",", 1)
            addr = self.address(a)
            if not 0 <= addr < size:
                raise MonitorError(f"address '{addr:o} outside memory")
            self.m.deposit(addr, [parse_word(v)])
            return
        lo, hi = self._range(arg)
        if not (0 <= lo <= hi < size):
            raise MonitorError("address outside memory")
        for base in range(lo, hi + 1, 8):
            words = self.m.examine(base, min(8, hi + 1 - base))
            self.say(f"'{base:06o}: " + " ".join(octal(w) for w in words))

    def c_limit(self, arg):
        if arg.lower() in ("off", "none", ""):
            self.limit = None
            return
        self.limit = self.m.cpu.cycles + parse_number(arg)

    def c_break(self, arg):
        self.breakpoints.add(self.address(arg))

    def c_unbreak(self, arg):
        self.breakpoints.discard(self.address(arg))

    def c_breaks(self, arg):
        self.say(", ".join(self.where(b) for b in sorted(self.breakpoints)) or "no breakpoints")

    def c_trace(self, arg):
        if self.trace_file:
            self.trace_file.close()
            self.trace_file = None
        if arg and arg.lower() != "off":
            self.trace_file = open(self._output(arg), "w")

    def c_time(self, arg):
        cpu = self.m.cpu
        self.say(f"{cpu.cycles} half-cycles = {self.m.seconds:.6f} s machine time, "
                 f"{cpu.instructions} instructions")

    def c_status(self, arg):
        for dev in self.m.bus.all_devices():
            self.say(f"'{dev.addresses[0]:02o} {dev.name}: {dev.status()}")

    def c_help(self, arg):
        if arg:
            word = arg.split()[0].lower()
            for words, usage, text in COMMANDS:
                if word in words:
                    self.say(f"{usage}: {text}")
                    return
            for line in self.extra_help:
                if line.split()[0].lower() == word:
                    self.say(line)
                    return
            raise MonitorError(f"no command {word!r} (help lists them)")
        self.out.write(HELP)
        for line in self.extra_help:
            self.out.write(f"  {line}\n")

    # --- SIMH words ----------------------------------------------------------------------
    REGISTERS = ("a", "b", "x", "p", "c", "sc", "mask")

    def c_examine(self, arg):
        parts = arg.split()
        if parts and parts[0].lower() == "-m":
            return self.c_disassemble(" ".join(parts[1:]))
        if len(parts) == 1 and parts[0].lower() in self.REGISTERS:
            return self.c_reg(parts[0].lower(), "")
        if not arg:
            raise MonitorError("usage: e [-m] ADDR[-ADDR] | e REG")
        lo, hi = self._memory_range(arg)
        for a in range(lo, hi + 1):
            name = self.symbols.by_address.get(a)
            self.say(f"'{a:06o}: {octal(self.m.memory[a])}" + (f"  {name}" if name else ""))

    def c_deposit(self, arg):
        parts = arg.replace(",", " ").split()
        if len(parts) != 2:
            raise MonitorError("usage: d ADDR VALUE | d REG VALUE")
        if parts[0].lower() in self.REGISTERS:
            return self.c_reg(parts[0].lower(), str(parse_number(parts[1], 8)))
        addr = self.address(parts[0], 8)
        if not 0 <= addr < len(self.m.memory):
            raise MonitorError(f"address '{addr:o} outside memory")
        self.m.deposit(addr, [parse_number(parts[1], 8) & 0xFFFF])

    def c_disassemble(self, arg):
        from .disasm import listing
        if not arg:
            raise MonitorError("usage: dis ADDR[-ADDR]")
        lo, hi = self._memory_range(arg)
        for line in listing(self.m.memory, lo, hi, self.symbols, self.m.model.name):
            self.say(line)

    def _memory_range(self, arg):
        lo, hi = self._range(arg, 8)      # SIMH's radix for this machine: octal
        if not (0 <= lo <= hi < len(self.m.memory)):
            raise MonitorError("address outside memory")
        return lo, hi

    def c_show(self, arg):
        what = (arg.split() or ["registers"])[0].lower()
        shows = {"registers": self.c_regs, "regs": self.c_regs, "cpu": self._show_cpu,
                 "devices": self.c_status, "dev": self.c_status, "breaks": self.c_breaks,
                 "break": self.c_breaks, "time": self.c_time, "symbols": self._show_symbols,
                 "version": self._show_version}
        if what not in shows:
            raise MonitorError(f"show what? {', '.join(sorted(shows))}")
        shows[what]("")

    def _show_cpu(self, arg):
        m = self.m
        self.say(f"{m.model.name}, {len(m.memory)} words ({len(m.memory) // 1024}K), "
                 f"{m.model.cycle_us} us cycle")
        self.c_regs("")

    def _show_symbols(self, arg):
        if not self.symbols:
            self.say("no symbols (boot a program assembled from sources, or an .img)")
            return
        for addr in sorted(self.symbols.by_address):
            self.say(f"'{addr:06o} {self.symbols.by_address[addr]}")

    def _show_version(self, arg):
        from importlib.metadata import PackageNotFoundError, version
        try:
            self.say(f"ddp116 {version('ddp116')}")
        except PackageNotFoundError:
            self.say("ddp116 (not installed)")

    def c_set(self, arg):
        parts = arg.split()
        if not parts:
            raise MonitorError("usage: set ssN on|off | set limit N|off | set trace FILE|off")
        what, rest = parts[0].lower(), parts[1:]
        if what.startswith("ss") and what[2:].isdigit() and len(rest) == 1:
            value = {"on": "1", "off": "0"}.get(rest[0].lower(), rest[0])
            return self.c_ss(f"{what[2:]} {value}")
        if what == "limit":
            return self.c_limit(" ".join(rest))
        if what == "trace":
            return self.c_trace(" ".join(rest))
        raise MonitorError(f"set what? ssN, limit, trace (not {what!r})")

    def c_quit(self, arg):
        self.quit = True
