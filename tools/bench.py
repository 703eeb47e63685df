"""ddp116 bench: emulator speed, measured (never asserted in a test).

(a) a CPU-bound loop (LDA/ADD/STA/IRS/JMP with indexing and indirection mixed in),
(b) a teletype-bound program printing a few hundred characters at 10 char/s, run
with and without idle skipping to show that the cycle count is identical.
"""
from __future__ import annotations

import argparse
import time

from emulator.machine import Machine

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


def _message():
    text = "THE QUICK BROWN FOX JUMPS OVER THE LAZY DOG 0123456789\r\n"
    return [ord(c) | 0o200 for c in text] + [0]


def run_cpu_loop(runs=8, per_run=60_000):
    m = Machine("ddp116")
    for a, ws in CPU_LOOP:
        m.deposit(a, ws)
    m.deposit(0o200, [0, 3, 0, 0o205])
    t0 = time.perf_counter()
    for _ in range(runs):
        m.deposit(0o204, [(-per_run) & 0xFFFF])
        m.cpu.p = 0o1000
        m.cpu.run()
    dt = time.perf_counter() - t0
    return m, dt


def run_tty(repeats=6, idle_skip=True):
    m = Machine("ddp116", idle_skip=idle_skip)
    for a, ws in TTY_PROG:
        m.deposit(a, ws)
    m.deposit(0o300, _message())
    m.deposit(0o205, [(-repeats) & 0xFFFF])
    m.cpu.p = 0o1000
    t0 = time.perf_counter()
    m.cpu.run()
    dt = time.perf_counter() - t0
    return m, dt


def report(args=None):
    m, dt = run_cpu_loop()
    ips = m.cpu.instructions / dt
    ratio = m.seconds / dt
    print(f"(a) CPU-bound loop: {m.cpu.instructions:,} instructions in {dt:.2f} s wall = "
          f"{ips / 1e6:.2f} M instructions/s; machine time {m.seconds:.3f} s, "
          f"{ratio:.1f}x real time (a DDP-116 does about 0.29 M/s)")
    m1, dt1 = run_tty(idle_skip=True)
    chars = len(m1.asr.printed)
    print(f"(b) teletype-bound: {chars} characters, machine time {m1.seconds:.2f} s, "
          f"wall {dt1:.3f} s = {m1.seconds / dt1:.0f}x real time, "
          f"{m1.cpu.cycles} half-cycles, {m1.cpu.instructions:,} instructions")
    if not (args and args.quick):
        m2, dt2 = run_tty(idle_skip=False)
        same = "identical" if m2.cpu.cycles == m1.cpu.cycles else "DIFFERENT"
        print(f"    without idle skipping: wall {dt2:.2f} s = {m2.seconds / dt2:.1f}x real "
              f"time, {m2.cpu.cycles} half-cycles ({same}), {m2.cpu.instructions:,} instructions")


def main(argv=None):
    p = argparse.ArgumentParser(prog="ddp116 bench", description=__doc__)
    p.add_argument("--quick", action="store_true", help="skip the run without idle skipping")
    report(p.parse_args(argv))
    return 0


if __name__ == "__main__":
    main()
