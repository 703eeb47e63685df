"""The DAP-16 Mod 2 machine-instruction table: the shared Series 16 table
(emulator/opcodes.py, also the emulator's decoder and the disassembler), plus what only
the assembler needs.  An instruction outside the selected machine is still assembled,
but flagged O -- exactly as DAP does.
"""
from __future__ import annotations

from emulator.opcodes import (ALL, DDP116, DDP416, DDP516, GENERIC, H316, IO, MACHINES,  # noqa: F401
                              MR, NEW, NO416, OPCODES, SHIFT, SKIP, Opcode)

CONFIG_PSEUDO = {"CF1": DDP116, "CF3": H316, "CF4": DDP416, "CF5": DDP516}

# Pseudo-operations whose availability also depends on the machine (DAP's
# table puts DBP after the CF1 cut-off).
PSEUDO_MACHINES: dict[str, frozenset] = {"DBP": NEW}

# Machine names accepted on the command line / API, and DAP's CFx name for each.
MACHINE_CONFIG = {DDP116: "CF1", H316: "CF3", DDP416: "CF4", DDP516: "CF5"}
MACHINE_TITLE = {DDP116: "DDP-116", H316: "H316", DDP416: "DDP-416", DDP516: "DDP-516"}
