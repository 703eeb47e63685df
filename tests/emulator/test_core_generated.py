"""emulator/core.py's memory-reference handlers are what tools/gen_core.py writes
from its templates and the costs in emulator/isa.py (regenerate with
``python3 -m tools.gen_core``)."""
from emulator import isa
from tools import gen_core


def test_core_is_up_to_date():
    assert gen_core.TARGET.read_text() == gen_core.generate(), (
        "emulator/core.py is out of date: run python3 -m tools.gen_core")


def test_costs_come_from_isa():
    """A handler's cost is the generator's, and the generator's is isa.py's."""
    assert gen_core.cost_of("LDA") == isa.FETCH + 2
    assert gen_core.cost_of("DLD") == isa.FETCH + 2 + isa.DP_EXTRA
    assert gen_core.cost_of("LDX") == isa.FETCH + isa.LDX_EXTRA
    region = gen_core.generate_region()
    for name in ("JMP", "LDA", "IRS", "MPY"):
        assert f"return {gen_core.cost_of(name)}\n" in region.split(f"def mk_{name}_z")[1]
