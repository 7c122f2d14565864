"""Shadow-mask colour CRT: three guns, a mask, and triads of phosphor dots.

A colour tube has three electron guns, one per primary, and a screen of red, green and
blue phosphor dots.  A metal mask just behind the screen, with one hole per triad, lets
each gun's beam reach only the dots of its own colour: seen from the red gun, the green
and blue dots are in the mask's shadow (Hearn & Baker, ch. 2 "Color CRT Monitors").
Two layouts:

* ``"delta"``: the guns at the corners of a triangle, the dots on a hexagonal lattice,
  each triad an equilateral triangle of R, G, B dots.  The *dot pitch* is the distance
  between neighbouring dots of one colour (0.28 mm on a typical monitor), so the
  three dots of a triad are ``pitch / sqrt(3)`` apart.
* ``"in-line"``: the three guns side by side in one horizontal plane (easier to
  converge), the phosphors in vertical slots R G B across, ``pitch / 3`` apart, the slot
  triads of neighbouring columns offset by half a slot (a slot mask); the pitch is the
  horizontal distance between slots of one colour.

Each gun's picture is the machine's scan-out lit by that gun's phosphor
(``hw.PhosphorScreen``).  *Misconvergence* (a gun's beam landing beside where the other
two land, a few tenths of a millimetre at a screen's corners) shifts that gun's picture
against the others: colour fringes at every edge.  Two views:

* ``image`` / ``screenshot``: the far view, one value per pixel: each gun's light,
  shifted by its misconvergence, in its phosphor's colour.  From a normal viewing
  distance the eye blurs over about a millimetre (some 7 minutes of arc at 60 cm), and
  a lattice of 0.28 mm period keeps a fraction ``exp(-2 pi^2 sigma^2 / p^2)`` ~ 1e-20 of
  its contrast through such a blur: the triads fuse completely, the mask's structure is
  gone and only where each gun's beam lands (misconvergence) remains;
* ``closeup(x, y, width, height, zoom=...)``: the dots themselves under a magnifier,
  each glowing with its gun's light at its centre.

Example
-------
>>> import hw
>>> mode = hw.VideoTiming(16, 12, pixel_clock_hz=20 * 15 * 60, h_front_porch=1, h_sync=2, h_back_porch=1,
...                       v_front_porch=1, v_sync=1, v_back_porch=1)
>>> crt = hw.ShadowMaskCRT(hw.Machine(timing=mode, depth=4, pages=1), screen_width=6.4)
>>> round(crt.pixel_size[0], 3), crt.layout            # mm per pixel: 0.4 mm, 1.4 dot pitches
(0.4, 'delta')
>>> dots = crt.dots(0, 0, 4, 4)                         # (x mm, y mm, colour 0/1/2) of the dots there
>>> sorted(set(dots[:, 2].astype(int).tolist()))
[0, 1, 2]
"""

from __future__ import annotations

import math

import numpy as np

from .checks import check_choice, check_int, check_real
from .phosphor import get_phosphor
from .phosphor_screen import PhosphorScreen

__all__ = ["ShadowMaskCRT", "LAYOUTS"]

LAYOUTS = ("delta", "in-line")
_DOT_RADIUS = 0.46        # delta dots: radius in units of the dot spacing (nearly touching)
_SLOT_WIDTH = 0.8         # in-line slots: width in units of their spacing (pitch / 3)
_SLOT_HEIGHT = 0.8        # in-line slots: height in units of the vertical slot pitch


class ShadowMaskCRT(PhosphorScreen):
    """A shadow-mask colour tube on a machine's scan-out.

    Parameters
    ----------
    machine : hw.Machine
    layout : str
        ``"delta"`` or ``"in-line"``.
    dot_pitch : float
        Millimetres between neighbouring dots (slots) of one colour (default 0.28).
    screen_width : float
        Width of the visible picture in millimetres (default 270: a 14-inch tube).
    misconvergence : sequence of three (dx, dy)
        Where each gun's beam (red, green, blue) lands relative to the ideal, mm.
    phosphor : str or hw.Phosphor
        A tri-colour phosphor (default ``"P22"``).
    history : int
        Records kept per row.
    """

    def __init__(self, machine, *, layout: str = "delta", dot_pitch: float = 0.28, screen_width: float = 270.0,
                 misconvergence=((0.0, 0.0), (0.0, 0.0), (0.0, 0.0)), phosphor="P22", history: int = 8):
        layout = check_choice(layout, LAYOUTS, "layout")
        dot_pitch = check_real(dot_pitch, "dot_pitch", minimum=1e-3, maximum=100.0)
        screen_width = check_real(screen_width, "screen_width", minimum=1e-3, maximum=1e5)
        offsets = _check_misconvergence(misconvergence)
        screen = get_phosphor(phosphor)
        if not screen.tri_color or sorted(c.gun for c in screen.components) != [0, 1, 2]:
            raise ValueError(f"phosphor {screen.name} must be tri-colour with one component per gun")
        super().__init__(machine, phosphor=screen, history=history)
        self.layout, self.dot_pitch, self.screen_width = layout, dot_pitch, screen_width
        self.screen_height = screen_width / machine.timing.aspect_ratio
        self.pixel_size = (screen_width / self.width, self.screen_height / self.height)
        self.misconvergence = offsets
        self._shift = offsets / np.array(self.pixel_size)[None, :]            # pixels, per gun
        self._colors = np.zeros((3, 3))
        for component in self.phosphor.components:
            self._colors[component.gun] = component.color
        self._closeups: dict = {}        # region -> which dot each sample of the magnified view falls on
        self._guns_seen = None           # (when, how) -> the guns' light: one picture serves both views
        self.technology = f"shadow-mask CRT, {layout}, {dot_pitch:g} mm pitch"

    # ------------------------------------------------------------------ geometry
    def _dot_at(self, px: np.ndarray, py: np.ndarray):
        """For points (mm): the colour (0 R, 1 G, 2 B; -1 mask) and centre of the dot there."""
        if self.layout == "delta":
            return _delta_dot(px, py, self.dot_pitch / math.sqrt(3.0))
        return _inline_slot(px, py, self.dot_pitch)

    def dots(self, x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
        """(n, 3): x, y (mm from the picture's top-left) and colour of every dot centre
        inside the rectangle [x0, x1) x [y0, y1) (mm)."""
        x0, y0 = check_real(x0, "x0"), check_real(y0, "y0")
        x1, y1 = check_real(x1, "x1"), check_real(y1, "y1")
        if x1 <= x0 or y1 <= y0 or (x1 - x0) * (y1 - y0) > 1e4 * self.dot_pitch ** 2:
            raise ValueError(f"x0..x1, y0..y1 must be a non-empty rectangle of at most 10,000 pitches squared, "
                             f"got {x0}..{x1} x {y0}..{y1}")
        step = self.dot_pitch / 12.0
        gx, gy = np.meshgrid(np.arange(x0, x1, step), np.arange(y0, y1, step))
        colour, cx, cy = self._dot_at(gx.ravel(), gy.ravel())
        found = np.unique(np.round(np.stack([cx, cy, colour], axis=1)[colour >= 0], 9), axis=0)
        inside = (found[:, 0] >= x0) & (found[:, 0] < x1) & (found[:, 1] >= y0) & (found[:, 1] < y1)
        return found[inside]

    # ------------------------------------------------------------------ views
    def _gun_picture(self, exposure, pursuit) -> np.ndarray:
        """``gun_light``, kept while nothing changes, so the far view and a close-up of one
        instant light the phosphor once."""
        exposure, vx, vy = self._check_look(exposure, pursuit)
        self.catch_up()
        key = (self.machine.video.tick, self.records_taken, exposure, vx, vy)
        if self._guns_seen is None or self._guns_seen[0] != key:
            self._guns_seen = (key, self.gun_light(exposure, pursuit=pursuit))
        return self._guns_seen[1]

    def image(self, exposure: float | None = None, *, pursuit=None) -> np.ndarray:
        """The far view: (height, width, 3) float32 (see the module docstring)."""
        guns = self._gun_picture(exposure, pursuit)
        out = np.zeros_like(guns)
        for gun in range(3):
            shifted = _shift_bilinear(guns[..., gun], *self._shift[gun])
            out += shifted[..., None] * self._colors[gun].astype(np.float32)
        return out

    def closeup(self, x: int, y: int, width: int, height: int, *, zoom: int = 16,
                exposure: float | None = None, pursuit=None) -> np.ndarray:
        """The dots of pixels [x, x+width) x [y, y+height) magnified ``zoom`` times:
        (height*zoom, width*zoom, 3) float32, each dot lit by its gun's light at its centre."""
        x = check_int(x, "x", minimum=0, maximum=self.width - 1)
        y = check_int(y, "y", minimum=0, maximum=self.height - 1)
        width = check_int(width, "width", minimum=1, maximum=self.width - x)
        height = check_int(height, "height", minimum=1, maximum=self.height - y)
        zoom = check_int(zoom, "zoom", minimum=1, maximum=256)
        if width * height * zoom * zoom > 4_000_000:
            raise ValueError(f"zoom {zoom} on {width}x{height} pixels makes more than 4 million samples")
        guns = self._gun_picture(exposure, pursuit)
        region = (x, y, width, height, zoom)
        if region not in self._closeups:
            self._closeups[region] = self._closeup_taps(*region)
        lit, taps, fx, fy, tint = self._closeups[region]
        flat = guns.reshape(-1)
        top = flat[taps[0]] * (1 - fx) + flat[taps[1]] * fx
        bottom = flat[taps[2]] * (1 - fx) + flat[taps[3]] * fx
        out = np.zeros((height * zoom * width * zoom, 3), dtype=np.float32)
        out[lit] = (top * (1 - fy) + bottom * fy)[:, None] * tint
        return out.reshape(height * zoom, width * zoom, 3)

    def _closeup_taps(self, x, y, width, height, zoom):
        """What a close-up reads, worked out once per region: the samples that fall on a
        dot (the rest is the mask), and for each the four gun-picture values around its
        dot's centre as seen by its own gun (misconvergence shifts it) as flat indices
        into the (height, width, 3) gun picture, the bilinear fractions and the dot's
        colour.  The lookup ``_sample_bilinear`` would do every frame, done once."""
        sx, sy = self.pixel_size
        u = (x + (np.arange(width * zoom) + 0.5) / zoom) * sx
        v = (y + (np.arange(height * zoom) + 0.5) / zoom) * sy
        gx, gy = np.meshgrid(u, v)
        colour, cx, cy = self._dot_at(gx.ravel(), gy.ravel())
        lit = np.flatnonzero(colour >= 0)
        gun = colour[lit]
        px = np.clip(cx[lit] / sx - 0.5 - self._shift[gun, 0], 0.0, self.width - 1.0)
        py = np.clip(cy[lit] / sy - 0.5 - self._shift[gun, 1], 0.0, self.height - 1.0)
        x0, y0 = np.floor(px).astype(np.int64), np.floor(py).astype(np.int64)
        x1, y1 = np.minimum(x0 + 1, self.width - 1), np.minimum(y0 + 1, self.height - 1)
        taps = [(row * self.width + col) * 3 + gun for row, col in ((y0, x0), (y0, x1), (y1, x0), (y1, x1))]
        fx, fy = (px - x0).astype(np.float32), (py - y0).astype(np.float32)
        return lit, taps, fx, fy, self._colors[gun].astype(np.float32)


def _check_misconvergence(misconvergence) -> np.ndarray:
    try:
        offsets = np.array(misconvergence, dtype=np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"misconvergence must be three (dx, dy) pairs in mm, got {misconvergence!r:.60}") from None
    if offsets.shape != (3, 2):
        raise ValueError(f"misconvergence must be three (dx, dy) pairs (red, green, blue) in mm, "
                         f"got shape {offsets.shape}")
    if not np.all(np.isfinite(offsets)) or np.abs(offsets).max() > 100.0:
        raise ValueError("misconvergence offsets must be finite and at most 100 mm")
    return offsets


def _delta_dot(px, py, spacing):
    """Nearest dot of the hexagonal lattice i*(s, 0) + j*(s/2, s*sqrt(3)/2), colour (i - j) mod 3."""
    row_height = spacing * math.sqrt(3.0) / 2.0
    j0 = np.floor(py / row_height)
    best = np.full(px.shape, np.inf)
    colour = np.full(px.shape, -1, dtype=np.int64)
    cx, cy = np.zeros(px.shape), np.zeros(px.shape)
    for dj in (0.0, 1.0):
        j = j0 + dj
        i0 = np.floor((px - j * spacing / 2.0) / spacing)
        for di in (0.0, 1.0):
            i = i0 + di
            x = i * spacing + j * spacing / 2.0
            y = j * row_height
            d2 = (px - x) ** 2 + (py - y) ** 2
            closer = d2 < best
            best = np.where(closer, d2, best)
            cx, cy = np.where(closer, x, cx), np.where(closer, y, cy)
            colour = np.where(closer, np.mod(i - j, 3).astype(np.int64), colour)
    colour = np.where(best <= (_DOT_RADIUS * spacing) ** 2, colour, -1)
    return colour, cx, cy


def _inline_slot(px, py, pitch):
    """Slot of an in-line (slot-mask) screen: colour by the slot column, columns of one
    triad share a vertical phase, the next triad is offset by half a slot pitch."""
    spacing = pitch / 3.0
    column = np.floor(px / spacing)
    colour = np.mod(column, 3).astype(np.int64)
    triad = np.floor(column / 3.0)
    vertical = pitch                       # slot pitch down a column
    phase = np.where(np.mod(triad, 2) == 1, vertical / 2.0, 0.0)
    k = np.floor((py - phase) / vertical)
    cy = phase + (k + 0.5) * vertical
    cx = (column + 0.5) * spacing
    inside = (np.abs(px - cx) <= _SLOT_WIDTH * spacing / 2.0) & (np.abs(py - cy) <= _SLOT_HEIGHT * vertical / 2.0)
    return np.where(inside, colour, -1), cx, cy


def _sample_bilinear(img: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """img at fractional (px, py) (pixel centres at integers), edge pixels extended."""
    h, w = img.shape
    px = np.clip(px, 0.0, w - 1.0)
    py = np.clip(py, 0.0, h - 1.0)
    x0, y0 = np.floor(px).astype(np.int64), np.floor(py).astype(np.int64)
    x1, y1 = np.minimum(x0 + 1, w - 1), np.minimum(y0 + 1, h - 1)
    fx, fy = (px - x0).astype(np.float32), (py - y0).astype(np.float32)
    top = img[y0, x0] * (1 - fx) + img[y0, x1] * fx
    bottom = img[y1, x0] * (1 - fx) + img[y1, x1] * fx
    return top * (1 - fy) + bottom * fy


def _shift_bilinear(img: np.ndarray, dx: float, dy: float) -> np.ndarray:
    """img moved by (dx, dy) pixels (a beam landing dx to the right shows pixel x at x + dx)."""
    if dx == 0.0 and dy == 0.0:
        return img
    h, w = img.shape
    gy, gx = np.mgrid[0:h, 0:w].astype(np.float64)
    return _sample_bilinear(img, gx - dx, gy - dy)
