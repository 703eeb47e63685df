"""Facts of the Honeywell Series 16 instruction set as pure data, shared by the assembler,
the emulator's decoder and the disassembler (neither depends on the other)."""
