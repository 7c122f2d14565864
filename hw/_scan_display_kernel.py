"""Compiled bookkeeping of ``hw.scan_display``: taking records into the per-row rings.

Rings: ``ring_times`` (H, K), ``ring`` (H, K, W, 3), ``head`` (H,) the newest slot,
``count`` (H,) records held.  ``rows`` are checked at the entry of each function
(0 <= row < H, sources as wide as the ring), so the loops index only what was checked.
"""

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _rows_ok(rows, source, index, ring):
    height, width = ring.shape[0], ring.shape[2]
    if source.shape[1] != width or source.shape[2] != 3 or index.shape[0] != rows.shape[0]:
        return False
    for i in range(rows.shape[0]):
        if not (0 <= rows[i] < height and 0 <= index[i] < source.shape[0]):
            return False
    return True


@njit(cache=True)
def differs(rows, source, index, ring, head, count):
    """(n,) bool: does the pass of rows[i] (source[index[i]]) differ from the row's newest record?"""
    n = rows.shape[0]
    out = np.ones(n, dtype=np.bool_)
    if not _rows_ok(rows, source, index, ring):
        return out
    width = ring.shape[2]
    for i in range(n):
        y = rows[i]
        if count[y] == 0:
            continue
        k = head[y]
        src = index[i]
        same = True
        for x in range(width):
            if source[src, x, 0] != ring[y, k, x, 0] or source[src, x, 1] != ring[y, k, x, 1] \
                    or source[src, x, 2] != ring[y, k, x, 2]:
                same = False
                break
        out[i] = not same
    return out


@njit(cache=True)
def store(rows, times, source, index, ring_times, ring, head, count):
    """Put source[index[i]] as the newest record of rows[i] (the caller folded full rows
    and took one off their count); returns how many were stored."""
    if not _rows_ok(rows, source, index, ring) or times.shape[0] != rows.shape[0]:
        return 0
    capacity, width = ring.shape[1], ring.shape[2]
    for i in range(rows.shape[0]):
        y = rows[i]
        k = (head[y] + 1) % capacity
        head[y] = k
        ring_times[y, k] = times[i]
        src = index[i]
        for x in range(width):
            ring[y, k, x, 0] = source[src, x, 0]
            ring[y, k, x, 1] = source[src, x, 1]
            ring[y, k, x, 2] = source[src, x, 2]
        count[y] = min(count[y] + 1, capacity)
    return rows.shape[0]


@njit(cache=True, inline="always")
def slices_of(lo, hi, start, ds, slices):
    """The slices [start + i ds, start + (i + 1) ds] of an exposure that the interval
    [lo, hi] reaches: i from the first to the last (both clamped to 0 .. slices - 1)."""
    return max(0, int(math.floor((lo - start) / ds))), min(slices - 1, int(math.floor((hi - start) / ds)))


@njit(cache=True, inline="always")
def slice_overlap(lo, hi, start, ds, i):
    """The part (a, b) of [lo, hi] inside slice i (empty when b <= a)."""
    return max(lo, start + i * ds), min(hi, start + (i + 1) * ds)


@njit(cache=True)
def splat_row(out, y, acc, slices, off_y, frac_y, off_x, frac_x):
    """Add a row's light, ``acc[i, x, c]`` the light of screen pixel (y, x) during slice i,
    to ``out`` where an eye offset by (off + frac) pixels during slice i sees it: each
    slice's row lands shifted by its offset, split bilinearly over two output rows and
    two columns.  The shifted adds run along contiguous memory (they vectorise), and
    ``acc`` is left zeroed for the next row."""
    height, width = out.shape[0], out.shape[1]
    cells = width * 3
    for i in range(min(slices, acc.shape[0], off_y.size, frac_y.size, off_x.size, frac_x.size)):
        src = acc[i].reshape(cells)
        fy, fx = frac_y[i], frac_x[i]
        for dy in range(2):
            wy = (1.0 - fy) if dy == 0 else fy
            yy = y + off_y[i] + dy
            if wy == 0.0 or not (0 <= yy < height):
                continue
            dst = out[yy].reshape(cells)
            for dx in range(2):
                w = wy * ((1.0 - fx) if dx == 0 else fx)
                shift = off_x[i] + dx                  # output column = screen column + shift
                lo, hi = max(0, -shift), min(width, width - shift)
                if w == 0.0 or lo >= hi:
                    continue
                base = 3 * shift
                for q in range(3 * lo, 3 * hi):
                    dst[q + base] += src[q] * w
        src[:] = 0.0


@njit(cache=True, inline="always")
def oldest_pair(y, height, head, count, capacity):
    """Slots of row y's oldest record and the one after it, or (-1, -1) when y is not a
    row or holds fewer than two records (nothing to fold)."""
    if not (0 <= y < height) or count[y] < 2:
        return -1, -1
    oldest = (head[y] - count[y] + 1) % capacity
    return oldest, (oldest + 1) % capacity
