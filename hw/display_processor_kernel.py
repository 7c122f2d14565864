"""The display processor's register layout and its compiled microcode loop.

The one definition of the processor's state: ``hw.display_processor`` (the device)
keeps its registers in two small arrays, indexed by the names below, so the loop can
stop at any instant and resume; this module owns the layout and the loop that runs it.
The device imports this module, never the reverse (docs/architecture.md, "Kernels": a
device owns its register layout and its compiled kernel, defined once).

Integer registers (``INT_REGISTERS``)::

    PC          address of the next instruction to fetch
    INTENSITY   beam intensity 0..7          LINETYPE   line pattern 0..3
    BLINK       blink on/off                 NAME       name register (light pen)
    SP          stack pointer                FRAMES     HALT/SYNC executed since reset
    ERROR       fault code (OK = running)    ERROR_ADDR address of the fault
    MODE        what ends the operation in flight (FETCH, TEXT, RESTART, RESUME)
    IADDR       address of the instruction executing
    TEXT_I, TEXT_N, TEXT_STEP  character generator: character, count, stroke
    BUSY        a beam operation is in flight
    VIS_MOTION, VIS_DWELL      its sweep / its dwell lights the tube
    DETAIL      what the fault was about (a jump target, the word, a character code)
    FETCHES     instructions fetched since reset
    COLOR       colour register 0..3 (a beam-penetration tube's voltage step: RED .. GREEN)

Float registers (``FLOAT_REGISTERS``): TIME, the beam X, Y, the operation in flight
(T_M0 sweep start, T_M1 sweep end, T_END end, FX0/FY0 -> FX1/FY1 its path, EMITTED how
far it has been emitted), FRAME_START, PREV_FRAME_START, PASS_TIME, the character
generator's CURSOR_X, CURSOR_Y and SCALE.

Parameters (``PARAMETERS``): FETCH_TIME, SETTLE_TIME, SPEED, DWELL_UNIT, STROKE_TIME,
SYNC_HZ (0 = free running), BLINK_HZ, WATCHDOG, and from COLOR_WAIT on the 4 x 4 waits
of a COLOR instruction, P[COLOR_WAIT + 4 * old + new] seconds from colour ``old`` to
``new`` (the high voltage of a penetration tube slewing and settling; all 0 for a
monochrome tube).

The loop (``run``) makes every instruction one *beam operation*: stand still until
T_M0 (fetch and settling), sweep from (FX0, FY0) to (FX1, FY1) until T_M1 (beam on for
a draw), dwell until T_END (beam on for a point).  An operation still in flight when a
run stops is emitted up to that instant and finished by the next call, so a run may
stop at any instant.  Registers live in locals there (the compiler keeps them in
machine registers) and go back to the arrays on exit; the steps are inlined helpers,
except the emission of the operation in flight, which as one made the loop three times
slower (measured: 0.6 -> 1.9 ms a refresh of a 10,000-vector file).

Imported on first use of a display processor (numba comes with it), so ``import hw``
stays fast.
"""

import math

import numpy as np
from numba import njit

from hw.displayfile import BY_MNEMONIC, COLORS

INT_REGISTERS = ("PC", "INTENSITY", "LINETYPE", "BLINK", "NAME", "SP", "FRAMES", "ERROR", "ERROR_ADDR", "MODE",
                 "IADDR", "TEXT_I", "TEXT_N", "TEXT_STEP", "BUSY", "VIS_MOTION", "VIS_DWELL", "DETAIL", "FETCHES", "COLOR")
FLOAT_REGISTERS = ("TIME", "X", "Y", "T_M0", "T_M1", "T_END", "FX0", "FY0", "FX1", "FY1", "EMITTED", "FRAME_START",
                   "PREV_FRAME_START", "PASS_TIME", "CURSOR_X", "CURSOR_Y", "SCALE")
N_COLORS = len(COLORS)    # colour register values
PARAMETERS = ("FETCH_TIME", "SETTLE_TIME", "SPEED", "DWELL_UNIT", "STROKE_TIME", "SYNC_HZ", "BLINK_HZ", "WATCHDOG") + \
    tuple(f"COLOR_WAIT_{a}{b}" for a in range(N_COLORS) for b in range(N_COLORS))

(PC, INTENSITY, LINETYPE, BLINK, NAME, SP, FRAMES, ERROR, ERROR_ADDR, MODE, IADDR,
 TEXT_I, TEXT_N, TEXT_STEP, BUSY, VIS_MOTION, VIS_DWELL, DETAIL, FETCHES, COLOR) = range(len(INT_REGISTERS))
(TIME, X, Y, T_M0, T_M1, T_END, FX0, FY0, FX1, FY1, EMITTED, FRAME_START,
 PREV_FRAME_START, PASS_TIME, CURSOR_X, CURSOR_Y, SCALE) = range(len(FLOAT_REGISTERS))
(FETCH_TIME, SETTLE_TIME, SPEED, DWELL_UNIT, STROKE_TIME, SYNC_HZ, BLINK_HZ, WATCHDOG, COLOR_WAIT) = range(9)
N_INT, N_FLOAT, N_PARAMETERS = len(INT_REGISTERS), len(FLOAT_REGISTERS), len(PARAMETERS)

# Modes: what happens when the operation in flight completes.
M_FETCH, M_TEXT, M_RESTART, M_RESUME = range(4)
MODE_NAMES = ("fetch", "text", "wait (HALT)", "wait (SYNC)")
# Fault codes the loop leaves in ERROR (the device words the messages).
(OK, E_OPCODE, E_BADWORD, E_END, E_JUMP, E_OVERFLOW, E_UNDERFLOW, E_WATCHDOG, E_TEXT) = range(9)
FONT_CODES = 128          # character codes the stroke font tables cover (ASCII)

# Opcodes as compile-time constants, from the one opcode table.
MOVE, LINE, MOVER, LINER, POINT, TEXT = (BY_MNEMONIC[m].code for m in ("MOVE", "LINE", "MOVER", "LINER", "POINT", "TEXT"))
SET_INTENSITY, SET_LINETYPE, SET_BLINK, SET_NAME, SET_COLOR = (BY_MNEMONIC[m].code for m in
                                                          ("INTENSITY", "LINETYPE", "BLINK", "NAME", "COLOR"))
JUMP, CALL, RET, HALT, SYNC = (BY_MNEMONIC[m].code for m in ("JUMP", "CALL", "RET", "HALT", "SYNC"))
MOTIONS = (MOVE, LINE, POINT, MOVER, LINER)
ATTRIBUTES = (SET_INTENSITY, SET_LINETYPE, SET_BLINK, SET_NAME, SET_COLOR)
CONTROLS = (JUMP, CALL, RET)


@njit(cache=True)
def _beam_on(intensity, blink, t, blink_hz):
    """The beam is unblanked when the intensity is > 0 and the blink clock (if used) is in its on half."""
    if intensity == 0:
        return False
    return blink == 0 or math.floor(t * blink_hz * 2.0) % 2 == 0


@njit(cache=True)
def _next_tick(t, sync_hz):
    """First tick of the refresh clock at or after t (free running: t itself)."""
    if sync_hz <= 0.0:
        return t
    k = math.ceil(t * sync_hz - 1e-9)     # a pass ending within ~1e-9 of a period of a tick makes it
    return max(t, k / sync_hz)


@njit(cache=True)
def layout_ok(words, op, size, operands, font_off, font_ent, char_sizes, R, F, stack, P, seg):
    """Entry check of ``run``: every array has the shape the loop indexes, the registers
    that index arrays are in range, the font tables stay inside themselves, the twelve
    segment buffers are as long as each other.  numba does not check bounds, so the loop
    may index only what this has checked (and what it checks itself as it goes: pc,
    jump targets, text words, character codes)."""
    cap = seg[0].size
    for length in (seg[1].size, seg[2].size, seg[3].size, seg[4].size, seg[5].size, seg[6].size, seg[7].size,
                   seg[8].size, seg[9].size, seg[10].size, seg[11].size):
        if length != cap:
            return False
    nmem = op.size
    if words.size != nmem or size.size != nmem or operands.shape[0] < 3 or operands.shape[1] != nmem:
        return False
    if R.size != N_INT or F.size != N_FLOAT or P.size < N_PARAMETERS:     # the loop unpacks R and F
        return False
    if font_off.size != FONT_CODES + 1 or font_ent.shape[1] < 3 or char_sizes.size < 8:
        return False
    if font_off[0] < 0 or font_off[FONT_CODES] > font_ent.shape[0]:
        return False
    for c in range(FONT_CODES):
        if font_off[c + 1] < font_off[c]:
            return False
    if not 0 <= R[SP] <= stack.size or not 0 <= R[MODE] <= M_RESUME:
        return False
    if R[IADDR] < 0 or R[TEXT_I] < 0 or R[TEXT_STEP] < 0 or not 0 <= R[COLOR] < N_COLORS:
        return False
    return True


@njit(cache=True)
def _emit(n, a, b, t_m0, t_m1, fx0, fy0, fx1, fy1, intensity, linetype, iaddr, name, color, seg):
    """Write the part [a, b] of the sweep (fx0, fy0) -> (fx1, fy1) over [t_m0, t_m1] as
    segment n of ``seg`` (x0, y0, x1, y1, t0, t1, intensity, linetype, address, name,
    offset, color: ``hw.beam.BeamSegments``' fields); a dwell when t_m0 == t_m1 and the
    ends coincide.  Returns n + 1."""
    dx = fx1 - fx0
    dy = fy1 - fy0
    s0 = (a - t_m0) / (t_m1 - t_m0) if t_m1 > t_m0 else 1.0
    s1 = (b - t_m0) / (t_m1 - t_m0) if t_m1 > t_m0 else 1.0
    seg[0][n], seg[1][n] = fx0 + s0 * dx, fy0 + s0 * dy
    seg[2][n], seg[3][n] = fx0 + s1 * dx, fy0 + s1 * dy
    seg[4][n], seg[5][n] = a, b
    seg[6][n], seg[7][n], seg[8][n], seg[9][n] = intensity, linetype, iaddr, name
    seg[10][n] = s0 * math.hypot(dx, dy) if t_m1 > t_m0 else 0.0   # where the line pattern resumes
    seg[11][n] = color
    return n + 1


@njit(cache=True, inline="always")
def _text_stroke(words, nmem, font_off, font_ent, iaddr, text_i, text_n, text_step, cursor_x, cursor_y, scale):
    """The character generator's next stroke of a TEXT at ``iaddr``: it reads its
    characters from memory as it goes, so a word patched (or cut off) under a TEXT in
    progress is checked here, at the stroke that reads it.

    Returns (kind, detail, text_i, text_step, cursor_x, cursor_y, x, y, pen_down): kind 0
    a stroke to (x, y), 1 a code without a glyph (skipped), 2 a fault (detail: the code,
    or -1 for a word past the end of memory), 3 the text is done."""
    if text_i >= text_n:
        return 3, 0, text_i, text_step, cursor_x, cursor_y, cursor_x, cursor_y, False
    address = iaddr + 1 + text_i // 2
    if address >= nmem:
        return 2, -1, text_i, text_step, cursor_x, cursor_y, cursor_x, cursor_y, False
    w = words[address]
    ch = (w >> 8) if text_i % 2 == 0 else (w & 0xFF)
    if ch >= FONT_CODES:
        return 2, ch, text_i, text_step, cursor_x, cursor_y, cursor_x, cursor_y, False
    first = font_off[ch]
    count = font_off[ch + 1] - first
    if count == 0:                     # no glyph (decoding lets printable codes only)
        return 1, 0, text_i + 1, text_step, cursor_x, cursor_y, cursor_x, cursor_y, False
    if text_step >= count:             # the character changed under the generator: restart it
        text_step = 0
    e = first + text_step
    x = cursor_x + scale * font_ent[e, 0]
    y = cursor_y + scale * font_ent[e, 1]
    pen_down = font_ent[e, 2] > 0.0
    text_step += 1
    if text_step >= count:             # that was the pen-up move to the next cell
        text_i += 1
        text_step = 0
        cursor_x = x
        cursor_y = y
    return 0, 0, text_i, text_step, cursor_x, cursor_y, x, y, pen_down


@njit(cache=True, inline="always")
def _control(code, target, pc, sp, stack, nmem, detail):
    """JUMP, CALL and RET: returns (fault, detail, pc, sp), fault OK when the flow moved;
    ``detail`` becomes the target of a jump outside memory."""
    if code == RET:
        if sp <= 0:
            return E_UNDERFLOW, detail, pc, sp
        return OK, detail, stack[sp - 1], sp - 1
    if target < 0 or target >= nmem:
        return E_JUMP, target, pc, sp
    if code == CALL:
        if sp >= stack.size:
            return E_OVERFLOW, detail, pc, sp
        stack[sp] = pc
        sp += 1
    return OK, detail, target, sp


@njit(cache=True, inline="always")
def _motion(code, a_op, b_op, dwell, x, y, t1, settle, speed, dwell_unit, intensity, blink, blink_hz):
    """MOVE, LINE, MOVER, LINER, POINT from the beam at (x, y), fetched by ``t1``: the target,
    the sweep's start and end (settling, then the length at the deflection speed), the
    end of the dwell, and whether the sweep and the dwell are lit (the beam is unblanked
    once it has settled).  Returns (fx1, fy1, t_m0, t_m1, t_end, vis_m, vis_d)."""
    on = _beam_on(intensity, blink, t1 + settle, blink_hz)
    if code == MOVER or code == LINER:
        fx1, fy1 = x + a_op, y + b_op
    else:
        fx1, fy1 = float(a_op), float(b_op)
    t_m0 = t1 + settle
    t_m1 = t_m0 + math.hypot(fx1 - x, fy1 - y) / speed
    t_end, vis_m, vis_d = t_m1, 0, 0
    if code == POINT:
        t_end = t_m1 + dwell * dwell_unit
        vis_d = 1 if on and t_end > t_m1 else 0
    elif code == LINE or code == LINER:
        vis_m = 1 if on else 0
    return fx1, fy1, t_m0, t_m1, t_end, vis_m, vis_d


@njit(cache=True, inline="always")
def _attribute(code, a_op, intensity, linetype, blink, name, color, t1, P):
    """INTENSITY, LINETYPE, BLINK, NAME, COLOR: the registers after it, and the end of the
    operation (a COLOR waits, beam blanked, while the high voltage slews and settles).
    Returns (intensity, linetype, blink, name, color, t_end)."""
    t_end = t1
    if code == SET_INTENSITY:
        intensity = a_op
    elif code == SET_LINETYPE:
        linetype = a_op
    elif code == SET_BLINK:
        blink = a_op
    elif code == SET_NAME:
        name = a_op
    elif 0 <= a_op < N_COLORS:             # SET_COLOR (a 2-bit field: always in range)
        t_end = t1 + P[COLOR_WAIT + N_COLORS * color + a_op]
        color = a_op
    return intensity, linetype, blink, name, color, t_end


@njit(cache=True, inline="always")
def _fetch_fault(t, frame_start, watchdog, pc, nmem, op, operands, words, char_sizes, detail):
    """What stops a fetch at ``pc`` before it executes: (fault, detail), OK when none."""
    if t - frame_start > watchdog:
        return E_WATCHDOG, detail
    if pc < 0 or pc >= nmem:
        return E_END, detail
    if op[pc] < 0:                          # a word that does not decode: its fault code
        return -op[pc], words[pc]
    if op[pc] == TEXT and not 0 <= operands[0, pc] < char_sizes.size:
        return E_BADWORD, words[pc]         # a character size the generator does not have
    return OK, detail


@njit(cache=True)
def run(words, op, size, operands, font_off, font_ent, char_sizes, R, F, stack, P, target, frame_limit,
        fetch_limit, seg):
    """The microcode loop (module docstring): run until time ``target``, the buffers ``seg`` (``_emit``) are
    full, ``frame_limit`` frames have ended or ``fetch_limit`` instructions have been fetched and finished
    (limits < 0: none).  Returns (segments written, full?); (-1, False), touching nothing, if refused."""
    if not layout_ok(words, op, size, operands, font_off, font_ent, char_sizes, R, F, stack, P, seg):
        return -1, False
    fetch, settle, speed, dwell_unit, stroke_t, sync_hz, blink_hz, watchdog = P[:COLOR_WAIT]   # PARAMETERS, in order
    nmem, cap = op.size, seg[0].size
    (pc, intensity, linetype, blink, name, sp, frames, err, err_addr, mode, iaddr, text_i, text_n, text_step,
     busy, vis_m, vis_d, detail, fetches, color) = R                      # INT_REGISTERS, in order
    (t, x, y, t_m0, t_m1, t_end, fx0, fy0, fx1, fy1, emitted, frame_start, prev_frame_start, pass_time,
     cursor_x, cursor_y, scale) = F                                       # FLOAT_REGISTERS, in order
    n, full = 0, False
    while True:
        if busy == 1:                  # ---- the operation in flight: emit its visible part up to t_stop
            full = n + 2 > cap
            if full:
                break
            t_stop = min(t_end, target)
            if vis_m == 1 and t_m1 > t_m0:
                a, b = max(emitted, t_m0), min(t_stop, t_m1)
                if b > a:
                    n = _emit(n, a, b, t_m0, t_m1, fx0, fy0, fx1, fy1, intensity, linetype, iaddr, name, color, seg)
            if vis_d == 1:
                a, b = max(emitted, t_m1), min(t_stop, t_end)
                if b > a:                       # the dwell: the beam stands at the target
                    n = _emit(n, a, b, t_m1, t_m1, fx1, fy1, fx1, fy1, intensity, linetype, iaddr, name, color, seg)
            emitted = t_stop
            if t_end > target:
                t = target
                break
            # ---- over: the beam is at its target; a frame wait ends (HALT: restart from the top)
            t, x, y, busy = t_end, fx1, fy1, 0
            if mode == M_RESTART or mode == M_RESUME:
                pc, sp = (0, 0) if mode == M_RESTART else (pc, sp)
                prev_frame_start, frame_start, mode = frame_start, t, M_FETCH
            continue
        if err != 0 or t >= target or (mode != M_TEXT and 0 <= fetch_limit <= fetches):
            break                          # (a fetch limit lets the character generator finish a TEXT)
        fx0, fy0, fx1, fy1, emitted, vis_m, vis_d, busy = x, y, x, y, t, 0, 0, 1
        if mode == M_TEXT:             # the character generator: one stroke (pen up or down) per step
            kind, bad_code, text_i, text_step, cursor_x, cursor_y, fx1, fy1, pen_down = _text_stroke(
                words, nmem, font_off, font_ent, iaddr, text_i, text_n, text_step, cursor_x, cursor_y, scale)
            if kind == 0:
                t_m0, t_m1, t_end = t, t + stroke_t, t + stroke_t
                vis_m = 1 if pen_down and _beam_on(intensity, blink, t, blink_hz) else 0
            err, err_addr, detail = (E_TEXT, iaddr, bad_code) if kind == 2 else (err, err_addr, detail)
            mode, busy = M_FETCH if kind == 3 else mode, 1 if kind == 0 else 0
            continue
        # ---- fetch and start the instruction at pc
        fault, detail = _fetch_fault(t, frame_start, watchdog, pc, nmem, op, operands, words, char_sizes, detail)
        if fault != OK:
            err, err_addr, busy = fault, pc, 0
            continue
        code, iaddr, fetches, a_op, b_op = op[pc], pc, fetches + 1, operands[0, pc], operands[1, pc]
        pc, t1 = pc + size[pc], t + size[pc] * fetch
        t_m0, t_m1, t_end = t1, t1, t1
        if code in MOTIONS:
            fx1, fy1, t_m0, t_m1, t_end, vis_m, vis_d = _motion(code, a_op, b_op, operands[2, iaddr], x, y, t1,
                                                                 settle, speed, dwell_unit, intensity, blink, blink_hz)
        elif code == TEXT:                 # (its size field was checked by _fetch_fault)
            scale, cursor_x, cursor_y, text_i, text_n, text_step, mode = char_sizes[a_op], x, y, 0, b_op, 0, M_TEXT
        elif code in ATTRIBUTES:
            intensity, linetype, blink, name, color, t_end = _attribute(code, a_op, intensity, linetype, blink,
                                                                        name, color, t1, P)
        elif code in CONTROLS:
            err, detail, pc, sp = _control(code, a_op, pc, sp, stack, nmem, detail)
            err_addr, busy = (iaddr, 0) if err != OK else (err_addr, busy)
        elif code == HALT or code == SYNC:
            frames, pass_time, mode = frames + 1, t1 - frame_start, M_RESTART if code == HALT else M_RESUME
            t_end = t_m0 = t_m1 = _next_tick(t1, sync_hz)
            if 0 <= frame_limit <= frames:
                break
    R[:] = np.array((pc, intensity, linetype, blink, name, sp, frames, err, err_addr, mode, iaddr, text_i, text_n,
                     text_step, busy, vis_m, vis_d, detail, fetches, color), dtype=np.int64)
    F[:] = np.array((t, x, y, t_m0, t_m1, t_end, fx0, fy0, fx1, fy1, emitted, frame_start, prev_frame_start,
                     pass_time, cursor_x, cursor_y, scale), dtype=np.float64)
    return n, full
