"""Flat panels and the phosphor screen on a machine's scan-out: the physics that tells them apart.

A moving white bar on black, drawn at every vertical retrace, is the test card: a slow
LCD trails a smear as long as the bar travels while a cell falls to 10 %, a CRT's
phosphor trails nothing; an eye that follows the bar sees a hold-type panel smear one
frame of travel and the CRT sharp.  None of it is painted: each comes out of the
device's own law of light, so a faked device fails here.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import hw
from tests.hw._panels import machine, mode, moving_bar

LN9, LN10 = math.log(9.0), math.log(10.0)


def _trail(row: np.ndarray, trailing_edge: int, threshold: float = 0.1) -> int:
    """Pixels right behind ``trailing_edge`` (to its left) lit above ``threshold``."""
    n = 0
    while trailing_edge - n - 1 >= 0 and row[trailing_edge - n - 1] > threshold:
        n += 1
    return n


def _edge_width(row: np.ndarray, low: float = 0.1, high: float = 0.9) -> int:
    """Pixels of the rising (left) edge of a pursued bar between 10 % and 90 % of its peak."""
    peak = row.max()
    return int(np.count_nonzero((row > low * peak) & (row < high * peak) & (np.arange(row.size) < row.argmax())))


@settings(max_examples=12)
@given(fall_ms=st.integers(15, 90), speed=st.integers(2, 4))
def test_an_lcd_smears_a_moving_bar_over_speed_times_its_fall_time(fall_ms, speed):
    m = machine(160, 8)
    lcd = hw.ActiveMatrixLCD(m, rise_time=1e-3, fall_time=fall_ms * 1e-3, contrast=1e6, history=4)
    bar = moving_bar(m, speed)
    m.run_frames(24)
    row = lcd.image()[4, :, 1]
    # time for a lit cell to fall to 10 %: tau * ln 10, tau = fall time / ln 9
    expected = speed * (fall_ms * 1e-3 * LN10 / LN9) / m.timing.frame_period
    scanned = bar["x"] - speed     # the last frame scanned shows the bar drawn at the retrace before it
    assert abs(_trail(row, scanned) - expected) <= speed + 1


def test_a_crt_trails_nothing_behind_the_same_bar():
    m = machine(160, 8)
    crt = hw.PhosphorScreen(m, phosphor="P22")
    lcd = hw.ActiveMatrixLCD(m, rise_time=1e-3, fall_time=50e-3, contrast=1e6)
    bar = moving_bar(m, 3)
    m.run_frames(24)
    frame = m.timing.frame_period
    scanned = bar["x"] - 3
    assert _trail(crt.image(frame)[4, :, 0], scanned) == 0
    assert _trail(lcd.image(frame)[4, :, 1], scanned) >= 6


@pytest.mark.parametrize("speed", [2, 4, 6])
def test_a_pursuing_eye_sees_a_hold_panel_blur_one_frame_of_travel_and_a_crt_sharp(speed):
    m = machine(160, 8)
    oled, crt = hw.OLEDPanel(m), hw.PhosphorScreen(m, phosphor="P22")
    moving_bar(m, speed, width=12)
    m.run_frames(20)
    frame = m.timing.frame_period
    eye = dict(pursuit=(speed / frame, 0.0))
    held = oled.image(2 * frame, **eye)[4, :, 1]
    flashed = crt.image(2 * frame, **eye)[4, :, 1]
    # a box of one frame's travel: 10 % -> 90 % over 0.8 of it (to the eye's quarter pixel)
    assert abs(_edge_width(held) - 0.8 * speed) <= 1
    assert _edge_width(flashed) <= 1


def test_lighting_a_hold_panel_for_a_quarter_frame_shortens_the_blur_fourfold():
    m = machine(160, 8)
    hold, strobed = hw.OLEDPanel(m), hw.OLEDPanel(m, duty=0.25)
    moving_bar(m, 8, width=16)
    m.run_frames(20)
    frame = m.timing.frame_period
    eye = dict(pursuit=(8 / frame, 0.0))
    assert abs(_edge_width(hold.image(2 * frame, **eye)[4, :, 2]) - 6.4) <= 1
    assert _edge_width(strobed.image(2 * frame, **eye)[4, :, 2]) <= 2


def test_a_still_picture_costs_one_record_per_row_however_long_it_is_shown():
    m = machine(32, 6)
    panels = [hw.ActiveMatrixLCD(m), hw.PlasmaPanel(m), hw.PhosphorScreen(m), hw.OLEDPanel(m)]
    m.fb.fill(9)
    m.run_frames(200)
    assert [p.records_taken for p in panels] == [6] * 4
    white = hw.ActiveMatrixLCD(m)          # a panel switched on later sees the same still picture
    m.run_frames(3)
    assert white.records_taken == 6


def _random_movie(m, seed_values):
    frames = iter(seed_values)

    def step(event):
        picture = next(frames, None)
        if picture is not None:
            m.fb.load(picture)

    m.video.on("vblank", step)


@settings(max_examples=8)
@given(data=st.data())
def test_forgetting_old_records_changes_no_light(data):
    """A short history folds old records into the device's state: exactly the light of a
    long history that keeps them all."""
    frames = data.draw(st.integers(6, 14))
    pictures = [np.array(data.draw(st.lists(st.integers(0, 15), min_size=48, max_size=48)), np.uint8).reshape(4, 12)
                for _ in range(frames)]
    m = hw.Machine(timing=mode(12, 4), depth=4, pages=1)
    kinds = [lambda **k: hw.ActiveMatrixLCD(m, rise_time=20e-3, fall_time=40e-3, **k),
             lambda **k: hw.PhosphorScreen(m, phosphor="P7", **k), lambda **k: hw.PlasmaPanel(m, **k),
             lambda **k: hw.PassiveMatrixLCD(m, response_time=0.1, **k), lambda **k: hw.OLEDPanel(m, duty=0.5, **k)]
    pairs = [(kind(history=5), kind(history=40)) for kind in kinds]
    _random_movie(m, pictures)
    m.run_frames(frames + 2)
    m.video.step_pixel(data.draw(st.integers(1, m.timing.frame_ticks - 1)))
    for short, long in pairs:
        for exposure in (None, short.max_exposure):
            np.testing.assert_allclose(short.image(exposure), long.image(exposure), rtol=1e-5, atol=1e-6)


def test_an_eye_at_rest_sees_the_plain_exposure():
    m = machine(24, 4)
    panels = [hw.ActiveMatrixLCD(m), hw.PlasmaPanel(m), hw.ShadowMaskCRT(m), hw.OLEDPanel(m)]
    moving_bar(m, 2)
    m.run_frames(9)
    for panel in panels:
        np.testing.assert_array_equal(panel.image(0.03), panel.image(0.03, pursuit=(0.0, 0.0)))


def test_every_device_reads_one_for_steady_white():
    m = machine(16, 4)
    panels = [hw.ActiveMatrixLCD(m, contrast=1e9), hw.PlasmaPanel(m), hw.PhosphorScreen(m), hw.OLEDPanel(m),
              hw.ShadowMaskCRT(m, screen_width=16 * 0.28 * 3)]
    m.fb.fill(15)
    m.run_frames(6)
    for panel in panels:
        assert panel.image(m.timing.frame_period).mean(axis=(0, 1)) == pytest.approx([1, 1, 1], abs=2e-3), panel


def test_looking_longer_than_the_history_is_refused_naming_the_exposure():
    m = machine(16, 4)
    lcd = hw.ActiveMatrixLCD(m, history=4)
    with pytest.raises(ValueError, match="^exposure must be at most"):
        lcd.image(3 * m.timing.frame_period)
    with pytest.raises(ValueError, match="^pursuit needs an exposure"):
        lcd.image(None, pursuit=(10.0, 0.0))
    with pytest.raises(TypeError, match="^pursuit"):
        lcd.image(0.01, pursuit="left")


def test_a_detached_panel_keeps_its_light_and_takes_no_more_records():
    m = machine(16, 4)
    lcd = hw.OLEDPanel(m)
    m.fb.fill(15)
    m.run_frames(2)
    lcd.detach()
    m.fb.fill(0)
    m.run_frames(2)
    assert lcd.records_taken == 4 and lcd.image()[0, 0, 0] == 1.0


# ---------------------------------------------------------------------------- LCD response
def test_a_cell_follows_the_first_order_response_of_its_rise_and_fall_times():
    m = machine(16, 4)
    lcd = hw.ActiveMatrixLCD(m, rise_time=30e-3, fall_time=60e-3, contrast=1e9)
    m.fb.fill(15)
    m.run_until(0.2)
    latch = m.timing.line_period                  # row 0 is driven from the start of line 1
    for t in (0.21, 0.25, 0.3):
        m.run_until(t)
        assert lcd.image()[0, 0, 0] == pytest.approx(lcd.level_after(t - latch, 0.0, 1.0), abs=1e-4)
    down = m.video.time
    m.fb.fill(0)
    m.run_frames(4)
    # the first pass after the write began at the next frame: row 0 driven black one line later
    addressed = math.ceil(down / m.timing.frame_period) * m.timing.frame_period + latch
    level = lcd.level_after(addressed - latch, 0.0, 1.0)
    assert lcd.image()[0, 0, 0] == pytest.approx(lcd.level_after(m.video.time - addressed, level, 0.0), abs=1e-4)


def test_contrast_sets_the_light_of_black():
    m = machine(16, 4)
    lcd = hw.ActiveMatrixLCD(m, contrast=300.0)
    m.fb.fill(0)
    m.run_frames(30)
    assert lcd.image(m.timing.frame_period)[2, 2, 0] == pytest.approx(1 / 300, rel=1e-3)


# ---------------------------------------------------------------------------- passive matrix
def test_alt_and_pleshkos_ratio_limits_how_many_rows_a_liquid_crystal_can_multiplex():
    m = hw.Machine(timing=hw.timing.VGA_640x480_60, depth=4, pages=1)
    dstn = hw.PassiveMatrixLCD(m)
    assert dstn.multiplex == 240
    assert dstn.selection_ratio == pytest.approx(math.sqrt((math.sqrt(240) + 1) / (math.sqrt(240) - 1)))
    assert dstn.selection_ratio == pytest.approx(1.0668, abs=1e-4)
    assert dstn.on_level == 1.0                                              # STN saturates within it
    assert hw.PassiveMatrixLCD(m, liquid_crystal="TN").on_level < 0.1        # TN at 240 rows: no contrast
    few = hw.Machine(timing=mode(16, 10), depth=4, pages=1)
    assert hw.PassiveMatrixLCD(few, liquid_crystal="TN", dual_scan=False).on_level > 0.99   # ~10 rows


def test_passive_crosstalk_streaks_the_rows_and_columns_of_bright_objects():
    picture = np.zeros((480, 32), np.uint8)
    picture[100:102, :] = 15                     # a busy row: every cell on
    picture[300:420, 10:14] = 15                 # a tall bar in the lower section
    m = hw.Machine(timing=mode(32, 480), depth=4, pages=1)
    ideal = hw.PassiveMatrixLCD(m, horizontal_crosstalk=0.0, vertical_crosstalk=0.0, response_time=1e-3)
    real = hw.PassiveMatrixLCD(m, response_time=1e-3)
    m.fb.load(picture)
    m.run_frames(3)
    frame = m.timing.frame_period
    clean, streaked = ideal.image(frame)[..., 1], real.image(frame)[..., 1]
    on, off = picture == 15, picture == 0
    step = 0.5 / 65535                           # targets are kept in 1/65535 steps
    assert np.allclose(clean[off], ideal.black, atol=step) and np.allclose(clean[on], 1.0, atol=step)
    assert streaked[100, 20] < streaked[350, 11] - 0.02       # horizontal: the busy row's cells dimmer
    assert streaked[260, 11] > streaked[260, 25] + 0.01       # vertical: a glow above the bar, in its column
    assert streaked[50, 11] == pytest.approx(streaked[50, 25])  # the other section's columns are their own


def test_passive_matrix_responds_slowly():
    m = machine(16, 4)
    stn = hw.PassiveMatrixLCD(m)
    m.fb.fill(15)
    m.run_until(0.1)
    assert 0.3 < stn.image()[1, 1, 0] < 0.7           # 350 ms to switch: a tenth of a second in, halfway


def test_the_readme_example_of_the_display_devices_runs_and_says_true():
    import pathlib
    import re

    text = (pathlib.Path(__file__).resolve().parents[2] / "README.md").read_text()
    section = text[text.index("### More raster displays"):]
    block = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["plasma"].code(128).tolist() == [0, 0, 0, 0, 0, 0, 0, 1]


@settings(max_examples=40, deadline=None)
@given(off_x=st.lists(st.integers(-9, 9), min_size=1, max_size=4), off_y=st.integers(-3, 3),
       fx=st.sampled_from([0.0, 0.25, 0.5, 0.999]), fy=st.sampled_from([0.0, 0.5, 0.75]), y=st.integers(0, 4))
def test_splat_row_lands_each_slice_where_the_eye_sees_it(off_x, off_y, fx, fy, y):
    """The eye's bilinear landing of a row's light, slice by slice, against the plain
    per-cell formula; light shifted off the picture is lost, nothing is written out of it."""
    from hw._scan_display_kernel import splat_row

    slices, height, width = len(off_x), 5, 7
    rng = np.random.default_rng(len(off_x) * 100 + y)
    acc = rng.random((slices, width, 3))
    expected = np.zeros((height, width, 3))
    for i in range(slices):
        for x in range(width):
            for dy, wy in ((0, 1 - fy), (1, fy)):
                for dx, wx in ((0, 1 - fx), (1, fx)):
                    yy, xx = y + off_y + dy, x + off_x[i] + dx
                    if 0 <= yy < height and 0 <= xx < width:
                        expected[yy, xx] += acc[i, x] * wy * wx
    out = np.zeros((height, width, 3))
    eye = (np.full(slices, off_y, np.int64), np.full(slices, fy), np.array(off_x, np.int64), np.full(slices, fx))
    splat_row(out, y, acc, slices, *eye)
    assert np.allclose(out, expected, rtol=1e-12, atol=1e-15)
    assert not acc.any()                                  # left zeroed for the next row
