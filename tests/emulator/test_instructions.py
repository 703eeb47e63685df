"""Every instruction class, its result and its exact cost in half-cycles."""
import pytest

from emulator import isa

LDA, STA, ADD, SUB, ANA, ERA = 0o004000, 0o010000, 0o014000, 0o016000, 0o006000, 0o012000
JMP, JST, CAS, IRS, IMA, MPY, DIV = 0o002000, 0o020000, 0o022000, 0o024000, 0o026000, 0o034000, 0o036000
IND, IDX, CUR = 0o100000, 0o040000, 0o001000
HLT = 0


@pytest.mark.parametrize("a, m, result, carry", [
    (1, 2, 3, 0),
    (0o077777, 1, 0o100000, 1),            # positive overflow sets C
    (0o100000, 0o177777, 0o077777, 1),     # negative overflow
    (0o177777, 1, 0, 0),                   # carry out is not overflow: C = 0
    (0o100000, 0o100000, 0, 1),
])
def test_add_sets_c_on_signed_overflow(run, a, m, result, carry):
    r = run([ADD | 0o200], a=a, c=1 - carry, data={0o200: m})
    assert (r.a, r.c, r.cycles) == (result, carry, 4)


@pytest.mark.parametrize("a, m, result, carry", [
    (5, 3, 2, 0),
    (0, 0o100000, 0o100000, 1),            # 0 - (-32768) overflows
    (0o100000, 0o100000, 0, 0),            # -32768 - -32768 = 0, no overflow
    (0o077777, 0o177777, 0o100000, 1),     # 32767 - (-1)
    (0o100000, 1, 0o077777, 1),
    (3, 5, 0o177776, 0),
])
def test_sub_overflow_including_100000_operand(run, a, m, result, carry):
    r = run([SUB | 0o200], a=a, c=1 - carry, data={0o200: m})
    assert (r.a, r.c, r.cycles) == (result, carry, 4)


@pytest.mark.parametrize("op, a, m, result", [
    (LDA, 0o1234, 0o7777, 0o7777),
    (ANA, 0o1234, 0o0770, 0o0230),
    (ERA, 0o1234, 0o7777, 0o6543),
])
def test_load_and_logic(run, op, a, m, result):
    r = run([op | 0o200], a=a, data={0o200: m})
    assert (r.a, r.cycles) == (result, 4)


def test_sta_stores_and_costs_two_cycles(run):
    r = run([STA | 0o200], a=0o4321)
    assert (r.mem(0o200), r.cycles) == (0o4321, 4)


@pytest.mark.parametrize("a, m, skipped", [(5, 3, 0), (3, 3, 1), (2, 3, 2),
                                           (0o177777, 1, 2),     # signed: -1 < 1
                                           (1, 0o177777, 0), (0o100000, 0o077777, 2)])
def test_cas_is_signed_three_way(run, a, m, skipped):
    # CAS; then three IRS counters tell which word was executed first
    words = [CAS | 0o200, IRS | 0o201, IRS | 0o202, IRS | 0o203]
    r = run(words, a=a, data={0o200: m})
    hits = [r.mem(0o201), r.mem(0o202), r.mem(0o203)]
    assert hits == [1 if i >= skipped else 0 for i in range(3)]
    assert r.c == 0


def test_irs_skips_when_result_is_zero_and_leaves_a_and_c(run):
    r = run([IRS | 0o200, IRS | 0o201, IRS | 0o202], a=0o55, c=1,
            data={0o200: 0o177777, 0o201: 7})
    assert (r.mem(0o200), r.mem(0o201), r.mem(0o202)) == (0, 7, 1)
    assert (r.a, r.c) == (0o55, 1)
    assert r.cycles == 6 + 6


def test_ima_exchanges(run):
    r = run([IMA | 0o200], a=1, data={0o200: 2})
    assert (r.a, r.mem(0o200), r.cycles) == (2, 1, 6)


def test_jst_keeps_the_top_two_bits_of_the_entry_word(run):
    # JST '1010 (current sector); subroutine at '1011 is a HLT
    r = run([JST | CUR | 0o010], data={0o1010: 0o140000, 0o1011: HLT})
    assert r.mem(0o1010) == 0o140000 | 0o1001
    assert r.p == 0o1012
    assert r.cycles == 6


def test_jmp_costs_one_cycle(run):
    r = run([JMP | CUR | 0o002, HLT, HLT])
    assert (r.p, r.cycles) == (0o1003, 2)


@pytest.mark.parametrize("a, m, hi, lo", [
    (3, 5, 0, 15),
    (0o177777, 2, 0o177777, 0o077776),      # -1 * 2 = -2
    (0o040000, 0o040000, 0o020000, 0),      # 2^14 * 2^14 = 2^28
    (0o100000, 0o100000, 0o100000, 0),      # the one wrong-sign case
])
def test_mpy(run, a, m, hi, lo):
    r = run([MPY | 0o200], a=a, b=0o100000, c=1, data={0o200: m})
    assert (r.a, r.b, r.c) == (hi, lo, 1)
    assert r.cycles == 11                    # 5.5 cycles


# --- addressing ---------------------------------------------------------------------
def test_current_sector_uses_the_instructions_own_sector(run):
    r = run([LDA | CUR | 0o100], data={0o1100: 0o777, 0o100: 1})
    assert r.a == 0o777


def test_indexing_adds_location_0(run):
    r = run([LDA | IDX | 0o200], x=3, data={0o203: 0o4444})
    assert (r.a, r.cycles) == (0o4444, 4)


def test_x_is_location_0(run):
    # STA 0 sets X; IRS 0 increments it; LDA '200,1 then sees it
    r = run([0o004300, STA | 0, IRS | 0, LDA | IDX | 0o200], data={0o300: 4, 0o205: 0o7070})
    assert r.a == 0o7070 and r.x == 5 and r.mem(0) == 5


@pytest.mark.parametrize("levels", [1, 2, 3, 5])
def test_each_indirect_level_costs_one_cycle(run, levels):
    chain = {0o200 + i: IND | (0o201 + i) for i in range(levels - 1)}
    chain[0o200 + levels - 1] = 0o300
    r = run([LDA | IND | 0o200], data={**chain, 0o300: 0o1357})
    assert r.a == 0o1357
    assert r.cycles == 4 + 2 * levels


def test_pre_indexing_then_index_bit_of_the_indirect_word(run):
    # LDA* '200,1 with X=1: pointer at '201 = '300 with its tag set -> '300 + X
    r = run([LDA | IND | IDX | 0o200], x=1, data={0o201: IDX | 0o300, 0o301: 0o2525})
    assert (r.a, r.cycles) == (0o2525, 6)


# --- generic and operate --------------------------------------------------------------
@pytest.mark.parametrize("word, a, c, a_after, c_after, cost", [
    (0o140040, 0o1234, 1, 0, 1, 2),            # CRA
    (0o140024, 0o1234, 0, 0o101234, 0, 2),     # CHS
    (0o140100, 0o177777, 0, 0o077777, 0, 2),   # SSP
    (0o140500, 0o1, 0, 0o100001, 0, 2),        # SSM
    (0o140200, 0o5, 1, 0o5, 0, 2),             # RCB
    (0o140600, 0o5, 0, 0o5, 1, 2),             # SCB
    (0o140320, 0o100007, 0, 0o7, 1, 2),        # CSA
    (0o140401, 0o000777, 0, 0o177000, 0, 2),   # CMA
    (0o140407, 0o000001, 1, 0o177777, 1, 3),   # TCA: 1.5 cycles, C unchanged
    (0o141407, 0o000001, 0, 0o177777, 0, 3),   # TCA with bit 7 set: the same
    (0o140407, 0o100000, 0, 0o100000, 0, 3),   # -(-32768)
    (0o141206, 0o077777, 0, 0o100000, 1, 2),   # AOA overflow
    (0o141206, 0o000005, 1, 0o000006, 0, 2),
    (0o141216, 0o077777, 1, 0o100000, 1, 2),   # ACA
    (0o141216, 0o000005, 0, 0o000005, 0, 2),
    (0o140240, 0o1234, 1, 0, 0, 2),            # CCA on the 116: clear C and A
    (0o000201, 0o1111, 0, 0o2222, 0, 2),       # IAB (B = '2222)
])
def test_generic(run, word, a, c, a_after, c_after, cost):
    r = run([word], a=a, b=0o2222, c=c)
    assert (r.a, r.c, r.cycles) == (a_after, c_after, cost)


def test_iab_swaps(run):
    r = run([0o000201], a=1, b=2)
    assert (r.a, r.b) == (2, 1)


def test_cca_on_the_316_is_icr(run):
    r = run([0o140240], model="h316", a=0o1234, c=1)
    assert (r.a, r.c) == (0o116000, 1)


# --- skips -----------------------------------------------------------------------------
SKIPS = {"SKP": 0o100000, "NOP": 0o101000, "SZE": 0o100040, "SNZ": 0o101040,
         "SPL": 0o100400, "SMI": 0o101400, "SLZ": 0o100100, "SLN": 0o101100,
         "SRC": 0o100001, "SSC": 0o101001, "SR1": 0o100020, "SS1": 0o101020,
         "SR4": 0o100002, "SS4": 0o101002, "SSR": 0o100036, "SSS": 0o101036}


@pytest.mark.parametrize("name, a, c, sense, skips", [
    ("SKP", 0, 0, (), True), ("NOP", 0, 0, (), False),
    ("SZE", 0, 0, (), True), ("SZE", 1, 0, (), False),
    ("SNZ", 1, 0, (), True), ("SNZ", 0, 0, (), False),
    ("SPL", 0o077777, 0, (), True), ("SPL", 0o100000, 0, (), False),
    ("SMI", 0o100000, 0, (), True), ("SMI", 0, 0, (), False),
    ("SLZ", 2, 0, (), True), ("SLN", 3, 0, (), True), ("SLN", 2, 0, (), False),
    ("SRC", 0, 0, (), True), ("SRC", 0, 1, (), False),
    ("SSC", 0, 1, (), True), ("SSC", 0, 0, (), False),
    ("SR1", 0, 0, (), True), ("SR1", 0, 0, (1,), False),
    ("SS1", 0, 0, (1,), True), ("SS4", 0, 0, (4,), True), ("SS4", 0, 0, (3,), False),
    ("SR4", 0, 0, (1,), True),
    ("SSR", 0, 0, (), True), ("SSR", 0, 0, (2,), False),
    ("SSS", 0, 0, (3,), True), ("SSS", 0, 0, (), False),
])
def test_skips(run, name, a, c, sense, skips):
    r = run([SKIPS[name], IRS | 0o200], a=a, c=c, sense=sense)
    assert r.mem(0o200) == (0 if skips else 1)
    assert r.a == a and r.c == c


def test_reset_form_is_and_set_form_is_or(run):
    # '100041 = skip if A = 0 AND C = 0; '101041 = skip if A != 0 OR C = 1
    assert run([0o100041, IRS | 0o200], a=0, c=1).mem(0o200) == 1
    assert run([0o100041, IRS | 0o200], a=0, c=0).mem(0o200) == 0
    assert run([0o101041, IRS | 0o200], a=0, c=1).mem(0o200) == 0
    assert run([0o101041, IRS | 0o200], a=0, c=0).mem(0o200) == 1


# --- shifts --------------------------------------------------------------------------
def shift(base, n):
    return base | ((64 - n) & 0o77)


@pytest.mark.parametrize("name, base, n, a, b, c, a_after, b_after, c_after", [
    ("LGL", 0o041400, 8, 0o000377, 0, 0, 0o177400, 0, 0),
    ("LGL", 0o041400, 1, 0o100001, 0, 0, 0o000002, 0, 1),
    ("LGR", 0o040400, 3, 0o000017, 0, 0, 0o000001, 0, 1),
    ("ARS", 0o040500, 2, 0o100000, 0, 0, 0o160000, 0, 0),
    ("ALS", 0o041500, 1, 0o040000, 0, 0, 0o100000, 0, 1),   # sign changed: C = overflow
    ("ALS", 0o041500, 1, 0o140000, 0, 1, 0o100000, 0, 0),
    ("ALR", 0o041600, 1, 0o100001, 0, 0, 0o000003, 0, 1),
    ("ARR", 0o040600, 1, 0o000001, 0, 0, 0o100000, 0, 1),
    ("LLL", 0o041000, 4, 0o000001, 0o170000, 0, 0o000037, 0, 0),
    ("LRL", 0o040000, 1, 0o000001, 0o000000, 0, 0, 0o100000, 0),
    ("LLR", 0o041200, 1, 0o100000, 0o000000, 0, 0, 1, 1),
    ("LRR", 0o040200, 1, 0o000000, 0o000001, 0, 0o100000, 0, 1),
    ("LRS", 0o040100, 1, 0o100001, 0o000002, 0, 0o140000, 0o040001, 0),   # B bit 1 skipped
    ("LLS", 0o041100, 1, 0o000000, 0o040000, 0, 0o000001, 0, 0),          # B bit 2 -> A bit 16
    ("LGL", 0o041400, 16, 0o177777, 0, 0, 0, 0, 1),
    ("ARS", 0o040500, 20, 0o100000, 0, 0, 0o177777, 0, 1),
])
def test_shifts(run, name, base, n, a, b, c, a_after, b_after, c_after):
    r = run([shift(base, n)], a=a, b=b, c=c)
    assert (r.a, r.b, r.c) == (a_after, b_after, c_after), name
    assert r.cycles == 2 + n                 # 1 + n/2 cycles


def test_shift_count_is_stored_as_64_minus_n():
    assert shift(0o041400, 8) == 0o041470     # LGL 8
    assert isa.shift_count(0o041470) == 8


# --- input/output ----------------------------------------------------------------------
def _attach_const(m, value, addr=0o33):
    from emulator.io import Device
    class Const(Device):
        name = "const"
        def ina(self, fn, dev):
            return value
        def sks(self, fn, dev):
            return fn == 0
    m.bus.attach(Const(), addr)


def test_ina_ors_into_a_and_ina_1000_clears_first(run):
    r = run([0o130033], a=0o700, setup=lambda m: _attach_const(m, 0o070))
    assert (r.a, r.cycles) == (0o770, 4)
    r = run([0o131033, HLT, IRS | 0o200], a=0o700, setup=lambda m: _attach_const(m, 0o070))
    assert r.a == 0o070


def test_io_to_a_missing_device_does_not_skip(run):
    r = run([0o070077, IRS | 0o200, 0o130077, IRS | 0o201])
    assert (r.mem(0o200), r.mem(0o201)) == (1, 1)


# --- DDP-116 subset ------------------------------------------------------------------
@pytest.mark.parametrize("word, name", [
    (0o072100, "LDX"), (0o032100, "STX"), (0o141044, "CAR"), (0o141050, "CAL"),
    (0o141140, "ICL"), (0o141240, "ICR"), (0o141340, "ICA"), (0o000007, "DBL"),
    (0o000005, "SGL"), (0o000043, "INK"), (0o171020, "OTK"), (0o140003, "OPR"),
])
def test_ddp116_stops_on_an_instruction_it_lacks(run, word, name):
    r = run([0o140040, word])
    assert r.reason.startswith(f"illegal instruction {word:06o}")
    assert "at 001001" in r.reason and "ddp116" in r.reason
    assert r.p == 0o1001                     # P points at the offending word


def test_illegal_policy_nop_executes_nothing(run):
    from emulator.machine import Machine
    m = Machine("ddp116", illegal="nop")
    m.deposit(0o1000, [0o072100, 0o141340, 0])
    m.cpu.p = 0o1000
    assert m.cpu.run() == "HLT"


@pytest.mark.parametrize("word, a, x_after, a_after", [
    (0o072200, 0, 0o1234, 0),                # LDX '200
    (0o141340, 0o1234, 0, 0o116002),         # ICA
    (0o141140, 0o1234, 0, 0o000002),         # ICL
])
def test_h316_executes_them(run, word, a, x_after, a_after):
    r = run([word], model="h316", a=a, data={0o200: 0o1234})
    assert r.reason == "HLT"
    assert (r.x, r.a) == (x_after, a_after)


# --- key-in loader protection --------------------------------------------------------
def test_keyin_area_write_protected_on_316_not_on_116(run):
    assert run([STA | 0o5], a=0o7777, model="h316").mem(5) != 0o7777
    assert run([STA | 0o5], a=0o7777, model="ddp116").mem(5) == 0o7777


# --- cost of every memory-reference instruction in every addressing mode -------------
BASE_COST = {"JMP": 2, "LDA": 4, "ANA": 4, "STA": 4, "ERA": 4, "ADD": 4, "SUB": 4,
             "JST": 6, "CAS": 6, "IRS": 6, "IMA": 6, "MPY": 11, "DIV": 20}
OPCODES = {"JMP": JMP, "LDA": LDA, "ANA": ANA, "STA": STA, "ERA": ERA, "ADD": ADD,
           "SUB": SUB, "JST": JST, "CAS": CAS, "IRS": IRS, "IMA": IMA, "MPY": MPY, "DIV": DIV}
MODES = {  # word bits, extra half-cycles, where the operand ends up
    "sector 0": (0o300, 0, 0o300),
    "current sector": (CUR | 0o300, 0, 0o1300),
    "indexed": (IDX | 0o276, 0, 0o300),            # X = 2
    "indirect": (IND | 0o200, 2, 0o300),           # '200 -> '300
    "indexed indirect": (IND | IDX | 0o176, 2, 0o300),   # '176 + 2 -> '200 -> '300
    "two levels": (IND | 0o201, 4, 0o300),         # '201 -> '200 -> '300
}


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("op", OPCODES)
def test_cost_per_instruction_and_addressing_mode(run, op, mode):
    bits, extra, target = MODES[mode]
    # the operand/target word is a HLT so that JMP and JST stop right there
    data = {0o200: 0o300, 0o201: IND | 0o200, 0o300: 0, 0o1300: 0, 0o301: 0, 0o1301: 0}
    r = run([OPCODES[op] | bits], x=2, a=1, data=data)
    assert r.reason == "HLT"
    assert r.cycles == BASE_COST[op] + extra
    if op == "JMP":
        assert r.p == target + 1
    elif op == "JST":
        assert r.p == target + 2 and r.mem(target) & 0o37777 == 0o1001


# --- memory sizes and master clear -----------------------------------------------------
@pytest.mark.parametrize("words", [4096, 8192])
def test_addresses_wrap_at_the_installed_memory(run, words):
    # LDA* '200 through a pointer past the top of a small memory reads '300
    r = run([LDA | IND | 0o200], memory=words, data={0o200: words + 0o300, 0o300: 0o1234})
    assert r.a == 0o1234


def test_memory_size_must_be_a_power_of_two_from_4k_to_32k():
    from emulator.machine import Machine
    with pytest.raises(ValueError, match="memory must be one of"):
        Machine("ddp116", memory_words=12288)


def test_master_clear_resets_registers_and_devices_not_memory():
    from emulator.machine import Machine
    m = Machine("ddp116")
    m.deposit(0o1000, [0o030104, 0o000401, 0o003002])      # output mode, ENB, JMP *
    m.cpu.a, m.cpu.b, m.cpu.c = 1, 2, 1
    m.cpu.p = 0o1000
    m.cpu.run(100)
    assert m.asr.output_mode and m.cpu.pi
    m.master_clear()
    assert (m.cpu.a, m.cpu.b, m.cpu.c, m.cpu.p, m.cpu.pi, m.cpu.sc) == (0, 0, 0, 0, False, 0o77)
    assert not m.asr.output_mode and not m.asr.ready
    assert m.memory[0o1000] == 0o030104
