"""dap_src/tables/install.dap is generated from manipulator_model/constants.py by
tools/gen_tables.py and must equal the generator's output (so the DAP tables
cannot drift from the plant, the kinematics and the GPI model)."""

import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from tools import gen_tables


def test_checked_in_tables_equal_the_generator():
    assert gen_tables.TARGET.read_text() == gen_tables.generate(), (
        "run python3 -m tools.gen_tables")


def test_generator_check_mode():
    assert gen_tables.main(["--check"]) == 0


@pytest.fixture(scope="module")
def session():
    return ArmSession()


@pytest.mark.parametrize("label", [lab for lab, _ in C.DAP_TABLES])
def test_assembled_tables_hold_the_constants(session, label):
    words = C.dap_table_words()[label]
    name = "RTBL" if label == "RATE" else label
    assert session.get_signed(name, 7) == words


def test_inverse_rates_are_exact_table_2_1_values(session):
    got = [w / 128 for w in session.get_signed("IRAT", 7)]
    for a, inv in zip(C.AXIS_TABLE, got):
        assert inv == pytest.approx(1 / a.rate_program, rel=1e-12), a.name
    assert got == [40.0, 40.0, 40.0, 12.0, 0.625, 0.5, 0.625]


def test_geometry_words(session):
    g = C.GEOMETRY
    assert session.get_signed("LLEN")[0] == C.inches_to_word(g.L)
    assert session.get_signed("MLEN")[0] == C.inches_to_word(g.M)
    assert session.get_signed("NLEN")[0] == C.inches_to_word(g.N)
    assert session.get_signed("HLEN")[0] == 0          # no object in the hand
    assert [session.get_signed(n)[0] for n in ("MX0", "MY0", "MZ0")] == [
        C.inches_to_word(v) for v in (g.MX0, g.MY0, g.MZ0)]
    assert session.get_signed("FLRZ")[0] == C.inches_to_word(g.floor_z)
