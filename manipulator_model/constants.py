"""Installation constants of the Case manipulator: THE single source of truth.

Everything the plant, the kinematics, the GPI device model and the DAP-16 control
program must agree on lives here, as data: one row per axis (``AXIS_TABLE``, buffer
order SP EP WP SR X Y Z), the geometry, the hand, the breaker model, the word layouts
of the GPI (``ERROR_BITS``, ``HAND_BITS``) and the fixed-point formats of Appendix I.
``dap_table_source()`` emits the DAP-16 tables (SCAL, BIAS, rates, limits, error-bit
masks) from the same rows, so a generator never re-types a number.

Sources: report (Beckett 1967) Table 2-1, sections 2.3-2.8, Appendix I; the project's
system specification for the figures that are lost.  Every reconstructed choice and
its reason is written down in docs/hardware.md.

Conventions
-----------
* counts: the 10-bit manipulator position buffer value MPB, 0..'1777.
* engineering units: inches for X, Y, Z; degrees for SP, EP, WP, SR (what the operator
  types).  The program's internal angle unit is the revolution (Appendix I).
* SCAL(axis): value of a change of '1000 counts, in inches or revolutions;
  MPB = FMV * '1000 / SCAL + BIAS;  IMV = (MPB - BIAS) * SCAL / '1000.
* Honeywell bit numbering: bit 1 is the most significant (sign) bit, bit 16 the least;
  mask(bit n) = 1 << (16 - n).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import NamedTuple, Sequence

# ---------------------------------------------------------------------------------
# Fixed-point formats (Appendix I)
# ---------------------------------------------------------------------------------


class FixedFormat(NamedTuple):
    """A signed 16-bit fixed-point format: sign, ``int_bits`` integer bits and
    ``frac_bits`` fraction bits (int_bits + frac_bits = 15).  In DAP notation the
    binary scale is ``B<int_bits>``: word = trunc(x * 2**frac_bits)."""

    name: str
    int_bits: int
    frac_bits: int
    unit: str

    @property
    def scale(self) -> int:
        return 1 << self.frac_bits

    @property
    def lsb(self) -> float:
        return 1.0 / self.scale

    @property
    def max_value(self) -> float:
        return 32767 / self.scale

    @property
    def min_value(self) -> float:
        return -32768 / self.scale


#: Linear distances and times: 8 integer + 7 fraction bits (inches, seconds) = B8.
LINEAR = FixedFormat("linear", 8, 7, "in")
#: Times use the same format as linear distances (seconds).
TIME = FixedFormat("time", 8, 7, "s")
#: Angles: revolutions with 2 integer + 13 fraction bits = B2.
ANGLE = FixedFormat("angle", 2, 13, "rev")

WORD_MASK = 0o177777


def to_word(value: float, fmt: FixedFormat, rounding: str = "trunc") -> int:
    """Signed fixed-point word (-32768..32767) for ``value`` in ``fmt.unit``.

    ``rounding='trunc'`` truncates towards zero exactly as DAP-16 converts ``DEC xBn``
    constants and as the DDP-116 divide truncates; ``'round'`` rounds to nearest.
    Raises OverflowError if the value does not fit."""
    scaled = Fraction(value) * fmt.scale
    if rounding == "trunc":
        w = math.trunc(scaled)
    elif rounding == "round":
        w = math.floor(scaled + Fraction(1, 2))
    else:
        raise ValueError(f"rounding must be 'trunc' or 'round', not {rounding!r}")
    if not -32768 <= w <= 32767:
        raise OverflowError(f"{value} does not fit format {fmt.name} (B{fmt.int_bits})")
    return int(w)


def from_word(word: int, fmt: FixedFormat) -> float:
    """Value of a fixed-point word; accepts a signed int or a 16-bit pattern."""
    w = int(word) & WORD_MASK
    if w & 0o100000:
        w -= 1 << 16
    return w / fmt.scale


def to_pattern(word: int) -> int:
    """16-bit two's complement pattern (0..'177777) of a signed word."""
    return int(word) & WORD_MASK


def inches_to_word(inches: float, rounding: str = "trunc") -> int:
    return to_word(inches, LINEAR, rounding)


def word_to_inches(word: int) -> float:
    return from_word(word, LINEAR)


def seconds_to_word(seconds: float, rounding: str = "trunc") -> int:
    return to_word(seconds, TIME, rounding)


def word_to_seconds(word: int) -> float:
    return from_word(word, TIME)


def degrees_to_word(degrees: float, rounding: str = "trunc") -> int:
    """Angle word (revolutions, B2) for an angle typed in degrees."""
    return to_word(Fraction(degrees) / 360, ANGLE, rounding)


def word_to_degrees(word: int) -> float:
    return from_word(word, ANGLE) * 360.0


def revolutions_to_word(rev: float, rounding: str = "trunc") -> int:
    return to_word(rev, ANGLE, rounding)


def word_to_revolutions(word: int) -> float:
    return from_word(word, ANGLE)


def dap_dec_operand(word: int, fmt: FixedFormat) -> str:
    """A DAP-16 ``DEC`` operand ``xBn`` that assembles to exactly ``word``.

    x is the exact decimal value of the word (a multiple of 2**-frac_bits always has a
    finite decimal expansion), so DAP's truncating conversion reproduces it."""
    w = int(word)
    frac = Fraction(w, fmt.scale)
    sign = "-" if frac < 0 else ""
    frac = abs(frac)
    ip = frac.numerator // frac.denominator
    rem = frac - ip
    digits = ""
    while rem:
        rem *= 10
        d = rem.numerator // rem.denominator
        digits += str(d)
        rem -= d
    text = f"{sign}{ip}" + (f".{digits}" if digits else ".0")
    return f"{text}B{fmt.int_bits}"


# ---------------------------------------------------------------------------------
# Buffers and counts
# ---------------------------------------------------------------------------------

BUFFER_BITS = 10
MAX_COUNT = (1 << BUFFER_BITS) - 1  # '1777
HALF_SCALE = 1 << (BUFFER_BITS - 1)  # '1000: the count change that SCAL measures

# ---------------------------------------------------------------------------------
# The axis table
# ---------------------------------------------------------------------------------

RPM = 360.0 / 60.0  # degrees per second per rpm
FPM = 12.0 / 60.0  # inches per second per ft/min


@dataclass(frozen=True)
class Axis:
    """One closed-loop axis, in buffer order.  Numbers in engineering units
    (inches, degrees, seconds) unless the field name says otherwise."""

    index: int  # 0..6, buffer order (the GPI AXIS counter value is index + 1)
    name: str  # SP EP WP SR X Y Z
    title: str  # Table 2-1 element
    kind: str  # "angle" or "linear"
    unit: str  # "deg" or "in" (operator's unit)
    travel_lo: float  # engineering units, lower end of travel (limit switch)
    travel_hi: float  # engineering units, upper end of travel (limit switch)
    rate_typed: float  # Table 2-1 rate as the operator types it
    rate_typed_unit: str  # "rpm" or "ft/min"
    scal_word: int  # SCAL as a fixed-point word in the axis's format (B8 in, B2 rev)
    bias: int  # BIAS: buffer count at the axis's zero
    dead_zone: float  # null detector dead zone, counts (half width)
    amp_dead_band: float  # SCR amplifier dead band, counts of filtered error
    prop_band: float  # filtered error (counts) at which the amplifier saturates
    limit_switches: bool = True

    # -- formats -----------------------------------------------------------------
    @property
    def fmt(self) -> FixedFormat:
        return ANGLE if self.kind == "angle" else LINEAR

    @property
    def buffer_number(self) -> int:
        """AXIS counter value that addresses this buffer (Figure 2-8)."""
        return self.index + 1

    # -- scaling -----------------------------------------------------------------
    @property
    def scal(self) -> float:
        """SCAL in the program's unit (inches or revolutions) per '1000 counts."""
        return from_word(self.scal_word, self.fmt)

    @property
    def scal_units(self) -> float:
        """SCAL in engineering units (inches or degrees) per '1000 counts."""
        return self.scal * (360.0 if self.kind == "angle" else 1.0)

    @property
    def counts_per_unit(self) -> float:
        """Buffer counts per engineering unit (inch or degree)."""
        return HALF_SCALE / self.scal_units

    def to_counts(self, value: float) -> float:
        """Engineering units -> (fractional) counts; A.2 in real arithmetic."""
        return value * self.counts_per_unit + self.bias

    def to_units(self, counts: float) -> float:
        """Counts -> engineering units; A.1 in real arithmetic."""
        return (counts - self.bias) / self.counts_per_unit

    # -- travel ------------------------------------------------------------------
    @property
    def lo_counts(self) -> float:
        return self.to_counts(self.travel_lo)

    @property
    def hi_counts(self) -> float:
        return self.to_counts(self.travel_hi)

    @property
    def lo_limit(self) -> int:
        """Smallest whole buffer count inside the travel."""
        return math.ceil(self.lo_counts)

    @property
    def hi_limit(self) -> int:
        """Largest whole buffer count inside the travel."""
        return math.floor(self.hi_counts)

    @property
    def travel(self) -> float:
        return self.travel_hi - self.travel_lo

    # -- rates -------------------------------------------------------------------
    @property
    def rate(self) -> float:
        """Table 2-1 rate in engineering units per second (in/s or deg/s)."""
        return self.rate_typed * (RPM if self.rate_typed_unit == "rpm" else FPM)

    @property
    def rate_counts(self) -> float:
        """Table 2-1 rate in buffer counts per second."""
        return self.rate * self.counts_per_unit

    @property
    def rate_program(self) -> float:
        """Rate in the program's unit per second (in/s or rev/s)."""
        return self.rate / (360.0 if self.kind == "angle" else 1.0)

    @property
    def rate_word(self) -> int:
        """RATE table word: program unit per second in the axis's format (truncated)."""
        return to_word(self.rate_program, self.fmt)

    @property
    def rate_counts_word(self) -> int:
        """RCNT table word: counts per second, B7 (truncated)."""
        return to_word(self.rate_counts, RATE_COUNTS_FORMAT)

    @property
    def full_travel_time(self) -> float:
        return self.travel / self.rate


#: Counts-per-second rate table format (7 integer bits, 8 fraction bits).
RATE_COUNTS_FORMAT = FixedFormat("counts/s", 7, 8, "counts/s")

# Null detector dead zone and amplifier dead band, in counts of (filtered) error.
# The dead zone is wider than half a count, so for every potentiometer position at
# least one buffer value shows "no error" (the hardware A/D and SAD can terminate);
# the amplifier's is the report's "small dead-band" around a zero signal (2.4.1
# item 2: the stiction bias is deleted only there), a twelfth of it: the servo
# creeps on after its null lines clear and stops within a twentieth of a count.
# See docs/hardware.md.
NULL_DEAD_ZONE = 0.6
AMP_DEAD_BAND = 0.05
#: Proportional band of the servo, expressed as a time: the amplifier saturates when
#: the filtered error exceeds rate_counts * SERVO_PROP_TIME counts, so every axis has
#: the same loop gain 1/SERVO_PROP_TIME.
SERVO_PROP_TIME = 0.15


def _axis(index, name, title, kind, lo, hi, rate, rate_unit, scal_word, bias):
    a = Axis(index, name, title, kind, "deg" if kind == "angle" else "in", lo, hi,
             rate, rate_unit, scal_word, bias, NULL_DEAD_ZONE, AMP_DEAD_BAND, 0.0)
    # The proportional band follows from the rate; dataclass is frozen, rebuild.
    return Axis(**{**a.__dict__, "prop_band": a.rate_counts * SERVO_PROP_TIME})


#: The seven closed-loop axes in buffer order (report Figure 2-8).
#:   SCAL words: B2 revolutions for angles, B8 inches for X Y Z; each chosen as the
#:   smallest "round" value (exact in the word) making the travel span slightly more
#:   than 0 to slightly less than '1777 counts.
AXIS_TABLE: tuple[Axis, ...] = (
    #     idx name  title               kind    lo      hi     rate unit      SCAL  BIAS
    _axis(0, "SP", "shoulder pivot", "angle", -110.0, 110.0, 1.5, "rpm", 2560, 0o1000),
    _axis(1, "EP", "elbow pivot", "angle", -185.0, 185.0, 1.5, "rpm", 4288, 0o1000),
    _axis(2, "WP", "wrist pivot", "angle", -270.0, 270.0, 1.5, "rpm", 6272, 0o1000),
    _axis(3, "SR", "shoulder rotation", "angle", -180.0, 540.0, 5.0, "rpm", 8320, 0o404),
    _axis(4, "X", "bridge", "linear", -87.0, 87.0, 8.0, "ft/min", 11264, 0o1000),
    _axis(5, "Y", "carriage", "linear", -72.0, 72.0, 10.0, "ft/min", 9344, 0o1000),
    _axis(6, "Z", "hoist", "linear", -24.0, 24.0, 8.0, "ft/min", 3104, 0o1000),
)

AXES = tuple(a.name for a in AXIS_TABLE)
N_AXES = len(AXIS_TABLE)
AXIS_BY_NAME = {a.name: a for a in AXIS_TABLE}


def axis_index(axis: int | str) -> int:
    """Index (0..6) of an axis given by index or name."""
    if isinstance(axis, str):
        return AXIS_BY_NAME[axis.upper()].index
    i = int(axis)
    if not 0 <= i < N_AXES:
        raise IndexError(f"axis index {axis} out of range 0..{N_AXES - 1}")
    return i


# ---------------------------------------------------------------------------------
# Geometry (Appendix I, equations (1), (3), (7), (8); Figure 2-5 is lost)
# ---------------------------------------------------------------------------------


class Geometry(NamedTuple):
    L: float  # upper arm, inches
    M: float  # forearm, inches
    N: float  # wrist pivot to fingertip (plus held object, command L), inches
    MX0: float  # MX at mid travel (the origin), inches
    MY0: float
    MZ0: float
    floor_z: float  # HZ of the floor, inches


GEOMETRY = Geometry(L=24.0, M=24.0, N=9.0, MX0=0.0, MY0=0.0, MZ0=0.0, floor_z=-84.0)

# ---------------------------------------------------------------------------------
# Hand position control (report 3.3.4): the SP, EP grid, the arm's clearances from
# which the pivot-constraint table is derived, and the obstacle bounds.  The
# derivation is in docs/hardware.md ("Hand position control").
# ---------------------------------------------------------------------------------

#: SP and EP take every multiple of this many degrees inside their travel (3.3.4.2).
GRID_STEP_DEG = 15.0


class Clearance(NamedTuple):
    """What the limbs must keep clear of (Figure 3-15 is lost; **choice**).  In the
    arm's vertical plane, with the shoulder pivot at the origin: the motor platform
    is a cylinder of ``platform_radius`` from ``platform_below`` under the pivot to
    ``platform_above`` over it, the hoist tube a cylinder of ``tube_radius`` above
    the platform.  Neither the forearm nor the hand (wrist pivot to fingertip,
    N) may enter them.  The limbs' relative angles (the angle between two limbs)
    must be at least ``min_limb_angle`` degrees."""

    platform_radius: float
    platform_below: float
    platform_above: float
    tube_radius: float
    min_limb_angle: float
    sample_step: float  # inches between the points tested along a limb


CLEARANCE = Clearance(platform_radius=10.0, platform_below=4.0, platform_above=6.0,
                      tube_radius=4.0, min_limb_angle=45.0, sample_step=0.5)

#: Unit of the wrist-pivot limits in the constraint table: 1/128 revolution
#: (2.8125 degrees), so that a limit fits a signed byte and is 64 LSB of a B2 word.
WP_LIMIT_UNIT_REV = 1.0 / 128

#: Obstacles (3.3.4.3): the table holds four (assumption 3); the effective bounds
#: are the operator's enlarged by this margin on every side and on top (3.3.4.3.1
#: item 4, "five to ten inches"): the motor platform's radius, so that the
#: platform around the shoulder pivot clears an obstacle when the pivot does.
MAX_OBSTACLES = 4
OBSTACLE_MARGIN = CLEARANCE.platform_radius
#: Path simulation (3.3.4.3.2): points at most this many inches apart.
PATH_STEP = 1.0

# ---------------------------------------------------------------------------------
# Rest position (power-on and the reference position of tests): X Y Z at the origin
# (mid travel), the limbs hanging straight down, the arm towards +X.
# ---------------------------------------------------------------------------------

REST_UNITS = {"SP": 0.0, "EP": 0.0, "WP": 0.0, "SR": 0.0, "X": 0.0, "Y": 0.0, "Z": 0.0}
REST_COUNTS: tuple[int, ...] = tuple(
    int(round(a.to_counts(REST_UNITS[a.name]))) for a in AXIS_TABLE)

# ---------------------------------------------------------------------------------
# Hand (open-loop relay motors, Table 2-1)
# ---------------------------------------------------------------------------------


class Hand(NamedTuple):
    grip_max: float  # inches of opening
    grip_rate_ipm: float  # inches per minute
    rotation_rpm: float

    @property
    def grip_rate(self) -> float:
        """Inches per second."""
        return self.grip_rate_ipm / 60.0

    @property
    def rotation_rate(self) -> float:
        """Degrees per second (positive = CCW)."""
        return self.rotation_rpm * RPM


HAND = Hand(grip_max=4.0, grip_rate_ipm=120.0, rotation_rpm=50.0)
GRIP_REST = 0.0  # hand closed at power-on
ROTATION_REST = 0.0

# ---------------------------------------------------------------------------------
# Analog section
# ---------------------------------------------------------------------------------

#: Active filter: two identical cascaded first-order sections whose overall -3 dB
#: point is 20 cps; each pole at 20 / sqrt(sqrt(2) - 1) = 31.1 cps.  A full-scale
#: step settles to within 0.64 count after 50 ms.
FILTER_CORNER_HZ = 20.0
FILTER_TAU = math.sqrt(math.sqrt(2.0) - 1.0) / (2.0 * math.pi * FILTER_CORNER_HZ)
FILTER_SETTLE_TIME = 0.050  # the report's "approximately 50 msec"

#: Motor (series-wound universal) and load: first-order speed response.
MOTOR_TAU = 0.030
#: Stiction: an unpowered motor below this fraction of its full speed stops dead.
STICTION_SPEED = 0.02
#: EMF (rate) feedback of the SCR amplifier: fraction of full drive subtracted at
#: full speed (first-derivative compensation, reduces overshoot).
EMF_FEEDBACK = 0.3
#: Manual panel lever dead band (fraction of full lever throw).
LEVER_DEAD_BAND = 0.02

#: Hardware A/D (tracking): in Manual mode with SAD reset the buffers count one step
#: per tick of this clock towards the potentiometer: 1023 counts in 20.5 s.  Faster
#: than every axis (SR, the fastest, is 42 counts/s), so tracking keeps up.
TRACK_CLOCK_HZ = 50.0
#: The 20 cps clock that establishes Computer Control mode (Table 2-2, OCP 01).
MODE_CLOCK_HZ = 20.0

# ---------------------------------------------------------------------------------
# Breaker (15 A, section 2.4.1 note)
# ---------------------------------------------------------------------------------


class Breaker(NamedTuple):
    """Explicit current model.  Per motor (d the SCR drive, -1..1): the armature
    current a (a fraction of full) follows |d| with time constant ``current_tau``
    (the armature's inductance; a reversal of d starts it from zero); it draws
    ``run_amps * a`` running current, and every rise of a feeds a turn-on surge,
    ``surge_amps`` per unit of rise, that decays with time constant ``surge_tau``.
    The breaker trips when the sum over the seven motors exceeds ``trip_amps``.
    A drive applied for a short time raises a, and so the surge, only by the part
    of its way it had the time to go: 90 us of full drive is 9 % of a start.

    Seven motors started together at full drive: each peaks at about 0.7 of
    surge_amps plus its run current 2 ms later, about 31 A -> trips.  One motor
    every 17 ms: about 10 A -> holds (so does 5 ms spacing, about 12.5 A).  Four
    started together with the rest idle trip ("several"); three do not.  The drive
    of a starting servo rises over its first 1-2 ms (the filter), so the peaks
    observed in the plant are lower than these figures (docs/hardware.md)."""

    trip_amps: float
    run_amps: float
    surge_amps: float
    surge_tau: float
    current_tau: float
    spacing: float  # the report's rule: one motor on/off each 17 ms


BREAKER = Breaker(trip_amps=15.0, run_amps=1.0, surge_amps=5.0, surge_tau=0.005,
                  current_tau=0.001, spacing=0.017)

#: The longest interval the plant integrates as one step, seconds (the control
#: logic samples the null lines every 1 ms while the arm moves, so in a machine
#: every interval between two events is one step).
PLANT_MAX_STEP = 0.001

# ---------------------------------------------------------------------------------
# GPI word layouts (Figure 2-8 is lost; reconstruction)
# ---------------------------------------------------------------------------------


def hbit(n: int) -> int:
    """Mask of Honeywell bit n (1 = MSB/sign ... 16 = LSB)."""
    if not 1 <= n <= 16:
        raise ValueError(f"bit {n} not in 1..16")
    return 1 << (16 - n)


class ErrorBit(NamedTuple):
    axis: int  # index 0..6
    name: str  # axis name
    above_bit: int  # Honeywell bit number of "set point above position"
    below_bit: int  # Honeywell bit number of "set point below position"

    @property
    def above_mask(self) -> int:
        return hbit(self.above_bit)

    @property
    def below_mask(self) -> int:
        return hbit(self.below_bit)


#: Error status word (input, AXIS 0): bits 1-2 zero; axis k (buffer k+1) occupies bits
#: 3+2k ("set point above position") and 4+2k ("set point below position"): SP in bits
#: 3-4 ... Z in bits 15-16 (right-justified, buffer order).
ERROR_BITS: tuple[ErrorBit, ...] = tuple(
    ErrorBit(a.index, a.name, 3 + 2 * a.index, 4 + 2 * a.index) for a in AXIS_TABLE)
ERROR_WORD_MASK = 0o37777  # bits 3-16


def error_status_word(null_lines: Sequence[tuple[bool, bool]]) -> int:
    """Error status word from per-axis (above, below) null-detector lines."""
    w = 0
    for eb, (above, below) in zip(ERROR_BITS, null_lines):
        if above:
            w |= eb.above_mask
        if below:
            w |= eb.below_mask
    return w


def decode_error_status(word: int) -> list[tuple[bool, bool]]:
    """Per-axis (above, below) from an error status word."""
    return [(bool(word & eb.above_mask), bool(word & eb.below_mask))
            for eb in ERROR_BITS]


class HandBit(NamedTuple):
    name: str
    bit: int  # Honeywell bit number

    @property
    def mask(self) -> int:
        return hbit(self.bit)


#: Hand control word (output, AXIS 0): four right-justified bits, one per relay.
HAND_BITS: tuple[HandBit, ...] = (
    HandBit("open", 13), HandBit("close", 14), HandBit("ccw", 15), HandBit("cw", 16))
HAND_OPEN, HAND_CLOSE, HAND_CCW, HAND_CW = (hb.mask for hb in HAND_BITS)
HAND_WORD_MASK = 0o17

#: TTY Exec "I" codes 0..8 (Appendix II) -> hand control word.
HAND_CODES = {
    0: 0, 1: HAND_OPEN, 2: HAND_CLOSE, 3: HAND_CCW, 4: HAND_CW,
    5: HAND_CLOSE | HAND_CCW, 6: HAND_CLOSE | HAND_CW,
    7: HAND_OPEN | HAND_CCW, 8: HAND_OPEN | HAND_CW,
}

# ---------------------------------------------------------------------------------
# DAP-16 table source
# ---------------------------------------------------------------------------------


def _card(label: str, op: str, operand: str, comment: str = "") -> str:
    """One card image: label col 1-4, operation col 6, operand col 12, comment after
    a blank; trailing blanks stripped; nothing beyond column 72."""
    if len(label) > 4 or len(op) > 4 or " " in operand:
        raise ValueError("bad card fields")
    line = f"{label:<4} {op:<5} {operand}"
    if comment:
        line = f"{line:<29} {comment}"
    line = line[:72].rstrip()
    return line


#: Labels of the emitted tables, in order, with the attribute giving each word.
DAP_TABLES = (
    ("SCAL", "SCAL per '1000 counts (B8 in / B2 rev)"),
    ("BIAS", "BIAS, count at the axis zero"),
    ("RATE", "Table 2-1 rate per second (B8 in/s / B2 rev/s)"),
    ("RCNT", "Table 2-1 rate, counts per second (B7)"),
    ("LOLM", "lowest count inside travel"),
    ("HILM", "highest count inside travel"),
    ("EABV", "error word mask, set point above position"),
    ("EBLW", "error word mask, set point below position"),
)


def dap_table_words() -> dict[str, list[int]]:
    """The words each DAP table must assemble to (signed values), per label."""
    return {
        "SCAL": [a.scal_word for a in AXIS_TABLE],
        "BIAS": [a.bias for a in AXIS_TABLE],
        "RATE": [a.rate_word for a in AXIS_TABLE],
        "RCNT": [a.rate_counts_word for a in AXIS_TABLE],
        "LOLM": [a.lo_limit for a in AXIS_TABLE],
        "HILM": [a.hi_limit for a in AXIS_TABLE],
        "EABV": [eb.above_mask for eb in ERROR_BITS],
        "EBLW": [eb.below_mask for eb in ERROR_BITS],
    }


def dap_table_source(end: bool = False) -> str:
    """DAP-16 source text (80-column card images, fixed format) of the installation
    tables, one word per axis in buffer order SP EP WP SR X Y Z.  Each table's label
    names its first word.  With ``end=True`` an END card closes the text so it
    assembles on its own."""
    words = dap_table_words()
    cards = [
        "* MANIPULATOR INSTALLATION TABLES, ONE WORD PER AXIS,",
        "* ORDER SP EP WP SR X Y Z.  GENERATED FROM",
        "* MANIPULATOR_MODEL/CONSTANTS.PY -- DO NOT EDIT BY HAND.",
    ]
    for label, title in DAP_TABLES:
        cards.append(f"* {label}: {title.upper()}")
        for a in AXIS_TABLE:
            lab = label if a.index == 0 else ""
            w = words[label][a.index]
            if label == "SCAL":
                op, operand = "DEC", dap_dec_operand(w, a.fmt)
                cmt = f"{a.name} {a.scal_units:g} {a.unit.upper()}"
            elif label == "RATE":
                op, operand = "DEC", dap_dec_operand(w, a.fmt)
                cmt = f"{a.name} {a.rate_typed:g} {a.rate_typed_unit.upper()}"
            elif label == "RCNT":
                op, operand = "DEC", dap_dec_operand(w, RATE_COUNTS_FORMAT)
                cmt = f"{a.name} {a.rate_counts:.3f} COUNTS/S"
            elif label in ("EABV", "EBLW"):
                eb = ERROR_BITS[a.index]
                bit = eb.above_bit if label == "EABV" else eb.below_bit
                op, operand = "OCT", f"{w:o}"
                cmt = f"{a.name} BIT {bit}"
            else:
                op, operand = "OCT", f"{w:o}"
                cmt = f"{a.name} {w} DECIMAL"
            cards.append(_card(lab, op, operand, cmt))
    if end:
        cards.append(_card("", "END", ""))
    return "\n".join(cards) + "\n"
