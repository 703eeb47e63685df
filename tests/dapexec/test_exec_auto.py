"""The automatic mode end to end: P (PUNCH) on the high-speed punch, R (AUTO Exec)
and Q (REDRPT) on the high-speed reader, in the block format of docs/tape.md, which
tools/tasktape.py implements for the host.  Positions are read from the plant:
within 1.5 counts of the block's values (FBUF rounds to the nearest count, the servo
within the null detector's 0.6 count when a block ends)."""
import numpy as np
import pytest

from emulator.devices.tape import TapeImage
from execrun import ExecRun
from manipulator_model import constants as C
from manipulator_model import kinematics as K
from manipulator_model.transform import hand_direction
from tools import tasktape as tt

AXES = ("SP", "EP", "WP", "SR", "X", "Y", "Z")
COUNT = np.array([a.scal_units / 512 for a in C.AXIS_TABLE])


def units(st):
    return np.array([st["units"][a] for a in AXES])


def mount(exe, text):
    exe.m.ptr.mount(TapeImage(tt.tape_bytes(tt.parse_task(text)), "task"))


def punched(exe):
    return [tt.format_block(b) for b in tt.read_tape(bytes(exe.m.ptp.frames))]


def manip_units(line):
    """Manipulator variables of a task-file manip line, buffer order, degrees/in."""
    b = tt.parse_line(line)
    return np.array([tt.signed(w) * tt.UNITS[u] for w, (_, u) in zip(b.words, b.kind.fields)],
                    dtype=float)


def test_dap_tables_are_the_python_description(exe):
    mem, lab = exe.m.memory, exe.labels
    assert [mem[lab["FCNT"] + i] for i in range(9)] == [k.count for k in tt.KINDS]
    letters = "GHMLONRSIVWTX"
    assert [mem[lab["PLET"] + i] for i in range(13)] == [0o200 | ord(c) for c in letters]
    assert mem[lab["PLDR"]] == -tt.LEADER & 0o177777       # PUNCH's leader


@pytest.mark.slow
def test_every_P_subcommand_punches_its_block_in_the_tape_format(exe):
    exe.script(["P H 10 -3 -60 30 0", "P L 8 2 -3 10 30 15 -10", "P N 1 2 3",
                "P S 1 2 -3 30 -90", "P I T 4 0.5", "P I 1", "P V 7.5", "P W 2",
                "P T", "P X"])
    data = bytes(exe.m.ptp.frames)
    blocks = list(tt.read_tape(data))
    expect = ["hand X 10 Y -3 Z -60 W 30 R 0", "manip X 8 Y 2 Z -3 W 10 R 30 S 15 E -10",
              "origin X 1 Y 2 Z 3", "relhand X 1 Y 2 Z -3 W 30 R -90", "grip T 4 0.5",
              "grip 1", "vector 7.5", "wait 2", "tty", "ignore"]
    assert [tt.format_block(b) for b in blocks] == expect
    assert all(b.checksum_ok and not b.deleted for b in blocks)
    # byte for byte what the host tool makes, its leader first (no trailer: the
    # operator tears the tape off)
    assert data == bytes(tt.LEADER) + b"".join(tt.block_bytes(tt.parse_line(x))
                                               for x in expect)


@pytest.mark.slow
def test_P_present_variables_are_the_arm_read(exe):
    exe.script(["M A X 5 S 20 T", "P M", "P G", "P O", "P R"])
    st = exe.state()
    lines = punched(exe)
    assert [ln.split()[0] for ln in lines] == ["manip", "hand", "origin", "relhand"]
    assert np.abs(manip_units(lines[0]) - units(st)).max() <= COUNT.max()
    hv = [float(tt.signed(w) * tt.UNITS[u]) for w, (_, u) in
          zip(tt.parse_line(lines[1]).words, tt.HAND_FIELDS)]
    ref = K.forward(manip_units(lines[0]))          # CIHV of the same IMV words
    assert np.abs(np.array(hv[:3]) - ref[:3]).max() < 0.015
    assert lines[2] == "origin " + " ".join(lines[1].split()[1:7])
    assert lines[3] == "rel" + lines[1]


def test_P_wrong_letter_gets_a_slash(exe):
    out = exe.script(["P Q V 2"])
    assert "Q/" in out and punched(exe) == ["vector 2"]


@pytest.mark.slow
def test_recorded_task_is_replayed_by_R_on_a_fresh_boot():
    rec = ExecRun()
    rec.script(["M A X 5 S 20 T", "P M", "P L 8 2 -3 10 30 15 -10", "P I T 4 0.5",
                "P V 3", "P W 1", "P T"])
    typed = punched(rec)
    assert typed[1:] == ["manip X 8 Y 2 Z -3 W 10 R 30 S 15 E -10", "grip T 4 0.5",
                         "vector 3", "wait 1", "tty"]
    first = units(rec.state())
    tape = bytes(rec.m.ptp.frames)

    run = ExecRun()
    run.m.ptr.mount(TapeImage(tape, "recorded"))
    run.m.cpu.set_sense(3, True)            # one block at a time
    run.script(["R"])
    assert np.all(np.abs(units(run.state()) - first) <= 1.5 * COUNT)
    run.script(["R"])
    target = manip_units(typed[1])
    assert np.all(np.abs(units(run.state()) - target) <= 1.5 * COUNT)
    rot0, t0 = run.state()["rotation"], run.seconds
    run.script(["R"])                        # grip: rotate CW half a second
    assert run.state()["rotation"] != rot0 and run.seconds - t0 > 0.5
    before = run.state()
    run.script(["R"])                        # vector 3 along the hand
    st = run.state()
    d = hand_direction(before["units"]["WP"], before["units"]["SR"])
    moved = np.array([st["hand"][k] - before["hand"][k] for k in ("HX", "HY", "HZ")])
    assert np.linalg.norm(moved - 3 * d) < 0.1
    t0 = run.seconds
    out = run.script(["R", "R"])             # wait 1, then the TTY return block
    assert 1.0 <= run.seconds - t0
    assert "END OF TAPE" not in out
    assert run.script(["R"]).endswith("END OF TAPE\n> ")
    assert run.gpi.reports == []


TASK = """\
manip X 4 Y 0 Z 0 W 0 R 0 S 0 E 0
deleted manip X 20 Y 0 Z 0 W 0 R 0 S 0 E 0
ignore
manip X 4 Y 3 Z 0 W 0 R 0 S 0 E 0
tty
manip X 0 Y 3 Z 0 W 0 R 0 S 0 E 0
"""


def test_R_skips_deleted_and_ignore_blocks_and_stops_at_tty(exe):
    mount(exe, TASK)
    out = exe.script(["R"])
    assert out == "R\n> "
    u = units(exe.state())
    assert abs(u[4] - 4) <= 1.5 * COUNT[4] and abs(u[5] - 3) <= 1.5 * COUNT[5]
    assert exe.script(["R"]).endswith("END OF TAPE\n> ")      # after the last block
    assert abs(units(exe.state())[4]) <= 1.5 * COUNT[4]


def test_R_stops_at_a_bad_checksum_with_its_number_and_moves_nothing(exe):
    data = bytearray(tt.tape_bytes(tt.parse_task(TASK)))
    blocks = list(tt.read_tape(bytes(data)))
    data[blocks[3].offset + 3 + 8] ^= 0o20          # block 4's X word
    exe.m.ptr.mount(TapeImage(bytes(data), "bad"))
    out = exe.script(["R"])
    assert out.endswith("BAD BLOCK 4\n> ")
    u = units(exe.state())
    assert abs(u[4] - 4) <= 1.5 * COUNT[4] and abs(u[5]) <= 1.5 * COUNT[5]


def test_R_on_a_torn_or_foreign_tape(exe):
    data = tt.tape_bytes(tt.parse_task("wait 0\nvector 3\n"))
    exe.m.ptr.mount(TapeImage(data[:20 + 8 + 4], "torn"))
    assert exe.script(["R"]).endswith("BAD BLOCK 2\n> ")
    exe.m.ptr.mount(TapeImage(b"\0\0HELLO", "text"))
    assert exe.script(["R"]).endswith("BAD BLOCK 3\n> ")     # numbers count on
    assert np.abs(units(exe.state())).max() <= COUNT.max()


def test_a_key_while_a_block_is_punched_waits_for_the_prompt(exe):
    exe.keys("P V 3\r")
    while len(exe.m.ptp.frames) < tt.LEADER + 3:          # inside the block
        exe.run_for(0.002)
    exe.keys(" ")
    exe.run(3.0)
    assert "INTERRUPTED" not in exe.printed
    # the ASR printed the blank where the carriage was, before the prompt
    assert exe.printed.endswith("DIST: 3\r\n > ")
    assert punched(exe) == ["vector 3"]                    # the block is whole
    assert exe.script(["T 5"]).startswith("T 5\n")        # the blank was read there


def test_the_end_of_a_tape_starts_the_block_count_again(exe):
    mount(exe, "wait 0\n")
    assert exe.script(["R"]).endswith("END OF TAPE\n> ")
    data = tt.tape_bytes(tt.parse_task("wait 0\nvector 3\n"))
    exe.m.ptr.mount(TapeImage(data[:20 + 8 + 4], "torn"))
    assert exe.script(["R"]).endswith("BAD BLOCK 2\n> ")   # not 3: a new tape


def read_into_block_1(exe, typed):
    """Type R and run until the reader is inside block 1 (behind its leader)."""
    mount(exe, "manip X 4 Y 0 Z 0 W 0 R 0 S 0 E 0\ntty\n")
    exe.keys("R\r")
    tape = exe.m.ptr.tape
    while tape.pos < tt.LEADER + 6:
        exe.run_for(0.002)
    typed()
    return tape


@pytest.mark.parametrize("how", ["key", "sense switch 4"])
def test_an_interrupt_while_a_block_is_read_waits_for_the_block_and_Q_runs_it(exe, how):
    def interrupt():
        if how == "key":
            exe.keys(" ")
        else:
            exe.m.cpu.set_sense(4, True)
    tape = read_into_block_1(exe, interrupt)
    exe.run(2.0)
    if how != "key":
        exe.m.cpu.set_sense(4, False)
        exe.run(2.0)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")
    assert tape.pos == tt.LEADER + 20         # the whole block was read, no more
    assert np.abs(units(exe.state())).max() <= COUNT.max()      # nothing moved
    assert exe.script(["Q"]) == "Q\n> "       # block 1, then the TTY return
    assert abs(units(exe.state())[4] - 4) <= 1.5 * COUNT[4]


def test_sense_switch_3_stops_after_the_current_block(exe):
    mount(exe, TASK)
    exe.m.cpu.set_sense(3, True)
    assert exe.script(["R"]) == "R\n> "
    assert abs(units(exe.state())[4] - 4) <= 1.5 * COUNT[4]
    exe.m.cpu.set_sense(3, False)
    exe.script(["R"])
    assert abs(units(exe.state())[5] - 3) <= 1.5 * COUNT[5]


@pytest.mark.slow
def test_a_key_interrupts_a_block_and_Q_finishes_it_then_reads_on(exe):
    mount(exe, "manip X 20 Y 0 Z 0 W 0 R 0 S 0 E 0\nwait 0\ntty\n")
    exe.keys("R\r")
    exe.run_for(6.0)                          # on its way (X at 1.6 in/s)
    exe.keys(" ")
    exe.run(5.0)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")
    x = units(exe.state())[4]
    assert 3 < x < 15
    out = exe.script(["Q"])
    assert out == "Q\n> "                     # block 1 again, then wait, tty
    assert abs(units(exe.state())[4] - 20) <= 1.5 * COUNT[4]
    assert exe.script(["R"]).endswith("END OF TAPE\n> ")


def test_Q_with_nothing_read_reads_the_tape(exe):
    mount(exe, "manip X 2 Y 0 Z 0 W 0 R 0 S 0 E 0\ntty\n")
    assert exe.script(["Q"]) == "Q\n> "
    assert abs(units(exe.state())[4] - 2) <= 1.5 * COUNT[4]


def test_an_origin_block_returns_to_the_operator(exe):
    mount(exe, "origin X 1 Y 2 Z -3\nmanip X 2 Y 0 Z 0 W 0 R 0 S 0 E 0\ntty\n")
    assert exe.script(["R"]) == "R\nORIGIN\n> "
    o = exe.labels["ORGN"]
    assert [tt.signed(exe.m.memory[o + i]) for i in range(3)] == [128, 256, -384]
    assert abs(units(exe.state())[4]) <= COUNT[4]
    exe.script(["R"])
    assert abs(units(exe.state())[4] - 2) <= 1.5 * COUNT[4]


def hand_of(st):
    return np.array([st["hand"][k] for k in ("HX", "HY", "HZ", "W", "R")])


def hand_words(line):
    return np.array([float(tt.signed(w) * tt.UNITS[u]) for w, (_, u) in
                     zip(tt.parse_line(line).words, tt.HAND_FIELDS)])


def angle_diff(a, b):
    return abs((a - b + 180) % 360 - 180)


@pytest.mark.slow
def test_recorded_hand_blocks_are_replayed_through_HOPOUT():
    rec = ExecRun()
    rec.script(["M A S 30 E 60 W 90 X 20 T", "P G", "P H 45 10 -40 60 20", "P T"])
    lines = punched(rec)
    assert lines[1:] == ["hand X 45 Y 10 Z -40 W 60 R 20", "tty"]
    present = hand_words(lines[0])
    assert np.abs(present[:3] - hand_of(rec.state())[:3]).max() < 0.25

    run = ExecRun()
    run.m.ptr.mount(TapeImage(bytes(rec.m.ptp.frames), "recorded"))
    run.m.cpu.set_sense(3, True)
    for line in lines[:2]:
        assert run.script(["R"], max_s=200) == "R\n> "
        got, want = hand_of(run.state()), hand_words(line)
        assert np.linalg.norm(got[:3] - want[:3]) < 0.25, (line, got)
        assert angle_diff(got[3], want[3]) < 1.0 and angle_diff(got[4], want[4]) < 1.0
    assert run.gpi.reports == []


@pytest.mark.slow
def test_section_3_4_3_relative_blocks_follow_the_moved_object():
    """Record relative hand variables against an object (origin and points typed),
    turn the object 30 degrees about Z and shift it, give the new points with N,
    run the tape: every hand position within 0.2 in and 1 degree of equations 10-14."""
    from manipulator_model import transform as TR
    rel = [(4, 2, 6, 90, 0), (-3, 5, 3, 60, 45), (2, -4, 0, 75, -30)]
    rec = ExecRun()
    rec.script(["P N 0 0 0"] + [f"P S {x} {y} {z} {w} {r}" for x, y, z, w, r in rel]
               + ["P T"])
    assert punched(rec) == (["origin X 0 Y 0 Z 0"]
                            + [f"relhand X {x} Y {y} Z {z} W {w} R {r}" for x, y, z, w, r in rel]
                            + ["tty"])
    obj = np.array([[40, 0, -50], [48, 0, -50], [40, 8, -50], [40, 0, -42]], dtype=float)
    moved = np.round(TR.placed(obj, 30.0, (-4.0, -12.0, 2.0)), 2)
    a, t = TR.transformation(*moved)

    run = ExecRun()
    run.m.ptr.mount(TapeImage(bytes(rec.m.ptp.frames), "relative"))
    assert run.script(["R"]) == "R\nORIGIN\n> "
    run.script([f"N R {x:.2f} {y:.2f} {z:.2f} {i}" for i, (x, y, z) in enumerate(moved)]
               + ["N T"])
    run.m.cpu.set_sense(3, True)
    for block in rel:
        assert run.script(["R"], max_s=200) == "R\n> "
        want = TR.relative_to_hand(block, (0, 0, 0), a, t)
        got = hand_of(run.state())
        assert np.linalg.norm(got[:3] - want[:3]) < 0.2, (block, got, want)
        assert angle_diff(got[3], want[3]) < 1.0 and angle_diff(got[4], want[4]) < 1.0
    assert run.gpi.reports == []
