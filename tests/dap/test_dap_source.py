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


def sector0_areas(rel):
    """The sector-0 words a source reserves without loading them: COMN below a SETC
    under '1000, and BSS after an ABS ORG under '1000.  [(first, end, label)]."""
    areas, common, loc, absolute = [], None, None, False
    for line in (harness.DAP_SRC / rel).read_text().split("\n"):
        if line.startswith("*") or len(line) < 6:
            continue
        label, op = line[:4].strip(), line[5:10].strip()
        operand = line[11:].split(" ")[0] if len(line) > 11 else ""
        number = (lambda v: int(v[1:], 8) if v.startswith("'") else int(v))
        if op == "SETC":
            common = number(operand)
        elif op == "COMN" and common is not None and common <= 0o1000:
            common -= number(operand)
            areas.append((common, common + number(operand), label))
        elif op in ("ABS", "REL"):
            absolute, loc = op == "ABS", None
        elif op == "ORG" and absolute:
            loc = number(operand)
        elif op == "BSS" and absolute and loc is not None and loc < 0o1000:
            areas.append((loc, loc + number(operand), label))
            loc += number(operand)
    return areas


def test_sector0_work_areas_are_disjoint_and_clear_of_the_links():
    # the sector-0 map of dap_src/README.md: the link table grows up from '100, the
    # work areas (never loaded, so the loader cannot see them) lie above it or in the
    # free words '20-'77 below it (not X, the key-in loader, '62 WTIM's counter, '63)
    from emulator.machine import Machine
    from tools.boot import DEFAULT_PROGRAM, assemble_sources
    image, labels = assemble_sources(list(DEFAULT_PROGRAM), Machine("ddp116"))
    words = {}
    for path in DEFAULT_PROGRAM:
        rel = path.resolve().relative_to(harness.DAP_SRC.resolve()).as_posix()
        symbols = harness.assemble_file(rel).symbols
        for first, end, label in sector0_areas(rel):
            assert symbols[label].value == first, (rel, label)
            for a in range(first, end):
                assert a not in words, f"{rel} {label}: '{a:o} is also {words[a]}"
                words[a] = f"{rel} {label}"
    assert words, "no sector-0 work area found"
    above = min(a for a in words if a >= image.link_base)
    assert image.link_next <= above, (
        f"the link table reaches '{image.link_next:o}, the work area starts at '{above:o}")
    below = {a for a in words if a < image.link_base}
    assert all(0o20 <= a and a not in (0o62, 0o63) for a in below), sorted(below)
    assert max(words) < 0o1000
    assert not set(words) & set(image.words)


def test_program_fits_the_budget():
    # the 1967 program with everything (the AUTO Exec and part 2 included) took about
    # 5,000 of the 8,192 words (Appendix III): the whole program as boot links it,
    # sector-0 links included (common work areas are not loaded); 4,744 today (4,623
    # loaded + 121 links; main before the budget work 5,820 with 311 links)
    from emulator.machine import Machine
    from tools.boot import DEFAULT_PROGRAM, assemble_sources
    image, _ = assemble_sources(list(DEFAULT_PROGRAM), Machine("ddp116"))
    assert len(image.words) <= 5000
    # counted the strict way too: the core each subprogram occupies, its reserved
    # (BSS) areas included, plus the links (4,816 today: 4,695 + 121)
    occupied = sum(s.end - s.base for s in image.subprograms) + len(image.links)
    assert occupied <= 5000
