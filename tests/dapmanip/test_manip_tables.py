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


@pytest.mark.parametrize("label", gen_tables.LOADED_TABLES)
def test_assembled_tables_hold_the_constants(session, label):
    assert session.get_signed(label, 7) == C.dap_table_words()[label]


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


def test_the_harness_link_table_stays_below_the_work_areas():
    # this harness links its own subset in its own order: its links must not reach the
    # sector-0 work areas either (dap_src/README.md's map; the loader cannot see them)
    import armsession
    import harness
    from test_dap_source import FILES, sector0_areas
    image = harness.build(harness.driver_source("IMVR"), armsession.LIBS).image
    low = min(first for rel in FILES for first, _, _ in sector0_areas(rel)
              if first >= image.link_base)
    assert image.link_next <= low, f"links to '{image.link_next:o}, work areas from '{low:o}"
