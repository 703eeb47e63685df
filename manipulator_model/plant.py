"""The physical arm: seven servo loops, hand relays, operator's panel and breaker.

``ServoPlant`` implements ``interface.ArmPlant``.  Everything is vectorised over the
seven axes (buffer order SP EP WP SR X Y Z) and integrated on a fixed grid of
``PLANT_DT`` (1 ms) in machine time; inputs that arrive at time t take effect from the
first grid step after t (a zero-order hold), so the result depends only on the
sequence of (input, time) pairs, never on how often ``advance_to`` is called, and
never on the host clock.  While nothing moves the plant jumps over time at no cost.

Per axis, per step (all positions and errors in buffer counts):

    bridge      u  = D/A(buffer) - pot                       (10-bit D/A, ideal ladder)
    filter      two cascaded first-order sections, -3 dB at 20 cps (exact ZOH update)
    null det.   above = f > +dz, below = f < -dz              (dz = NULL_DEAD_ZONE)
    amplifier   Computer Control: d = clip(f/prop_band - EMF*v/vmax, -1, 1),
                d = 0 inside the dead band |f| < AMP_DEAD_BAND (stiction bias model);
                Manual: d = panel lever (0 inside LEVER_DEAD_BAND)
    limits      d > 0 at the upper end or d < 0 at the lower end -> d = 0
    breaker     I = sum(run*|d| + surge), surge += surge_amps*(rise of |d|), decays
                with surge_tau; I > 15 A trips: all drives 0 until reset_breaker()
    motor       v -> d*vmax with time constant MOTOR_TAU; pot += v dt (exact),
                clamped to the travel (the limb stops at the switch)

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


class ServoPlant:
    """The Case manipulator behind the control logic (implements ArmPlant)."""

    def __init__(self, panel: Panel | None = None,
                 initial_counts: Sequence[float] | None = None,
                 dt: float = C.PLANT_DT, computer_control: bool = False,
                 grip: float = C.GRIP_REST, rotation: float = C.ROTATION_REST,
                 hand_length: float | None = None) -> None:
        self.panel = panel if panel is not None else Panel()
        self.dt = float(dt)
        self.hand_length = C.GEOMETRY.N if hand_length is None else float(hand_length)
        pos = np.array(C.REST_COUNTS if initial_counts is None else initial_counts,
                       dtype=float)
        if pos.shape != (C.N_AXES,):
            raise ValueError("initial_counts needs one value per axis")
        self._pos = np.clip(pos, LO_COUNTS, HI_COUNTS)
        self._vel = np.zeros(C.N_AXES)
        # The buffers start equal to the nearest count: no error at power-on.
        self._buffer = np.clip(np.rint(self._pos), 0, C.MAX_COUNT)
        u = self._buffer - self._pos
        self._f1 = u.copy()
        self._f2 = u.copy()
        self._drive = np.zeros(C.N_AXES)
        self._surge = np.zeros(C.N_AXES)
        self._current = 0.0
        self._computer = bool(computer_control)
        self._hand_bits = 0
        self.grip = float(grip)
        self.rotation = float(rotation)
        self._grip_dir = 0
        self._rot_dir = 0
        self._tripped = False
        self.trip_time: float | None = None
        self.trip_count = 0
        self._n = 0  # grid steps done: time = n * dt
        self._t_last = 0.0
        self._quiet = False
        self._null = np.zeros((C.N_AXES, 2), dtype=bool)
        self._update_null()
        # per-axis constants
        self._vmax = RATE_COUNTS.copy()
        self._lo = LO_COUNTS
        self._hi = HI_COUNTS
        self._prop = np.array([a.prop_band for a in C.AXIS_TABLE])
        self._amp_db = np.array([a.amp_dead_band for a in C.AXIS_TABLE])
        self._dz = np.array([a.dead_zone for a in C.AXIS_TABLE])
        self._inv_prop = 1.0 / self._prop
        self._emf_per_v = C.EMF_FEEDBACK / self._vmax
        self._hi_sw = self._hi - _EPS
        self._lo_sw = self._lo + _EPS
        # exact discretisation factors
        tau = C.FILTER_TAU
        self._fa = math.exp(-self.dt / tau)
        self._fb = (self.dt / tau) * self._fa
        self._ma = math.exp(-self.dt / C.MOTOR_TAU)
        self._mb = C.MOTOR_TAU * (1.0 - self._ma)  # integral of the decaying part
        self._sa = math.exp(-self.dt / C.BREAKER.surge_tau)
        # recorder
        self._rec_file = None
        self._rec_writer = None
        self._rec_every = 0
        self._rec_last = None        # the last row written, less its time

    # ------------------------------------------------------------------ ArmPlant
    def advance_to(self, t: float) -> None:
        """Integrate up to machine time t (the last grid point <= t)."""
        self._check_time(t)
        target = int(math.floor(t / self.dt + 1e-6))
        wrote = False
        while self._n < target:
            if self._quiet and self._still_quiet():
                # Nothing can change until an input does: jump (the recorder keeps
                # the state the arm came to rest in, once).
                if self._rec_writer is not None:
                    wrote = self._write_row() or wrote
                self._n = target
                break
            self._step()
            self._n += 1
            if self._rec_writer is not None and self._n % self._rec_every == 0:
                wrote = self._write_row() or wrote
        if wrote:
            self._rec_file.flush()

    def set_buffer(self, axis: int, counts: int, t: float) -> None:
        c = int(counts)
        if not 0 <= c <= C.MAX_COUNT:
            raise ValueError(f"buffer value {counts} outside 0..{C.MAX_COUNT}")
        self.advance_to(t)
        self._buffer[C.axis_index(axis)] = c
        self._quiet = False

    def set_computer_control(self, on: bool, t: float) -> None:
        self.advance_to(t)
        self._computer = bool(on)
        self._quiet = False

    def set_hand(self, bits: int, t: float) -> None:
        self.advance_to(t)
        self._hand_bits = int(bits) & C.HAND_WORD_MASK
        self._quiet = False

    def null_lines(self) -> list[tuple[bool, bool]]:
        return [(bool(a), bool(b)) for a, b in self._null]

    def pot_counts(self) -> list[float]:
        return [float(p) for p in self._pos]

    @property
    def breaker_tripped(self) -> bool:
        return self._tripped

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
        self._surge[:] = 0.0
        self._drive[:] = 0.0
        self._quiet = False

    def set_lever(self, axis: int | str, value: float, t: float | None = None) -> None:
        """Move a panel rate lever at machine time t (default: the plant's time)."""
        if t is not None:
            self.advance_to(t)
        self.panel.set_lever(axis, value)
        self._quiet = False

    def set_panel_hand(self, grip: int = 0, rotate: int = 0,
                       t: float | None = None) -> None:
        """Panel hand switches (grip +1 open / -1 close, rotate +1 CCW / -1 CW)."""
        if t is not None:
            self.advance_to(t)
        self.panel.set_grip(grip)
        self.panel.set_rotate(rotate)
        self._quiet = False

    @staticmethod
    def rest_position() -> tuple[int, ...]:
        """Buffer counts of the rest position (constants.REST_COUNTS)."""
        return C.REST_COUNTS

    @property
    def time(self) -> float:
        """Machine time of the plant's state (a multiple of dt)."""
        return self._n * self.dt

    @property
    def computer_control(self) -> bool:
        return self._computer

    @property
    def buffers(self) -> list[int]:
        return [int(b) for b in self._buffer]

    @property
    def current(self) -> float:
        """Motor supply current through the breaker, amperes (last step)."""
        return self._current

    def error_status_word(self) -> int:
        """The null lines as the error status word (constants.ERROR_BITS)."""
        return C.error_status_word(self.null_lines())

    def filtered_error(self) -> list[float]:
        """Per axis the active filter's output (counts of error, set point minus
        position) that the null detector and the amplifier see."""
        return [float(f) for f in self._f2]

    def limit_switches(self) -> list[tuple[bool, bool]]:
        """Per axis (at lower limit, at upper limit)."""
        return [(bool(lo), bool(hi)) for lo, hi in
                zip(self._pos <= self._lo + _EPS, self._pos >= self._hi - _EPS)]

    def units(self) -> np.ndarray:
        """Axis positions in engineering units (degrees / inches)."""
        return counts_to_units(self._pos)

    def hand_variables(self) -> np.ndarray:
        """HX HY HZ (in), W R (deg) of the present position."""
        return forward_counts(self._pos, n=self.hand_length)

    def state(self) -> dict:
        """Snapshot of everything observable."""
        units = self.units()
        hv = self.hand_variables()
        return {
            "time": self.time,
            "counts": self.pot_counts(),
            "units": {a.name: float(units[a.index]) for a in C.AXIS_TABLE},
            "velocity_counts": [float(v) for v in self._vel],
            "buffers": self.buffers,
            "drive": [float(d) for d in self._drive],
            "null_lines": self.null_lines(),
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
        """Record the trajectory to a CSV file, one row every ``interval`` seconds of
        machine time (a multiple of dt) while anything changes, starting with the present
        state; a row equal to the previous one but for the time is not written."""
        self.stop_recording()
        k = max(1, int(round(interval / self.dt)))
        self._rec_file = open(csv_path, "w", newline="")
        self._rec_writer = csv.writer(self._rec_file)
        self._rec_writer.writerow(self.CSV_COLUMNS)
        self._rec_every = k
        self._rec_last = None
        self._write_row()
        self._rec_file.flush()

    def stop_recording(self) -> None:
        if self._rec_file is not None:
            self._rec_file.close()
        self._rec_file = None
        self._rec_writer = None

    close = stop_recording

    def _write_row(self) -> bool:
        """Write a row if anything changed since the last one (so the file holds only
        the motion, however long the arm stands still); True if written."""
        units = counts_to_units(self._pos)
        hv = forward_counts(self._pos, n=self.hand_length)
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

    def _update_null(self) -> None:
        dz = C.NULL_DEAD_ZONE if not hasattr(self, "_dz") else self._dz
        self._null[:, 0] = self._f2 > dz
        self._null[:, 1] = self._f2 < -dz

    def _hand_dirs(self) -> tuple[int, int]:
        if self._tripped:
            return 0, 0
        if self._computer:
            b = self._hand_bits
            g = (1 if b & C.HAND_OPEN else 0) - (1 if b & C.HAND_CLOSE else 0)
            r = (1 if b & C.HAND_CCW else 0) - (1 if b & C.HAND_CW else 0)
            return g, r
        return self.panel.grip, self.panel.rotate

    def _drive_now(self, f: np.ndarray) -> np.ndarray:
        if self._tripped:
            return np.zeros(C.N_AXES)
        if self._computer:
            d = f * self._inv_prop - self._vel * self._emf_per_v
            np.minimum(np.maximum(d, -1.0, out=d), 1.0, out=d)
            d *= np.abs(f) >= self._amp_db  # dead band: SCRs not fired
        else:
            lv = self.panel.levers
            d = np.minimum(np.maximum(lv, -1.0), 1.0)
            d *= np.abs(lv) >= C.LEVER_DEAD_BAND
        # limit switches in series with the motor: block motion out of range only
        d *= ~(((self._pos >= self._hi_sw) & (d > 0)) | ((self._pos <= self._lo_sw) & (d < 0)))
        return d

    def _still_quiet(self) -> bool:
        """Re-check after a jump could be disturbed by direct panel changes."""
        if not self._computer and not self._tripped:
            if (np.abs(self.panel.levers) >= C.LEVER_DEAD_BAND).any():
                return False
            if self.panel.grip or self.panel.rotate:
                return False
        return True

    def _step(self) -> None:
        dt = self.dt
        # bridge and active filter (exact update for a constant input over dt)
        u = self._buffer - self._pos
        f1, f2 = self._f1, self._f2
        f2n = u + (f2 - u) * self._fa + (f1 - u) * self._fb
        f1n = u + (f1 - u) * self._fa
        self._f1, self._f2 = f1n, f2n
        # amplifier and limit switches
        d = self._drive_now(f2n)
        # breaker: running current plus turn-on surges
        br = C.BREAKER
        prev = self._drive
        ad = np.abs(d)
        rise = np.where(d * prev < 0.0, ad, np.maximum(ad - np.abs(prev), 0.0))
        self._surge = self._surge * self._sa + br.surge_amps * rise
        self._current = float((br.run_amps * ad + self._surge).sum())
        if self._current > br.trip_amps and not self._tripped:
            self._tripped = True
            self.trip_time = (self._n + 1) * dt
            self.trip_count += 1
            d = np.zeros(C.N_AXES)
        self._drive = d
        # motor: first-order speed response, exact position integral
        vt = d * self._vmax
        dv = self._vel - vt
        self._pos = self._pos + vt * dt + dv * self._mb
        self._vel = vt + dv * self._ma
        # the limb stops at the end of travel
        over = self._pos > self._hi
        under = self._pos < self._lo
        if over.any() or under.any():
            self._pos = np.clip(self._pos, self._lo, self._hi)
            self._vel[over & (self._vel > 0)] = 0.0
            self._vel[under & (self._vel < 0)] = 0.0
        # hand relay motors (open loop, fixed speed)
        g, r = self._hand_dirs()
        self._grip_dir, self._rot_dir = g, r
        if g:
            self.grip = min(C.HAND.grip_max, max(0.0, self.grip + g * C.HAND.grip_rate * dt))
        if r:
            self.rotation += r * C.HAND.rotation_rate * dt
        # stiction: an unpowered motor that has slowed to a crawl stops dead
        self._vel[(d == 0.0) & (np.abs(self._vel) < C.STICTION_SPEED * self._vmax)] = 0.0
        self._update_null()
        # at rest?  settle tiny residues so that rest is exactly rest
        self._quiet = False
        if d.any() or self._vel.any() or r:
            return
        self._surge[self._surge < _EPS] = 0.0
        u = self._buffer - self._pos
        settled = (np.abs(self._f1 - u) < _EPS) & (np.abs(self._f2 - u) < _EPS)
        self._f1 = np.where(settled, u, self._f1)
        self._f2 = np.where(settled, u, self._f2)
        grip_stuck = (g == 0) or (g > 0 and self.grip >= C.HAND.grip_max) or \
                     (g < 0 and self.grip <= 0.0)
        self._quiet = bool(settled.all() and not self._surge.any() and grip_stuck
                           and not self._drive_now(self._f2).any())
