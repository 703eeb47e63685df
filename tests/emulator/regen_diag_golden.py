"""Rewrite tests/emulator/diagnostics_golden.json: the machine each Honeywell
diagnostic leaves when the interpreter alone runs it (blocks off).

    python3 -m tests.emulator.regen_diag_golden
"""
import sys

from tests.emulator import test_diagnostics
from tests.goldens import regen

if __name__ == "__main__":
    sys.exit(regen(test_diagnostics))
