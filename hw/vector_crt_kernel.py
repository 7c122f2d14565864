"""The vector CRT's compiled loops: beam energy into the phosphor, decay, the eye, glow, light pen.

``hw.vector_crt`` (the device) keeps the tube's state in float32 buffers of
(component, row, column); these loops read and write them.  Every index a loop uses is
checked at its entry (``segments_ok``) or as it goes: numba does not check bounds.
Beam coordinates become pixels through ``hw.beam.beam_to_pixel``, the mapping the
raster display processor and the display's beam overlay use too, compiled here.
The device imports this module, never the reverse.
"""

import math

import numpy as np
from numba import njit

from hw.beam import beam_to_pixel

_beam_to_pixel = njit(cache=True, inline="always")(beam_to_pixel)

_EXP_FLOOR = -700.0      # exp() of anything lower underflows float64: that light is gone
_BLOCK = 32              # pixels of a row the picture loops pass over at once while they are dark


@njit(cache=True)
def _clip_parameter(p0, d, lo, hi, s_lo, s_hi):
    """Liang-Barsky on one axis: narrow [s_lo, s_hi] to where p0 + s*d lies in [lo, hi)."""
    if d == 0.0:
        if p0 < lo or p0 >= hi:
            return 1.0, 0.0
        return s_lo, s_hi
    s_a = (lo - p0) / d
    s_b = (hi - p0) / d
    if s_a > s_b:
        s_a, s_b = s_b, s_a
    return max(s_lo, s_a), min(s_hi, s_b)


@njit(cache=True)
def _pattern_on(distance, lengths, count):
    """Is the beam on at ``distance`` beam units along a vector with this line pattern?"""
    if count == 0:
        return True
    period = 0.0
    for k in range(count):
        period += lengths[k]
    m = distance % period
    for k in range(count):
        if m < lengths[k]:
            return k % 2 == 0
        m -= lengths[k]
    return False


@njit(cache=True, nogil=True)
def segments_valid(x0, y0, x1, y1, t0, t1, intensity, linetype, offset, patterns):
    """Beam segments the tube can take: equal lengths, finite coordinates, times and
    offsets, t1 >= t0, intensity 0..7, a line type below ``patterns``.  One compiled pass
    (the tube checks every deposit with it)."""
    n = x0.size
    if (y0.size != n or x1.size != n or y1.size != n or t0.size != n or t1.size != n or intensity.size != n
            or linetype.size != n or offset.size != n):
        return False
    for j in range(n):
        if not (math.isfinite(x0[j]) and math.isfinite(y0[j]) and math.isfinite(x1[j]) and math.isfinite(y1[j])
                and math.isfinite(t0[j]) and math.isfinite(t1[j]) and math.isfinite(offset[j])):
            return False
        if t1[j] < t0[j] or not 0 <= intensity[j] <= 7 or not 0 <= linetype[j] < patterns:
            return False
    return True


@njit(cache=True)
def segments_ok(x0, y0, x1, y1, t0, t1, intensity, linetype, offset, energy, eye, taus, weights,
                pattern_lengths, pattern_counts, active):
    """Entry check of ``deposit_segments``: ``segments_valid``, and state buffers of one
    shape.  A hand-built ``hw.BeamSegments`` edited after it was checked cannot make the
    loop read outside its tables."""
    if eye.shape != energy.shape or taus.size != energy.shape[0] or weights.size != energy.shape[0]:
        return False
    if active.size != energy.shape[1] or pattern_lengths.shape[0] != pattern_counts.size:
        return False
    for k in range(pattern_counts.size):
        if not 0 <= pattern_counts[k] <= pattern_lengths.shape[1]:
            return False
    return segments_valid(x0, y0, x1, y1, t0, t1, intensity, linetype, offset, pattern_counts.size)


@njit(cache=True, inline="always")
def _near_tube(bx0, by0, bx1, by1, t0, t1, offset):
    """The part of a far-off segment near the tube (its times and pattern offset follow),
    so a deposit's sample arithmetic stays in exact integer range: (any left, x0, y0, x1,
    y1, t0, t1, offset, length)."""
    u_lo, u_hi = _clip_parameter(bx0, bx1 - bx0, -4096.0, 5120.0, 0.0, 1.0)
    u_lo, u_hi = _clip_parameter(by0, by1 - by0, -4096.0, 5120.0, u_lo, u_hi)
    length = math.hypot(bx1 - bx0, by1 - by0)
    return (u_lo <= u_hi, bx0 + u_lo * (bx1 - bx0), by0 + u_lo * (by1 - by0), bx0 + u_hi * (bx1 - bx0),
            by0 + u_hi * (by1 - by0), t0 + u_lo * (t1 - t0), t0 + u_hi * (t1 - t0), offset + u_lo * length,
            (u_hi - u_lo) * length)


@njit(cache=True, nogil=True)
def deposit_segments(x0, y0, x1, y1, t0, t1, intensity, linetype, offset, t_now, energy, eye,
                     taus, weights, eye_time, ref_speed, pattern_lengths, pattern_counts, active):
    """Add the beam energy of segments (all ended by ``t_now``) to the phosphor state at ``t_now``.

    Per output pixel the beam leaves energy = intensity/7 * (time it spends on the pixel)
    / (time a reference-speed beam spends crossing one pixel): a slow vector is brighter,
    a long fast one dimmer.  Component k keeps ``energy[k]`` (excitation, decaying with
    tau_k, emitting at energy/tau) and ``eye[k]`` (that emission low-passed by the eye
    with time constant ``eye_time``); a deposit made ``age`` seconds before t_now
    contributes q*w*exp(-age/tau) to energy and q*w*(exp(-age/tau) - exp(-age/T))/(tau - T)
    to eye.  The factors are stepped by one multiplication per sample.  Rows that
    receive light are marked in ``active``.  Returns False, touching nothing, if
    ``segments_ok`` refuses the input.
    """
    if not segments_ok(x0, y0, x1, y1, t0, t1, intensity, linetype, offset, energy, eye, taus, weights,
                       pattern_lengths, pattern_counts, active):
        return False
    height, width = energy.shape[1], energy.shape[2]
    pixel_units = 1024.0 / width                 # beam units per output pixel (x)
    ncomp = taus.size
    for j in range(x0.size):
        level = intensity[j]
        if level == 0:
            continue
        near, bx0, by0, bx1, by1, seg_t0, seg_t1, seg_offset, length = _near_tube(
            float(x0[j]), float(y0[j]), float(x1[j]), float(y1[j]), t0[j], t1[j], offset[j])
        if not near:
            continue
        # beam units -> output pixels (row 0 at the top of the tube), endpoints on pixel
        # centres, then one sample per pixel along the major axis (a DDA), so a line is
        # evenly bright at any output resolution
        cx0, cy0 = _beam_to_pixel(bx0, by0, width, height)
        cx1, cy1 = _beam_to_pixel(bx1, by1, width, height)
        px0, py0, px1, py1 = math.floor(cx0), math.floor(cy0), math.floor(cx1), math.floor(cy1)
        dx, dy = px1 - px0, py1 - py0
        steps = int(max(abs(dx), abs(dy)))
        n = steps + 1
        s_lo, s_hi = _clip_parameter(px0, dx, -0.5, width - 0.5, 0.0, 1.0)
        s_lo, s_hi = _clip_parameter(py0, dy, -0.5, height - 0.5, s_lo, s_hi)
        if s_lo > s_hi:
            continue                              # wholly off the face of the tube
        i_lo = int(math.ceil(s_lo * steps)) if steps else 0
        i_hi = int(math.floor(s_hi * steps)) if steps else 0
        duration = seg_t1 - seg_t0
        q = (level / 7.0) * (duration / n) * ref_speed / pixel_units
        dt = duration / steps if steps else 0.0
        lt = linetype[j]
        for k in range(ncomp):
            tau = taus[k]
            qk = q * weights[k]
            inv = 1.0 / (tau - eye_time)
            age0 = t_now - (seg_t0 + i_lo * dt)
            ea = -age0 / tau                      # exponent of the phosphor factor at sample i_lo
            eb = -age0 / eye_time                 # exponent of the eye factor
            da = dt / tau
            db = dt / eye_time
            fa = math.exp(ea) if ea > _EXP_FLOOR else 0.0
            fb = math.exp(eb) if eb > _EXP_FLOOR else 0.0
            ra = math.exp(da)
            rb = math.exp(db)
            for i in range(i_lo, i_hi + 1):
                if lt == 0 or _pattern_on(seg_offset + (i / steps if steps else 0.0) * length,
                                          pattern_lengths[lt], pattern_counts[lt]):
                    col = int(math.floor(px0 + (i / steps if steps else 0.0) * dx + 0.5))
                    row = int(math.floor(py0 + (i / steps if steps else 0.0) * dy + 0.5))
                    if 0 <= col < width and 0 <= row < height:
                        energy[k, row, col] += qk * fa
                        eye[k, row, col] += qk * (fa - fb) * inv
                        active[row] = True
                # step the factors to the next sample (and start them once above underflow)
                ea += da
                eb += db
                fa = fa * ra if fa > 0.0 else (math.exp(ea) if ea > _EXP_FLOOR else 0.0)
                fb = fb * rb if fb > 0.0 else (math.exp(eb) if eb > _EXP_FLOOR else 0.0)
    return True


@njit(cache=True, nogil=True)
def propagate_phosphor(energy, eye, taus, eye_time, elapsed, active):
    """Let ``elapsed`` seconds pass with the beam off.

    Per component: energy' = energy * a, eye' = eye * b + energy * (a - b) / (tau - T),
    with a = exp(-elapsed/tau), b = exp(-elapsed/T).  Only rows marked ``active`` hold
    light; a row whose light has all fallen below 1e-30 is marked dark (values that
    small are flushed to 0, which also keeps away from slow denormal arithmetic), so the
    cost follows what is lit.  The inner loop is branch-free, so it vectorises.
    """
    ncomp, height, width = energy.shape
    tiny = np.float32(1e-30)
    zero = np.float32(0.0)
    for k in range(ncomp):
        tau = taus[k]
        a = math.exp(-elapsed / tau) if elapsed / tau < -_EXP_FLOOR else 0.0
        b = math.exp(-elapsed / eye_time) if elapsed / eye_time < -_EXP_FLOOR else 0.0
        fa = np.float32(a)
        fb = np.float32(b)
        fc = np.float32((a - b) / (tau - eye_time))
        for r in range(height):
            if not active[r]:
                continue
            for q in range(width):
                e = energy[k, r, q]
                v = eye[k, r, q] * fb + e * fc
                e = e * fa
                energy[k, r, q] = e if e > tiny else zero
                eye[k, r, q] = v if v > tiny else zero
    for r in range(height):
        if active[r]:
            lit = False
            for k in range(ncomp):
                for q in range(width):
                    if eye[k, r, q] != zero or energy[k, r, q] != zero:
                        lit = True
                        break
                if lit:
                    break
            active[r] = lit


@njit(cache=True, nogil=True)
def _row_is_zero(bits, r):
    """Every value of row ``r`` of a picture seen as (h, n) uint32 bit patterns is +0.0."""
    row = bits[r]
    acc = np.uint32(0)
    for q in range(row.size):                   # an OR of the bit patterns, no branch: SIMD
        acc |= row[q]
    return acc == 0


@njit(cache=True, nogil=True)
def eye_image(eye, colours, gain, active, out):
    """Perceived RGB into ``out`` (height, width, 3): sum over components of colour * eye * gain.

    Dark rows are zero-filled without reading the state, and only where ``out`` is not
    zero already (a picture reused frame after frame is mostly dark rows that are still
    zero: reading them costs half what writing them does).  Returns False, touching
    nothing, unless the shapes agree.
    """
    ncomp, height, width = eye.shape
    if (colours.shape[0] != ncomp or colours.shape[1] < 3 or active.size != height or out.shape[0] != height
            or out.shape[1] != width or out.shape[2] != 3):
        return False
    c = colours * gain
    bits = out.reshape(height, width * 3).view(np.uint32) if out.flags.c_contiguous else None
    for r in range(height):
        if not active[r]:
            if bits is None or not _row_is_zero(bits, r):
                out[r, :, :] = 0.0
            continue
        for q in range(width):
            v = eye[0, r, q]
            out[r, q, 0] = v * c[0, 0]
            out[r, q, 1] = v * c[0, 1]
            out[r, q, 2] = v * c[0, 2]
        for k in range(1, ncomp):
            for q in range(width):
                v = eye[k, r, q]
                out[r, q, 0] += v * c[k, 0]
                out[r, q, 1] += v * c[k, 1]
                out[r, q, 2] += v * c[k, 2]
    return True


@njit(cache=True, nogil=True)
def eye_rgb8(eye, colours, light_gain, gain, active, binning, out):
    """``eye_image`` times ``gain``, clipped to 0..1 and quantised to uint8 in one pass:
    the same float32 arithmetic as ``np.clip(image * gain, 0, 1) * 255 + 0.5`` truncated,
    without the float picture.  With ``binning`` b > 1 each output pixel is the mean
    (integer division) of the quantised b x b tube pixels it covers, a camera with
    coarser pixels.  Dark rows are zero-filled.  Returns False, touching nothing, unless
    the shapes agree."""
    ncomp, height, width = eye.shape
    if (binning < 1 or colours.shape[0] != ncomp or colours.shape[1] < 3 or active.size != height
            or out.shape[0] * binning != height or out.shape[1] * binning != width or out.shape[2] != 3):
        return False
    c = colours * light_gain
    zero = np.float32(0.0)
    area = binning * binning
    totals = np.zeros((out.shape[1], 3), np.int64)
    bits = eye.reshape(ncomp * height, width).view(np.uint32) if eye.flags.c_contiguous else None
    for r in range(out.shape[0]):
        totals[:, :] = 0
        for dr in range(binning):
            row = r * binning + dr
            if not active[row]:
                continue
            for block in range(0, width, _BLOCK):
                end = min(block + _BLOCK, width)
                if bits is not None:           # most of a lit row is dark: thin lines on black,
                    lit = np.uint32(0)         # so a block of it is passed over when all its bits
                    for k in range(ncomp):     # are 0 (an OR, no branch: SIMD)
                        for col in range(block, end):
                            lit |= bits[k * height + row, col]
                    if lit == 0:
                        continue
                for col in range(block, end):
                    dark = True
                    for k in range(ncomp):
                        if eye[k, row, col] != zero:
                            dark = False
                            break
                    if dark:
                        continue
                    _add_quantised(eye, c, gain, row, col, col // binning, totals)
        for q in range(out.shape[1]):
            for ch in range(3):
                total = totals[q, ch]          # dark mostly: no integer division for those
                out[r, q, ch] = total // area if total else 0
    return True


@njit(cache=True, nogil=True, inline="always")
def _add_quantised(eye, c, gain, row, col, q, totals):
    """One tube pixel's colour, gained, clipped and quantised, added to ``totals[q]``."""
    ncomp = eye.shape[0]
    one = np.float32(1.0)
    zero = np.float32(0.0)
    scale = np.float32(255.0)
    half = np.float32(0.5)
    for ch in range(3):
        v = eye[0, row, col] * c[0, ch]
        for k in range(1, ncomp):
            v += eye[k, row, col] * c[k, ch]
        v = min(max(v * gain, zero), one)
        totals[q, ch] += np.uint8(v * scale + half)


@njit(cache=True, nogil=True)
def add_glow(img, kernel, strength):
    """Add ``strength`` times the separable blur of ``img`` ((h, w, 3) float32) to it, in place.

    Per channel: a blur along each row into float64, then along each column, each pass
    spreading every non-zero value over its neighbours (zero outside the picture); the
    result rounded to float32 and added.  Only the runs of each row that the row blur
    reached are walked by the column pass (a vector picture is thin lines on black: a
    border alone would make a row's whole width its span), and the column pass runs
    along memory; every sum still takes its terms in the same order.
    """
    height, width = img.shape[0], img.shape[1]
    radius = kernel.size // 2
    rows = np.zeros((height, width), np.float64)
    both = np.zeros((height, width), np.float64)
    runs = np.empty((height, width + 2), np.int64)   # per row: start, end, ... of its runs (at most (width + 1) / 2)
    nruns = np.zeros(height, np.int64)
    out_lo = np.empty(height, np.int64)      # the columns [out_lo, out_hi) of a row the glow reaches
    out_hi = np.empty(height, np.int64)
    for ch in range(img.shape[2]):
        for r in range(height):
            out_lo[r], out_hi[r] = width, 0
            n, end = 0, -1                   # runs found in this row, the end of the last one
            for q in range(width):
                v = np.float64(img[r, q, ch])
                if v == 0.0:
                    continue
                a, b = max(q - radius, 0), min(q + radius + 1, width)
                if n and a <= end:           # reaches the last run: it grows
                    end = b
                    runs[r, 2 * n - 1] = end
                else:                        # a new run (at most one per 2 * radius + 1 columns)
                    runs[r, 2 * n], runs[r, 2 * n + 1], end = a, b, b
                    n += 1
                for k in range(kernel.size):
                    c = q + k - radius
                    if 0 <= c < width:
                        rows[r, c] += v * kernel[k]
            nruns[r] = n
        for r in range(height):
            n = nruns[r]
            if n == 0:
                continue
            a, b = runs[r, 0], runs[r, 2 * n - 1]
            for k in range(kernel.size):
                rr = r + k - radius
                if not 0 <= rr < height:
                    continue
                out_lo[rr] = min(out_lo[rr], a)
                out_hi[rr] = max(out_hi[rr], b)
                w = kernel[k]
                for j in range(n):
                    # branch-free (it vectorises): adding 0 * w leaves a sum of light as it is
                    for q in range(runs[r, 2 * j], runs[r, 2 * j + 1]):
                        both[rr, q] += rows[r, q] * w
            for j in range(n):
                for q in range(runs[r, 2 * j], runs[r, 2 * j + 1]):
                    rows[r, q] = 0.0         # ready for the next channel
        for r in range(height):
            for q in range(out_lo[r], out_hi[r]):
                img[r, q, ch] += np.float32(strength * both[r, q])
                both[r, q] = 0.0


@njit(cache=True, nogil=True)
def light_rgb8(light, gain, binning, out):
    """``light`` ((h, w, 3) float32) times ``gain``, clipped to 0..1 and quantised to uint8
    into ``out``, binned as ``eye_rgb8`` does: the float32 arithmetic of
    ``np.clip(light * gain, 0, 1) * 255 + 0.5`` truncated, in one pass, no temporaries.
    Returns False, touching nothing, unless the shapes agree."""
    height, width = light.shape[0], light.shape[1]
    if (binning < 1 or light.shape[2] != 3 or out.shape[0] * binning != height or out.shape[1] * binning != width
            or out.shape[2] != 3):
        return False
    one = np.float32(1.0)
    zero = np.float32(0.0)
    scale = np.float32(255.0)
    half = np.float32(0.5)
    area = binning * binning
    totals = np.zeros((out.shape[1], 3), np.int64)
    for r in range(out.shape[0]):
        totals[:, :] = 0
        for dr in range(binning):
            row = r * binning + dr
            for col in range(width):
                for ch in range(3):
                    v = min(max(light[row, col, ch] * gain, zero), one)
                    totals[col // binning, ch] += np.uint8(v * scale + half)
        for q in range(out.shape[1]):
            for ch in range(3):
                total = totals[q, ch]
                out[r, q, ch] = total // area if total else 0
    return True


@njit(cache=True)
def first_pen_hit(x0, y0, x1, y1, t0, t1, intensity, px, py, radius, since):
    """Index and time of the first lit segment whose beam passes within ``radius`` of the pen.

    The pen's photocell fires when the beam comes under it, so the answer is the moment
    the beam enters the pen's circle (smallest s with |P(s) - pen| <= radius), in time
    order: the hardware's timing, not a search for the nearest line.
    """
    r2 = radius * radius
    for j in range(x0.size):
        if intensity[j] == 0 or t1[j] < since:
            continue
        ax = x0[j] - px
        ay = y0[j] - py
        dx = x1[j] - x0[j]
        dy = y1[j] - y0[j]
        c = ax * ax + ay * ay - r2
        if c <= 0.0:
            s = 0.0
        else:
            a = dx * dx + dy * dy
            if a == 0.0:
                continue
            b = ax * dx + ay * dy
            disc = b * b - a * c
            if disc < 0.0:
                continue
            s = (-b - math.sqrt(disc)) / a
            if s < 0.0 or s > 1.0:
                continue
        t = t0[j] + s * (t1[j] - t0[j])
        if t >= since:
            return j, t
    return -1, 0.0
