"""The F (obstacle table) and G (hand position control) commands end to end through
the teletype; the README's worked example covers the ordinary dialogue, these the
messages.  The table itself is read back from memory and compared with what was
typed plus the margin."""
from manipulator_model import constants as C
from manipulator_model import kinematics as K


def obstacle_words(exe):
    return [w - 0x10000 if w & 0x8000 else w
            for w in exe.m.examine(exe.labels["OBST"], 24)]


def test_f_table_full_reversed_bounds_and_replacing(exe):
    for k, name in enumerate(("A1", "B", "C3", "D4")):
        exe.script([f"F A {name}", "0", str(k + 1), "0", "1", "-80"])
    words = obstacle_words(exe)
    m = C.OBSTACLE_MARGIN
    assert words[6:12] == [0o141240 - 0x10000] + [C.inches_to_word(v) for v in
                                         (-m, 2 + m, -m, 1 + m, -80 + m)]
    out = exe.script(["F A E5 1 2 3 4 5"])
    assert out == "F A E5 1 2 3 4 5\nTABLE FULL\n> "
    out = exe.script(["F A B", "5", "1", "0", "1", "-80"])      # LX > HX
    assert out.endswith("LOW ABOVE HIGH\n> ")
    assert obstacle_words(exe) == words                          # nothing changed
    exe.script(["F A B", "-1", "1", "-2", "2", "-70"])           # replaces B
    assert obstacle_words(exe)[6:12] == [0o141240 - 0x10000] + [
        C.inches_to_word(v) for v in (-1 - m, 1 + m, -2 - m, 2 + m, -70 + m)]
    out = exe.script(["F R C3", "F R C3"])
    assert out.endswith("F R C3\n> F R C3\nNO SUCH OBSTACLE\n> ")
    out = exe.script(["F X T"])
    assert out.startswith("F X/")


def test_g_moves_the_hand_and_t_4_shows_fhv(exe):
    out = exe.script(["G", "10", "-20", "-50", "45", "-45", "T 4"])
    assert out.endswith("> T 4\nHX 10.00  HY -20.00  HZ -50.00  W 45.00  R -45.00\n> ")
    hand = K.forward_counts(exe.plant.pot_counts())
    assert abs(hand[0] - 10) < 0.3 and abs(hand[1] + 20) < 0.3 and abs(hand[2] + 50) < 0.3
    assert exe.gpi.reports == []


def words(exe, label, n):
    return [w - 0x10000 if w & 0x8000 else w for w in exe.m.examine(exe.labels[label], n)]


def test_h_increments_and_absolute_values_keep_the_other_hand_variables(exe):
    out = exe.script(["H I X 10 Z 5 T"])
    assert out == "H I X 10 Z 5 T\n> "
    ihv, fhv = words(exe, "IHV", 5), words(exe, "FHV", 5)
    assert [f - i for f, i in zip(fhv, ihv)] == [10 * 128, 0, 5 * 128, 0, 0]
    hand = K.forward_counts(exe.plant.pot_counts())
    assert max(abs(hand[k] - fhv[k] / 128) for k in range(3)) < 0.3
    exe.script(["H A W 30 Y -4 Y 6 T"])                   # the last value counts
    ihv, fhv = words(exe, "IHV", 5), words(exe, "FHV", 5)
    assert fhv == [ihv[0], 6 * 128, ihv[2], C.degrees_to_word(30, "round"), ihv[4]]
    hand = K.forward_counts(exe.plant.pot_counts())
    assert abs(hand[1] - 6) < 0.3 and abs(hand[3] - 30) < 1


def test_h_wrong_letters_get_a_slash_and_out_of_reach_a_message(exe):
    out = exe.script(["H Q A S X 1 T"])                   # Q: no mode; S: not a hand variable
    assert out.startswith("H Q/ A S/ X 1 T\n")
    out = exe.script(["H I X 200 T"])
    assert out == "H I X 200 T\nOUT OF REACH\n> "
