"""Generate dap_src/tables/install.dap, the installation tables of the DAP-16
control program, from manipulator_model/constants.py (the one source of truth).

    python3 -m tools.gen_tables            # rewrite dap_src/tables/install.dap
    python3 -m tools.gen_tables --check    # exit 1 if the checked-in file differs

The text is the part of ``constants.dap_table_source()`` the program reads (SCAL BIAS
LOLM HILM EABV, seven words each in buffer order; the RATE, RCNT and EBLW tables
and the floor are the model's and the tests', no DAP routine reads them) with some
additions:

* ``IRAT``: inverse Table 2-1 rates, seconds per inch (X Y Z) or per revolution
  (SP EP WP SR), B8 (SETMAX multiplies by it; IRTE may overwrite it);
* the geometry in B8 inches: ``LLEN`` ``MLEN`` ``NLEN`` (L, M, N), ``HLEN``,
  ``MX0`` ``MY0`` ``MZ0`` (origin).  ``HLEN`` is a variable, 0 at load: the
  length of the object held in the hand, which the TTY Exec L command stores and
  CIHV adds to N;
* ``OMSP``: minus OMANIP's spacing between axis outputs in milliseconds, from
  the breaker model's 17 ms (``constants.BREAKER.spacing``).

Every label is exported with SUBR and has a header line, so that the program's
files reach them with EXT.  Each seven-word table also exports its end, ``SCA7`` =
SCAL+7 and so on (an EXT cannot take an offset in DAP-16, and names must differ in
their first four characters): the axis loops count X from -7 to zero and index
``SCA7,1``.  The tables are loaded in sector 0 at ``INSTALL_ORG``
(ABS), where every sector reads them without an intersector link (the sector-0 map
of dap_src/README.md); the file's relocatable part is empty.
"""
from __future__ import annotations

import sys
from fractions import Fraction
from pathlib import Path

from manipulator_model import constants as C

REPO = Path(__file__).resolve().parents[1]
TARGET = REPO / "dap_src" / "tables" / "install.dap"
#: The hand position control tables (report 3.3.4.2), from manipulator_model.handopt.
GRID_TARGET = REPO / "dap_src" / "tables" / "grid.dap"

#: Where the tables load: sector 0, between the shared buffers and the work areas of
#: the files (dap_src/README.md, the sector-0 map)
INSTALL_ORG = 0o644

TABLE_TITLES = {
    "SCAL": "SCAL PER '1000 COUNTS (B8 IN / B2 REV)",
    "BIAS": "BIAS, BUFFER COUNT AT THE AXIS ZERO",
    "LOLM": "LOWEST WHOLE COUNT INSIDE THE TRAVEL",
    "HILM": "HIGHEST WHOLE COUNT INSIDE THE TRAVEL",
    "EABV": "ERROR WORD MASKS, SET POINT ABOVE POSITION",
    "IRAT": "INVERSE RATES, SEC PER IN / PER REV (B8)",
}
#: the tables of constants.dap_table_source() that the program reads
LOADED_TABLES = ("SCAL", "BIAS", "LOLM", "HILM", "EABV")

GEOMETRY_CARDS = (
    ("LLEN", "L", "UPPER ARM"),
    ("MLEN", "M", "FOREARM"),
    ("NLEN", "N", "WRIST PIVOT TO FINGERTIP"),
    ("HLEN", None, "OBJECT IN THE HAND, ADDED TO N (COMMAND L)"),
    ("MX0", "MX0", "ORIGIN X"),
    ("MY0", "MY0", "ORIGIN Y"),
    ("MZ0", "MZ0", "ORIGIN Z"),
)


def inverse_rate_words() -> list[int]:
    """IRAT: 1 / (Table 2-1 rate in the program's unit per second), B8 seconds,
    rounded (the Table 2-1 values give exact words: 40, 40, 40, 12, 0.625, 0.5,
    0.625)."""
    words = []
    for a in C.AXIS_TABLE:
        per_unit = C.RPM if a.rate_typed_unit == "rpm" else C.FPM
        rate = Fraction(a.rate_typed).limit_denominator(1000) * Fraction(per_unit).limit_denominator(1000)
        if a.kind == "angle":
            rate /= 360
        words.append(C.to_word(1 / rate, C.TIME, rounding="round"))
    return words


def spacing_ms() -> int:
    """OMANIP's wait between axis outputs, whole milliseconds (WTMS counts ms)."""
    return round(C.BREAKER.spacing * 1000)


def geometry_words() -> dict[str, int]:
    g = C.GEOMETRY
    return {label: C.inches_to_word(getattr(g, attr) if attr else 0.0)
            for label, attr, _ in GEOMETRY_CARDS}


def _card(label, op, operand, comment=""):
    return C._card(label, op, operand, comment)


def _deck(cards: list[str]) -> str:
    """The cards with END, checked as DAP-16 reads them (72 columns, upper case)."""
    text = "\n".join(cards + [_card("", "END", "")]) + "\n"
    for line in text.split("\n")[:-1]:
        if len(line) > 72 or line != line.upper():
            raise ValueError(f"bad card: {line!r}")
    return text


def _end_label(table: str) -> str:
    """The local label of a seven-word table's end: SCAL -> SCL7."""
    return table[:3] + "7"


def _end_card(table: str) -> str:
    return _card(_end_label(table), "EQU", "*", f"{table}+7")


def generate() -> str:
    body = C.dap_table_source().rstrip("\n").split("\n")
    out_body, keep = [], True
    for line in body:
        label = line[2:].split(":")[0] if line.startswith("* ") else None
        if label in dict(C.DAP_TABLES):
            keep = label in LOADED_TABLES
        if keep:
            out_body.append(line)
    labels = list(LOADED_TABLES) + ["IRAT"]
    geo = geometry_words()
    cards = [
        "* INSTALL  -  MANIPULATOR INSTALLATION TABLES (APPENDIX I)",
        "*",
        "* GENERATED BY TOOLS/GEN_TABLES.PY FROM MANIPULATOR_MODEL/",
        "* CONSTANTS.PY -- DO NOT EDIT BY HAND (TESTS/DAPMANIP CHECK IT).",
        "* SEVEN-WORD TABLES ARE IN BUFFER ORDER SP EP WP SR X Y Z; THE",
        "* LABEL NAMES THE FIRST WORD.  GEOMETRY WORDS ARE INCHES B8.",
        "*",
    ]
    for lab in labels:
        cards.append(f"* {lab} - {TABLE_TITLES[lab]}")
    cards += [f"* {_end_label(lab)} - {lab}+7, THE END (AXIS LOOPS INDEX IT BY X = -7..-1)"
              for lab in labels]
    for lab, attr, title in GEOMETRY_CARDS:
        cards.append(f"* {lab} - {title}")
    cards.append("* OMSP - MINUS OMANIP'S SPACING OF AXIS OUTPUTS, MSEC (BREAKER)")
    cards.append("*")
    for lab in labels + [g[0] for g in GEOMETRY_CARDS] + ["OMSP"]:
        cards.append(_card("", "SUBR", lab))
    for lab in labels:
        cards.append(_card("", "SUBR", _end_label(lab)))
    cards.append(_card("", "ABS", "", "LOADED IN SECTOR 0 (THE README'S MAP)"))
    cards.append(_card("", "ORG", f"'{INSTALL_ORG:o}"))
    for line in out_body:
        label = line[2:].split(":")[0] if line.startswith("* ") else None
        if label in LOADED_TABLES[1:]:
            cards.append(_end_card(LOADED_TABLES[LOADED_TABLES.index(label) - 1]))
        cards.append(line)
    cards.append(_end_card(LOADED_TABLES[-1]))
    cards.append("* IRAT: " + TABLE_TITLES["IRAT"])
    for a, w in zip(C.AXIS_TABLE, inverse_rate_words()):
        unit = "REV" if a.kind == "angle" else "IN"
        cards.append(_card("IRAT" if a.index == 0 else "", "DEC",
                           C.dap_dec_operand(w, C.TIME),
                           f"{a.name} {C.from_word(w, C.TIME):g} S/{unit}"))
    cards.append(_end_card("IRAT"))
    cards.append("* GEOMETRY, INCHES B8")
    for lab, attr, title in GEOMETRY_CARDS:
        w = geo[lab]
        cards.append(_card(lab, "DEC", C.dap_dec_operand(w, C.LINEAR),
                           f"{C.from_word(w, C.LINEAR):g} IN"))
    cards.append("* OMANIP SPACING (THE 15 A BREAKER)")
    cards.append(_card("OMSP", "DEC", str(-spacing_ms()), f"{spacing_ms()} MSEC"))
    cards.append(_card("", "REL", "", "NO RELOCATABLE PART: THE NEXT FILE LOADS"))
    cards.append(_card("", "ORG", "0", "WHERE THIS ONE WOULD"))
    return _deck(cards)


GRID_TITLES = (
    ("GANG", "GRID ANGLES -180..180 DEG BY 15 (B2 REV)"),
    ("SPAN", "SP'S FIRST GRID ANGLE, -105 DEG, INSIDE GANG"),
    ("LSIN", "L SIN FSP, FSP = -105..105 BY 15 (B8 IN); INSIDE MSIN"),
    ("", "WHEN L = M (THE SAME WORDS)"),
    ("LCOS", "L COS FSP (B8 IN); INSIDE MCOS WHEN L = M"),
    ("MSIN", "M SIN FEP, FEP = -180..180 BY 15 (B8 IN); RUNS ON TO 270"),
    ("", "DEG WHEN MCOS IS INSIDE IT"),
    ("MCOS", "M COS FEP (B8 IN): M SIN (FEP + 90 DEG), INSIDE MSIN"),
    ("XRCH", "BOUNDARY TABLE: ABS(MX) AT MOST XRCH (B8 IN); THE TRAVEL"),
    ("", "IS SYMMETRIC ABOUT THE ORIGIN"),
    ("YRCH", "ABS(MY) AT MOST YRCH"),
    ("ZRCH", "ABS(MZ) AT MOST ZRCH"),
    ("SRLO", "SR'S TRAVEL FROM SRLO (B2 REV), FOR FSRT"),
    ("SRHI", "TO SRHI"),
    ("CTAB", "PIVOT CONSTRAINTS BY EP (-180..180 BY 15) INSIDE THE BAND:"),
    ("", "HIGH BYTE = LOWEST WP, LOW BYTE = HIGHEST WP + 128, UNITS OF"),
    ("", "1/128 REV (DOCS/HARDWARE.MD, DERIVATION).  THE ROW OF SP INDEX"),
    ("", "I IS THE BAND OF EP INDEXES I+GCTO..I+GCTH; OUTSIDE IT THE ZERO"),
    ("", "FLAG (LIMBS CLOSER THAN 45 DEG), INSIDE IT THE SAME ENTRY FOR"),
    ("", "AN EP IN EVERY ROW"),
    ("CTED", "THE ENTRY AT THE BAND'S ENDS (THE ELBOW FOLDED TO ITS LIMIT,"),
    ("", "WHERE THE PLATFORM NARROWS WP), BY EP; WORDS NO ROW READS HOLD"),
    ("", "THE ONE-WORD TABLES BELOW"),
    ("GCTO", "THE BAND'S FIRST EP INDEX IN ROW I, MINUS I"),
    ("GCTH", "THE BAND'S LAST EP INDEX IN ROW I, MINUS I"),
    ("GNSP", "NUMBER OF SP GRID ANGLES"),
    ("GNEP", "NUMBER OF EP GRID ANGLES"),
    ("OBSM", "OBSTACLE MARGIN, B8 IN (EFFECTIVE BOUNDS, 3.3.4.3.1)"),
)


def generate_grid() -> str:
    """dap_src/tables/grid.dap: GRID's tables (``handopt.dap_grid_words``)."""
    from manipulator_model import handopt as H
    words = H.dap_grid_words()
    cards = [
        "* GRID  -  TABLES OF THE HAND POSITION CONTROL (REPORT 3.3.4.2)",
        "*",
        "* GENERATED BY TOOLS/GEN_TABLES.PY FROM MANIPULATOR_MODEL/",
        "* CONSTANTS.PY AND HANDOPT.PY -- DO NOT EDIT BY HAND.",
        "*",
    ]
    cards += [f"* {lab + ' - ' if lab else '       '}{title}" for lab, title in GRID_TITLES]
    cards.append("*")
    for lab in ("GANG", "SPAN", "LSIN", "LCOS", "MSIN", "MCOS", "XRCH", "YRCH", "ZRCH",
                "SRLO", "SRHI", "CTAB", "CTED", "GCTO", "GCTH",
                "GNSP", "GNEP", "OBSM"):
        cards.append(_card("", "SUBR", lab))
    cards.append(_card("", "REL", ""))

    def dec(label, w, fmt, comment):
        cards.append(_card(label, "DEC", C.dap_dec_operand(w, fmt), comment))
    for k, (a, w) in enumerate(zip(H.GRID_EP, words["GANG"])):
        label = "GANG" if k == 0 else ("SPAN" if k == H.SP_OFFSET else "")
        dec(label, w, C.ANGLE, f"{a:g} DEG")
    sp_rows = slice(H.SP_OFFSET, H.SP_OFFSET + H.N_SP)
    shared = all(words[lm] == words[mm][sp_rows] for lm, mm in (("LSIN", "MSIN"),
                                                                 ("LCOS", "MCOS")))
    # M cos FEP is M sin (FEP + 90 deg): MSIN runs on a quarter turn further and
    # MCOS starts a quarter turn inside it, when the rounded words agree
    q = round(90 / C.GRID_STEP_DEG)
    n = len(words["MSIN"])
    folded = shared and words["MCOS"][:n - q] == words["MSIN"][q:]
    if folded:
        names = {0: "MSIN", H.SP_OFFSET: "LSIN", q: "MCOS", q + H.SP_OFFSET: "LCOS"}
        assert len(names) == 4
        sines = words["MSIN"] + words["MCOS"][n - q:]
        for k, w in enumerate(sines):
            a = H.GRID_EP[0] + k * C.GRID_STEP_DEG
            dec(names.get(k, ""), w, C.LINEAR, f"SIN {a:g} DEG")
    tables = () if folded else (("MSIN", "LSIN"), ("MCOS", "LCOS")) if shared else (
        ("LSIN", None), ("LCOS", None), ("MSIN", None), ("MCOS", None))
    for lab, inner in tables:
        angles = H.GRID_EP if lab[0] == "M" else H.GRID_SP
        for k, (a, w) in enumerate(zip(angles, words[lab])):
            name = lab if k == 0 else (inner if inner and k == H.SP_OFFSET else "")
            dec(name, w, C.LINEAR, f"{a:g} DEG")
    # the one-word tables, in order: the first ones in the CTED words no row reads
    singles = [(lab, "DEC", C.dap_dec_operand(words[lab], C.LINEAR), f"ABS({lab[0]}) REACHABLE")
               for lab in ("XRCH", "YRCH", "ZRCH")]
    singles += [(lab, "DEC", C.dap_dec_operand(words[lab], C.ANGLE),
                 f"{C.word_to_degrees(words[lab]):.3f} DEG") for lab in ("SRLO", "SRHI")]
    singles += [("GCTO", "DEC", str(words["GCTO"]), "GRID STEPS"),
                ("GCTH", "DEC", str(words["GCTH"]), "GRID STEPS"),
                ("GNSP", "DEC", str(H.N_SP), "SP ANGLES"),
                ("GNEP", "DEC", str(H.N_EP), "EP ANGLES"),
                ("OBSM", "DEC", C.dap_dec_operand(C.inches_to_word(C.OBSTACLE_MARGIN),
                                                  C.LINEAR), "IN")]
    inner, ends = H.CONSTRAINT_COLUMNS
    for lab, column in (("CTAB", inner), ("CTED", ends)):
        for j, (ep, e) in enumerate(zip(H.GRID_EP, column)):
            name = lab if j == 0 else ""
            if e is None:
                single = singles.pop(0)
                assert not name, "CTED's first word is read"
                cards.append(_card(*single))
            else:
                cards.append(_card(name, "OCT", f"{C.to_pattern(words[lab][j]):o}",
                                   f"EP {ep:g} WP {e[0]}..{e[1]}"))
    cards += [_card(*single) for single in singles]
    return _deck(cards)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    outputs = ((TARGET, generate()), (GRID_TARGET, generate_grid()))
    if "--check" in argv:
        bad = [t for t, text in outputs if (t.read_text() if t.exists() else "") != text]
        for t in bad:
            print(f"{t} differs from the generator's output; run "
                  "python3 -m tools.gen_tables", file=sys.stderr)
        return 1 if bad else 0
    for t, text in outputs:
        t.parent.mkdir(parents=True, exist_ok=True)
        t.write_text(text)
        print(f"wrote {t}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
