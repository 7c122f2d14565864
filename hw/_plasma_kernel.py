"""The compiled law of light of a plasma panel: sub-field pulses, whole panel at once.

A frame received during frame f is shown during frame f + 1 (the panel's controller
must have the whole frame before it can address its first sub-field).  Display frame D
starts at ``D * P``; sub-field j of it lights the cells whose code has bit j set, for
``[D*P + on[j], D*P + on[j] + length[j])``, at ``intensity``.  The cell's code comes
from the record that stands for frame D - 1: the newest whose first pass began in
frame D - 1 or earlier.

Every ring slot read is ``(first + j) % K`` with j < count[y] <= K; codes index a
(256, n) table with 8-bit values; output indices are checked before the write.
"""

import math

import numpy as np
from numba import njit

from ._scan_display_kernel import slice_overlap, slices_of, splat_row


@njit(cache=True, inline="always")
def _frame_of(time, period):
    """The frame a pass that began at ``time`` belongs to (row starts are never near a
    frame boundary except line 0, which sits on it: hence the nudge)."""
    return int(math.floor(time / period + 1e-6))


@njit(cache=True, inline="always")
def _record_for(times, y, first, n, capacity, frame, period):
    """Slot of the record that stands for ``frame`` (-1: none yet)."""
    found = -1
    for j in range(n):
        k = (first + j) % capacity
        if _frame_of(times[y, k], period) <= frame:
            found = k
        else:
            break
    return found


@njit(cache=True, nogil=True)   # a window draws on a worker thread
def plasma_light(times, rgb, head, count, codes, on, length, intensity, period,
                 t, start, ds, slices, off_y, frac_y, off_x, frac_x, instant, out):
    """Add the panel's light to ``out`` (see ``hw.scan_display.ScanDisplay._light``)."""
    height, capacity, width = rgb.shape[0], rgb.shape[1], rgb.shape[2]
    fields = on.shape[0]
    first_frame = _frame_of(start, period)
    last_frame = _frame_of(t, period)
    acc = np.zeros((0 if instant else slices, width, 3))   # a row's light per slice, then splat_row
    for y in range(height):
        n = count[y]
        if n <= 0:
            continue
        first = (head[y] - n + 1) % capacity
        for frame in range(first_frame, last_frame + 1):
            k = _record_for(times, y, first, n, capacity, frame - 1, period)
            if k < 0:
                continue
            frame_start = frame * period
            for x in range(width):
                for c in range(3):
                    level = rgb[y, k, x, c]
                    for j in range(fields):
                        if codes[level, j] == 0:
                            continue
                        a = frame_start + on[j]
                        b = a + length[j]
                        if instant:
                            if a <= t < b:
                                out[y, x, c] += intensity
                            continue
                        lo, hi = max(a, start), min(b, t)
                        if hi <= lo:
                            continue
                        i0, i1 = slices_of(lo, hi, start, ds, slices)
                        for i in range(i0, i1 + 1):
                            p, q = slice_overlap(lo, hi, start, ds, i)
                            if q > p:
                                acc[i, x, c] += intensity * (q - p)
        if not instant:
            splat_row(out, y, acc, slices, off_y, frac_y, off_x, frac_x)
