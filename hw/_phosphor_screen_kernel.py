"""The compiled law of light of a phosphor screen fed by the raster scan (impulse light).

Every pass of the beam excites the phosphor at pixel x of a row at ``h = T + x * tp``
(T the pass's start, tp the pixel period) by the drive d of the component's gun; the
excitation then decays as ``exp(-(s - h) / tau)`` and adds up over passes:
``X(s) = sum over passes h <= s of d * exp(-(s - h) / tau)``.  A record stands for its
first pass and its repeats one frame period P apart, so the N passes of one record up
to an instant form a geometric series, summed in closed form:
``sum_{m<N} exp(-(s - h_m)/tau) = exp(-(s - h_{N-1})/tau) * (1 - q**N) / (1 - q)``,
``q = exp(-P/tau)`` (``expm1`` keeps it exact when q is near 1, a long phosphor).

The light of an exposure window needs no walk through it: since ``dX/ds = -X/tau``
between passes and X jumps by d at each, ``integral of X over (a, b] =
tau * (X(a) - X(b) + sum of the drives of the passes in (a, b])``.  So each slice of the
window costs the excitation at its two ends.

Speed: along a row, pixel x is hit ``x * tp`` later than pixel 0, so
``exp(-(e - h)/tau) = exp(-(e - h_0)/tau) * exp(x * tp / tau)``: the first factor is
worked out once per row, record and slice end, the second is a table per column.  To
keep the table finite (``exp(709)`` overflows) a row is cut into blocks at most
``30 tau / tp`` pixels wide, each with its own reference column; on a slow teaching
mode that is one pixel per block and the loop is the plain per-pixel formula.  Records
whose light has decayed below ``_NEGLIGIBLE`` at a slice end are skipped there, and a
pass inside a slice adds nothing to the excitation at the slice's end once it is
``_FADED`` e-folds old (a short phosphor: P22's green and blue decay with 26 and 17 us).

``excitation`` (H, W, C) holds, per pixel and component, the excitation just before the
oldest kept record's first pass: what the forgotten records left (``fold_excitation``).
Every ring slot read is ``(first + j) % K`` with j < count[y] <= K; every output index is
checked against the image before the write.
"""

import math

import numpy as np
from numba import njit

from ._scan_display_kernel import oldest_pair, splat_row

_NEGLIGIBLE = 1e-12    # light far below one 8-bit level (4e-3): a record that has faded out
_BLOCK_EXPONENT = 30.0
_FADED = -math.log(_NEGLIGIBLE * 1e-4)   # e-folds after which a pass's light is 1e-16 of it: none


@njit(cache=True)
def _repeats(m, period, tau):
    """(1 - q**m) / (1 - q) for q = exp(-period / tau): m passes' worth of a unit pass."""
    if m <= 0:
        return 0.0
    denominator = math.expm1(-period / tau)
    if denominator == 0.0:
        return float(m)
    return math.expm1(-m * period / tau) / denominator


@njit(cache=True, inline="always")
def _drive(rgb, y, k, x, gun):
    if gun < 0:   # a monochrome tube: the beam current follows the signal's luma (Rec. 601)
        return (0.299 * rgb[y, k, x, 0] + 0.587 * rgb[y, k, x, 1] + 0.114 * rgb[y, k, x, 2]) / 255.0
    return rgb[y, k, x, gun] / 255.0


@njit(cache=True, inline="always")
def _clip(value, total):
    return 0 if value < 0 else (total if value > total else value)


@njit(cache=True)
def _block_tables(times, y, first, n, capacity, x0, columns, pixel_period, period, tau, bounds, big,
                  count_hi, count_lo, switch, g_hi, g_lo, active, active_count, decay):
    """For one block of row y (``columns`` wide from column x0): per slice end e
    (``bounds``) and record j, the passes counted up to e at column x0 (``count_hi``; from
    column ``switch`` on, ``count_lo``, one fewer); at the first end only, G =
    exp(-(e - h_last)/tau) * repeats relative to column x0 for both counts,
    ``active[0, :active_count[0]]`` the records whose light still matters there and
    ``decay[0]`` the forgotten records' decay to it."""
    reference = times[y, first] + x0 * pixel_period
    growth = math.exp((columns - 1) * pixel_period / tau)
    for b in range(bounds.shape[0]):
        e = bounds[b]
        decay[b] = math.exp(-max(e - reference, 0.0) / tau)
        active_count[b] = 0
        for j in range(n):
            k = (first + j) % capacity
            t0 = times[y, k]
            total = big if j + 1 == n else int(round((times[y, (k + 1) % capacity] - t0) / period))
            since = e - t0 - x0 * pixel_period
            raw = int(math.floor(since / period + 1e-9)) + 1
            count_hi[b, j], count_lo[b, j] = _clip(raw, total), _clip(raw - 1, total)
            # the count drops by one at the first column hit after e - (raw - 1) P
            switch[b, j] = x0 + int(math.floor((since - (raw - 1 - 1e-9) * period) / pixel_period)) + 1
            if b > 0:
                continue        # later slice ends step on from the first: their counts are enough
            hi, lo = count_hi[b, j], count_lo[b, j]
            g_hi[b, j] = 0.0 if hi < 1 else math.exp(-(since - (hi - 1) * period) / tau) * _repeats(hi, period, tau)
            g_lo[b, j] = 0.0 if lo < 1 else math.exp(-(since - (lo - 1) * period) / tau) * _repeats(lo, period, tau)
            if max(g_hi[b, j], g_lo[b, j]) * growth > _NEGLIGIBLE:
                active[b, active_count[b]] = j
                active_count[b] += 1


@njit(cache=True, nogil=True)   # a window draws on a worker thread
def phosphor_light(times, rgb, head, count, excitation, pixel_period, period, guns, weights, taus, tints,
                   t, start, ds, slices, off_y, frac_y, off_x, frac_x, instant, out):
    """Add the screen's light to ``out`` (see ``hw.scan_display.ScanDisplay._light``).

    The instant light of a component is ``weight * X(t) * tint`` (1.0 just after a full
    hit); a window's integral is scaled by ``P / tau`` so a spot refreshed every frame
    averages ``weight * tint``, the same scale as the panels.
    """
    height, capacity, width = rgb.shape[0], rgb.shape[1], rgb.shape[2]
    ends = 1 if instant else slices + 1
    bounds = np.full(ends, t)                         # the instant, or the slices' ends up to t
    for b in range(ends - 1):
        bounds[b] = start + b * ds
    big = 1 << 40                                     # the newest record repeats up to now
    count_hi = np.zeros((ends, capacity), dtype=np.int64)
    count_lo = np.zeros((ends, capacity), dtype=np.int64)
    switch = np.zeros((ends, capacity), dtype=np.int64)
    g_hi, g_lo = np.zeros((ends, capacity)), np.zeros((ends, capacity))
    active = np.zeros((ends, capacity), dtype=np.int64)
    active_count = np.zeros(ends, dtype=np.int64)
    decay = np.zeros(ends)
    step = np.zeros(max(ends - 1, 1))
    drives = np.zeros((capacity, width))
    passing = np.zeros((ends, capacity), dtype=np.int64)
    passing_count = np.zeros(ends, dtype=np.int64)
    acc = np.zeros((0 if instant else slices, width, 3))   # a row's light per slice, then splat_row
    for c in range(guns.shape[0]):
        tau, gun, weight = taus[c], guns[c], weights[c]
        block = max(1, min(width, int(_BLOCK_EXPONENT * tau / pixel_period)))
        column = np.exp(np.arange(block) * pixel_period / tau)
        for i in range(ends - 1):
            step[i] = math.exp(-(bounds[i + 1] - bounds[i]) / tau)
        for y in range(height):
            n = count[y]
            if n <= 0:
                continue
            first = (head[y] - n + 1) % capacity
            for j in range(n):           # each record's drive of this component, column by column
                k = (first + j) % capacity
                for x in range(width):
                    drives[j, x] = _drive(rgb, y, k, x, gun)
            for x0 in range(0, width, block):
                x1 = min(x0 + block, width)
                _block_tables(times, y, first, n, capacity, x0, x1 - x0, pixel_period, period, tau, bounds, big,
                              count_hi, count_lo, switch, g_hi, g_lo, active, active_count, decay)
                if not instant:
                    _passing(n, slices, count_hi, count_lo, switch, passing, passing_count)
                for x in range(x0, x1):
                    # the excitation at the window's start (or the instant): every record's passes
                    level = excitation[y, x, c] * decay[0]
                    for a in range(active_count[0]):
                        j = active[0, a]
                        level += drives[j, x] * (g_hi[0, j] if x < switch[0, j] else g_lo[0, j])
                    excited = level * column[x - x0]
                    if instant:
                        for channel in range(3):
                            out[y, x, channel] += weight * excited * tints[c, channel]
                        continue
                    for i in range(slices):
                        # to the slice's end: the decay, and the passes within (bound i, bound i + 1]
                        after_end = excited * step[i]
                        hits = 0.0
                        for a in range(passing_count[i]):
                            j = passing[i, a]
                            before = count_hi[i, j] if x < switch[i, j] else count_lo[i, j]
                            after = count_hi[i + 1, j] if x < switch[i + 1, j] else count_lo[i + 1, j]
                            for m in range(before, after):
                                age = (bounds[i + 1] - (times[y, (first + j) % capacity] + x * pixel_period
                                                        + m * period)) / tau
                                hits += drives[j, x]
                                if age < _FADED:        # what is left of the pass at the slice's end
                                    after_end += drives[j, x] * math.exp(-age)
                        amount = (excited - after_end + hits) * weight * period
                        excited = after_end
                        for channel in range(3):
                            if tints[c, channel] != 0.0:     # a gun's own picture has one channel
                                acc[i, x, channel] += amount * tints[c, channel]
            if not instant:
                splat_row(out, y, acc, slices, off_y, frac_y, off_x, frac_x)


@njit(cache=True)
def _passing(n, slices, count_hi, count_lo, switch, passing, passing_count):
    """Per slice: the records with a pass inside it at some column of the block."""
    for i in range(slices):
        passing_count[i] = 0
        for j in range(n):
            if count_hi[i + 1, j] != count_hi[i, j] or count_lo[i + 1, j] != count_lo[i, j] \
                    or switch[i + 1, j] != switch[i, j]:
                passing[i, passing_count[i]] = j
                passing_count[i] += 1


@njit(cache=True)
def fold_excitation(rows, excitation, times, rgb, head, count, period, guns, taus):
    """Forget the oldest record of each of ``rows``: ``excitation`` becomes the excitation
    just before the next record's first pass.  Both records hit column x at ``x * tp``
    after their start, so the decays are the same along the row: worked out once per row.
    Rows holding fewer than two records are left alone."""
    height, capacity, width = rgb.shape[0], rgb.shape[1], rgb.shape[2]
    components = guns.shape[0]
    keep = np.zeros(components)
    add = np.zeros(components)
    for r in range(rows.shape[0]):
        y = rows[r]
        oldest, following = oldest_pair(y, height, head, count, capacity)
        if oldest < 0:
            continue
        gap = times[y, following] - times[y, oldest]
        passes = int(round(gap / period))
        last = gap - (passes - 1) * period             # from the oldest record's last repeat
        for c in range(components):
            keep[c] = math.exp(-gap / taus[c])
            add[c] = math.exp(-last / taus[c]) * _repeats(passes, period, taus[c])
        for x in range(width):            # (per column: the drive is the record's, the factors the row's)
            for c in range(components):
                excitation[y, x, c] = excitation[y, x, c] * keep[c] + _drive(rgb, y, oldest, x, guns[c]) * add[c]
