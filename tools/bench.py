"""ddp116 bench: emulator speed, measured (never asserted in a test).

(a) a CPU-bound loop (LDA/ADD/STA/IRS/JMP with indexing and indirection mixed in),
    run directly, through the console monitor on a 32K H316 and through ddp116 boot
    (a DAP-16 version of it, booted through the key-in loader);
(b) a teletype-bound program printing a few hundred characters at 10 char/s, run
    with and without idle skipping to show that the cycle count is identical;
(c) arm-bound: the control program booted as ddp116 boot --speed max does it, with
    a script of motion commands (ARM_SCRIPT: M, V, I, T; about two minutes of machine
    time) typed at its prompts.
Rates are per second of this process's CPU time (time.process_time), not of the
wall clock, and the best of three runs: on a shared machine that is the figure that
depends least on the load.
"""
from __future__ import annotations

import argparse
import io
import tempfile
import time
from pathlib import Path

from emulator.machine import Machine
from emulator.monitor import Monitor

# (a) CPU-bound: an inner loop of 8 instructions, counted down by IRS
CPU_LOOP = [
    (0o1000, [0o004200,          # LOOP LDA '200
              0o014201,          #      ADD '201
              0o010200,          #      STA '200
              0o044202,          #      LDA '202,1   (indexed)
              0o114203,          #      ADD* '203    (indirect)
              0o140407,          #      TCA
              0o024204,          #      IRS '204
              0o003000,          #      JMP LOOP
              0o000000])]        #      HLT
# (b) teletype-bound: print a message N times through OTA '0004 / JMP *-1
TTY_PROG = [
    (0o1000, [0o030104,          # START OCP '0104   output mode
              0o140040,          #       CRA
              0o010000,          #       STA 0       X = 0
              0o044300,          # NEXT  LDA MSG,1
              0o101040,          #       SNZ
              0o003013,          #       JMP END
              0o170004,          #       OTA '0004
              0o003006,          #       JMP *-1
              0o024000,          #       IRS 0
              0o003003,          #       JMP NEXT
              0o000000,          # (pad)
              0o024205,          # END   IRS COUNT
              0o003001,          #       JMP START+1
              0o000000])]        #       HLT


# (a) through ddp116 boot: the same loop in DAP-16 (operands in sector 0), for ever
CPU_LOOP_DAP = """\
     ABS
     ORG   '200
V1   DEC   0
V2   DEC   3
TBL  DEC   0
PTR  DAC   V2
CNT  DEC   0
     ORG   '1000
STRT LDA   N
     STA   CNT
LOOP LDA   V1
     ADD   V2
     STA   V1
     LDA   TBL,1
     ADD*  PTR
     TCA
     IRS   CNT
     JMP   LOOP
     JMP   STRT
N    DEC   5536               60000 TURNS: IRS COUNTS 5536 UP TO 65536
     END   STRT
"""

# (c) the arm-bound session: typed at the TTY Exec's prompts, one line each
ARM_SCRIPT = ["T 5", "M A X 10.5 Y -3 T", "V 7.5", "T 6", "M I S 20 W -30 T", "I 1",
              "I T 3 0.5", "T 5", "M A X 0 Y 0 Z 0 S 0 W 0 T", "V 5", "T 6",
              "M A Y 4 Z -4 T", "T 5", "M I X -2 Z 1.5 T", "V -3", "T 6", "I 2",
              "M I E 15 R 40 T", "V 4", "T 5"]


def _message():
    text = "THE QUICK BROWN FOX JUMPS OVER THE LAZY DOG 0123456789\r\n"
    return [ord(c) | 0o200 for c in text] + [0]


def run_cpu_loop(runs=8, per_run=60_000):
    m = Machine("ddp116")
    for a, ws in CPU_LOOP:
        m.deposit(a, ws)
    m.deposit(0o200, [0, 3, 0, 0o205])
    t0 = time.process_time()
    for _ in range(runs):
        m.deposit(0o204, [(-per_run) & 0xFFFF])
        m.cpu.p = 0o1000
        m.cpu.run()
    dt = time.process_time() - t0
    return m, dt


def run_monitor_loop(runs=8, per_run=60_000):
    """The loop as a monitor user runs it: deposited and started with monitor
    commands, on an H316 with 32K words (sector 0 is then the bank's)."""
    m = Machine("h316", memory_words=32768)
    mon = Monitor(m, out=io.StringIO())
    for a, ws in CPU_LOOP:
        for i, w in enumerate(ws):
            mon.execute(f"m '{a + i:o},'{w:o}")
    for i, w in enumerate([0, 3, 0, 0o205]):
        mon.execute(f"m '{0o200 + i:o},'{w:o}")
    t0 = time.process_time()
    for _ in range(runs):
        mon.execute(f"m '204,'{(-per_run) & 0xFFFF:o}")
        mon.execute("g'1000")
    dt = time.process_time() - t0
    return m, dt


def _setup(argv):
    from tools.boot import Setup, build_parser
    setup = Setup(build_parser().parse_args(argv), interactive_allowed=False)
    setup.session.out = io.StringIO()
    return setup


def run_boot_loop(seconds=20.0):
    """The DAP-16 loop booted with ddp116 boot --speed max --time SECONDS."""
    with tempfile.TemporaryDirectory() as d:
        src = Path(d) / "loop.dap"
        src.write_text(CPU_LOOP_DAP)
        setup = _setup([str(src), "--speed", "max", "--time", str(seconds), "--no-arm"])
        # a line that is never typed: the session runs its slices to the time limit
        # instead of ending as soon as the program looks idle at its keyboard
        setup.session.lines = ["(never typed)"]
        setup.session._feed = lambda: None
        m = setup.machine
        i0, c0 = m.cpu.instructions, m.cpu.cycles
        t0 = time.process_time()
        setup.session.run()
        dt = time.process_time() - t0
        setup.close()
    return m.cpu.instructions - i0, m.clock.seconds(m.cpu.cycles - c0), dt


def run_arm_session():
    """ddp116 boot --speed max --keys ARM_SCRIPT (the control program, arm attached)."""
    setup = _setup(["--speed", "max", "--keys", "\\n".join(ARM_SCRIPT)])
    m = setup.machine
    c0 = m.cpu.cycles
    t0 = time.process_time()
    reason = setup.session.run()
    dt = time.process_time() - t0
    setup.close()
    return reason, m.clock.seconds(m.cpu.cycles - c0), m.cpu.cycles - c0, dt


def run_tty(repeats=6, idle_skip=True):
    m = Machine("ddp116", idle_skip=idle_skip)
    for a, ws in TTY_PROG:
        m.deposit(a, ws)
    m.deposit(0o300, _message())
    m.deposit(0o205, [(-repeats) & 0xFFFF])
    m.cpu.p = 0o1000
    t0 = time.process_time()
    m.cpu.run()
    dt = time.process_time() - t0
    return m, dt


def best(run, n=3):
    """The run with the least CPU time of n: the others lost time to the machine's
    other users (caches, hyperthreads), not to the emulator."""
    runs = [run() for _ in range(n)]
    return min(runs, key=lambda r: r[-1])


def report(args=None):
    m, dt = best(run_cpu_loop)
    ips = m.cpu.instructions / dt
    print(f"(a) CPU-bound loop: {m.cpu.instructions:,} instructions in {dt:.2f} s CPU = "
          f"{ips / 1e6:.2f} M instructions/s; machine time {m.seconds:.3f} s, "
          f"{m.seconds / dt:.1f}x real time (a DDP-116 does about 0.29 M/s)")
    mm, dtm = best(run_monitor_loop)
    print(f"    through the monitor (H316, 32K): {mm.cpu.instructions / dtm / 1e6:.2f} M/s "
          f"({100 * mm.cpu.instructions / dtm / ips:.0f}% of the above)")
    n, secs, dtb = best(run_boot_loop)
    print(f"    through ddp116 boot --speed max: {n / dtb / 1e6:.2f} M/s "
          f"({100 * n / dtb / ips:.0f}%), {secs / dtb:.1f}x real time")
    m1, dt1 = run_tty(idle_skip=True)
    chars = len(m1.asr.printed)
    print(f"(b) teletype-bound: {chars} characters, machine time {m1.seconds:.2f} s, "
          f"CPU {dt1:.3f} s = {m1.seconds / dt1:.0f}x real time, "
          f"{m1.cpu.cycles} half-cycles, {m1.cpu.instructions:,} instructions")
    if not (args and args.quick):
        m2, dt2 = run_tty(idle_skip=False)
        same = "identical" if m2.cpu.cycles == m1.cpu.cycles else "DIFFERENT"
        print(f"    without idle skipping: CPU {dt2:.2f} s = {m2.seconds / dt2:.1f}x real "
              f"time, {m2.cpu.cycles} half-cycles ({same}), {m2.cpu.instructions:,} instructions")
    reason, secs, half, dta = best(run_arm_session)
    print(f"(c) arm-bound: {len(ARM_SCRIPT)} motion and type commands ({reason}), machine "
          f"time {secs:.1f} s in {dta:.2f} s CPU = {secs / dta:.0f}x real time, "
          f"{half} half-cycles")


def main(argv=None):
    p = argparse.ArgumentParser(prog="ddp116 bench", description=__doc__)
    p.add_argument("--quick", action="store_true", help="skip the run without idle skipping")
    report(p.parse_args(argv))
    return 0


if __name__ == "__main__":
    main()
