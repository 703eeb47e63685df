"""The physical arm: seven servo loops, hand relays, operator's panel and breaker.

``ServoPlant`` implements ``interface.ArmPlant``.  The model is continuous in machine
time: an input handed in at time t (buffer, mode, hand register, lever) acts from t
exactly, and ``advance_to(t)`` integrates the whole interval since the last call in
one step (an interval longer than ``max_step`` is cut into pieces of at most that;
the control logic calls at least every 1 ms while the arm moves, so in a running
machine every interval between two GPI events is one step).  The plant never reads
the host clock; while nothing moves it jumps over time at no cost.

Per axis (all positions and errors in buffer counts):

    bridge      u  = D/A(buffer) - pot                       (10-bit D/A, ideal ladder)
    filter      two cascaded first-order sections, -3 dB at 20 cps
    null det.   above = f > +dz, below = f < -dz              (dz = NULL_DEAD_ZONE)
    amplifier   Computer Control: d = clip(f/prop_band - EMF*v/vmax, -1, 1),
                d = 0 inside the dead band |f| < AMP_DEAD_BAND (stiction bias model);
                Manual: d = panel lever (0 inside LEVER_DEAD_BAND)
    limits      d > 0 at the upper end or d < 0 at the lower end -> d = 0
    motor       v -> d*vmax with time constant MOTOR_TAU, pot = integral of v,
                clamped to the travel (the limb stops at the switch)
    breaker     the armature current a follows |d| with BREAKER.current_tau; each
                rise of a feeds a turn-on surge that decays with surge_tau;
                I = sum(run_amps*a + surge) > trip_amps trips: all drives 0 until
                reset_breaker()

One step of length h (docs/hardware.md, section 8): the drive is held over the step
and everything else is the exact solution for that drive (filter, motor and pot in
closed form: the bridge input is a constant plus a ramp plus the motor's decaying
exponential); the drive held is d at the start of the step when the drive the
solution gives at the end is the same (saturated, off, a lever), else the mean of
the two (Heun's rule).  The breaker current within the step is a constant plus two
decaying exponentials: its peak and the instant it crosses trip_amps are found
exactly, and a trip ends the step there.

The constants are in ``constants.py`` and their reasons in docs/hardware.md.
"""
from __future__ import annotations

import csv
import math
from typing import Sequence

import numpy as np

from . import constants as C
from .kinematics import (HI_COUNTS, LO_COUNTS, RATE_COUNTS, counts_to_units,
                         forward_counts)
from .panel import Panel

_EPS = 1e-9
# A step whose drive would change by more than _DRIVE_JUMP within it (a motor
# starting or stopping) is halved, down to _MIN_STEP seconds.
_DRIVE_JUMP = 0.1
_MIN_STEP = 50e-6
_NO_DRIVES = (None,) * C.N_AXES
_ALL_AXES = tuple(range(C.N_AXES))


class _StepCoefficients:
    """The closed-form solution of the filter and motor of one axis over a step of
    length h with the drive held, as coefficients shared by every axis (the filter
    and motor time constants are the same for all seven).

    With D = d*vmax held, w = v0 - D and u0 = buffer - pot at the start:
        v(h)  = D + w*M,   pot(h) = pot0 + D*h + w*tm*(1 - M)
        u(s)  = (u0 - tm*w) - D*s + tm*w*exp(-s/tm)      (the bridge input)
        f1(h) = E*f1 + U0*c1 + U1*r1 + U2*e1
        f2(h) = E*f2 + a*h*E*f1 + U0*c2 + U1*r2 + U2*e2
    (a = 1/FILTER_TAU; c, r, e the sections' responses to a unit constant, a unit
    ramp and exp(-s/tm) from rest); the breaker's exponentials over h too."""

    __slots__ = ("terms",)

    def __init__(self, h: float, br) -> None:
        a = 1.0 / C.FILTER_TAU
        tm = C.MOTOR_TAU
        m = 1.0 / tm
        E = math.exp(-a * h)
        M = math.exp(-m * h)
        q = a / (a - m)
        # in the order _step unpacks them
        self.terms = (
            E, a * h * E, M, tm * (1.0 - M),                      # E ahE M mw
            1.0 - E, h - (1.0 - E) / a, q * (M - E),               # c1 r1 e1
            1.0 - E - a * h * E, h - 2.0 / a + (2.0 / a + h) * E,  # c2 r2
            q * q * (M - E) - q * a * h * E,                       # e2
            math.exp(-h / br.current_tau), math.exp(-h / br.surge_tau))   # Ee Es


def _no_drive(f: float, v: float, p: float) -> float:
    """The amplifiers with the breaker open."""
    return 0.0


_NO_AMPS = [_no_drive] * C.N_AXES


def _manual_amplifier(lever: float, hi_sw: float, lo_sw: float):
    """The amplifier of one axis in Manual mode for one lever setting: the lever is
    the drive (0 within LEVER_DEAD_BAND of neutral, no EMF term); the limit
    switches in series with the motor block motion out of range only."""
    d = lever if lever >= -1.0 else -1.0
    d = d if d <= 1.0 else 1.0
    d *= 1.0 if abs(lever) >= C.LEVER_DEAD_BAND else 0.0

    def drive(f: float, v: float, p: float) -> float:
        if (p >= hi_sw and d > 0) or (p <= lo_sw and d < 0):
            return d * 0.0
        return d
    return drive


def _computer_amplifier(inv_prop: float, emf_per_v: float, dead_band: float,
                        hi_sw: float, lo_sw: float):
    """The amplifier of one axis in Computer Control as a function of filter output f,
    motor speed v and pot p (the limit switches included): a closure over the axis'
    constants.  ``ServoPlant._step`` has the same lines inline for the end state of
    each moving axis (a call saved per axis and step); keep the two alike."""
    def drive(f: float, v: float, p: float) -> float:
        d = f * inv_prop - v * emf_per_v
        d = d if d >= -1.0 else -1.0
        d = d if d <= 1.0 else 1.0
        if not abs(f) >= dead_band:      # dead band: SCRs not fired
            d *= 0.0
        if (p >= hi_sw and d > 0) or (p <= lo_sw and d < 0):   # limit switches
            d *= 0.0
        return d
    return drive


class ServoPlant:
    """The Case manipulator behind the control logic (implements ArmPlant)."""

    def __init__(self, panel: Panel | None = None,
                 initial_counts: Sequence[float] | None = None,
                 max_step: float = C.PLANT_MAX_STEP, computer_control: bool = False,
                 grip: float = C.GRIP_REST, rotation: float = C.ROTATION_REST,
                 hand_length: float | None = None) -> None:
        self.panel = panel if panel is not None else Panel()
        self.max_step = float(max_step)
        self.hand_length = C.GEOMETRY.N if hand_length is None else float(hand_length)
        pos = np.array(C.REST_COUNTS if initial_counts is None else initial_counts,
                       dtype=float)
        if pos.shape != (C.N_AXES,):
            raise ValueError("initial_counts needs one value per axis")
        # The state is kept per axis in lists of floats: a step works axis by axis
        # and leaves an axis at rest alone (same IEEE arithmetic as vectors would).
        pos = np.clip(pos, LO_COUNTS, HI_COUNTS)
        self._pos = pos.tolist()
        self._vel = [0.0] * C.N_AXES
        # The buffers start equal to the nearest count: no error at power-on.
        self._buffer = np.clip(np.rint(pos), 0, C.MAX_COUNT).tolist()
        u = [b - q for b, q in zip(self._buffer, self._pos)]
        self._f1 = list(u)
        self._f2 = list(u)
        self._drive = [0.0] * C.N_AXES     # the drive held over the last step
        self._arm = [0.0] * C.N_AXES       # armature current, fraction of full
        self._surge = [0.0] * C.N_AXES
        self._current = 0.0
        self.peak_current = 0.0            # the largest breaker current so far
        self.peak_time: float | None = None
        self._computer = bool(computer_control)
        self._hand_bits = 0
        self.grip = float(grip)
        self.rotation = float(rotation)
        self._tripped = False
        self.trip_time: float | None = None
        self.trip_count = 0
        self._t = 0.0                      # machine time of the state, seconds
        # per axis: settled in Computer Control with no drive, so left out of the
        # steps until its buffer, the mode or the breaker changes
        self._idle = [False] * C.N_AXES
        self._active = None                # the axes not idle (a tuple), or None: ask _idle
        self._t_last = 0.0
        self._quiet = False
        # called when an operator's input (lever, hand switch, breaker) may set a
        # plant at rest moving again: the control logic's ticks start again
        self.on_disturb = None
        self._null = tuple((f > C.NULL_DEAD_ZONE, f < -C.NULL_DEAD_ZONE) for f in self._f2)
        # per-axis constants
        self._vmax = RATE_COUNTS.tolist()
        self._lo = LO_COUNTS.tolist()
        self._hi = HI_COUNTS.tolist()
        self._amp_db = [a.amp_dead_band for a in C.AXIS_TABLE]
        self._dz = [a.dead_zone for a in C.AXIS_TABLE]
        self._inv_prop = [1.0 / a.prop_band for a in C.AXIS_TABLE]
        self._emf_per_v = [C.EMF_FEEDBACK / v for v in self._vmax]
        self._hi_sw = [h - _EPS for h in self._hi]
        self._lo_sw = [lo + _EPS for lo in self._lo]
        self._stick = [C.STICTION_SPEED * v for v in self._vmax]
        self._cc_consts = list(zip(
            self._inv_prop, self._emf_per_v, self._amp_db, self._hi_sw, self._lo_sw))
        self._cc_amps = [_computer_amplifier(*k) for k in self._cc_consts]
        self._manual_levers = None     # the lever setting _manual_amps are for
        self._manual_amps = None
        # per axis in Computer Control: the drive the amplifier gives for the state
        # the last step left (its end-of-step drive, when nothing clamped that state),
        # or None; the next step starts from it instead of asking again
        self._d0: list[float | None] = [None] * C.N_AXES
        self._coeffs: dict[float, _StepCoefficients] = {}
        self._coeff_breaker = None
        # recorder
        self._rec_file = None
        self._rec_writer = None
        self._rec_interval = 0.0
        self._rec_next = math.inf    # machine time of the next row
        self._rec_last = None        # the last row written, less its time

    # ------------------------------------------------------------------ ArmPlant
    def advance_to(self, t: float) -> None:
        """Integrate up to machine time t: the interval since the last call is one
        step (cut into pieces of at most max_step; at a record time; at a trip)."""
        self._check_time(t)
        wrote = False
        while self._t < t:
            if self._quiet and self._still_quiet():
                # Nothing can change until an input does: jump (the recorder keeps
                # the state the arm came to rest in, once).
                if self._rec_writer is not None:
                    wrote = self._write_row() or wrote
                    self._rec_next = self._next_record_time(t)
                self._t = t
                break
            end = t if t < self._rec_next else self._rec_next
            h = end - self._t
            if h > self.max_step:
                # equal pieces of at most max_step (1 % more is still one step: the
                # logic's 1 ms ticks fall on whole half-cycles)
                n = math.ceil(h / self.max_step - 0.01)
                if n > 1:
                    h /= n
                    end = self._t + h
            done = self._step(h)
            self._t = end if done == h else self._t + done
            if self._t >= self._rec_next:
                wrote = self._write_row() or wrote
                self._rec_next = self._next_record_time(self._t)
        if wrote:
            self._rec_file.flush()

    def set_buffer(self, axis: int, counts: int, t: float) -> None:
        c = int(counts)
        if not 0 <= c <= C.MAX_COUNT:
            raise ValueError(f"buffer value {counts} outside 0..{C.MAX_COUNT}")
        self.advance_to(t)
        i = C.axis_index(axis)
        self._buffer[i] = float(c)
        self._idle[i] = False
        self._active = None
        self._quiet = False

    def set_computer_control(self, on: bool, t: float) -> None:
        self.advance_to(t)
        self._computer = bool(on)
        self._idle = [False] * C.N_AXES
        self._active = None
        self._quiet = False

    def set_hand(self, bits: int, t: float) -> None:
        self.advance_to(t)
        self._hand_bits = int(bits) & C.HAND_WORD_MASK
        self._quiet = False

    def null_lines(self) -> tuple[tuple[bool, bool], ...]:
        return self._null

    def pot_counts(self) -> list[float]:
        return list(self._pos)

    @property
    def breaker_tripped(self) -> bool:
        return self._tripped

    @property
    def at_rest(self) -> bool:
        """Nothing in the plant can change until an input does: no step is taken
        while it holds, and the null lines stay as they are."""
        return self._quiet and self._still_quiet()

    def _disturbed(self) -> None:
        self._quiet = False
        if self.on_disturb is not None:
            self.on_disturb()

    # ------------------------------------------------------------- extensions
    def reset_breaker(self, t: float | None = None) -> None:
        """Close the breaker again (operator action).  Motors whose drive is non-zero
        start again at once, with their surges: reset it in Manual mode with the
        levers neutral, or it may trip again."""
        if t is not None:
            self.advance_to(t)
        if not self._tripped:
            return
        self._tripped = False
        self._surge[:] = [0.0] * C.N_AXES
        self._arm[:] = [0.0] * C.N_AXES
        self._drive[:] = [0.0] * C.N_AXES
        self._idle = [False] * C.N_AXES
        self._active = None
        self._disturbed()

    def set_lever(self, axis: int | str, value: float, t: float | None = None) -> None:
        """Move a panel rate lever at machine time t (default: the plant's time)."""
        if t is not None:
            self.advance_to(t)
        self.panel.set_lever(axis, value)
        self._disturbed()

    def set_panel_hand(self, grip: int = 0, rotate: int = 0,
                       t: float | None = None) -> None:
        """Panel hand switches (grip +1 open / -1 close, rotate +1 CCW / -1 CW)."""
        if t is not None:
            self.advance_to(t)
        self.panel.set_grip(grip)
        self.panel.set_rotate(rotate)
        self._disturbed()

    @staticmethod
    def rest_position() -> tuple[int, ...]:
        """Buffer counts of the rest position (constants.REST_COUNTS)."""
        return C.REST_COUNTS

    @property
    def time(self) -> float:
        """Machine time of the plant's state (the last time advanced to)."""
        return self._t

    @property
    def computer_control(self) -> bool:
        return self._computer

    @property
    def buffers(self) -> list[int]:
        return [int(b) for b in self._buffer]

    def _pos_array(self) -> np.ndarray:
        return np.array(self._pos)

    @property
    def current(self) -> float:
        """Motor supply current through the breaker now, amperes."""
        return self._current

    def error_status_word(self) -> int:
        """The null lines as the error status word (constants.ERROR_BITS)."""
        return C.error_status_word(self.null_lines())

    def filtered_error(self) -> list[float]:
        """Per axis the active filter's output (counts of error, set point minus
        position) that the null detector and the amplifier see."""
        return list(self._f2)

    def limit_switches(self) -> list[tuple[bool, bool]]:
        """Per axis (at lower limit, at upper limit)."""
        return [(p <= lo + _EPS, p >= hi - _EPS)
                for p, lo, hi in zip(self._pos, self._lo, self._hi)]

    def units(self) -> np.ndarray:
        """Axis positions in engineering units (degrees / inches)."""
        return counts_to_units(self._pos_array())

    def hand_variables(self) -> np.ndarray:
        """HX HY HZ (in), W R (deg) of the present position."""
        return forward_counts(self._pos_array(), n=self.hand_length)

    def state(self) -> dict:
        """Snapshot of everything observable."""
        units = self.units()
        hv = self.hand_variables()
        return {
            "time": self.time,
            "counts": self.pot_counts(),
            "units": {a.name: float(units[a.index]) for a in C.AXIS_TABLE},
            "velocity_counts": list(self._vel),
            "buffers": self.buffers,
            "drive": list(self._drive),
            "null_lines": list(self.null_lines()),
            "error_status": self.error_status_word(),
            "hand": {k: float(v) for k, v in zip(("HX", "HY", "HZ", "W", "R"), hv)},
            "below_floor": bool(hv[2] < C.GEOMETRY.floor_z),
            "grip": self.grip,
            "rotation": self.rotation,
            "hand_bits": self._hand_bits,
            "computer_control": self._computer,
            "breaker_tripped": self._tripped,
            "breaker_current": self._current,
            "trip_time": self.trip_time,
            "limit_switches": self.limit_switches(),
            "panel": [float(v) for v in self.panel.levers],
        }

    # ---------------------------------------------------------------- recorder
    CSV_COLUMNS = (["t"] + [f"{a}_counts" for a in C.AXES]
                   + [f"{a.name}_{a.unit}" for a in C.AXIS_TABLE]
                   + [f"{a}_buffer" for a in C.AXES]
                   + ["HX_in", "HY_in", "HZ_in", "W_deg", "R_deg",
                      "grip_in", "rotation_deg", "breaker_tripped", "computer_control"])

    def record(self, csv_path, interval: float = 0.01) -> None:
        """Record the trajectory to a CSV file (a path, or a text file already open with
        newline=''), one row at every multiple of ``interval`` seconds of machine time
        while anything changes, starting with the present state; a row equal to the
        previous one but for the time is not written."""
        self.stop_recording()
        if not interval > 0:
            raise ValueError("the recording interval must be positive")
        self._rec_file = (csv_path if hasattr(csv_path, "write")
                          else open(csv_path, "w", newline=""))
        self._rec_writer = csv.writer(self._rec_file)
        self._rec_writer.writerow(self.CSV_COLUMNS)
        self._rec_interval = float(interval)
        self._rec_next = self._next_record_time(self._t)
        self._rec_last = None
        self._write_row()
        self._rec_file.flush()

    def stop_recording(self) -> None:
        if self._rec_file is not None:
            self._rec_file.close()
        self._rec_file = None
        self._rec_writer = None
        self._rec_next = math.inf

    close = stop_recording

    def _next_record_time(self, t: float) -> float:
        """The first multiple of the recording interval after t."""
        return (math.floor(t / self._rec_interval + 1e-9) + 1) * self._rec_interval

    def _write_row(self) -> bool:
        """Write a row if anything changed since the last one (so the file holds only
        the motion, however long the arm stands still); True if written."""
        units = counts_to_units(self._pos_array())
        hv = forward_counts(self._pos_array(), n=self.hand_length)
        row = ([f"{self.time:.6f}"] + [f"{p:.4f}" for p in self._pos]
               + [f"{u:.4f}" for u in units] + [str(int(b)) for b in self._buffer]
               + [f"{h:.4f}" for h in hv]
               + [f"{self.grip:.4f}", f"{self.rotation:.4f}",
                  int(self._tripped), int(self._computer)])
        if row[1:] == self._rec_last:
            return False
        self._rec_last = row[1:]
        self._rec_writer.writerow(row)
        return True

    # ---------------------------------------------------------------- internals
    def _check_time(self, t: float) -> None:
        if t < self._t_last - 1e-12:
            raise ValueError(f"time went backwards: {t} < {self._t_last}")
        self._t_last = t

    def _hand_dirs(self) -> tuple[int, int]:
        if self._tripped:
            return 0, 0
        if self._computer:
            b = self._hand_bits
            g = (1 if b & C.HAND_OPEN else 0) - (1 if b & C.HAND_CLOSE else 0)
            r = (1 if b & C.HAND_CCW else 0) - (1 if b & C.HAND_CW else 0)
            return g, r
        return self.panel.grip, self.panel.rotate

    def _amplifiers(self, levers) -> list:
        """Per axis the drive as a function of (f, v, p) for a step with the inputs
        as they are (levers: the panel's, as a list, in Manual mode)."""
        if self._tripped:
            return _NO_AMPS
        if self._computer:
            return self._cc_amps
        key = tuple(levers)
        if key != self._manual_levers:
            self._manual_levers = key
            self._manual_amps = [_manual_amplifier(*k) for k in zip(
                levers, self._hi_sw, self._lo_sw)]
        return self._manual_amps

    def _still_quiet(self) -> bool:
        """Re-check after a jump could be disturbed by direct panel changes."""
        if not self._computer and not self._tripped:
            if (np.abs(self.panel.levers) >= C.LEVER_DEAD_BAND).any():
                return False
            if self.panel.grip or self.panel.rotate:
                return False
        return True

    def _coefficients(self, h: float) -> _StepCoefficients:
        br = C.BREAKER
        if br is not self._coeff_breaker:
            self._coeffs.clear()
            self._coeff_breaker = br
            self._kap = br.surge_tau / (br.surge_tau - br.current_tau)
        co = self._coeffs.get(h)
        if co is None:
            if len(self._coeffs) > 4096:
                self._coeffs.clear()
            co = self._coeffs[h] = _StepCoefficients(h, br)
        return co

    def _step(self, h: float, trip_at: float | None = None) -> float:
        """One step of length h with the inputs as they are; returns the time it
        covered: less than h if a drive jumps within it (the first half is done
        instead) or the breaker trips inside it (the step is done again up to the
        crossing, ``trip_at`` the current there, and trips).  An axis whose filter
        has settled on its bridge error (within _EPS), with no speed, drive or
        current (within _EPS), and whose amplifier gives no drive, is settled and
        left out (in Computer Control marked idle; docs/hardware.md, 8)."""
        co = self._coeffs.get(h) if C.BREAKER is self._coeff_breaker else None
        if co is None:
            co = self._coefficients(h)
        pos, vel, buf = self._pos, self._vel, self._buffer
        F1, F2, drive, arm, surge = self._f1, self._f2, self._drive, self._arm, self._surge
        computer = self._computer
        levers = None if computer else self.panel.levers.tolist()
        amps = self._cc_amps if computer and not self._tripped else self._amplifiers(levers)
        # the start drives the last step left, valid while it is Computer Control
        cc = amps is self._cc_amps
        start = self._d0 if cc else _NO_DRIVES
        cc_consts = self._cc_consts
        br = C.BREAKER
        run_amps, samps, kap = br.run_amps, br.surge_amps, self._kap
        stick, vmaxs = self._stick, self._vmax
        if computer:                 # the axes not idle
            idle = self._idle
            axes = self._active
            if axes is None:
                axes = self._active = tuple(i for i in _ALL_AXES if not idle[i])
        else:
            idle, axes = None, _ALL_AXES
        new = []                     # per moving axis: (i, its state at the end)
        c0 = ce = cs = 0.0           # breaker current: c0 + ce e^(-s/tau_a) + cs e^(-s/tau_s)
        tm = C.MOTOR_TAU
        E, ahE, M, mw, c1, r1, e1, c2, r2, e2, Ee, Es = co.terms
        for i in axes:
            b, p, v, f1, f2 = buf[i], pos[i], vel[i], F1[i], F2[i]
            u = b - p
            amp = amps[i]
            d0 = start[i]
            if d0 is None:
                d0 = amp(f2, v, p)
            if d0 == 0.0 and v == 0.0 and drive[i] == 0.0 and surge[i] < _EPS \
                    and arm[i] < _EPS and -_EPS < f1 - u < _EPS and -_EPS < f2 - u < _EPS:
                # settled by itself: its residues put to rest (as the whole plant's
                # are below when nothing moves) and the axis left out of the steps
                if f1 != u or f2 != u or surge[i] != 0.0 or arm[i] != 0.0:
                    F1[i] = F2[i] = u
                    surge[i] = arm[i] = 0.0
                    self._d0[i] = None
                    self._set_null(i)
                if idle is not None:
                    idle[i] = True
                    self._active = None
                continue
            if d0 == 0.0 and -stick[i] < v < stick[i]:
                v = 0.0              # stiction: an unpowered crawl stops dead
            vmax = vmaxs[i]
            if cc:
                ip, ev, db, hs, ls = cc_consts[i]
            d = d0
            for corrected in (False, True):
                # the closed form of _StepCoefficients with the drive d held
                D = d * vmax
                w = v - D
                tw = tm * w
                u0 = u - tw
                x1 = E * f1 + u0 * c1 - D * r1 + tw * e1
                x2 = E * f2 + ahE * f1 + u0 * c2 - D * r2 + tw * e2
                xv = D + w * M
                xp = p + D * h + w * mw
                if corrected:
                    d1 = None        # the amplifier not asked at the end state
                    break
                if cc:
                    # the amplifier at the end state: _computer_amplifier inline (the
                    # one call per moving axis and step)
                    d1 = x2 * ip - xv * ev
                    d1 = d1 if d1 >= -1.0 else -1.0
                    d1 = d1 if d1 <= 1.0 else 1.0
                    if not abs(x2) >= db:
                        d1 *= 0.0
                    if (xp >= hs and d1 > 0) or (xp <= ls and d1 < 0):
                        d1 *= 0.0
                else:
                    d1 = amp(x2, xv, xp)
                if d1 == d0:
                    break
                if (d1 - d0 > _DRIVE_JUMP or d0 - d1 > _DRIVE_JUMP) and h > _MIN_STEP \
                        and trip_at is None:
                    return self._step(0.5 * h)   # a start or a stop: finer steps
                d = 0.5 * (d0 + d1)  # the drive changes within the step: Heun's mean
            # armature current and turn-on surge (a reversal starts from zero)
            a0 = arm[i] if d * drive[i] >= 0.0 else 0.0
            ad = d if d >= 0.0 else -d
            rise = samps * kap * (ad - a0) if ad > a0 else 0.0
            c0 += run_amps * ad
            ce += run_amps * (a0 - ad) - rise
            cs += surge[i] + rise
            new.append((i, x1, x2, xv, xp, d, ad + (a0 - ad) * Ee,
                        surge[i] * Es + rise * (Es - Ee), d1))
        end_current = c0 + ce * Ee + cs * Es
        peak, t_peak = end_current, h
        if c0 + (ce if ce > 0.0 else 0.0) + (cs if cs > 0.0 else 0.0) > min(
                self.peak_current, br.trip_amps):     # (a bound of I over the step)
            peak, t_peak = self._current_peak(c0, ce, cs, h, end_current, br)
        if trip_at is not None:
            peak, t_peak = max(peak, trip_at), h
        elif peak > br.trip_amps and not self._tripped:
            tau = self._crossing(c0, ce, cs, t_peak, br)
            if tau < h:
                return self._step(tau, c0 + ce * math.exp(-tau / br.current_tau)
                                  + cs * math.exp(-tau / br.surge_tau))
        if peak > self.peak_current:
            self.peak_current, self.peak_time = peak, self._t + t_peak
        hi, lo, d_end = self._hi, self._lo, self._d0
        dz, null = self._dz, list(self._null)
        for i, f1, f2, v, p, d, a, s, d1 in new:
            drive[i], arm[i], surge[i] = d, a, s
            # the limb stops at the end of travel
            if p > hi[i]:
                p = hi[i]
                d1 = None
                if v > 0:
                    v = 0.0
            elif p < lo[i]:
                p = lo[i]
                d1 = None
                if v < 0:
                    v = 0.0
            # stiction: an unpowered motor that has slowed to a crawl stops dead
            if d == 0.0 and abs(v) < stick[i] and (v != 0.0 or math.copysign(1.0, v) < 0.0):
                v = 0.0              # (a +0.0 left as it is keeps its end drive)
                d1 = None
            F1[i], F2[i], pos[i], vel[i] = f1, f2, p, v
            d_end[i] = d1
            z = dz[i]
            null[i] = (f2 > z, f2 < -z)
        if new:
            self._null = tuple(null)
        if start is _NO_DRIVES:      # not Computer Control: no start drive kept
            d_end[:] = _NO_DRIVES
        self._current = end_current
        if (peak > br.trip_amps or trip_at is not None) and not self._tripped:
            self._tripped = True
            self.trip_time = self._t + h
            self.trip_count += 1
            for n in new:            # the supply is open: no drive, no current
                i = n[0]
                drive[i] = arm[i] = surge[i] = 0.0
            self._current = 0.0
            d_end[:] = _NO_DRIVES
        # hand relay motors (open loop, fixed speed)
        g, r = self._hand_dirs() if self._hand_bits or not computer or self._tripped \
            else (0, 0)
        if g:
            self.grip = min(C.HAND.grip_max, max(0.0, self.grip + g * C.HAND.grip_rate * h))
        if r:
            self.rotation += r * C.HAND.rotation_rate * h
        # at rest?  settle tiny residues so that rest is exactly rest
        self._quiet = False
        if r or any(drive) or any(vel):
            return h
        for i in range(C.N_AXES):
            if surge[i] < _EPS:
                surge[i] = 0.0
            if arm[i] < _EPS:
                arm[i] = 0.0
        settled = True
        for i in range(C.N_AXES):
            u = buf[i] - pos[i]
            if abs(F1[i] - u) < _EPS and abs(F2[i] - u) < _EPS:
                F1[i] = F2[i] = u
                d_end[i] = None
            else:
                settled = False
        grip_stuck = (g == 0) or (g > 0 and self.grip >= C.HAND.grip_max) or \
                     (g < 0 and self.grip <= 0.0)
        amps = self._amplifiers(levers)      # (the breaker may have tripped)
        self._quiet = bool(settled and not any(surge) and not any(arm) and grip_stuck
                           and not any(amps[i](F2[i], vel[i], pos[i])
                                       for i in range(C.N_AXES)))
        if self._quiet:
            self._current = 0.0
        return h

    def _set_null(self, i: int) -> None:
        """The null lines of axis i from its filter output as it is now."""
        f, z = self._f2[i], self._dz[i]
        null = list(self._null)
        null[i] = (f > z, f < -z)
        self._null = tuple(null)

    @staticmethod
    def _current_peak(c0, ce, cs, h, end, br) -> tuple[float, float]:
        """The largest of I(s) = c0 + ce e^(-s/tau_a) + cs e^(-s/tau_s) on (0, h]
        (I(h) = end) and where it is (I has at most one turning point)."""
        ta, ts = br.current_tau, br.surge_tau
        best, where = end, h
        if ce * cs < 0.0:
            # I'(s) = 0:  e^(-s (1/ta - 1/ts)) = -cs ta / (ce ts)
            r = -cs * ta / (ce * ts)
            if r > 0.0:
                s = -math.log(r) / (1.0 / ta - 1.0 / ts)
                if 0.0 < s < h:
                    val = c0 + ce * math.exp(-s / ta) + cs * math.exp(-s / ts)
                    if val > best:
                        best, where = val, s
        return best, where

    @staticmethod
    def _crossing(c0, ce, cs, s_hi, br) -> float:
        """The first s in (0, s_hi] where I(s) reaches trip_amps (I rises up to its
        peak at s_hi): bisection to well under a microsecond."""
        ta, ts, lim = br.current_tau, br.surge_tau, br.trip_amps
        lo, hi = 0.0, s_hi
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            if c0 + ce * math.exp(-mid / ta) + cs * math.exp(-mid / ts) > lim:
                hi = mid
            else:
                lo = mid
        return hi
