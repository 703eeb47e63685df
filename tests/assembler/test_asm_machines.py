"""CF1..CF5 and --machine: instructions missing on a model get O but are still generated."""
import pytest

from asm_helpers import asm, card
from assembler.opcodes import OPCODES, H316, DDP516

NOT_ON_116 = ["STX", "LDX", "DLD", "DST", "DAD", "DSB", "CAR", "CAL", "ICL", "ICR", "ICA",
              "DBL", "SGL", "INK", "OTK"]
NOT_ON_416_EXTRA = ["IAB", "IMA", "ACA", "AOA", "TCA", "CSA", "CHS", "CMA", "SSM", "SSP",
                    "LLL", "LLR", "LLS", "LRL", "LRR", "LRS", "CAS", "RCB", "SCB", "SLN",
                    "SLZ", "SR1", "SR2", "SR3", "SR4", "SRC", "SS1", "SS2", "SS3", "SS4",
                    "SSC", "SSR", "SSS", "DXA", "EXA", "DIV", "MPY", "NRM", "SCA", "CCA"]


def operand_for(mn):
    return "" if OPCODES[mn].cls in ("generic", "skip") else "1"


@pytest.mark.parametrize("mn", NOT_ON_116)
def test_ddp116_flags_missing_instruction(mn):
    r = asm(card("", mn, operand_for(mn)), machine="ddp116")
    assert [d.flag for d in r.errors] == ["O"]
    assert "DDP-116" in r.errors[0].message
    assert len(r.words) == 1                  # still generated
    assert r.object is None


@pytest.mark.parametrize("mn", NOT_ON_116)
@pytest.mark.parametrize("machine", [H316, DDP516])
def test_316_and_516_accept_them(mn, machine):
    assert asm(card("", mn, operand_for(mn)), machine=machine).ok


def test_dbp_is_not_on_the_116():
    assert [d.flag for d in asm(card("", "DBP", "1"), machine="ddp116").errors] == ["O"]
    assert asm(card("", "DBP", "1"), machine="h316").ok


@pytest.mark.parametrize("mn", sorted(set(OPCODES) - set(NOT_ON_116)))
def test_ddp116_accepts_the_rest(mn):
    assert asm(card("", mn, operand_for(mn)), machine="ddp116").ok


@pytest.mark.parametrize("mn", NOT_ON_416_EXTRA + NOT_ON_116)
def test_cf4_flags_416_missing(mn):
    r = asm("     CF4", card("", mn, operand_for(mn)), machine="h316")
    assert [d.flag for d in r.errors] == ["O"]


def test_cf_pseudo_switches_in_mid_program():
    r = asm("     CF1", card("", "LDX", "1"), "     CF5", card("", "LDX", "1"), machine="h316")
    assert [(d.line, d.flag) for d in r.errors] == [(3, "O")]


def test_default_machine_is_ddp116():
    from assembler.assemble import assemble
    r = assemble([("t.dap", "     LDX   1\n     END\n")])
    assert [d.flag for d in r.errors] == ["O"]
