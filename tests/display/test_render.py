"""The rendering core and the headless renderer: pictures from hardware state, state untouched."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from PIL import Image

import hw
from display import render
from display.headless import render_frames, render_to, write_gif
from display.scene import MachineScene, step_target

T16 = hw.timing.TEACHING_16x12


def _machine(timing=T16, pages=1):
    m = hw.Machine(timing=timing, depth=4, pages=pages)
    m.fb.fill(15)
    return m


def _state(m):
    crt = m.crt
    return (m.video.tick, m.fb.generation, m.lut.generation, crt.beam_rgb.copy(),
            crt.row_time_new.copy(), crt.row_time_old.copy(), crt.row_split.copy())


def _same(a, b):
    return all(np.array_equal(x, y) for x, y in zip(a, b))


def test_drawing_a_monitor_changes_no_hardware_state():
    m = _machine()
    m.video.step_pixel(T16.h_active + 1)  # in horizontal retrace: the path is drawn too
    before = _state(m)
    render.raster_monitor(m, exposure=0.1, scale=8, scanlines=True, gutter=True)
    render.register_panel(m.video)
    render.LutPanel(m.lut).render()
    render.timing_bars(m.video)
    assert _same(before, _state(m))


def test_monitor_is_the_scaled_tube_plus_the_gutter():
    m = _machine()
    m.run_frames(1)
    img = render.raster_monitor(m, exposure=0.5, scale=4, beam=False, gutter=True)
    assert img.shape == (12 * 4, 16 * 4 + render.GUTTER, 3)
    plain = render.raster_monitor(m, exposure=0.5, scale=4, beam=False)
    assert np.array_equal(plain[::4, ::4], m.crt.rgb8(m.time, 0.5)) or \
        np.abs(plain[::4, ::4].astype(int) - m.crt.rgb8(m.time, 0.5)).max() <= 1


def test_beam_spot_is_drawn_where_the_beam_is():
    m = hw.Machine(timing=T16, depth=4, pages=1)  # black picture: only the beam can light it
    m.video.step_pixel(T16.h_total * 5 + 7)       # row 5, column 7
    img = render.raster_monitor(m, exposure=None, scale=8)
    sx, sy = m.video.beam.spot
    assert img[int(sy * 8), int(sx * 8)].min() > 200
    assert img[2, 120].max() == 0


def test_retrace_path_exists_only_while_blanked():
    m = _machine()
    m.video.step_pixel(5)
    assert len(render.retrace_path(m.video)) == 0
    m.video.step_pixel(T16.h_active - 5 + 2)    # two clocks into horizontal blanking
    path = render.retrace_path(m.video)
    assert len(path) >= 2 and path[0][0] > path[-1][0]  # flying back to the left
    m.video.run_to_vblank()
    m.video.step_pixel(T16.h_total)              # a line into vertical retrace
    assert len(render.retrace_path(m.video)) > 2


def test_lookup_table_panel_marks_the_entry_just_written():
    m = _machine()
    panel = render.LutPanel(m.lut)
    quiet = panel.render()
    m.lut[5] = (63, 63, 0)
    marked = panel.render()
    assert not np.array_equal(quiet, marked)


def test_register_readout_names_the_retrace():
    m = _machine()
    m.video.step_pixel(T16.h_active)
    assert any("horizontal retrace" in line for line in render.register_lines(m.video))
    m.video.run_to_vblank()
    assert any("vertical retrace" in line for line in render.register_lines(m.video))


def test_register_panel_keeps_one_size_as_the_beam_moves():
    """Painting, horizontal retrace with its sync, vertical retrace: one panel size, so a
    headless animation's frames (one GIF) and a window's layout stay put."""
    m = _machine()
    shapes = {render.register_panel(m.video).shape}
    m.video.step_pixel(T16.h_active + T16.h_front_porch)          # in the horizontal sync pulse
    assert m.video.beam.h_sync
    shapes.add(render.register_panel(m.video).shape)
    m.video.run_to_vblank()
    shapes.add(render.register_panel(m.video).shape)
    assert len(shapes) == 1, shapes


def test_step_targets_are_the_next_boundaries():
    m = _machine()
    m.video.step_pixel(3)
    assert m.video.ticks_at(step_target(m.video, "pixel")) == 4
    assert m.video.ticks_at(step_target(m.video, "line")) == T16.h_total
    assert m.video.ticks_at(step_target(m.video, "frame")) == T16.frame_ticks


def test_headless_frames_follow_the_frame_count_not_the_clock():
    runs = []
    for _ in range(2):
        scene = MachineScene(_machine())
        frames = list(render_frames(scene, frames=4, fps=10, speed=0.5, progress=False))
        runs.append(frames)
        assert scene.primary.video.ticks_at(scene.time) == scene.primary.video.ticks_at(4 * 0.5 / 10)
    assert all(np.array_equal(a, b) for a, b in zip(*runs))


def test_headless_writes_pngs_and_a_gif(tmp_path):
    result = render_to(MachineScene(_machine()), tmp_path, frames=3, fps=10, progress=False)
    assert [p.name for p in result["pngs"]] == ["machine_0000.png", "machine_0001.png", "machine_0002.png"]
    with Image.open(result["gif"]) as gif:
        assert gif.n_frames == 3


@pytest.mark.parametrize("kwargs", [{"frames": 0}, {"frames": 2, "seconds": 1.0}, {"seconds": -1.0},
                                    {"frames": 2, "fps": 0}, {"frames": 2, "speed": float("nan")}])
def test_headless_rejects_bad_arguments(kwargs):
    with pytest.raises(ValueError):
        list(render_frames(MachineScene(_machine()), progress=False, **kwargs))


def test_a_gif_needs_frames(tmp_path):
    with pytest.raises(ValueError, match="at least one frame"):
        write_gif([], tmp_path / "x.gif")


def test_importing_display_starts_neither_pygame_nor_the_compiler():
    import subprocess
    import sys
    code = ("import display, sys; print('pygame' in sys.modules, 'numba' in sys.modules); "
            "print(display.Window.__name__, display.MachineScene.__name__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=str(__import__("pathlib").Path(__file__).resolve().parents[2]))
    assert out.stdout.split() == ["False", "False", "Window", "MachineScene"]


@settings(max_examples=100, deadline=None)
@given(timing=st.sampled_from([hw.timing.TEACHING_16x12, hw.timing.TEACHING_32x24, hw.timing.TEACHING_32x24I]),
       ticks=st.integers(0, 4000), scale=st.integers(1, 6))
def test_any_instant_renders_without_touching_the_hardware_and_paths_only_in_retrace(timing, ticks, scale):
    m = hw.Machine(timing=timing, depth=4, pages=1)
    m.fb.fill(9)
    if ticks:
        m.video.step_pixel(ticks)
    before = _state(m)
    img = render.raster_monitor(m, exposure=timing.field_period, scale=scale, scanlines=True, gutter=True)
    assert img.shape == (timing.v_active * scale, timing.h_active * scale + render.GUTTER, 3)
    assert _same(before, _state(m))
    assert (len(render.retrace_path(m.video)) > 0) == (not m.video.beam.visible)


@settings(max_examples=25, deadline=None)
@given(start=st.floats(0.0, 0.1), fraction=st.floats(0.0, 1.0))
def test_a_scene_runs_to_any_time_between_the_last_pixel_edge_and_the_clock(start, fraction):
    # The video controller's time is its last pixel edge, up to a pixel before the clock's
    # present: the window asking for a time in that gap must not be "time moving backwards".
    m = hw.Machine()
    m.run_until(start)
    scene = MachineScene(m)
    before = m.clock.time
    scene.run_until(m.video.time + fraction * (m.clock.time - m.video.time))
    assert m.clock.time == before


def _solid(h, w, value):
    img = np.empty((h, w, 3), np.uint8)
    img[:] = value
    return img


@pytest.mark.parametrize("align", ["top", "centre"])
def test_hstack_puts_each_image_in_place_and_background_everywhere_else(align):
    from display.layout import hstack

    a, b, c = _solid(5, 3, 200), _solid(9, 2, 100), _solid(1, 4, 50)
    out = hstack(a, None, b, c, gap=2, color=(1, 2, 3), align=align)
    expected = np.empty((9, 3 + 2 + 2 + 2 + 4, 3), np.uint8)
    expected[:] = (1, 2, 3)
    x = 0
    for img in (a, b, c):
        y = 0 if align == "top" else (9 - img.shape[0]) // 2
        expected[y:y + img.shape[0], x:x + img.shape[1]] = img
        x += img.shape[1] + 2
    assert np.array_equal(out, expected)


def test_vstack_puts_each_image_in_place_and_background_everywhere_else():
    from display.layout import vstack

    a, b = _solid(2, 7, 200), _solid(3, 4, 100)
    out = vstack(a, b, _solid(1, 1, 9), gap=1, color=(4, 5, 6))
    expected = np.empty((2 + 1 + 3 + 1 + 1, 7, 3), np.uint8)
    expected[:] = (4, 5, 6)
    expected[0:2] = 200
    expected[3:6, :4] = 100
    expected[7, 0] = 9
    assert np.array_equal(out, expected)
    assert np.array_equal(vstack(a, gap=5), a)
