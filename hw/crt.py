"""Raster CRT: the light the screen emits.

For every pixel the tube remembers the colour the beam last wrote there and when.
Brightness at time ``t`` is that colour times the phosphor's decay
``exp(-(t - t_hit) / tau)`` (see ``hw.phosphor``).  The frame buffer never holds this
physics, so frame-buffer tests stay exact.

Hit times are stored per scan line, not per pixel: the beam crosses a row at a known
speed, so pixel ``x`` of a pass that started at ``t_row`` was hit at
``t_row + x * pixel_period``.  A row can hold two passes at once (the beam is halfway
along it): columns left of ``split`` belong to the newest pass, the rest to the one
before.  That is exact and costs three numbers per row.

Left of ``split`` the tube also knows the hit before the newest (the previous pass).
The light of each phosphor component is that of the brighter of a pixel's two last
hits.  Normally that is the newest; but a pixel the beam has only just written has not
yet given its light, and an exposure longer than a frame (the eye's 1/30 s) still holds
the previous refresh's light in full: counting only the newest hit would draw a dark
band just behind the beam (issue 14: row 262 of the lut demo at half brightness).  The
previous hit is lit with the newest hit's colour (the tube keeps one colour per pixel).

With a short phosphor and interlace, ``image(t)`` shows the field just drawn bright
and the other one faded: the two fields alternate, which is interlace flicker.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._interpreted import Kernel, interpreted
from .checks import check_count, check_positive, check_real
from .phosphor import Phosphor, get_phosphor

__all__ = ["RasterCRT", "MAX_PIXELS", "MAX_EXPOSURE", "INTERPRETED_PIXELS"]

MAX_PIXELS = 1 << 24     # 16.8 M pixels (4096 x 4096): a picture's light is 12 bytes a pixel
MAX_EXPOSURE = 1e4       # seconds: a camera left open for hours sees nothing new
# Tubes of at most this many pixels (the teaching modes) are lit by the light kernel's
# interpreted twin while the kernel compiles (hw._interpreted): bit-identical.
INTERPRETED_PIXELS = 1024


class RasterCRT:
    """A raster-scan picture tube of ``width x height`` pixels with a phosphor.

    Parameters
    ----------
    width, height : int
        Visible pixels per line and lines (the video mode's visible area).
    phosphor : str or Phosphor
        Preset name (``"P22"`` colour, ``"P4"`` white, ``"P31"`` green, ``"P7"`` long
        persistence, ...) or a ``Phosphor``.
    pixel_period : float
        Seconds per pixel along a line; the video controller sets it.

    The beam's record is four arrays, written in place by the video controller and
    read-only attributes here (their shapes are what the compiled light walk trusts):
    ``beam_rgb`` (height, width, 3) uint8, the colour the beam last wrote at each pixel;
    ``row_time_new`` / ``row_time_old``, the start times of each row's newest pass and
    of the one before (-inf: none); ``row_split``, the column where the newest pass
    stopped.  ``refresh_period`` is the time between refreshes of a row (the controller
    sets it to the frame period; 0 = unknown).
    """

    def __init__(self, width: int, height: int, phosphor="P22", pixel_period: float = 1e-6):
        width = check_count(width, "width", maximum=MAX_PIXELS)
        height = check_count(height, "height", maximum=MAX_PIXELS)
        if width * height > MAX_PIXELS:
            raise ValueError(f"width x height must be at most {MAX_PIXELS:,} pixels (4096 x 4096), "
                             f"got {width}x{height}")
        self.phosphor: Phosphor = get_phosphor(phosphor)
        self.pixel_period = pixel_period
        self.width, self.height = width, height
        self._refresh_period = 0.0
        self._beam_rgb = np.zeros((height, width, 3), dtype=np.uint8)
        self._row_time_new = np.full(height, -np.inf)
        self._row_time_old = np.full(height, -np.inf)
        self._row_split = np.zeros(height, dtype=np.int64)

    @property
    def pixel_period(self) -> float:
        """Seconds per pixel along a line (set by the video controller)."""
        return self._pixel_period

    @pixel_period.setter
    def pixel_period(self, seconds: float) -> None:
        self._pixel_period = check_positive(seconds, "pixel_period", maximum=1e3)

    @property
    def refresh_period(self) -> float:
        """Seconds between two passes of a row (set by the video controller; 0 = unknown)."""
        return self._refresh_period

    @refresh_period.setter
    def refresh_period(self, seconds: float) -> None:
        seconds = check_real(seconds, "refresh_period", minimum=0.0, maximum=1e6)
        shortest = self._pixel_period * self.width * self.height   # a frame holds every pixel once
        if 0 < seconds < shortest:
            raise ValueError(f"refresh_period must be 0 or at least {shortest!r} s (one pixel period per "
                             f"pixel), got {seconds!r}")
        self._refresh_period = seconds

    @property
    def beam_rgb(self) -> np.ndarray:
        """(height, width, 3) uint8: the colour the beam last wrote at each pixel."""
        return self._beam_rgb

    @property
    def row_time_new(self) -> np.ndarray:
        """(height,) float64: start time of each row's newest pass (-inf: never scanned)."""
        return self._row_time_new

    @property
    def row_time_old(self) -> np.ndarray:
        """(height,) float64: start time of the pass before the newest (-inf: none)."""
        return self._row_time_old

    @property
    def row_split(self) -> np.ndarray:
        """(height,) int64: columns left of it belong to the newest pass."""
        return self._row_split

    def __repr__(self) -> str:
        return f"RasterCRT({self.width}x{self.height}, {self.phosphor.name})"

    def clear(self) -> None:
        """Switch the tube off and on: no light, no history."""
        self._beam_rgb[...] = 0
        self._row_time_new[...] = -np.inf
        self._row_time_old[...] = -np.inf
        self._row_split[...] = 0

    def hit_times(self) -> np.ndarray:
        """(height, width) float64 seconds at which the beam last wrote each pixel (-inf: never)."""
        x = np.arange(self.width)
        newest = x[None, :] < self.row_split[:, None]
        start = np.where(newest, self.row_time_new[:, None], self.row_time_old[:, None])
        return start + x[None, :] * self.pixel_period

    def previous_hit_times(self) -> np.ndarray:
        """(height, width) float64 seconds of the hit before the newest, where the tube
        knows it (left of each row's split); -inf elsewhere."""
        x = np.arange(self.width)
        older = x[None, :] < self.row_split[:, None]
        start = np.where(older & np.isfinite(self.row_time_new)[:, None], self.row_time_old[:, None], -np.inf)
        return start + x[None, :] * self.pixel_period

    @property
    def last_hit_time(self) -> float:
        """Time of the most recent write anywhere on the screen (-inf before the first)."""
        tp = self.pixel_period
        newest = np.where(self.row_split > 0, self.row_time_new + (self.row_split - 1) * tp, -np.inf)
        older = np.where(self.row_split < self.width, self.row_time_old + (self.width - 1) * tp, -np.inf)
        return float(max(newest.max(), older.max()))

    def ages(self, t: float) -> np.ndarray:
        """(height, width) seconds since each pixel was hit, at time ``t`` (inf: never)."""
        t = check_real(t, "t")
        self._check_not_past(t)
        return np.maximum(t - self.hit_times(), 0.0)

    def _check_not_past(self, t: float) -> None:
        # A pixel cannot be seen before the beam wrote it; the screen has no future.
        latest = self.last_hit_time
        if t < latest - 1e-12:
            raise ValueError(f"t = {t!r} s is before the last beam write at {latest!r} s; "
                             "the CRT only knows the present")

    def _check_light_args(self, t, exposure, gain):
        t = check_real(t, "t")
        self._check_not_past(t)
        if exposure is not None:
            exposure = check_positive(exposure, "exposure", maximum=MAX_EXPOSURE)
        return t, exposure, check_real(gain, "gain", minimum=0.0)

    def _run_light(self, t, exposure, gain, as_bytes):
        p = self.phosphor
        guns = np.array([-1 if c.gun is None else c.gun for c in p.components], dtype=np.int64)
        weights = np.array([c.weight for c in p.components], dtype=np.float64)
        taus = np.array([c.tau for c in p.components], dtype=np.float64)
        tints = np.array([c.color for c in p.components], dtype=np.float64)
        shape = (self.height, self.width, 3)
        out_float = np.zeros(shape if not as_bytes else (1, 1, 3), dtype=np.float32)
        out_bytes = np.zeros(shape if as_bytes else (1, 1, 3), dtype=np.uint8)
        _light_kernel(self.beam_rgb, self.row_time_new, self.row_time_old, self.row_split,
               float(self.pixel_period), float(self.refresh_period), float(t), guns, weights, taus, tints,
               -1.0 if exposure is None else float(exposure), float(gain), as_bytes,
               out_float, out_bytes, np.zeros((self.width, 3)), np.zeros(self.width), np.zeros(self.width),
               wait=self.width * self.height > INTERPRETED_PIXELS)
        return out_bytes if as_bytes else out_float

    def image(self, t: float, exposure: float | None = None) -> np.ndarray:
        """Light emitted at time ``t``: (height, width, 3) float32, 1.0 = full drive just hit.

        With ``exposure`` (seconds) it is the average over [t - exposure, t] instead of
        the instant, normalised so a pixel hit during the window reads about 1 — what a
        camera with that shutter time, or roughly the eye, sees.  Per phosphor component
        the pixel shows the brighter of its last two hits (``hit_times`` and
        ``previous_hit_times``; see the module docstring).  The numbers are those of
        ``Phosphor.emission`` / ``Phosphor.mean_emission`` (tests check it); a compiled
        walk along each row computes them, with one multiplication per pixel instead of
        an exponential, and stops where the light has settled.
        """
        t, exposure, _ = self._check_light_args(t, exposure, 1.0)
        return self._run_light(t, exposure, 1.0, False)

    def rgb8(self, t: float, exposure: float | None = None, gain: float = 1.0) -> np.ndarray:
        """``image`` scaled by ``gain``, clipped and quantised to uint8 RGB, in one pass.

        Fast enough for a 60 fps window on a VGA screen (a few ms).
        """
        t, exposure, gain = self._check_light_args(t, exposure, gain)
        return self._run_light(t, exposure, gain, True)


_LUMA = (0.299, 0.587, 0.114)   # as hw.phosphor: a monochrome tube sees the drive's luma
_SETTLED = 14.0                  # exp(-14) ~ 8e-7: far below one 8-bit level (4e-3)


@njit(cache=True, nogil=True)
def _drive(row, x, gun):
    """Beam drive 0..1 of one component at column x: its gun, or the luma on a monochrome tube."""
    if gun < 0:
        return (_LUMA[0] * row[x, 0] + _LUMA[1] * row[x, 1] + _LUMA[2] * row[x, 2]) / 255.0
    return row[x, gun] / 255.0


@njit(cache=True, nogil=True)
def _segment(light, row, gun, x0, x1, start, t, pixel_period, tau, exposure, weight):
    """Add one component's light (before its tint) for columns x0..x1-1 of one pass that
    began at ``start``; return the leftmost column written (x1 if none).

    Walking left from x1-1 the age grows by one pixel period per column, so the cases
    come in order: (a) hit inside the window, still giving light: exact;
    (b) inside the window, all its light given: constant 1/norm; (c) hit before the
    window: exp(-(age - exposure)/tau) (the window catches the tail: the normalisation
    cancels); (d) decayed to nothing: stop.  Without an exposure only (a) and (d).
    """
    mean = exposure > 0.0
    norm = 1.0 - math.exp(-exposure / tau) if mean else 1.0
    step = math.exp(-pixel_period / tau)
    x = x1 - 1
    age = max(t - (start + x * pixel_period), 0.0)
    q = math.exp(-age / tau)  # exp(-age/tau), kept by one multiplication per column
    while x >= x0 and age < _SETTLED * tau and (not mean or age <= exposure):  # (a)
        light[x] += weight * _drive(row, x, gun) * ((1.0 - q) / norm if mean else q)
        x -= 1
        age += pixel_period
        q *= step
    if not mean:
        return x + 1
    # (b): columns whose age is still within the window
    if x >= x0 and age <= exposure:  # (a) ended by settling, not by leaving the window
        last = int(math.ceil((t - start - exposure) / pixel_period))
        stop = max(x0, min(last, x + 1))
        k = weight / norm
        for c in range(x, stop - 1, -1):
            light[c] += k * _drive(row, c, gun)
        x = stop - 1
        age = max(t - (start + x * pixel_period), 0.0)
    while x >= x0 and age <= exposure:  # the window's edge, should rounding leave a column
        light[x] += weight * _drive(row, x, gun) * (1.0 - math.exp(-age / tau)) / norm
        x -= 1
        age += pixel_period
    if x < x0:
        return x + 1
    before = age - exposure   # > 0 here: the exponential cannot overflow
    tail = math.exp(-before / tau)
    while x >= x0 and before < _SETTLED * tau:  # (c)
        light[x] += weight * _drive(row, x, gun) * tail
        x -= 1
        before += pixel_period
        tail *= step
    return x + 1


@njit(cache=True, nogil=True)  # nogil: a window may draw on a worker thread
def _light(beam_rgb, t_new, t_old, split, pixel_period, refresh_period, t, guns, weights, taus, tints,
           exposure, gain, as_bytes, out_float, out_bytes, acc, light, scratch):
    """The light of every pixel: per row and phosphor component, each pass walked from
    its newest column back (see ``_segment``): the newest pass left of ``split``, the one
    before right of it; then the older hits (the previous pass left of ``split``, and
    with an exposure the refreshes before, one ``refresh_period`` apart), each component
    showing its brightest hit (see ``RasterCRT.image``).  Work stops where the light has
    settled.  Writes float light to ``out_float``, or gain-scaled 8-bit RGB to
    ``out_bytes``; ``acc`` (width, 3), ``light`` and ``scratch`` (width,) are work space,
    ``light`` and ``scratch`` all zero.  (One function and one helper: numba's compile
    time, most of a demo's first start, grows with each function and call signature.)"""
    height, width = beam_rgb.shape[0], beam_rgb.shape[1]
    periodic = exposure > 0.0 and refresh_period > 0.0
    for y in range(height):
        acc[:, :] = 0.0
        row = beam_rgb[y]
        cut = min(max(split[y], 0), width)      # the split is trusted only within the row
        new_start, old_start = t_new[y], t_old[y]
        has_new, has_old = new_start != -np.inf, old_start != -np.inf
        k0 = 1
        if periodic and has_old:
            first = math.floor((exposure - (t - old_start)) / refresh_period)
            k0 = 1 if first < 1 else int(min(first, 2.0 ** 40))
        for c in range(guns.shape[0]):
            gun, tau, weight = guns[c], taus[c], weights[c]
            lo_new, lo_old = cut, width
            if cut > 0 and has_new:
                lo_new = _segment(light, row, gun, 0 * cut, cut, new_start, t, pixel_period, tau, exposure, weight)
            if cut < width and has_old:
                lo_old = _segment(light, row, gun, cut, width, old_start, t, pixel_period, tau, exposure, weight)
            # Older hits: j = 0 the previous pass (left of the split); with an exposure,
            # j = 1..3 refreshes k0 + j - 1 frames before the old pass.  In the window a
            # hit gives more light the older it is, before it less: the brightest is the
            # oldest inside the window or the first before it, and as the ages along one
            # row differ by less than a frame, three values of k cover every column.
            for j in range(4 if periodic and has_old else (1 if has_old else 0)):
                start = old_start if j == 0 else old_start - (k0 + j - 1) * refresh_period
                for part in range(1 if j == 0 else 2):
                    x0 = 0 * cut if part == 0 else cut
                    x1 = cut if part == 0 else width
                    newest = new_start if part == 0 else old_start
                    if x0 >= x1 or newest == -np.inf:
                        continue
                    # the newest hit outshines an older one once it has given its light
                    # (same drive, no less light in the window): walk only younger columns
                    young = (t - _SETTLED * tau - newest) / pixel_period
                    if young >= x1:
                        continue
                    lo = x0 if young <= x0 else int(math.ceil(young))
                    lo = _segment(scratch, row, gun, lo, x1, start, t, pixel_period, tau, exposure, weight)
                    for x in range(lo, x1):
                        if scratch[x] > light[x]:
                            light[x] = scratch[x]
                        scratch[x] = 0.0
                    if part == 0:
                        lo_new = min(lo_new, lo)
                    else:
                        lo_old = min(lo_old, lo)
            tint = tints[c]
            for part in range(2):
                x0 = lo_new if part == 0 else lo_old
                x1 = cut if part == 0 else width
                for x in range(x0, x1):
                    acc[x, 0] += light[x] * tint[0]
                    acc[x, 1] += light[x] * tint[1]
                    acc[x, 2] += light[x] * tint[2]
                    light[x] = 0.0
        if as_bytes:
            for x in range(width):
                for i in range(3):
                    v = acc[x, i] * gain
                    v = 0.0 if v < 0.0 else (1.0 if v > 1.0 else v)
                    out_bytes[y, x, i] = np.uint8(v * 255.0 + 0.5)
        else:
            for x in range(width):
                for i in range(3):
                    out_float[y, x, i] = acc[x, i]


_drive_interpreted = interpreted(_drive)
_segment_interpreted = interpreted(_segment, _drive=_drive_interpreted)
_light_interpreted = interpreted(_light, _segment=_segment_interpreted)
_light_kernel = Kernel(_light, _light_interpreted)
