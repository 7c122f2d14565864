"""Display devices benchmark (issue 11): each device following a moving VGA picture.

Run:  python -m tests.perf.bench_displays [--quick]

For every device on the scan-out of a VGA 640x480 machine whose picture changes every
frame (a bar and a ramp moving, colour bars below):

* follow: milliseconds per frame to scan the frame and take the device's records, best
  of three runs of 30 frames (the machine alone is printed too: it includes this
  benchmark's own host program, which builds and loads a new 640x480 picture every
  frame); ``x real`` = the frame period over that; ``device`` = the frame period over
  the device's own share (follow minus the machine alone), how far the device alone
  keeps ahead of its signal;
* look: milliseconds for one picture of the eye's 1/30 s exposure, beside a numpy
  implementation of the same law of light (``reference_light``: vectorised over
  pixels, a Python loop over records and passes), and their ratio;
* window: the real-time factor left when a 30 fps window also looks every 1/30 s of
  wall time: ``(1 - 30 * look) / (60 * follow)``.

Text mode: a VGA 80x25 screen with a character typed every frame; the decode of the
page beside a numpy peer that unpacks the ROM bytes cell by cell row (``reference_text``).
Then the ``displays`` demo in a real window under Xvfb (as tests/perf/bench_window.py
measures a window): frames per second.

``check()``: on small machines every device's picture equals its numpy reference and
the text decode equals the peer's.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import hw  # noqa: E402
from hw.text_mode import TextMode, attribute, text_timing  # noqa: E402
from tests.perf._timing import best, run  # noqa: E402

DEVICES = {
    "shadow-mask CRT (far view)": lambda m, **k: hw.ShadowMaskCRT(m, **k),
    "phosphor screen P7": lambda m, **k: hw.PhosphorScreen(m, phosphor="P7", **k),
    "active-matrix LCD": lambda m, **k: hw.ActiveMatrixLCD(m, **k),
    "passive-matrix LCD": lambda m, **k: hw.PassiveMatrixLCD(m, **k),
    "plasma": lambda m, **k: hw.PlasmaPanel(m, **k),
    "OLED": lambda m, **k: hw.OLEDPanel(m, **k),
}


def moving_picture(m, speed: int = 4) -> None:
    """At every vertical retrace a new frame: a bar and a grey ramp move on, colour bars stay."""
    width, height = m.timing.visible_area
    x = np.arange(width)
    bars = np.array([0xFF0000, 0x00FF00, 0x0000FF, 0xFFFF00, 0x00FFFF, 0xFF00FF, 0xFFFFFF, 0x808080], np.uint32)
    state = {"frame": 0}

    def step(event):
        state["frame"] += 1
        left = (speed * state["frame"]) % width
        page = np.zeros((height, width), np.uint32)
        page[: height // 3, left:left + max(width // 32, 1)] = 0xFFFFFF
        grey = np.clip(128 + (x - left) // 2, 0, 255).astype(np.uint32) * 0x010101
        page[height // 3: 2 * height // 3] = grey[None, :]
        page[2 * height // 3:] = bars[(x * len(bars)) // width][None, :]
        m.fb.load(page)

    m.video.on("vblank", step)


# ---------------------------------------------------------------------------- numpy peers
def _records(device):
    """Per row: the kept records oldest first, as (slot, start time)."""
    out = []
    for y in range(device.height):
        n, head = int(device._count[y]), int(device._head[y])
        slots = [(head - n + 1 + j) % device.history for j in range(n)]
        out.append([(k, float(device._times[y, k])) for k in slots])
    return out


def _hold_reference(d, t, a):
    offset, gain = d._mapping()
    light = np.zeros((d.height, d.width, 3))
    for y, records in enumerate(_records(d)):
        level = d._base[y].astype(np.float64)
        for j, (k, start) in enumerate(records):
            u = start + d.latch
            u_next = records[j + 1][1] + d.latch if j + 1 < len(records) else math.inf
            v = offset + gain * d._content[y, k].astype(np.float64)
            tau = np.where(v > level, d._tau_up, d._tau_down)
            lo, hi = max(u, a), min(u_next, t)
            if hi > lo:
                light[y] += v * (hi - lo) + (level - v) * tau * (np.exp(-(lo - u) / tau) - np.exp(-(hi - u) / tau))
            if j + 1 < len(records):
                level = v + (level - v) * np.exp(-(u_next - u) / tau)
    return light * d._scale / (t - a)


def _phosphor_reference(d, t, a):
    """Every pass of every record, one by one: d * tau * (exp(-(lo - h)/tau) - exp(-(t - h)/tau))."""
    period, tp = d.timing.frame_period, d.timing.pixel_period
    x = np.arange(d.width)
    luma = np.array([0.299, 0.587, 0.114])
    light = np.zeros((d.height, d.width, 3))
    for y, records in enumerate(_records(d)):
        if not records:
            continue
        reference = records[0][1] + x * tp
        for c, (gun, weight, tau) in enumerate(zip(d._guns, d._weights, d._taus)):
            energy = d._excitation[y, :, c] * tau * (np.exp(-(a - reference) / tau) - np.exp(-(t - reference) / tau))
            for j, (k, start) in enumerate(records):
                rgb = d._content[y, k].astype(np.float64) / 255.0
                drive = rgb @ luma if gun < 0 else rgb[:, gun]
                passes = (round((records[j + 1][1] - start) / period) if j + 1 < len(records)
                          else int((t - start) // period) + 1)
                for m in range(passes):
                    h = start + x * tp + m * period
                    if (a - h).min() > 60 * tau:
                        continue              # faded to nothing before the window opened
                    lo = np.maximum(h, a)
                    energy += np.where(h <= t, drive * tau * (np.exp(-(lo - h) / tau) - np.exp(-(t - h) / tau)), 0.0)
            light[y] += (weight * period / tau) * energy[:, None] * d._tints[c][None, :]
    return light / (t - a)


def _plasma_reference(d, t, a):
    period = d.timing.frame_period
    light = np.zeros((d.height, d.width, 3))
    for y, records in enumerate(_records(d)):
        for frame in range(int(a / period + 1e-6), int(t / period + 1e-6) + 1):
            shown = [k for k, start in records if int(start / period + 1e-6) <= frame - 1]
            if not shown:
                continue
            codes = d._codes[d._content[y, shown[-1]]]                     # (W, 3, fields)
            for j, (on, length) in enumerate(zip(d._on, d._length)):
                lo, hi = max(frame * period + on, a), min(frame * period + on + length, t)
                if hi > lo:
                    light[y] += d._intensity * (hi - lo) * codes[:, :, j]
    return light / (t - a)


def reference_light(device, exposure: float) -> np.ndarray:
    """The device's mean light over the last ``exposure`` seconds, by the numpy peer."""
    device.catch_up()
    t = device.time
    if isinstance(device, hw.PlasmaPanel):
        return _plasma_reference(device, t, t - exposure)
    if isinstance(device, hw.PhosphorScreen):     # a converged shadow mask: each gun in its own colour
        return _phosphor_reference(device, t, t - exposure)
    return _hold_reference(device, t, t - exposure)


def reference_text(screen: TextMode, cursor_shown: bool = False, characters_shown: bool = True) -> np.ndarray:
    """The text page by unpacking ROM bytes: for each cell row, the codes' ROM rows as bits."""
    rom = screen.font.rom
    bits = 8 * rom.dtype.itemsize
    h, w = screen.font.cell_height, screen.font.cell_width
    codes, attrs = screen.memory[..., 0], screen.memory[..., 1]
    fg = attrs & 15
    bg = (attrs >> 4) & (7 if screen.blink_enabled else 15)
    shifts = (bits - 1 - np.arange(w)).astype(np.uint32)
    page = np.zeros((screen.rows * h, screen.columns * w), np.uint8)
    for r in range(screen.rows):
        words = rom[codes[r]].astype(np.uint32)                          # (columns, h)
        dots = (words[:, :, None] >> shifts) & 1                         # (columns, h, w)
        if screen.blink_enabled and not characters_shown:
            dots = np.where((attrs[r] & 0x80 != 0)[:, None, None], 0, dots)
        if cursor_shown and screen.cursor_enabled and screen.cursor[0] == r:
            s, e = screen.cursor_lines
            if s <= e:
                dots[screen.cursor[1], s:e + 1, :] = 1
        cells = np.where(dots != 0, fg[r][:, None, None], bg[r][:, None, None])
        page[r * h:(r + 1) * h] = cells.transpose(1, 0, 2).reshape(h, screen.columns * w)
    return page


# ---------------------------------------------------------------------------- check
def check() -> None:
    """Small machines: every device's picture is its numpy peer's; the text decode is the peer's."""
    timing = hw.VideoTiming(24, 6, pixel_clock_hz=40 * 10 * 60, h_front_porch=4, h_sync=8, h_back_porch=4,
                            v_front_porch=1, v_sync=2, v_back_porch=1)
    for name, make in DEVICES.items():
        m = hw.Machine(timing=timing, depth=24, pages=1)
        device = make(m, history=6)
        moving_picture(m, speed=3)
        m.run_frames(9)
        m.video.step_pixel(123)
        exposure = device.max_exposure * 0.8
        ours, peer = device.image(exposure), reference_light(device, exposure)
        assert np.allclose(ours, peer, rtol=1e-4, atol=1e-5), f"{name}: {np.abs(ours - peer).max()}"
    m = hw.Machine(timing=text_timing("8x16", 12, 4), depth=4, pages=1)
    screen = TextMode(m)
    rng = np.random.default_rng(7)
    for r in range(4):
        for c in range(12):
            screen.put(r, c, int(rng.integers(0, 256)), int(rng.integers(0, 256)))
    for phase in [(False, True), (True, True), (True, False)]:
        assert np.array_equal(screen.decode(*phase), reference_text(screen, *phase)), phase


# ---------------------------------------------------------------------------- main
def _follow_ms(make, frames: int = 30, repeats: int = 3):
    """(device, seconds per frame): the best of ``repeats`` runs of ``frames`` frames (the
    machine is shared)."""
    m = hw.Machine(timing=hw.timing.VGA_640x480_60, depth=24, pages=1)
    device = make(m) if make is not None else None
    moving_picture(m)
    m.run_frames(10)
    if device is not None:
        device.image(1 / 30)
    follow = best(lambda: m.run_frames(frames), repeats=repeats) / frames
    return device, follow


def bench_devices() -> None:
    frame = hw.timing.VGA_640x480_60.frame_period
    _, alone = _follow_ms(None)
    print(f"VGA 640x480 at {1 / frame:.2f} Hz, the picture changing every frame; the machine alone: "
          f"{alone * 1e3:.2f} ms per frame ({frame / alone:.0f}x real time)")
    print(f"  {'device':28s} {'follow ms':>9s} {'x real':>7s} {'device':>7s} {'look ms':>8s} {'numpy ms':>9s} "
          f"{'ratio':>6s} {'x real, 30 fps view':>20s}")
    for name, make in DEVICES.items():
        device, follow = _follow_ms(make)
        look = best(lambda: device.image(1 / 30), repeats=3)
        peer = best(lambda: reference_light(device, 1 / 30), repeats=1)
        window = (1 - 30 * look) / (60 * follow)
        device_only = frame / max(follow - alone, 1e-9)
        print(f"  {name:28s} {follow * 1e3:9.2f} {frame / follow:7.1f} {device_only:7.1f} {look * 1e3:8.2f} {peer * 1e3:9.1f} "
              f"{peer / look:6.1f} {window:20.1f}")


def bench_text() -> None:
    m = hw.Machine(timing=text_timing("8x16"), depth=4, pages=1)
    screen = TextMode(m)
    state = {"typed": 0}

    def type_one(event):
        k = state["typed"] = state["typed"] + 1
        screen.write((k // 80) % 25, k % 80, chr(0x41 + k % 26), attribute(k % 16, 0))

    m.video.on("vblank", type_one)
    m.run_frames(10)
    frames = 140
    t0 = time.perf_counter()
    m.run_frames(frames)
    per_frame = (time.perf_counter() - t0) / frames
    ours = best(lambda: screen._render(True, True), repeats=5)
    peer = best(lambda: reference_text(screen, True, True), repeats=3)
    frame = m.timing.frame_period
    print(f"text mode 80x25 (640x400 at {1 / frame:.1f} Hz), a character typed every frame: "
          f"{per_frame * 1e3:.2f} ms per frame ({frame / per_frame:.0f}x real time); "
          f"page decode {ours * 1e3:.2f} ms, numpy cell-row peer {peer * 1e3:.2f} ms ({peer / ours:.1f}x)")


def bench_window(frames: int = 150) -> None:
    """The displays demo in a real window (Xvfb when there is no DISPLAY), 60 fps asked:
    tests/perf/bench_window.py's window run."""
    from tests.display.xvfb import Xvfb
    from tests.perf.bench_window import _with_x, window_run

    if not os.environ.get("DISPLAY") and not Xvfb.available():
        print("window: no DISPLAY and no Xvfb, skipped")
        return

    def body():
        from demos import displays

        intervals, work = window_run(displays.Demo(), 1.0, frames)
        print(f"displays demo in a window ({os.environ['DISPLAY']}): median frame interval "
              f"{np.median(intervals) * 1e3:.1f} ms -> {1 / np.median(intervals):.1f} fps "
              f"(p90 {np.percentile(intervals, 90) * 1e3:.1f} ms), work median {np.median(work) * 1e3:.1f} ms")

    _with_x(body)


def main() -> None:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"load average {load:.1f} on {os.cpu_count()} cores")
    bench_devices()
    bench_text()
    bench_window()


if __name__ == "__main__":
    run(main, check)
