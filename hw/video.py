"""Video controller: the beam, its retrace, and scan-out through the lookup table.

Hearn & Baker (ch. 2, "Video Controller") show the raster-scan refresh: x and y
registers follow the beam along each line and down the frame, with horizontal and
vertical retrace between.  Here the registers are a pure function of simulated time
(one pixel clock = one tick; ``hw.raster_beam``).  Timeline of one progressive frame
(interlaced: each field is half the lines, the second starting half a line later)::

    line 0        | active pixels ......... | h blank |   <- beam paints row 0
    ...
    line A-1      | active pixels ......... | h blank |
    line A        | v blank (front porch, sync, back porch): vertical retrace ...
    line v_total-1|                                    |  -> next frame

Scan-out is lazy and exact.  The controller remembers the tick up to which it has
painted the CRT and catches up only when something visible is about to change (a
checked frame-buffer write, a page flip) or when a run call returns.  Lookup-table
writes are queued with their tick and applied inside the compiled scan loop at that
very pixel, so a callback that rewrites an entry at every scan line (raster bars)
costs a list append, not a repaint; a line program (``on_lines``, ``hw.line_writes``)
makes such writes with no Python call at all.  An unchanged frame (same page, same
table) is not repainted: only the hit times move on.

Events: ``on("hblank" | "vblank" | "vsync" | "field_end" | "frame_end", callback)``
and ``on_line(row, callback)`` (scan-line compare).  Callbacks get an ``Event`` and
run with the controller's clock at the event's tick.  Raw writes to
``framebuffer.pixels`` from a callback should be preceded by
``framebuffer.touch()``; checked writes announce themselves.

Double buffering: ``flip()`` asks to show the active page and draw into the other.
With ``vsync`` on, the request is latched at the start of the next vertical blank,
so every field is scanned from one page; with it off, the flip happens at once, in
the middle of the frame, and the picture tears.
"""

from __future__ import annotations

import math

import numpy as np

from .checks import check_bool, check_count, check_int, check_seconds
from .crt import INTERPRETED_PIXELS, RasterCRT
from .framebuffer import FrameBuffer
from .line_writes import LinePrograms
from .raster_beam import BeamState, RasterGeometry
from .lut import LookupTable
from .scanout import MODE_RGB24, MODE_TABLE, decode_table, scan_kernel
from .timing import VideoTiming
from .video_events import EVENT_KINDS, MAX_EVENTS_PER_RUN, Event, EventScheduler, Schedule

__all__ = ["VideoController", "BeamState", "Event", "EVENT_KINDS", "MAX_EVENTS_PER_RUN"]

class VideoController(EventScheduler):
    """Raster-scan video controller.

    Parameters
    ----------
    framebuffer : FrameBuffer
        Must match the mode's visible area.
    lut : LookupTable or None
        Colour table for indexed depths (at least 2**depth entries); None for direct colour.
    timing : VideoTiming
        The mode.
    crt : RasterCRT or None
        Where the light goes; without one the controller only keeps time and events.
    vsync : bool
        Latch page flips at vertical retrace (True) or flip at once (False).
    field_order : (int, int)
        Raster-line parity of the first and second field of an interlaced frame.
    """

    def __init__(self, framebuffer: FrameBuffer, lut, timing: VideoTiming, crt=None,
                 vsync: bool = True, field_order=(0, 1)):
        if not isinstance(framebuffer, FrameBuffer):
            raise TypeError(f"framebuffer must be a hw.FrameBuffer, got {type(framebuffer).__name__}")
        if lut is not None and not isinstance(lut, LookupTable):
            raise TypeError(f"lut must be a hw.LookupTable or None, got {type(lut).__name__}")
        if not isinstance(timing, VideoTiming):
            raise TypeError(f"timing must be a hw.VideoTiming, got {type(timing).__name__}")
        if crt is not None and not isinstance(crt, RasterCRT):
            raise TypeError(f"crt must be a hw.RasterCRT or None, got {type(crt).__name__}")
        vsync = check_bool(vsync, "vsync")
        if not isinstance(field_order, (tuple, list)) or tuple(field_order) not in ((0, 1), (1, 0)):
            raise ValueError(f"field_order must be (0, 1) or (1, 0), got {field_order!r}")
        if (framebuffer.width, framebuffer.height) != timing.visible_area:
            raise ValueError(f"framebuffer {framebuffer.width}x{framebuffer.height} does not match "
                             f"the mode's visible area {timing.h_active}x{timing.v_active}")
        if framebuffer.indexed:
            if lut is None:
                raise ValueError(f"lut must be given for an indexed frame buffer (depth {framebuffer.depth})")
            if lut.entries < framebuffer.color_count:
                raise ValueError(f"lut has {lut.entries} entries; depth {framebuffer.depth} "
                                 f"needs {framebuffer.color_count}")
        if crt is not None and (crt.width, crt.height) != timing.visible_area:
            raise ValueError(f"crt {crt.width}x{crt.height} does not match the mode {timing.visible_area}")
        self.framebuffer = framebuffer
        self._colours = framebuffer.color_count  # pixel values that address the table
        self.lut = lut
        self.timing = timing
        self.crt = crt
        self.vsync = bool(vsync)
        self.field_order = tuple(field_order)
        self._tick = 0
        self._scanned = 0
        self._flip_pending = False
        self._flip_tick = 0
        self.flips = 0
        self._init_geometry()
        self._init_scan_tables()
        # the teaching modes scan with the kernel's interpreted twin while it compiles
        # (bit-identical: see hw._interpreted)
        self._small = timing.h_active * timing.v_active <= INTERPRETED_PIXELS
        self._schedules: dict = {}
        self._heap: list = []
        framebuffer.add_write_listener(self._before_fb_write)
        if lut is not None and framebuffer.indexed:
            top = lut.max_level  # DAC level -> 8-bit output, as LookupTable.rgb8 scales it
            self._to8 = [(v * 510 + top) // (2 * top) for v in range(top + 1)]
            lut.add_write_listener(self._before_lut_write)
        if crt is not None:
            crt.pixel_period = timing.pixel_period
            crt.refresh_period = timing.frame_period
        self._flip_schedule = Schedule("flip", self._frame_ticks, self._vblank_offsets)

    # ------------------------------------------------------------------ geometry
    def _init_geometry(self) -> None:
        g = self._raster = RasterGeometry(self.timing, self.field_order)
        self._h_total, self._clock_hz, self._fields = g.h_total, g.clock_hz, g.fields
        self._frame_ticks, self._field_ticks, self._active_lines = g.frame_ticks, g.field_ticks, g.active_lines
        self._field_first_line, self._field_parity = g.field_first_line, g.field_parity
        self._vblank_offsets, self._vsync_offsets = g.vblank_offsets, g.vsync_offsets

    def _init_scan_tables(self) -> None:
        fb = self.framebuffer
        if fb.indexed:
            self._mode = MODE_TABLE
            self._table = self._lut_rgb8()
        elif fb.depth == 24:
            self._mode = MODE_RGB24
            self._table = np.zeros((1, 3), dtype=np.uint8)
        else:
            self._mode = MODE_TABLE
            self._table = decode_table(fb.depth)
        self._lut_log: list = []  # (tick, index, r8, g8, b8) writes not yet scanned
        self._program_log: list = []  # the same from line programs, as (ticks, index, rgb8) arrays
        self._programs = LinePrograms(self._frame_ticks)
        self._recording = False   # the table is recording a line program's writes: already logged
        self._clean = None  # a copy of the page when the tube holds exactly page -> table, else None
        # Another source of pixels for the scan (a text mode's character generator): a callable
        # (start, stop) -> [(tick_from, tick_to, page), ...] covering [start, stop) in order, each
        # page a frame buffer-shaped array of values the table addresses.  None: the visual page.
        self.page_source = None

    def _lut_rgb8(self) -> np.ndarray:
        return np.ascontiguousarray(self.lut.rgb8()[: self.framebuffer.color_count])

    # ------------------------------------------------------------------ time
    @property
    def tick(self) -> int:
        """Pixel clocks since time 0."""
        return self._tick

    @property
    def time(self) -> float:
        """Simulated seconds since time 0."""
        return self._tick / self.timing.pixel_clock_hz

    def ticks_at(self, t: float, name: str = "t") -> int:
        """The pixel clock reached at time ``t`` (seconds, 0 .. 10^7)."""
        t = check_seconds(t, name)
        return _check_tick(int(math.floor(t * self.timing.pixel_clock_hz + 1e-6)), name, t)

    @property
    def frame_count(self) -> int:
        """Complete frames scanned."""
        return self._tick // self._frame_ticks

    @property
    def field_count(self) -> int:
        """Complete fields scanned."""
        return self._tick // self._field_ticks

    # ------------------------------------------------------------------ beam
    @property
    def beam(self) -> BeamState:
        """The beam registers now."""
        return self.beam_at_tick(self._tick)

    def beam_at(self, t: float) -> BeamState:
        """The beam registers at time ``t``: a pure function of time."""
        return self.beam_at_tick(self.ticks_at(t))

    def beam_at_tick(self, tick: int) -> BeamState:
        """The beam registers at pixel clock ``tick`` (>= 0)."""
        return self._raster.state(check_int(tick, "tick", minimum=0, maximum=_MAX_TICK - 1))

    # ------------------------------------------------------------------ scan-out
    def _before_fb_write(self, page: int) -> None:
        if page == self.framebuffer.visual_page:
            self.sync()

    def _before_lut_write(self, lut, start: int, levels) -> None:
        if self._recording:
            return
        colours = self._colours
        to8 = self._to8
        if len(levels) == 1:  # the common case: one entry, e.g. a raster bar per line
            if start < colours:
                r, g, b = levels[0]
                self._lut_log.append((self._tick, start, to8[r], to8[g], to8[b]))
            return
        for i, (r, g, b) in enumerate(levels[: max(colours - start, 0)]):
            self._lut_log.append((self._tick, start + i, to8[r], to8[g], to8[b]))

    def sync(self) -> None:
        """Paint the CRT up to the beam now (normally automatic).

        Unchanged frames cost no painting: when the tube already holds every pixel of
        the page through the table (a whole frame was scanned with no table write since)
        and the page is still the same (compared, so raw writes count too), the scan
        only moves the hit times on."""
        stop = self._tick
        if self._programs:
            self._run_programs(stop)
        if stop <= self._scanned and not self._lut_log and not self._program_log:
            return
        log_ticks, log_index, log_rgb = self._take_log()
        if self.crt is None:
            for tick, idx, rgb in zip(log_ticks, log_index, log_rgb):
                self._table[idx] = rgb
            self._scanned = stop
            return
        crt = self.crt
        if self.page_source is not None:
            for start, end, page in self.page_source(self._scanned, stop):
                scan_kernel(page, self._mode, self._table, start, end, log_ticks, log_index, log_rgb,
                            self._h_total, self.timing.h_active, self.timing.v_total, self._field_first_line,
                            self._field_parity, self._active_lines, self.timing.interlaced,
                            self.timing.pixel_period, crt.beam_rgb, crt.row_time_new, crt.row_time_old,
                            crt.row_split, True, wait=not self._small)
            self._clean, self._scanned = None, stop
            return
        page = self.framebuffer.visual_pixels
        unchanged = not len(log_ticks) and self._clean is not None and np.array_equal(page, self._clean)
        scan_kernel(page, self._mode, self._table, self._scanned, stop,
               log_ticks, log_index, log_rgb, self._h_total, self.timing.h_active,
               self.timing.v_total, self._field_first_line, self._field_parity,
               self._active_lines, self.timing.interlaced, self.timing.pixel_period,
               crt.beam_rgb, crt.row_time_new, crt.row_time_old, crt.row_split, not unchanged,
               wait=not self._small)
        if unchanged:
            pass
        elif not len(log_ticks) and stop - self._scanned >= self._frame_ticks:
            # a whole frame through one table: the tube now holds page -> table everywhere
            if self._clean is None or self._clean.shape != page.shape:
                self._clean = page.copy()
            else:
                np.copyto(self._clean, page)
        else:
            self._clean = None
        self._scanned = stop

    def _take_log(self):
        """The queued table writes as (ticks, index, rgb8) arrays in clock order."""
        parts = self._program_log
        if self._lut_log:
            log = np.array(self._lut_log, dtype=np.int64)
            parts.append((log[:, 0], log[:, 1], log[:, 2:5].astype(np.uint8)))
        self._lut_log, self._program_log = [], []
        if not parts:
            return _NO_TICKS, _NO_TICKS, _NO_RGB
        if len(parts) == 1:
            ticks, index, rgb = parts[0]
        else:   # program writes first at a shared clock, then the callbacks' (as they ran)
            ticks, index, rgb = (np.concatenate([p[k] for p in parts]) for k in range(3))
            order = np.argsort(ticks, kind="stable")
            ticks, index, rgb = ticks[order], index[order], rgb[order]
        return np.ascontiguousarray(ticks), np.ascontiguousarray(index), np.ascontiguousarray(rgb)

    def _run_programs(self, upto: int) -> None:
        """Bring the line programs to clock ``upto``: their writes queued for the scan-out,
        the table told of them."""
        log, records = self._programs.emit(upto)
        if log is not None:
            self._program_log.append(log)
        self._recording = True
        try:
            for index, levels, count in records:
                self.lut.record_writes(index, tuple(int(v) for v in levels), count)
        finally:
            self._recording = False

    # ------------------------------------------------------------------ running
    def run_until(self, t: float) -> None:
        """Advance simulated time to ``t`` seconds, firing events and scanning the picture.

        A ``t`` before now raises ValueError (time only moves forward), as does a run
        that would fire more than ``MAX_EVENTS_PER_RUN`` callback events (run it in
        shorter steps)."""
        target = self.ticks_at(t)
        if target < self._tick:
            raise ValueError(f"t = {t!r} s is before the current time {self.time!r} s: time only moves forward")
        self._run_to(target, "t")

    def run_for(self, seconds: float) -> None:
        """Advance simulated time by ``seconds`` (0 .. 10^7; see ``run_until``)."""
        seconds = check_seconds(seconds, "seconds")
        target = self._tick + int(math.floor(seconds * self.timing.pixel_clock_hz + 1e-6))
        self._run_to(_check_tick(target, "seconds", seconds), "seconds")

    def run_to_tick(self, target: int) -> None:
        """Advance to pixel clock ``target`` (>= the current clock)."""
        target = check_int(target, "target", minimum=self._tick, maximum=_MAX_TICK - 1)
        self._run_to(target, "target")

    def _step(self, n, unit: int) -> None:
        n = check_count(n, "n", maximum=_MAX_TICK // unit)
        self._run_to(_check_tick((self._tick // unit + n) * unit, "n", n), "n")

    def step_pixel(self, n: int = 1) -> None:
        """Advance ``n`` pixel clocks."""
        self._step(n, 1)

    def step_line(self, n: int = 1) -> None:
        """Advance to the start of the n-th next line."""
        self._step(n, self._h_total)

    def step_field(self, n: int = 1) -> None:
        """Advance to the start of the n-th next field."""
        self._step(n, self._field_ticks)

    def step_frame(self, n: int = 1) -> None:
        """Advance to the start of the n-th next frame."""
        self._step(n, self._frame_ticks)

    def run_to_vblank(self) -> None:
        """Advance to the start of the next vertical retrace."""
        self.run_to_tick(self._flip_schedule.next_after(self._tick))

    # ------------------------------------------------------------------ page flips
    @property
    def flip_pending(self) -> bool:
        """A flip was requested and waits for vertical retrace."""
        return self._flip_pending

    def flip(self, vsync: bool | None = None) -> None:
        """Show the active page and make the previously visible page the active one.

        With vsync (the default from the constructor) the swap waits for the start of
        the next vertical retrace; without, it happens now, mid-frame (tearing).
        """
        fb = self.framebuffer
        use_vsync = self.vsync if vsync is None else check_bool(vsync, "vsync")
        if fb.pages < 2:
            raise ValueError("flip needs a frame buffer with at least 2 pages")
        if self._flip_pending:
            raise ValueError("flip: a page flip is already waiting for vertical retrace")
        if fb.active_page == fb.visual_page:
            raise ValueError(f"flip: the active page {fb.active_page} is already the visual page; "
                             "draw into another page before flipping")
        if use_vsync:
            self._flip_pending = True
            # the first start of vertical retrace at or after now (now, if we are exactly there)
            self._flip_tick = self._flip_schedule.next_after(self._tick - 1)
        else:
            self._swap_pages()

    def wait_for_flip(self) -> None:
        """Run until a pending flip has happened (returns at once if none is pending)."""
        if self._flip_pending:
            self.run_to_tick(self._flip_tick)

    def _latch_flip(self, tick: int) -> None:
        self._flip_pending = False
        self._swap_pages()

    def _swap_pages(self) -> None:
        fb = self.framebuffer
        self.sync()
        old_visual = fb.visual_page
        fb.visual_page = fb.active_page
        fb.active_page = old_visual
        self.flips += 1


_MAX_TICK = 1 << 62  # the scan-out engine counts pixel clocks in int64


_NO_TICKS = np.zeros(0, dtype=np.int64)
_NO_RGB = np.zeros((0, 3), dtype=np.uint8)


def _check_tick(tick: int, name: str, value) -> int:
    if tick >= _MAX_TICK:
        raise ValueError(f"{name} = {value!r} reaches beyond the simulated clock's range (2**62 pixel clocks, "
                         "about 5,800 years of VGA)")
    return tick
