"""Card images: how DAP-16 Mod 2 sees a source line.

DAP reads fixed 80-column cards.  The backslash is its tab character (stops at
columns 6, 12 and 30, then past 72); everything else, including an ASCII TAB, is
an ordinary character.  Fields are cut by column, not by blanks, so this module is the one
place that knows the columns.  It also keeps a map from card column back to the
column the person typed, so diagnostics point at their text, not at ours.
"""
from __future__ import annotations

from dataclasses import dataclass, field

CARD_WIDTH = 80
TEXT_END = 72          # BCI text must end here; the listing on an ASR-33 shows 72 columns
# The original scans the variable field to column 80 (an OCT list running into
# columns 73-80 is assembled), so a sequence number there must follow a blank.
# 1-based columns a backslash advances to.  The original sends a backslash past
# column 30 beyond column 72 (seen with BCI): modelled as a stop at column 73.
TAB_STOPS = (6, 12, 30, 73)


def expand_backslashes(line: str) -> tuple[str, list[int]]:
    """Expand DAP's backslash tabs; return (card text, card-col -> source-col map).

    The map has one 1-based source column per card character.  A backslash
    past the last stop becomes one blank (not observable: it is past column 72).
    """
    if "\\" not in line:
        return line, list(range(1, len(line) + 1))
    out: list[str] = []
    cols: list[int] = []
    n = 0                                # card characters so far
    i = 0                                # source characters so far
    for k, piece in enumerate(line.split("\\")):
        if k:                            # the backslash before this piece
            here = n + 1                 # column the next character would occupy
            stop = next((s for s in TAB_STOPS if s > here), here + 1)
            out.append(" " * (stop - here))
            cols.extend([i + 1] * (stop - here))
            n = stop - 1
            i += 1
        out.append(piece)
        cols.extend(range(i + 1, i + 1 + len(piece)))
        n += len(piece)
        i += len(piece)
    return "".join(out), cols


@dataclass
class Card:
    """One source statement cut into DAP's fields (all upper case)."""

    file: str
    line: int                    # 1-based line number in its file
    text: str                    # the card image, upper case, padded to 80
    # card column -> typed column (expand_backslashes); empty: the same columns
    colmap: list[int] = field(repr=False, default_factory=list)
    source: str = ""             # the line as typed
    kind: str = "statement"      # statement | comment | blank | deleted
    label: str = ""              # columns 1-4 (up to the first blank)
    op: str = ""                 # mnemonic, without a trailing '*'
    indirect: bool = False       # '*' right after the mnemonic
    opfield_ok: bool = True      # False: blank-led, too long or junk -> flag O
    variable: str = ""           # columns 12-80 exactly as punched
    #: the variable field as DAP takes it: from column 12 to the first blank
    operand: str = field(default="", init=False)
    notes: list[tuple[int, str]] = field(default_factory=list)  # (col, warning)

    def source_col(self, card_col: int) -> int:
        """Column in the typed line that produced card column `card_col`."""
        if 1 <= card_col <= len(self.colmap):
            return self.colmap[card_col - 1]
        return card_col if not self.colmap else self.colmap[-1] + (card_col - len(self.colmap))


def read_card(file: str, line: int, source: str) -> Card:
    """Turn one source line into a Card, recording the column traps as notes."""
    raw = source.rstrip("\r\n")
    # a line without a backslash keeps its columns: no map (source_col gives them back)
    text, colmap = raw.upper(), []
    if "\\" in text:
        text, colmap = expand_backslashes(text)
    notes: list[tuple[int, str]] = []
    if "\t" in text:
        notes.append((text.index("\t") + 1,
                      "ASCII TAB is an ordinary character to DAP-16, not a separator; "
                      "use spaces or backslash"))
    if len(text.rstrip()) > CARD_WIDTH:
        notes.append((CARD_WIDTH + 1, "text beyond column 80 is lost"))
    text = text[:CARD_WIDTH].ljust(CARD_WIDTH)
    card = Card(file=file, line=line, text=text, colmap=colmap, source=raw, notes=notes)
    if "_" in text:
        # '_' is the ASR-33 backarrow: the original's reader throws the whole line
        # away (it is neither assembled, listed nor numbered) -- observed.  Losing a
        # comment changes nothing, so only a statement gets a warning.
        card.kind = "deleted"
        card.notes = [] if text[0] == "*" else [
            (text.index("_") + 1, "DAP-16 deletes a line containing '_' (the ASR-33 "
             "backarrow): this statement is not assembled")]
        return card
    if not text.strip():
        card.kind = "blank"
        return card
    if text[0] == "*":
        card.kind = "comment"
        return card

    label_field = text[0:4]
    if label_field[0] != " ":
        card.label = label_field.split(" ", 1)[0]
    elif label_field.strip():
        notes.append((label_field.index(label_field.strip()[0]) + 1,
                      "label does not start in column 1; DAP-16 ignores it"))
    if text[4] != " ":
        notes.append((5, "column 5 is ignored by DAP-16"))

    opf = text[5:10]
    if opf[0] == " ":
        card.opfield_ok = not opf.strip()
        card.op = opf.strip().split(" ", 1)[0] if opf.strip() else ""
    else:
        word, _, rest = text[5:11].partition(" ")
        if rest.strip():
            col = 6 + len(word) + 1 + (len(rest) - len(rest.lstrip()))
            notes.append((col, f"column {col} is ignored by DAP-16: the operation ends at the "
                          "first blank and '*' must follow the mnemonic directly"))
        if word.startswith("***"):
            card.op, card.indirect = "***", word[3:] == "*"
            if len(word) > 4:
                card.opfield_ok = False
        elif len(word) > 1 and word.endswith("*"):
            card.op, card.indirect = word[:-1], True
        else:
            card.op = word
        if len(card.op) > 4:
            card.opfield_ok = False
    if text[10] != " " and len(text[5:11].split(" ", 1)[0]) < 6:
        notes.append((11, "column 11 is ignored by DAP-16"))
    card.variable = text[11:CARD_WIDTH]
    card.operand = card.variable.split(" ", 1)[0]
    op_end = 12 + len(card.operand)
    if card.variable[:1] != " " and op_end > TEXT_END + 1:
        notes.append((TEXT_END + 1, "the variable field runs into columns 73-80; DAP-16 reads "
                      "it (so a sequence number there must be separated by a blank)"))
    return card


def read_cards(file: str, text: str) -> list[Card]:
    """All lines of one source file as cards."""
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()          # the newline ending the last line is not a blank line
    return [read_card(file, i + 1, s) for i, s in enumerate(lines)]
