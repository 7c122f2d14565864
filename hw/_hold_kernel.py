"""The compiled law of light of hold-type panels: LCDs (active and passive matrix) and OLED.

A cell of a hold-type panel is driven to a new *target* level when its row is addressed
and holds it until the next addressing; its light follows the target with a first-order
response (the liquid crystal turning, the OLED's current settling): from the level L it
had at the addressing time u, ``level(s) = v + (L - v) * exp(-(s - u) / tau)``, with
``tau`` the rise or the fall time constant as the level goes up or down.  Optionally the
cell lights only for the first ``duty`` of each refresh period (a scanning backlight,
an impulse-driven OLED).

Every cell of a row is addressed at the same instant, so the exponentials depend on the
row and the direction only: they are worked out once per row (``_row_shapes``) and each
cell's light is then a few multiplications and additions per record:
``integral over [a, b] of level = v * A + (L - v) * B``, ``A = b - a`` (the lit part of
it), ``B = tau * (exp(-(a - u)/tau) - exp(-(b - u)/tau))``.

``hw.scan_display`` keeps the records (row start times, per-cell targets) in rings of
``history`` slots per row.  Every slot read is ``(first + j) % K`` with
j < count[y] <= K, and every output index is checked against the image before the write.
"""

import math

import numpy as np
from numba import njit

from ._scan_display_kernel import oldest_pair, slice_overlap, slices_of, splat_row


@njit(cache=True, inline="always")
def _shape(u, tau, lo, hi, duty, period):
    """B of the lit part of [lo, hi] for a record addressed at u (and the lit length A)."""
    if duty >= 1.0:
        return hi - lo, tau * (math.exp(-(lo - u) / tau) - math.exp(-(hi - u) / tau))
    lit, shape = 0.0, 0.0
    m = math.floor((lo - u) / period)
    while True:
        on0 = u + m * period
        if on0 >= hi:
            break
        a, b = max(lo, on0), min(hi, on0 + duty * period)
        if b > a:
            lit += b - a
            shape += tau * (math.exp(-(a - u) / tau) - math.exp(-(b - u) / tau))
        m += 1
    return lit, shape


@njit(cache=True)
def _row_shapes(times, y, first, n, capacity, latch, tau_up, tau_down, duty, period, t, start, ds, slices,
                decay, seg_record, seg_slice, seg_lit, seg_up, seg_down):
    """Per record of row y: the decay to the next addressing (up, down); per piece of the
    window (a record's time within one slice): its record, slice, A, B_up, B_down.
    Returns the number of pieces."""
    pieces = 0
    for j in range(n):
        k = (first + j) % capacity
        u = times[y, k] + latch
        u_next = times[y, (k + 1) % capacity] + latch if j + 1 < n else math.inf
        if j + 1 < n:
            decay[j, 0] = math.exp(-(u_next - u) / tau_up)
            decay[j, 1] = math.exp(-(u_next - u) / tau_down)
        lo, hi = max(u, start), min(u_next, t)
        if hi <= lo:
            continue
        i0, i1 = slices_of(lo, hi, start, ds, slices)
        for i in range(i0, i1 + 1):
            a, b = slice_overlap(lo, hi, start, ds, i)
            if b <= a or pieces >= seg_record.shape[0]:
                continue
            lit, up = _shape(u, tau_up, a, b, duty, period)
            _, down = _shape(u, tau_down, a, b, duty, period)
            seg_record[pieces], seg_slice[pieces] = j, i
            seg_lit[pieces], seg_up[pieces], seg_down[pieces] = lit, up, down
            pieces += 1
    return pieces


@njit(cache=True, nogil=True)   # a window draws on a worker thread
def hold_light(times, targets, offset, gain, head, count, base, latch, tau_up, tau_down, duty, period, scale,
               t, start, ds, slices, off_y, frac_y, off_x, frac_x, instant, out):
    """Add the panel's light to ``out`` (see ``hw.scan_display.ScanDisplay._light``).

    ``times`` (H, K): start of each record's first pass; ``targets`` (H, K, W, 3): what
    its cells are driven to, the level ``offset + gain * target``, from ``latch`` seconds
    after the pass began; ``base`` (H, W, 3) the level at the oldest record's
    addressing; ``scale`` the light of a fully driven cell.
    """
    height, capacity, width = targets.shape[0], targets.shape[1], targets.shape[2]
    room = capacity + slices + 2 * capacity
    decay = np.zeros((capacity, 2))
    seg_record = np.zeros(room, dtype=np.int64)
    seg_slice = np.zeros(room, dtype=np.int64)
    seg_lit, seg_up, seg_down = np.zeros(room), np.zeros(room), np.zeros(room)
    acc = np.zeros((0 if instant else slices, width, 3))   # a row's light per slice, then splat_row
    for y in range(height):
        n = count[y]
        if n <= 0:
            continue
        first = (head[y] - n + 1) % capacity
        pieces = _row_shapes(times, y, first, n, capacity, latch, tau_up, tau_down, duty, period, t, start,
                             ds, slices, decay, seg_record, seg_slice, seg_lit, seg_up, seg_down)
        now = -1                           # the instant: which record holds at t, its decay so far, lit?
        now_up, now_down, lit_now = 0.0, 0.0, False
        if instant:
            for j in range(n):
                u = times[y, (first + j) % capacity] + latch
                if u <= t:
                    now = j
            if now >= 0:
                u = times[y, (first + now) % capacity] + latch
                now_up, now_down = math.exp(-(t - u) / tau_up), math.exp(-(t - u) / tau_down)
                lit_now = duty >= 1.0 or (t - u) % period < duty * period
        for x in range(width):
            for c in range(3):
                level = float(base[y, x, c])
                p = 0
                for j in range(n):
                    v = offset + gain * targets[y, (first + j) % capacity, x, c]
                    rising = v > level
                    if instant:
                        if j == now:
                            if lit_now:
                                out[y, x, c] += scale * (v + (level - v) * (now_up if rising else now_down))
                            break
                    else:
                        while p < pieces and seg_record[p] == j:
                            shape = seg_up[p] if rising else seg_down[p]
                            acc[seg_slice[p], x, c] += scale * (v * seg_lit[p] + (level - v) * shape)
                            p += 1
                    if j + 1 < n:
                        level = v + (level - v) * decay[j, 0 if rising else 1]
        if not instant:
            splat_row(out, y, acc, slices, off_y, frac_y, off_x, frac_x)


@njit(cache=True)
def fold_levels(rows, base, times, targets, offset, gain, head, count, tau_up, tau_down):
    """Forget the oldest record of each of ``rows``: ``base`` becomes the level at the
    next record's addressing.  Rows holding fewer than two records are left alone.

    (float32 and a select rather than a branch, over the row as one run of cells: the
    loop vectorises, three times faster than cell by cell.)"""
    height, capacity = targets.shape[0], targets.shape[1]
    for r in range(rows.shape[0]):
        y = rows[r]
        oldest, following = oldest_pair(y, height, head, count, capacity)
        if oldest < 0:
            continue
        dt = times[y, following] - times[y, oldest]           # the latch delay cancels
        up, down = np.float32(math.exp(-dt / tau_up)), np.float32(math.exp(-dt / tau_down))
        off, g = np.float32(offset), np.float32(gain)
        level_row = base[y].reshape(-1)
        target_row = targets[y, oldest].reshape(-1)
        for i in range(level_row.shape[0]):
            v = off + g * np.float32(target_row[i])
            level = level_row[i]
            rising = v + (level - v) * up
            falling = v + (level - v) * down
            level_row[i] = rising if v > level else falling


@njit(cache=True)
def multiplexed_targets(rows, beam_rgb, section_rows, select_voltage, dual_scan, horizontal, vertical, steepness,
                        black):
    """(n, W, 3) uint16: the transmission each cell of ``rows`` settles to, in 1/65535
    steps, on a passive matrix of ``section_rows`` rows per section (see
    ``hw.passive_matrix_lcd``).

    Voltages are in units of the data voltage; RMS squares over a frame: the select
    pulse ``select_voltage`` plus or minus the data, ``(s +- 1)**2``, for 1/N of it, the
    other rows' data ``1`` for the rest, frame-rate control mixing on and off in
    proportion to the drive.

    (Each row is one run of W x 3 cells; the rows' and columns' loads are integer sums
    of the drive bytes, the columns' crosstalk term is worked out once per frame, and
    the per-cell law is float32 multiplications by per-row constants, every squared
    voltage already divided by V_off's: the inner loops vectorise, eight times faster
    than float64 cell by cell.  Two bytes a cell, not four, halve the records' traffic.)
    """
    height, width = beam_rgb.shape[0], beam_rgb.shape[1]
    n, cells = section_rows, width * 3
    out = np.empty((rows.shape[0], width, 3), dtype=np.uint16)
    sections = 2 if dual_scan else 1
    column_on = np.zeros((sections, cells), dtype=np.int64)     # each column's drive bytes summed
    for y in range(height):
        acc, src = column_on[1 if dual_scan and y >= n else 0], beam_rgb[y].reshape(cells)
        for i in range(cells):
            acc[i] += src[i]
    s0 = select_voltage
    ideal_on, ideal_off = ((s0 + 1.0) ** 2 + n - 1) / n, ((s0 - 1.0) ** 2 + n - 1) / n
    crosstalk = np.empty((sections, cells), dtype=np.float32)   # each column's share of the other rows' data
    for section in range(sections):
        size = max(n if section == 0 else height - n, 1)
        for i in range(cells):
            share = column_on[section, i] / (255.0 * size)
            crosstalk[section, i] = vertical * share * (ideal_on - ideal_off) / ideal_off
    zero, one, two, three = np.float32(0.0), np.float32(1.0), np.float32(2.0), np.float32(3.0)
    slope = np.float32(1.0 / (steepness - 1.0))
    dark, span = np.float32(65535.0 * black), np.float32(65535.0 * (1.0 - black))
    for r in range(rows.shape[0]):
        y = rows[r]
        if not (0 <= y < height):
            continue
        src, dst = beam_rgb[y].reshape(cells), out[r].reshape(cells)
        column = crosstalk[1 if dual_scan and y >= n else 0]
        row_sum = 0
        for i in range(cells):
            row_sum += src[i]
        row_on = row_sum / (255.0 * cells)
        select = s0 * (1.0 - horizontal * row_on)        # the select pulse sags with the row's load
        on = ((select + 1.0) ** 2 + (n - 1)) / n
        off = ((select - 1.0) ** 2 + (n - 1)) / n
        # the drive is set so V_off sits at threshold: v2 is (V / V_off)**2
        v2_off, v2_per_byte = np.float32(off / ideal_off), np.float32((on - off) / (255.0 * ideal_off))
        for i in range(cells):
            v2 = v2_off + np.float32(src[i]) * v2_per_byte + column[i]
            u = (math.sqrt(max(v2, zero)) - one) * slope
            u = min(max(u, zero), one)                    # smoothstep
            dst[i] = np.uint16(dark + span * (u * u * (three - two * u)) + np.float32(0.5))
    return out
