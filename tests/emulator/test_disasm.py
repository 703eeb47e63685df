"""One Series 16 opcode table for the assembler, the CPU's decoder and the disassembler:
every mnemonic on every machine assembles, disassembles and assembles back to the same
word; the decoder's names are the table's."""
import pytest

from assembler.assemble import assemble
from emulator import isa
from emulator.disasm import instruction
from emulator.machine import Machine
from emulator import opcodes as OPS

ORIGIN = 0o1000
OPERANDS = {OPS.MR: ["'1234", "*'1234", "'1234,1", "'55"], OPS.SHIFT: ["5"],
            OPS.IO: ["'0104"], OPS.GENERIC: [""], OPS.SKIP: [""]}


def word_of(statement: str, machine: str) -> int:
    op, _, operand = statement.partition(" ")
    card = f"     {op:<6}{operand.strip()}".rstrip()       # operation col 6, operand 12
    src = f"* T\n     ABS\n     ORG   '{ORIGIN:o}\n{card}\n     END\n"
    r = assemble([("t.dap", src)], machine=machine)
    assert r.ok and not r.flag_count, (statement, machine, [str(d) for d in r.diagnostics])
    (w,) = [w.value for w in r.words if w.location == ORIGIN]
    return w


def statements(machine):
    for op in OPS.OPCODES.values():
        if machine in op.machines:
            for operand in OPERANDS[op.cls]:
                if op.mnemonic in ("LDX", "STX") and operand.endswith(",1"):
                    continue                      # the tag bit is their opcode
                if operand.startswith("*"):
                    yield op, f"{op.mnemonic}* {operand[1:]}"
                else:
                    yield op, f"{op.mnemonic:<5} {operand}".rstrip()


CASES = [(m, op, st) for m in OPS.MACHINES for op, st in statements(m)]


@pytest.mark.parametrize("machine, op, statement", CASES,
                         ids=[f"{m}-{st}" for m, _, st in CASES])
def test_every_mnemonic_round_trips(machine, op, statement):
    w = word_of(statement, machine)
    text = instruction(w, ORIGIN)
    name = text.split()[0].rstrip("*")
    if op.mnemonic in ("PZE", "***"):          # a data word: whatever it decodes as
        other = OPS.OPCODES.get(name)
        if other is not None and machine not in other.machines:
            return                              # ... an instruction this machine lacks
    else:
        assert name == OPS.ALIASES.get(op.mnemonic, op.mnemonic)
    assert word_of(text, machine) == w


def test_every_mnemonic_of_every_machine_is_covered():
    assert {op.mnemonic for _, op, _ in CASES} == set(OPS.OPCODES)


@pytest.mark.parametrize("word, text", [
    (0o141240, "ICR"), (0o140240, "CCA"), (0o141040, "CRA"),   # bit 7 of the operate group
    (0o101040, "SNZ"), (0o100040, "SZE"), (0o101060, "OCT 101060"),
    (0o171020, "OTK"), (0o170020, "OTA '0020"), (0o041470, "LGL 8"),
    (0o003001, "JMP '1001"), (0o105260, "LDA* '1260"), (0o000002, "OCT 000002"),
])
def test_named_words(word, text):
    assert instruction(word, 0o1000) == text


def test_the_decoders_maps_are_the_tables():
    assert {name for name, _ in isa.MR.values()} == {op.mnemonic for op in OPS.MR_FIELDS.values()}
    for w, name in isa.GENERIC_A.items():
        assert OPS.lookup(w).mnemonic == name == instruction(w)
    for w, (name, _) in isa.GENERIC_B.items():
        assert OPS.lookup(w).mnemonic == name == instruction(w)


@pytest.mark.parametrize("model, word, a_before, a_after", [
    ("h316", 0o141240, 0o000123, 0o051400),     # ICR: the right byte goes left, then zero
    ("h316", 0o141140, 0o051400, 0o000123),     # ICL
])
def test_the_cpu_executes_what_the_disassembler_names(model, word, a_before, a_after):
    m = Machine(model)
    m.memory[0o1000] = word
    m.memory[0o1001] = 0
    m.cpu.a = a_before
    m.cpu.p = 0o1000
    m.cpu.step(1)
    assert m.cpu.a == a_after


def test_the_116_stops_on_icr_and_names_it():
    m = Machine("ddp116")
    m.memory[0o1000] = 0o141240
    m.cpu.p = 0o1000
    reason = m.cpu.run(m.cpu.cycles + 100)
    assert "141240 (ICR)" in reason
