"""Display processor: the engine of a random-scan (vector) display, timed by one clock.

Hearn & Baker (Computer Graphics, ch. 2, "Random-Scan Systems"): the display processor
cycles through the display file once per refresh, drawing each line by deflecting the
beam from one endpoint to the other, then starts over.  This processor does exactly
that, one instruction per step, and charges each step its time on a simulated clock:

* every instruction: ``fetch_time`` per word it occupies;
* MOVE, LINE, MOVER, LINER: ``settle_time`` (the deflection amplifiers settle on the
  new target) plus ``length / deflection_speed`` (the beam sweeps at constant writing
  speed, drawing if it is a LINE);
* POINT: settle and a blanked sweep to the point, then ``dwell * dwell_time`` with the
  beam on;
* TEXT: ``stroke_time`` for each stroke of the character generator, pen-up moves
  included (glyphs from ``hw.strokefont``, cell height ``CHAR_SIZES[size]``);
* HALT and SYNC end a frame: the processor waits for the next tick of the refresh
  clock (``sync_hz``: 60, 40 or 30 Hz), then HALT restarts at address 0, SYNC goes on.

So a short file keeps the clock's rate while a long one misses ticks: its refresh rate
falls by itself (and flicker follows on a short-persistence tube).  The timeline of
one LINE::

    |-- fetch 2 words --|-- settle --|====== sweep (beam on) ======|
    t                                 t_motion0                     t_motion1 = end

Timing presets (all figures configurable through ``VectorTiming``):

``"high-quality"`` (default)
    Hearn & Baker, ch. 2: high-quality vector systems draw about 100,000 short lines
    per refresh at 30 Hz, i.e. 333 ns per short line.  With 40 ns per word fetched
    (two words per LINE), 150 ns settling and a writing speed of 10^8 beam units/s
    (a full-screen stroke in about 10 us), a 10-unit line costs 80 + 150 + 100 = 330 ns:
    101,000 lines per 1/30 s.
``"asteroids"``
    An Atari digital vector generator class machine (Asteroids, 1979): its state
    machine runs at 1.512 MHz (12.096 MHz / 8, the master clock in MAME's avgdvg
    driver) and steps the beam one DAC count per clock, so 1.512e6 units/s; a 16-bit
    word is two bytes, two clocks (1.32 us).  A few hundred vectors fit a 60 Hz frame.
``"storage"``
    The vector generator of a storage terminal (``hw.storage_tube``): 10^6 units/s, so
    a full-intensity vector stores; settling 14 us (the Tektronix 613's figure for
    short moves); 1 us per word.

Running: ``run(seconds)`` advances the clock and returns the beam segments drawn (an
instruction still in flight is cut at the instant and finished next time, so the beam
can be watched at any speed); ``step(n)`` executes whole instructions (front-panel
single step); ``one_pass()`` gives one refresh pass for a raster display processor.
``registers`` shows pc, the executing address, beam x/y, intensity, line type, blink,
name, stack, mode, frames, instructions, time, refresh rate and time per pass.

Guards: the host never loops unbounded on display-file input.  A watchdog stops a
program that reaches no HALT or SYNC within ``watchdog`` simulated seconds; stack
overflow and underflow, unknown opcodes and bad words, and jumps outside display
memory stop the processor with ``error`` naming the fault and the address.

Example
-------
>>> from hw.displayfile import assemble
>>> dp = DisplayProcessor(assemble("MOVE 0, 0\\nLINE 100, 0\\nHALT"))
>>> segments = dp.run(1 / 30)
>>> len(segments), float(segments.t0[0]) * 1e9, float(segments.t1[0]) * 1e9   # ns
(2, 460.0, 1460.0)
>>> dp.frames, round(dp.refresh_rate_hz, 3), dp.error
(2, 60.0, None)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hw import display_processor_kernel as kernel
from hw.beam import BeamSegments
from hw.checks import check_count, check_positive, check_real, check_real_array, check_seconds
from hw.clock import MAX_SECONDS
from hw.displayfile import BY_MNEMONIC, CHAR_SIZES, COLORS, DisplayFile, decode, BadWord, OPCODE_SHIFT

__all__ = ["VectorTiming", "TIMING_PRESETS", "DisplayProcessor"]


@dataclass(frozen=True)
class VectorTiming:
    """Time figures of a display processor (seconds; speed in beam units per second)."""

    fetch_time: float = 40e-9          # per display-memory word
    settle_time: float = 150e-9        # deflection settling before each move, draw or point
    deflection_speed: float = 1.0e8    # beam writing speed
    dwell_time: float = 250e-9         # per unit of a POINT's dwell operand
    stroke_time: float = 100e-9        # per character-generator stroke
    name: str = "custom"

    def __post_init__(self):
        for field in ("fetch_time", "settle_time", "deflection_speed", "dwell_time", "stroke_time"):
            object.__setattr__(self, field, check_real(getattr(self, field), f"VectorTiming.{field}", minimum=0.0))
        for field in ("fetch_time", "deflection_speed"):
            if getattr(self, field) <= 0:
                raise ValueError(f"VectorTiming.{field} must be > 0 (every step must take time)")

    def short_line_time(self, length: float = 10.0) -> float:
        """Time of one LINE of ``length`` beam units: the calibration figure."""
        return 2 * self.fetch_time + self.settle_time + length / self.deflection_speed


TIMING_PRESETS = {
    "high-quality": VectorTiming(name="high-quality"),
    "asteroids": VectorTiming(fetch_time=2 / 1.512e6, settle_time=1 / 1.512e6, deflection_speed=1.512e6,
                              dwell_time=16 / 1.512e6, stroke_time=16 / 1.512e6, name="asteroids"),
    # a storage terminal's vector generator (hw.storage_tube): slow enough to store, settling
    # 14 us as the Tektronix 613 storage display unit specifies for short moves
    "storage": VectorTiming(fetch_time=1e-6, settle_time=14e-6, deflection_speed=1.0e6, dwell_time=2e-6,
                            stroke_time=20e-6, name="storage"),
}

_CHUNK = 1 << 16        # segments per kernel call before the host takes them
_MAX_STEP = 10 ** 9     # instructions or frames one call may ask for (int64-safe, minutes of host time)


def _decode_memory(words: np.ndarray):
    """Decode every address once into arrays: opcode (or -error), size, three operands."""
    n = words.size
    w = words.astype(np.int64)
    nxt = np.zeros(n, dtype=np.int64)
    nxt[:-1] = w[1:]
    code = w >> OPCODE_SHIFT
    op = np.full(n, -kernel.E_OPCODE, dtype=np.int64)
    size = np.ones(n, dtype=np.int64)
    operands = np.zeros((3, n), dtype=np.int64)
    for entry in BY_MNEMONIC.values():
        at = np.flatnonzero(code == entry.code)
        if entry.mnemonic == "TEXT":
            _decode_text(words, at, op, size, operands, entry.code)
            continue
        used = [0x1F << OPCODE_SHIFT, 0]
        pair = (w[at], nxt[at])
        for k, f in enumerate(entry.fields):
            used[f.word] |= f.mask
            raw = (pair[f.word] >> f.shift) & ((1 << f.bits) - 1)
            if f.signed:
                raw = np.where(raw >> (f.bits - 1), raw - (1 << f.bits), raw)
            operands[k, at] = raw
        ok = (pair[0] & ~used[0] & 0xFFFF) == 0
        if entry.words == 2:
            ok &= (pair[1] & ~used[1] & 0xFFFF) == 0
            ok &= at + 1 < n
        op[at] = np.where(ok, entry.code, -kernel.E_BADWORD)
        size[at] = entry.words
    return op, size, operands


def _decode_text(words, at, op, size, operands, code):
    for a in at.tolist():       # TEXT heads are few: check each with the table's own decoder
        try:
            ins = decode(words, a)
        except BadWord:
            op[a] = -kernel.E_BADWORD
            continue
        op[a] = code
        size[a] = ins.size
        operands[0, a] = ins.operands[1]          # size (cell height index)
        operands[1, a] = len(ins.operands[0])     # character count


def _font_tables(font):
    """Stroke font as flat arrays: per character code, entries (x, y, pen_down) in the unit cell.

    Each polyline starts with a pen-up move to its first point; the last entry of every
    glyph is the pen-up move to the next cell's origin (x = advance, y = 0).
    """
    offsets = np.zeros(129, dtype=np.int64)
    entries: list[tuple[float, float, float]] = []
    for c in range(128):
        offsets[c] = len(entries)
        ch = chr(c)
        if 32 <= c <= 126:
            for line in font.glyph(ch):
                for k, (x, y) in enumerate(np.asarray(line, dtype=np.float64)):
                    entries.append((x, y, 1.0 if k else 0.0))
            entries.append((float(font.advance(ch)), 0.0, 0.0))
    offsets[128] = len(entries)
    return offsets, np.array(entries, dtype=np.float64).reshape(-1, 3)


class DisplayProcessor:
    """Runs a DisplayFile on a simulated clock and emits the beam's path as BeamSegments.

    Parameters
    ----------
    display_file : DisplayFile
        Display memory.  Written words are seen at the next ``run`` (memory is decoded
        again when its ``generation`` changes).
    timing : str or VectorTiming
        ``"high-quality"`` (default, Hearn & Baker's figure) or ``"asteroids"``, or your own.
    sync_hz : float or None
        Refresh clock (60, 40 or 30 Hz on the classic machines); None = free running
        (HALT restarts at once, SYNC does not wait).
    blink_hz : float
        Blink clock: with BLINK ON the beam is on during the first half of each period.
    watchdog : float
        Simulated seconds a pass may run without reaching HALT or SYNC.
    stack_depth : int
        Return addresses the CALL stack holds.
    font : module-like with ``glyph(ch)`` and ``advance(ch)``; default ``hw.strokefont``.

    A COLOR instruction that changes the colour register waits, beam blanked, for the
    tube's high voltage (``set_color_switch``: nothing on a monochrome tube, the
    penetration tube's slewing and settling on ``hw.BeamPenetrationCRT``).
    """

    def __init__(self, display_file: DisplayFile, timing="high-quality", sync_hz=60.0, blink_hz=2.0,
                 watchdog=1.0, stack_depth=8, font=None):
        if not isinstance(display_file, DisplayFile):
            raise TypeError(f"display_file must be a hw.DisplayFile, got {type(display_file).__name__}")
        if isinstance(timing, str):
            if timing not in TIMING_PRESETS:
                raise ValueError(f"unknown timing preset {timing!r}; presets: {', '.join(TIMING_PRESETS)}")
            timing = TIMING_PRESETS[timing]
        if not isinstance(timing, VectorTiming):
            raise TypeError(f"timing must be a preset name or a VectorTiming, got {type(timing).__name__}")
        self.timing = timing
        self.sync_hz = None if sync_hz is None else check_positive(sync_hz, "sync_hz", maximum=1e6)
        self.blink_hz = check_positive(blink_hz, "blink_hz", maximum=1e6)
        self.watchdog = check_positive(watchdog, "watchdog", maximum=3600.0)
        if self.watchdog / timing.fetch_time > 1e9:
            raise ValueError(f"watchdog {self.watchdog} s allows over 1e9 instruction fetches of "
                             f"{timing.fetch_time} s: the host could spin for minutes; shorten it")
        stack_depth = check_count(stack_depth, "stack_depth", maximum=1024)
        if font is None:
            import hw.strokefont as font
        self._font_offsets, self._font_entries = _font_tables(font)
        self.display_file = display_file
        self._stack = np.zeros(int(stack_depth), dtype=np.int64)
        self._ints = np.zeros(kernel.N_INT, dtype=np.int64)
        self._floats = np.zeros(kernel.N_FLOAT, dtype=np.float64)
        self._ints[kernel.INTENSITY] = 7
        self._params = np.array([timing.fetch_time, timing.settle_time, timing.deflection_speed,
                                 timing.dwell_time, timing.stroke_time, self.sync_hz or 0.0,
                                 self.blink_hz, self.watchdog] + [0.0] * kernel.N_COLORS ** 2, dtype=np.float64)
        self._char_sizes = np.array(CHAR_SIZES, dtype=np.float64)
        self._decoded_generation = None
        self._buffers = None
        self.last_pass_error: str | None = None   # what stopped the last ``one_pass``, if anything

    def set_color_switch(self, waits) -> None:
        """What a COLOR instruction waits for, beam blanked: ``waits[old][new]`` seconds
        (a 4 x 4 table, zero on the diagonal) to go from colour ``old`` to ``new``: the high
        voltage of a penetration tube slewing to the new voltage and settling.  All zero
        (the default, a monochrome tube): a COLOR costs its fetch, nothing more."""
        waits = check_real_array(waits, "waits", shape=(kernel.N_COLORS, kernel.N_COLORS))
        if waits.min() < 0 or waits.max() > 1.0:
            raise ValueError(f"waits must be 0..1 s, got {waits.min()!r}..{waits.max()!r}")
        if np.diag(waits).any():
            raise ValueError("waits must be 0 on the diagonal: a COLOR to the colour already set changes nothing")
        self._params[kernel.COLOR_WAIT:kernel.COLOR_WAIT + kernel.N_COLORS ** 2] = waits.ravel()

    @property
    def color_switch(self) -> np.ndarray:
        """The 4 x 4 waits of a COLOR instruction (``set_color_switch``), a copy."""
        return self._params[kernel.COLOR_WAIT:kernel.COLOR_WAIT + kernel.N_COLORS ** 2].reshape(4, 4).copy()

    # ------------------------------------------------------------------ running
    def _decoded(self):
        df = self.display_file
        if self._decoded_generation != (id(df), df.generation, len(df)):
            self._decoded_arrays = (df.words.astype(np.int64),) + _decode_memory(df.words)
            self._decoded_generation = (id(df), df.generation, len(df))
        return self._decoded_arrays

    def run(self, seconds: float, sink=None) -> BeamSegments:
        """Advance the simulated clock by ``seconds``; return the beam segments drawn.

        With ``sink`` (e.g. ``crt.deposit``), segments are handed over in chunks as they
        are produced, in time order, and an empty BeamSegments is returned, so a long
        run needs no memory for its whole history.  A stopped processor (``error`` set)
        lets time pass and draws nothing.  Time is bounded by the clock's range
        (``hw.clock.MAX_SECONDS``).
        """
        seconds = check_seconds(seconds, "seconds", maximum=MAX_SECONDS)
        target = self.time + seconds
        if target > MAX_SECONDS:
            raise ValueError(f"seconds = {seconds!r} runs past the clock's range ({MAX_SECONDS:,} s); "
                             f"the processor is at {self.time!r} s")
        return self._run_until(target, -1, -1, sink)

    def run_until(self, t: float, sink=None) -> BeamSegments:
        """Advance the simulated clock to ``t`` seconds (not before now); as ``run``."""
        t = check_seconds(t, "t", maximum=MAX_SECONDS)
        if t < self.time:
            raise ValueError(f"time only moves forward: t = {t!r} s is before the processor's "
                             f"present {self.time!r} s")
        return self._run_until(t, -1, -1, sink)

    def step(self, count: int = 1, sink=None) -> BeamSegments:
        """Execute ``count`` more instructions to their end (a TEXT with all its strokes,
        a HALT or SYNC with its wait for the tick); return the beam segments drawn.

        The single-step of a front panel.  The watchdog still applies, so stepping a
        program that never ends a frame stops with its error.
        """
        count = check_count(count, "count", maximum=_MAX_STEP)
        limit = int(self._ints[kernel.FETCHES]) + count
        return self._run_until(min(self.time + 2 * self.watchdog + 1.0, MAX_SECONDS), -1, limit, sink)

    def frame_start_after(self, n: int = 1) -> float | None:
        """The instant the n-th next frame starts, if memory stays as it is: the end of the
        wait for the refresh tick after the n-th next HALT or SYNC (a processor waiting now
        starts its next frame when this wait ends); the instant the processor would stop,
        if it stops first; None if it is stopped already.

        A copy runs ahead; this processor is not touched.
        """
        n = check_count(n, "n", maximum=_MAX_STEP)
        if not self.running:
            return None
        ends = n - 1 if self.waiting else n      # frame ends still to execute
        if ends == 0:
            return float(self._floats[kernel.T_END])
        twin = self.copy()
        period = 1.0 / self.sync_hz if self.sync_hz else 0.0
        horizon = min(self.time + (ends + 1) * (self.watchdog + period) + 1.0, MAX_SECONDS)
        twin._execute(horizon, self.frames + ends, -1, _discard)
        if twin.running and twin.frames >= self.frames + ends:
            return float(twin._floats[kernel.T_END])      # the end of the wait for the refresh tick
        return twin.time

    def frame_end_after(self) -> float | None:
        """The instant the processor next ends a frame (fetches its next HALT or SYNC and
        starts waiting for the refresh clock), if memory stays as it is: the moment a host
        can rewrite display memory between passes.  Now, if it is waiting already; the
        instant it would stop, if it stops first; None if it is stopped.  A copy runs
        ahead; this processor is not touched."""
        if not self.running:
            return None
        if self.waiting:
            return self.time
        twin = self.copy()
        horizon = min(self.time + self.watchdog + 1.0, MAX_SECONDS)
        twin._execute(horizon, self.frames + 1, -1, _discard)
        return twin.time

    def _run_until(self, target: float, frame_limit: int, fetch_limit: int, sink) -> BeamSegments:
        parts = self._execute(target, frame_limit, fetch_limit, sink)
        if self._ints[kernel.ERROR] != kernel.OK and fetch_limit < 0:
            self._floats[kernel.TIME] = max(target, self._floats[kernel.TIME])     # a stopped processor lets time pass
        return BeamSegments.concatenate(parts)

    def _execute(self, target: float, frame_limit: int, fetch_limit: int, sink, max_segments=None) -> list:
        words, op, size, operands = self._decoded()
        produced = 0
        if self._buffers is None:
            self._buffers = BeamSegments.empty(_CHUNK)
        b = self._buffers
        parts = []
        while True:
            n, full = kernel.run(
                words, op, size, operands, self._font_offsets, self._font_entries, self._char_sizes,
                self._ints, self._floats, self._stack, self._params, target, frame_limit, fetch_limit,
                (b.x0, b.y0, b.x1, b.y1, b.t0, b.t1, b.intensity, b.linetype, b.address, b.name, b.offset, b.color))
            if n < 0:
                raise RuntimeError("the display processor's registers or tables are inconsistent "
                                   "(the compiled loop refused them at its entry); this is a bug")
            if n:
                chunk = b[:n]            # a copy: the buffers are reused by the next call
                produced += n
                if sink is None:
                    parts.append(chunk)
                else:
                    sink(chunk)
            if not full or (max_segments is not None and produced > max_segments):
                break
        return parts

    def copy(self) -> "DisplayProcessor":
        """An independent processor in this one's state, on the same display memory."""
        twin = DisplayProcessor.__new__(DisplayProcessor)
        twin.__dict__.update(self.__dict__)
        twin._stack = self._stack.copy()
        twin._ints = self._ints.copy()
        twin._floats = self._floats.copy()
        twin._params = self._params.copy()
        twin._buffers = None
        return twin

    def one_pass(self, max_segments: int = 250_000) -> BeamSegments:
        """The beam segments of one refresh pass from address 0, on a fresh processor.

        A copy with the same memory, timing and font runs from a reset state until its
        first HALT or SYNC (or a fault, or the watchdog), so no segment is cut at a run
        boundary; this processor is not touched.  Raster display processors use it.
        A pass longer than ``max_segments`` beam segments (2.5 times the 100,000 lines a
        high-quality system refreshes at 30 Hz: a loop that never reaches HALT) is cut
        there, with ``last_pass_error`` saying so.
        """
        max_segments = check_count(max_segments, "max_segments", maximum=10 ** 8)
        fresh = self.copy()
        fresh._stack[:] = 0
        fresh._ints[:] = 0
        fresh._floats[:] = 0.0
        fresh._ints[kernel.INTENSITY] = 7
        fresh._params[kernel.SYNC_HZ] = 0.0        # free running: no wait for the refresh clock
        parts = fresh._execute(2 * self.watchdog, 1, -1, None, max_segments)
        segments = BeamSegments.concatenate(parts)
        self.last_pass_error = fresh.error
        if len(segments) > max_segments:
            segments = segments[:max_segments]
            self.last_pass_error = (f"one pass drew more than {max_segments:,} beam segments by address "
                                    f"{fresh.address} (a loop that never reaches HALT or SYNC?); cut there")
        return segments

    def reset(self, time: float | None = None) -> None:
        """Restart at address 0, clearing the error, stack and frame counter, at ``time``
        (seconds, not before the present; default the present): the processor switched on."""
        now = float(self._floats[kernel.TIME])
        if time is not None:
            time = check_seconds(time, "time", maximum=MAX_SECONDS)
            if time < now:
                raise ValueError(f"time only moves forward: {time!r} s is before the present {now!r} s")
            now = time
        self._ints[:] = 0
        self._floats[:] = 0.0
        self._ints[kernel.INTENSITY] = 7
        self._floats[kernel.TIME] = self._floats[kernel.FRAME_START] = self._floats[kernel.PREV_FRAME_START] = now

    # ------------------------------------------------------------------ status
    @property
    def time(self) -> float:
        """Simulated time (s) the processor has reached."""
        return float(self._floats[kernel.TIME])

    @property
    def error(self) -> str | None:
        """None while healthy, else what stopped the processor and at which address.

        Worded from the registers latched at the fault (the word, the target), so it
        stays true after the display file has changed or shrunk since.
        """
        code, a = int(self._ints[kernel.ERROR]), int(self._ints[kernel.ERROR_ADDR])
        detail = int(self._ints[kernel.DETAIL])
        if code == kernel.OK:
            return None
        if code == kernel.E_OPCODE:
            return f"unknown opcode {detail >> OPCODE_SHIFT} at address {a} (word {detail:#06x})"
        if code == kernel.E_BADWORD:
            return f"bad word at address {a}: {self._bad_word_detail(a, detail)}"
        if code == kernel.E_END:
            return f"ran off the end of display memory at address {a} (no HALT or JUMP before it)"
        if code == kernel.E_JUMP:
            return f"jump outside display memory at address {a}: target {detail} is past the end of memory"
        if code == kernel.E_OVERFLOW:
            return f"stack overflow at address {a}: CALL with all {self._stack.size} return addresses in use"
        if code == kernel.E_UNDERFLOW:
            return f"stack underflow at address {a}: RET with an empty stack"
        if code == kernel.E_TEXT:
            what = ("its characters ran past the end of display memory" if detail < 0 else
                    f"character code {detail} is not in the stroke font")
            return f"TEXT at address {a}: {what} (memory rewritten under a TEXT in progress?)"
        return (f"watchdog at address {a}: no HALT or SYNC within {self.watchdog:g} s of simulated time "
                f"(does the program loop without ending a frame?)")

    def _bad_word_detail(self, a: int, word: int) -> str:
        words = self.display_file.words
        if a >= len(words) or int(words[a]) != word:
            return f"word {word:#06x} (display memory has changed since)"
        try:
            decode(words, a)
        except BadWord as exc:
            return str(exc)
        return "malformed instruction"

    @property
    def running(self) -> bool:
        """True until a fault stops the processor (``error`` then says why)."""
        return bool(self._ints[kernel.ERROR] == kernel.OK)

    @property
    def waiting(self) -> bool:
        """Waiting for the refresh clock after a HALT or SYNC: between passes, when the host
        can rewrite display memory without tearing a pass in progress."""
        return bool(self._ints[kernel.BUSY]) and int(self._ints[kernel.MODE]) in (kernel.M_RESTART, kernel.M_RESUME)

    @property
    def pc(self) -> int:
        """Program counter: address of the next instruction to fetch."""
        return int(self._ints[kernel.PC])

    @property
    def address(self) -> int:
        """Address of the instruction executing (the last one fetched)."""
        return int(self._ints[kernel.IADDR])

    @property
    def instructions(self) -> int:
        """Instructions fetched since start (a cost readout)."""
        return int(self._ints[kernel.FETCHES])

    @property
    def frames(self) -> int:
        """Frames ended (HALT or SYNC executed) since start."""
        return int(self._ints[kernel.FRAMES])

    @property
    def refresh_rate_hz(self) -> float:
        """Measured refresh rate: 1 / (time between the last two frame starts); 0 before that."""
        period = self._floats[kernel.FRAME_START] - self._floats[kernel.PREV_FRAME_START]
        return float(1.0 / period) if self.frames and period > 0 else 0.0

    @property
    def pass_time(self) -> float:
        """Time the last complete pass took from its first fetch to its HALT or SYNC (s)."""
        return float(self._floats[kernel.PASS_TIME])

    @property
    def beam_position(self) -> tuple[float, float]:
        """Where the beam is now (interpolated inside a sweep)."""
        f = self._floats
        if self._ints[kernel.BUSY] and f[kernel.T_M1] > f[kernel.T_M0] and f[kernel.T_M0] < f[kernel.TIME] < f[kernel.T_M1]:
            s = (f[kernel.TIME] - f[kernel.T_M0]) / (f[kernel.T_M1] - f[kernel.T_M0])
            return (float(f[kernel.FX0] + s * (f[kernel.FX1] - f[kernel.FX0])), float(f[kernel.FY0] + s * (f[kernel.FY1] - f[kernel.FY0])))
        if self._ints[kernel.BUSY] and f[kernel.TIME] >= f[kernel.T_M1]:
            return float(f[kernel.FX1]), float(f[kernel.FY1])
        return float(f[kernel.X]), float(f[kernel.Y])

    @property
    def registers(self) -> dict:
        """A snapshot of every register, for register panels and tests."""
        i = self._ints
        x, y = self.beam_position
        return {
            "pc": self.pc, "address": self.address, "x": x, "y": y, "intensity": int(i[kernel.INTENSITY]),
            "linetype": int(i[kernel.LINETYPE]), "blink": bool(i[kernel.BLINK]), "name": int(i[kernel.NAME]),
            "color": COLORS[int(i[kernel.COLOR])],
            "stack": self._stack[:int(i[kernel.SP])].tolist(), "mode": kernel.MODE_NAMES[int(i[kernel.MODE])],
            "frames": self.frames, "instructions": self.instructions, "time": self.time, "refresh_rate_hz": self.refresh_rate_hz,
            "pass_time": self.pass_time, "error": self.error,
        }

    def __repr__(self) -> str:
        state = self.error or f"pc={self.pc}, {self.refresh_rate_hz:.1f} Hz"
        return f"DisplayProcessor({self.timing.name}, t={self.time:.6g} s, {state})"


def _discard(segments) -> None:
    """A sink that drops the beam (a processor running ahead to find a time)."""
