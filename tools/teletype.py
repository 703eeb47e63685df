"""The user's terminal as the machine's ASR-33, with machine time paced to wall time.

The machine runs in short slices of machine time.  Between slices the session hands
typed keys to the teletype, feeds scripted lines (a key at a time) when the program
waits for input, and sleeps just enough that machine time keeps pace with the wall
clock (or not at all with ``speed=None``: as fast as the host allows, idle time
skipped).  Wall time
is used only for this pacing; it never enters the machine.

Ctrl-E (as in SIMH) leaves the teletype for the console monitor; ``cont`` there
returns to the teletype, ``q`` ends the session.
"""
from __future__ import annotations

import os
import select
import sys
import time

from emulator.clock import NEVER

ESCAPE_KEY = 0o005          # Ctrl-E
SLICE_S = 0.02              # machine time run between looks at the keyboard
QUIET_S = 0.25              # output silence that, in input mode, means "waiting for keys"


class Session:
    def __init__(self, machine, monitor, *, speed: float | None = 1.0, lines=None,
                 prompt: str | None = None, transcript=None, out=None,
                 interactive: bool = True, max_seconds: float | None = None,
                 escape_stops: bool = False, stall_seconds: float | None = None,
                 start: int | None = None):
        self.m = machine
        self.mon = monitor
        self.speed = speed
        self.lines = list(lines or [])
        self.typing = ""                    # the rest of the scripted line being typed
        self.prompt = prompt
        self.transcript = transcript
        self.out = out or sys.stdout
        self.interactive = interactive
        self.max_seconds = max_seconds
        self.last_output = 0
        self.fed_at_output = -1
        self.quit = False
        self.reason = ""
        self.mid_line = False               # the teletype's carriage is not at column 1
        self.escape_stops = escape_stops   # Ctrl-E ends run() (the monitor's own g/cont)
        # scripted lines wait for the prompt; after this much machine time in input mode
        # without output and without the prompt the program waits for something else
        self.stall_seconds = stall_seconds
        self.start = start                 # the program's start address, for 'restart'
        self.loaded_memory = list(machine.memory) if start is not None else None
        machine.asr.on_print = self._print

    # --- teletype output -----------------------------------------------------------------
    def _print(self, ch: int) -> None:
        self.last_output = self.m.cpu.cycles
        if ch == 0o12:
            s = "\n"
        elif ch == 0o15:
            s = "\r" if self.interactive else ""
        elif ch == 0o07:
            s = "\a"
        elif 0o40 <= ch < 0o177:
            s = chr(ch)
        else:
            return
        self.out.write(s)
        self.mid_line = s not in ("\n", "\r")
        if ch == 0o12 or self.interactive:
            self.out.flush()
        if self.transcript is not None and s not in ("\r", "\a"):
            self.transcript.write(s)

    # --- scripted input ------------------------------------------------------------------
    def waiting_for_input(self) -> bool:
        asr = self.m.asr
        if asr.output_mode and asr.busy or asr.keys_pending or asr.ready:
            return False
        if self.prompt is not None:
            return bytes(asr.printed).decode("ascii", "replace").endswith(self.prompt) and \
                len(asr.printed) != self.fed_at_output
        quiet = self.m.clock.us(QUIET_S * 1e6)
        return not asr.output_mode and self.m.cpu.cycles - self.last_output >= quiet

    def stalled(self) -> bool:
        """Lines wait for a prompt that a program quietly waiting for keys never prints."""
        asr = self.m.asr
        if (not self.lines or self.typing or self.stall_seconds is None or self.prompt is None
                or asr.output_mode or asr.keys or asr.ready):
            return False
        quiet = self.m.clock.us(self.stall_seconds * 1e6)
        return self.m.cpu.cycles - self.last_output >= quiet and not self.waiting_for_input()

    def _feed(self) -> None:
        """A line is started when the program waits for input; its keys (and the
        RETURN) are typed one at a time, each when the teletype is back in input
        mode with nothing printing and no key unread, as by an operator who
        watches the paper (the ASR prints every key: docs/emulator.md)."""
        asr = self.m.asr
        if not self.typing and self.lines and self.waiting_for_input():
            self.fed_at_output = len(asr.printed)
            self.typing = self.lines.pop(0).rstrip("\n") + "\r"
        if self.typing and not (asr.output_mode or asr.busy or asr.keys_pending):
            asr.type(self.typing[0])
            self.typing = self.typing[1:]

    # --- the loop --------------------------------------------------------------------------
    def run(self, limit: int | None = None, breakpoints=(), tracer=None) -> str:
        """Run until the program stops, the script is done, ``limit`` (absolute
        half-cycles) or ``max_seconds`` of machine time pass, or the user quits."""
        m = self.m
        cpu = m.cpu
        slice_ = m.clock.us(SLICE_S * 1e6)
        wall0 = time.monotonic()
        mach0 = m.seconds
        self.quit = False
        if self.max_seconds is not None:
            t = cpu.cycles + m.clock.us(self.max_seconds * 1e6)
            limit = t if limit is None else min(limit, t)
        while not self.quit:
            end = cpu.cycles + slice_
            if limit is not None:
                end = min(end, limit)
            trace = tracer
            if trace is None and self.mon is not None and self.mon.trace_file is not None:
                trace = self.mon.tracer()        # 'trace FILE' typed in the monitor
            c0, w0 = cpu.cycles, cpu.waited
            reason = cpu.run(end, breakpoints=breakpoints, tracer=trace)
            if reason not in ("limit", ""):
                self.reason = reason
                if self.escape_stops:
                    break
                self.out.write(f"\n[machine stopped: {reason}]\n")
                self.out.flush()
                if not self.interactive or not self._escape():
                    break
                wall0, mach0 = time.monotonic(), m.seconds
                continue
            if limit is not None and cpu.cycles >= limit:
                self.reason = "limit"
                break
            if self.lines or self.typing:
                self._feed()
            if self.interactive:
                # scripted lines first (boot --stay), then the keyboard; a machine that
                # can only wait for a key lets the host wait for it too
                rest = SLICE_S if self.speed is None and self._idle(c0, w0) else 0
                if self._keyboard(rest):
                    wall0, mach0 = time.monotonic(), m.seconds
            elif not self.lines and not self.typing and self.waiting_for_input():
                self.reason = "script done"
                break
            elif self.stalled():
                self.reason = "stalled"
                break
            if self.speed is not None:
                ahead = (m.seconds - mach0) / self.speed - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)
        self.out.flush()
        return self.reason

    def _idle(self, c0: int, w0: int) -> bool:
        """Only a key can change anything: the last slice was mostly skipped in a wait
        loop, nothing is scheduled and nothing scripted is left to type.  (Without
        this, --speed max at the prompt spins the host through empty slices.)"""
        cpu = self.m.cpu
        return (not self.lines and not self.typing and self.m.clock.next_time >= NEVER
                and 2 * (cpu.waited - w0) > cpu.cycles - c0)

    def _keyboard(self, wait: float = 0) -> bool:
        """Pass typed keys on (waiting up to ``wait`` seconds for the first); returns
        True after a visit to the monitor."""
        fd = sys.stdin.fileno()
        visited = False
        while select.select([fd], [], [], wait)[0]:
            wait = 0
            data = os.read(fd, 64)
            if not data:
                self.quit = True
                break
            for b in data:
                if b == ESCAPE_KEY and self.escape_stops:
                    self.quit = True
                    self.reason = "stopped from the console"
                    return True
                if b == ESCAPE_KEY:
                    if not self._escape():
                        self.quit = True
                        return True
                    visited = True
                else:
                    self.m.asr.type(bytes([b]))
        return visited

    def _escape(self) -> bool:
        """The console monitor; returns False when the user quits."""
        with cooked_terminal():
            self.out.write("\n[console monitor: 'cont' returns to the teletype, 'restart' "
                           "starts the program again, 'q' quits, 'help' lists commands]\n")
            self.mon.echo = False
            while True:
                try:
                    line = input("MON> ")
                except EOFError:
                    return False
                word = line.strip().lower()
                if word in ("cont", "c", "go", "g"):
                    return True
                if word in ("cl", "clear") and not self._confirm(
                        "master clear stops the program ('restart' starts it again); "
                        "clear? [y/N] "):
                    continue
                if word == "restart":
                    if self.start is None:
                        self.out.write("?the program has no start address\n")
                        continue
                    self.restart()
                    return True
                self.mon.execute(line)
                if self.mon.quit:
                    return False

    def restart(self) -> None:
        """The program as loaded (the memory it was booted with: a program that keeps
        state in memory, such as the teletype mode, must not resume a stale one),
        master clear, START at its start address."""
        if self.loaded_memory is not None:
            self.m.memory[:] = self.loaded_memory
        self.m.master_clear()
        self.m.cpu.p = self.start
        self.out.write(f"[program reloaded, master clear, start at '{self.start:06o}]\n")

    def _confirm(self, question: str) -> bool:
        try:
            return input(question).strip().lower() in ("y", "yes")
        except EOFError:
            return False


class _NullContext:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


class raw_keyboard:
    """cbreak mode on a real terminal (keys arrive one by one, no local echo: the
    machine does its own printing); a no-op when stdin is not a terminal."""

    def __enter__(self):
        self.saved = None
        if sys.stdin.isatty():
            import termios
            import tty
            fd = sys.stdin.fileno()
            self.saved = termios.tcgetattr(fd)
            tty.setcbreak(fd)
            # Ctrl-C and Ctrl-E reach the program as keys; Ctrl-E is our escape
        return self

    def __exit__(self, *exc):
        if self.saved is not None:
            import termios
            termios.tcsetattr(sys.stdin.fileno(), termios.TCSADRAIN, self.saved)
        return False


class cooked_terminal:
    """Back to line mode for the monitor prompt, then cbreak again."""

    def __enter__(self):
        self.saved = None
        if sys.stdin.isatty():
            import termios
            fd = sys.stdin.fileno()
            self.saved = termios.tcgetattr(fd)
            new = termios.tcgetattr(fd)
            new[3] |= termios.ICANON | termios.ECHO
            termios.tcsetattr(fd, termios.TCSADRAIN, new)
        return self

    def __exit__(self, *exc):
        if self.saved is not None:
            import termios
            termios.tcsetattr(sys.stdin.fileno(), termios.TCSADRAIN, self.saved)
        return False
