"""ddp116 profile: where a run's machine time goes, per DAP subroutine.

Runs a program exactly as ddp116 boot would (same options), non-interactively and
as fast as the host allows, and charges every instruction's cycles -- including the
cycles of device waits that were skipped -- to the subroutine whose entry point is the
nearest one at or below the instruction's address.  Subroutines are the program's
entry points (the linker's map) and, for DAP sources, every label that some JST in
memory calls.  Code below the first one is charged to (before first entry).
Cycles are exact; the instruction column counts a skipped device-wait loop once.

Under the table, the report's time budgets (section 4.2) as measured in the run:
every GRID call from its entry to its return ("approximately 80 msec"), and every
HOPOUT's computation from its entry to the output (OUTMAN) or to its return when
nothing moves (an evasion: "seldom more than two seconds").
"""
from __future__ import annotations

import bisect
import sys

from tools.boot import BootError, Setup, build_parser as boot_parser
from tools.outfiles import UserError, check_not_input, write_atomic


#: (routine, where its span ends besides its return, limit in seconds, what)
BUDGETS = (("GRID", None, 0.080, "GRID, a call"),
           ("HOPOUT", "OUTMAN", 2.0, "HOPOUT up to the output (evasion)"))


class Spans:
    """Inclusive machine time of a non-re-entrant routine: from the instruction after
    its entry word to the return address JST left there (or another routine's entry)."""

    def __init__(self, memory, symbols: dict[str, int], half_us: float):
        self.memory, self.half_us = memory, half_us
        self.watch = {}
        for name, stop, limit, what in BUDGETS:
            if name in symbols:
                self.watch[symbols[name] + 1] = (name, symbols.get(stop), limit, what)
        self.open: dict[str, tuple] = {}
        self.spans: dict[str, list[float]] = {name: [] for name, *_ in BUDGETS}

    def tracer(self, cyc, p):
        for name, (start, ends) in list(self.open.items()):
            if p in ends:
                self.spans[name].append((cyc - start) * self.half_us / 1e6)
                del self.open[name]
        if p in self.watch:
            name, stop, _, _ = self.watch[p]
            ret = self.memory[p - 1] & 0o77777
            self.open[name] = (cyc, {ret} | ({stop + 1} if stop is not None else set()))

    def report(self) -> str:
        out = []
        for name, _, limit, what in BUDGETS:
            t = self.spans[name]
            if t:
                out.append(f"budget: {what}: {len(t)} time(s), longest {max(t) * 1000:.1f} ms"
                           f" (report: {limit * 1000:.0f} ms)"
                           + ("" if max(t) <= limit else "  ** OVER **"))
        return "\n".join(out)


class Profile:
    def __init__(self, symbols: dict[str, int], half_us: float):
        self.half_us = half_us
        pairs = sorted((a, n) for n, a in symbols.items())
        self.addrs = [a for a, _ in pairs]
        self.names = [n for _, n in pairs]
        self.cycles: dict[str, int] = {}
        self.instructions: dict[str, int] = {}
        self.calls: dict[str, int] = {}
        self.entries = set(self.addrs)
        self._last = None          # (time, routine) of the previous instruction

    def routine(self, p: int) -> str:
        i = bisect.bisect_right(self.addrs, p) - 1
        return self.names[i] if i >= 0 else "(before first entry)"

    def tracer(self, cyc, p, w, a, b, x, c):
        if self._last is not None:
            t0, name = self._last
            self.cycles[name] = self.cycles.get(name, 0) + (cyc - t0)
        name = self.routine(p)
        self.instructions[name] = self.instructions.get(name, 0) + 1
        if p - 1 in self.entries and self.routine(p - 1) == name:
            self.calls[name] = self.calls.get(name, 0) + 1   # first word after the entry word
        self._last = (cyc, name)

    def finish(self, cyc):
        if self._last is not None:
            t0, name = self._last
            self.cycles[name] = self.cycles.get(name, 0) + (cyc - t0)
            self._last = None

    def table(self, top: int | None = None) -> str:
        total = sum(self.cycles.values()) or 1
        rows = sorted(self.cycles.items(), key=lambda kv: -kv[1])[:top]
        out = [f"{'routine':<22}{'calls':>8}{'instructions':>14}{'cycles':>16}"
               f"{'machine ms':>14}{'%':>8}"]
        for name, half in rows:
            out.append(f"{name:<22}{self.calls.get(name, 0):>8}{self.instructions.get(name, 0):>14}"
                       f"{half / 2:>16.1f}{half * self.half_us / 1000:>14.3f}"
                       f"{100 * half / total:>8.2f}")
        out.append(f"{'total':<22}{'':>8}{sum(self.instructions.values()):>14}"
                   f"{total / 2:>16.1f}{total * self.half_us / 1000:>14.3f}{100:>8.2f}")
        return "\n".join(out)


def jst_targets(memory) -> set[int]:
    """Addresses called by a direct or once-indirect JST anywhere in memory."""
    out = set()
    for addr, w in enumerate(memory):
        if (w >> 10) & 0o17 != 0o10 or w & 0o040000:
            continue
        y = (w & 0o777) | ((addr & 0o77000) if w & 0o1000 else 0)
        if w & 0o100000:
            y = memory[y] & 0o37777
        out.add(y)
    return out


def subroutines(memory, loaded) -> dict[str, int]:
    subs = dict(loaded.symbols)
    called = jst_targets(memory)
    for name, addr in loaded.labels.items():
        if addr in called and addr not in subs.values():
            subs[name] = addr
    return subs


def build_parser():
    p = boot_parser()
    p.prog = "ddp116 profile"
    p.description = __doc__
    p.set_defaults(speed="max")
    p.add_argument("--top", type=int, help="show only the N busiest routines")
    p.add_argument("--output", help="write the table here instead of standard output")
    return p


def main(argv) -> int:
    args = build_parser().parse_args(argv)
    args.speed = "max"
    try:
        if args.top is not None and args.top < 1:
            raise BootError(f"--top {args.top}: give 1 or more routines")
        if args.output:                     # refused before the run, not after it
            check_not_input(args.output, args.program, "--output")
        setup = Setup(args, interactive_allowed=False)
    except UserError as e:
        print(f"ddp116 profile: {e}", file=sys.stderr)
        return 2
    m = setup.machine
    subs = subroutines(m.memory, setup.loaded)
    prof = Profile(subs, m.clock.half_us)
    spans = Spans(m.memory, subs, m.clock.half_us)

    def tracer(cyc, p, *rest):
        prof.tracer(cyc, p, *rest)
        spans.tracer(cyc, p)
    devnull = open("/dev/null", "w") if not args.transcript else None
    if devnull:
        setup.session.out = devnull
    try:
        setup.session.run(tracer=tracer)
    finally:
        prof.finish(m.cpu.cycles)
        setup.close()
        if devnull:
            devnull.close()
    text = prof.table(args.top)
    budgets = spans.report()
    if budgets:
        text += "\n" + budgets
    if args.output:
        write_atomic(args.output, text + "\n", inputs=args.program, what="--output")
    else:
        if setup.session.mid_line:
            print()          # the teletype stopped mid-line (at a prompt): table below it
        print(text)
    return 0
