"""tools/load_order.py: the load order of the control program is the one with the
fewest sector-0 links that the tool finds (no single move or swap does better)."""
import pytest

from emulator.machine import Machine
from tools import load_order
from tools.boot import DEFAULT_PROGRAM, assemble_sources


@pytest.fixture(scope="module")
def orders():
    return load_order.Orders(DEFAULT_PROGRAM)


def test_the_tool_counts_the_links_boot_makes(orders):
    image, _ = assemble_sources(list(DEFAULT_PROGRAM), Machine("ddp116"))
    assert orders.fits(DEFAULT_PROGRAM)
    assert orders.links(DEFAULT_PROGRAM) == len(image.links)


def test_an_order_whose_links_overflow_is_still_counted(orders):
    # the search must be able to leave such an order: the count goes on past the
    # loaded words the table would run into (the one-file program has no links)
    ttyx_last = [DEFAULT_PROGRAM[-1], *DEFAULT_PROGRAM[1:-1], DEFAULT_PROGRAM[0]]
    assert 0 < orders.links(ttyx_last) < load_order.INFEASIBLE


def test_neighbours_keep_the_first_file_and_the_absolute_tables(orders):
    places = orders.movable(DEFAULT_PROGRAM)
    assert 0 not in places
    fixed = [i for i in range(len(DEFAULT_PROGRAM)) if i not in places]
    names = [DEFAULT_PROGRAM[i].name for i in fixed]
    assert names == ["ttyx.dap", "install.dap"]
    ns = list(orders.neighbours(DEFAULT_PROGRAM, places))
    assert len(ns) == len({tuple(n) for n in ns}) > len(places)
    assert all(n[i] == DEFAULT_PROGRAM[i] for n in ns for i in fixed)


@pytest.mark.slow
def test_default_program_is_no_worse_than_any_neighbour(orders):
    # the --check of the tool: one move or one swap of any two files gives no order
    # with fewer links (about 400 orders linked)
    assert orders.better_neighbour(DEFAULT_PROGRAM) is None
