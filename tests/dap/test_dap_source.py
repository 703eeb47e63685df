"""dap_src/ source form: what DAP-16 Mod 2 itself would accept on a card reader or
tape (research/dap16.md 2.1), and the header every library routine must carry."""
import re

import pytest

import harness

# the control program's directories (dap_src/README.md); demo/ belongs to tools
PROGRAM_DIRS = ("lib", "exec", "manip", "cmds", "tables")
FILES = sorted(p.relative_to(harness.DAP_SRC).as_posix()
               for d in PROGRAM_DIRS for p in (harness.DAP_SRC / d).rglob("*.dap"))


@pytest.mark.parametrize("rel", FILES)
def test_card_columns(rel):
    text = (harness.DAP_SRC / rel).read_text()
    assert text.endswith("\n")
    for n, line in enumerate(text.split("\n")[:-1], 1):
        where = f"{rel}:{n}: {line!r}"
        assert line.strip(), f"blank line (assembles a zero word): {where}"
        assert "\t" not in line, where
        assert len(line) <= 72, where
        assert line == line.upper(), f"lower case: {where}"
        if line.startswith("*"):
            continue
        assert line[4:5] in ("", " "), f"label longer than 4 columns: {where}"
        assert line[5:6] != " ", f"operation not in column 6: {where}"
        if len(line) > 11 and line[10] != " ":
            pytest.fail(f"column 11 not blank: {where}")


@pytest.mark.parametrize("rel", FILES)
def test_every_entry_has_a_header(rel):
    text = (harness.DAP_SRC / rel).read_text()
    names = re.findall(r"^     SUBR  ([A-Z0-9]+)", text, re.M)
    assert names
    for name in names:
        assert re.search(rf"^\* {name} - ", text, re.M), f"{rel}: no header for {name}"


@pytest.mark.parametrize("rel", FILES)
def test_assembles_clean_for_the_ddp116(rel):
    r = harness.assemble_file(rel)          # raises on any diagnostic
    assert r.machine == "ddp116"
    assert not any(w for w in r.words if w.value is None)


@pytest.mark.xfail(strict=True, reason=(
    "5,657 words linked (308 of them sector-0 links): hand position control (G, F, "
    "obstacles: 4,968 without the automatic mode) and the automatic mode (P R Q N: "
    "+686) together exceed the report's 5,000; what to cut is the "
    "lead's decision (issue 10 report).  strict: passes again only when it fits"))
def test_program_fits_the_budget():
    # the 1967 program with everything (the AUTO Exec and part 2 included) took about
    # 5,000 of the 8,192 words (Appendix III): the whole program as boot links it,
    # sector-0 links included (common work areas are not loaded)
    from emulator.machine import Machine
    from tools.boot import DEFAULT_PROGRAM, assemble_sources
    image, _ = assemble_sources(list(DEFAULT_PROGRAM), Machine("ddp116"))
    assert len(image.words) <= 5000
