"""Panels that read the devices' registers: beam and timing readouts, the lookup table.

* ``register_panel`` — the video controller's beam registers, timing figures and pages;
* ``timing_bars`` — the line and the field as bars of their parts, the beam marked;
* ``LutPanel`` — the lookup table as swatches with index and RGB, entries glowing when
  written (the panel remembers the write counters it saw; the table is only read).

Example
-------
>>> import hw
>>> m = hw.Machine(timing=hw.timing.TEACHING_16x12, depth=4, pages=1)
>>> m.video.step_pixel(16)
>>> register_lines(m.video)[2]
'horizontal retrace, blanked'
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from .layout import ACCENT, DIM, INK, PANEL, canvas, text_panel, vstack
from .text import draw_text, fill_rect, outline_rect, text_size

__all__ = ["format_si", "beam_state_text", "register_lines", "register_panel", "timing_bars", "LutPanel",
           "LIGHT_CAPTIONS", "phosphor_caption"]

_PADDING = 6   # the register panel's margin (text_panel's default)

#: what each exposure mode of a scene shows, in the words of a caption
LIGHT_CAPTIONS = {
    "eye": "the eye: light averaged over 1/30 s of wall time",
    "instant": "the instant: only what glows at this moment",
    "field": "a camera open for one field",
    "frame": "a camera open for one frame",
}


def phosphor_caption(phosphor) -> str:
    """``"P39: green, long persistence ...; monochrome: colours show only as brightness"``.

    A monochrome phosphor (no component excited by one gun) turns every colour into
    a brightness of its own colour of light: say so, or a test card's colour bars in
    shades of green look like a bug.

    >>> import hw
    >>> phosphor_caption(hw.phosphor.get_phosphor("P22"))
    'P22: colour TV: red 1 ms, green 60 us, blue 40 us to 10%'
    """
    text = f"{phosphor.name}: {phosphor.description}"
    if all(c.gun is None for c in phosphor.components):
        text += "; monochrome: colours show only as brightness"
    return text


def format_si(value: float, unit: str) -> str:
    if value == 0:
        return f"0 {unit}"
    for factor, prefix in ((1e6, "M"), (1e3, "k"), (1.0, ""), (1e-3, "m"), (1e-6, "u"), (1e-9, "n")):
        if abs(value) >= factor or factor == 1e-9:
            return f"{value / factor:.4g} {prefix}{unit}"
    return f"{value:g} {unit}"


def beam_state_text(beam) -> str:
    if beam.v_blank:
        return "vertical retrace" + (" (v sync)" if beam.v_sync else "") + ", blanked"
    if beam.h_blank:
        return "horizontal retrace" + (" (h sync)" if beam.h_sync else "") + ", blanked"
    return "painting"


def register_lines(video) -> list[str]:
    """The video controller's registers and the mode's figures, one line each."""
    b, t, fb = video.beam, video.timing, video.framebuffer
    field = f"field {b.field}" + (f" ({'odd' if b.parity else 'even'} lines)" if t.interlaced else "")
    pixel = f"pixel ({b.column}, {b.row})" if b.row is not None else "pixel  -- (blanked)"
    return [
        f"x {b.x:4d} / {t.h_total}   line {b.line:4d} / {t.v_total}",
        pixel,
        beam_state_text(b),
        f"{field}   frame {b.frame}",
        f"time {format_si(b.time, 's')}",
        f"line {format_si(t.line_rate_hz, 'Hz')}  field {format_si(t.field_rate_hz, 'Hz')}",
        f"pixel clock {format_si(t.pixel_clock_hz, 'Hz')}",
        _pages_line(fb.visual_page, fb.active_page, video.flips),
    ]


def _pages_line(visual: int, active: int, flips: int) -> str:
    return f"pages: visual {visual}  active {active}  flips {flips}"


def register_panel(video, extra=(), width: int | None = None) -> np.ndarray:
    """The register readout as a panel (plus any ``extra`` lines).

    Without a ``width`` it is as wide as the widest line the readout can show (the beam
    in a retrace with its sync, a six-digit flip count), so it keeps its size while the
    beam moves and a headless animation's frames stay one size."""
    lines = register_lines(video) + list(extra)
    colours = [INK, INK, ACCENT if video.beam.h_blank or video.beam.v_blank else INK] + \
        [INK] * (len(lines) - 3)
    if width is None:
        retraces = [SimpleNamespace(v_blank=v, v_sync=True, h_blank=True, h_sync=True) for v in (False, True)]
        widest = lines + [beam_state_text(b) for b in retraces] + [_pages_line(0, 0, 10**6 - 1)]
        width = max(text_size(s)[0] for s in widest) + 2 * _PADDING
    return text_panel(lines, width=width, colors=colours, padding=_PADDING)


def timing_bars(video, width: int = 512) -> np.ndarray:
    """The line and the frame as bars of their parts (active, front porch, sync, back porch),
    with the beam's place on each: where the time of a refresh goes."""
    t, b = video.timing, video.beam
    parts_h = [("active", t.h_active, (70, 150, 90)), ("fp", t.h_front_porch, (90, 90, 120)),
               ("sync", t.h_sync, (150, 80, 80)), ("bp", t.h_back_porch, (90, 90, 120))]
    lines_per_field = t.lines_per_field
    blank = lines_per_field - t.active_lines_per_field
    parts_v = [("active lines", t.active_lines_per_field, (70, 150, 90)),
               ("fp", t.v_front_porch / t.fields, (90, 90, 120)), ("sync", t.v_sync / t.fields, (150, 80, 80)),
               ("bp", t.v_back_porch / t.fields, (90, 90, 120))]
    rows = []
    beam_h = b.x / t.h_total
    field_start = (b.field % t.fields) * t.field_ticks
    beam_v = ((b.tick % t.frame_ticks) - field_start) / t.field_ticks
    for title, parts, total, pos in (
            (f"one line: {t.h_total} clocks = {format_si(t.line_period, 's')}", parts_h, t.h_total, beam_h),
            (f"one field: {lines_per_field:g} lines = {format_si(t.field_period, 's')} "
             f"({blank:g} blank)", parts_v, lines_per_field, beam_v)):
        img = canvas(44, width, PANEL)
        draw_text(img, 4, 2, title, DIM)
        x = 4
        span = width - 8
        for label, n, colour in parts:
            w = int(round(span * n / total))
            fill_rect(img, x, 20, x + max(w - 1, 1), 34, colour)
            if w > text_size(label, "5x7")[0] + 4:
                draw_text(img, x + 2, 24, label, (230, 230, 230), font="5x7")
            x += w
        bx = 4 + int(span * pos)
        fill_rect(img, bx - 1, 17, bx + 2, 38, ACCENT)
        rows.append(img)
    return vstack(*rows, gap=2)


class LutPanel:
    """The lookup table as a grid of swatches; entries glow for a while after a write.

    The panel remembers the write counters it last saw (its own state, not the
    table's), so each render highlights the entries written since the previous one.
    """

    def __init__(self, lut, cell: int | None = None, columns: int = 16, limit: int | None = None):
        self.lut = lut
        self.entries = lut.entries if limit is None else min(limit, lut.entries)
        self.columns = min(columns, self.entries)
        self.cell = cell or (30 if self.entries <= 16 else 15)
        self._seen = lut.write_count[:self.entries].copy()
        self._heat = np.zeros(self.entries)
        self._base = None
        self._pixels = None
        self._outlines = None

    def _geometry(self):
        n = self.entries
        label = 22 if n <= 16 else 0    # a 16-entry table has room for an index under each swatch
        left, top = (0, 0) if n <= 16 else (26, 12)
        return label, left, top

    def _origin(self, i: int):
        label, left, top = self._geometry()
        return top + (i // self.columns) * (self.cell + label), left + (i % self.columns) * self.cell

    def _background(self) -> np.ndarray:
        """The parts that never change: panel, labels."""
        n, cols, c = self.entries, self.columns, self.cell
        label, left, top = self._geometry()
        rows = -(-n // cols)
        img = canvas(top + rows * (c + label) + 40, max(left + cols * c, 300), PANEL)
        for i in range(n if label else 0):
            y, x = self._origin(i)
            draw_text(img, x + 2, y + c + 2, f"{i:X}" if n > 10 else str(i), DIM, font="5x7")
        if not label:
            for k in range(cols):
                draw_text(img, left + k * c + 4, 2, f"{k:X}", DIM, font="5x7")
            for r in range(rows):
                draw_text(img, 2, top + r * c + 4, f"{r * cols:02X}", DIM, font="5x7")
        return img

    def _swatch_pixels(self):
        """(ys, xs, entry) of every swatch pixel, computed once: the grid never moves."""
        if self._pixels is None:
            n, c = self.entries, self.cell
            yy, xx = np.mgrid[1:c - 1, 1:c - 1]  # a one-pixel gap around each swatch
            ys, xs, entry = [], [], []
            for i in range(n):
                y, x = self._origin(i)
                ys.append((yy + y).ravel())
                xs.append((xx + x).ravel())
                entry.append(np.full(yy.size, i))
            self._pixels = (np.concatenate(ys), np.concatenate(xs), np.concatenate(entry))
        return self._pixels

    def _outline_pixels(self):
        """(ys, xs, entry) of the 2-pixel frame of every swatch, computed once."""
        if self._outlines is None:
            c = self.cell
            frame = np.zeros((c, c), bool)
            frame[:2, :] = frame[-2:, :] = frame[:, :2] = frame[:, -2:] = True
            fy, fx = np.nonzero(frame)
            origins = np.array([self._origin(i) for i in range(self.entries)])
            self._outlines = ((origins[:, 0:1] + fy).ravel(), (origins[:, 1:2] + fx).ravel(),
                              np.repeat(np.arange(self.entries), fy.size))
        return self._outlines

    def render(self) -> np.ndarray:
        lut, n, c = self.lut, self.entries, self.cell
        counts = lut.write_count[:n]
        self._heat *= 0.8
        self._heat[counts != self._seen] = 1.0
        self._seen = counts.copy()
        if self._base is None:
            self._base = self._background()
        img = self._base.copy()
        rgb = lut.rgb8()[:n]
        ys, xs, entry = self._swatch_pixels()
        img[ys, xs] = rgb[entry]
        oy, ox, oentry = self._outline_pixels()
        hot = self._heat[oentry] > 0.05           # a 2-pixel frame, as bright as the write is recent
        img[oy[hot], ox[hot]] = (255 * self._heat[oentry[hot]]).astype(np.uint8)[:, None]
        last = lut.last_written
        if last is not None and last < n:
            y, x = self._origin(last)
            outline_rect(img, x - 1, y - 1, x + c + 1, y + c + 1, ACCENT, 1)
        shown = last if last is not None and last < n else 0
        r, g, b = lut[shown]
        r8, g8, b8 = (int(v) for v in rgb[shown])
        base = img.shape[0] - 36
        draw_text(img, 4, base, f"entry {shown} = ({r}, {g}, {b})", INK)
        draw_text(img, 4, base + 18, f"DAC {lut.dac_bits} bits/gun  #{r8:02X}{g8:02X}{b8:02X}", DIM)
        return img
