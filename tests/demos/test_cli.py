"""python -m demos: the listing, headless output, argument checks, per-demo help, and the
automatic fallback to headless without a display (or with one nobody can see)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

import demos
from demos.__main__ import console, display_available, main, suggestions

ROOT = Path(__file__).resolve().parents[2]


def test_listing_has_one_line_per_demo(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out.splitlines()
    assert len(out) == 1 + len(demos.available()) + len(demos.GROUPS)   # a heading per group
    assert all(any(line.strip().startswith(name) for line in out) for name in demos.available())


def test_headless_writes_pngs_and_gif_and_says_where(tmp_path, capsys):
    assert main(["lut", "--headless", "--frames", "2", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert str(tmp_path) in out and "lut.gif" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lut.gif", "lut_0000.png", "lut_0001.png"]


def _exit_status(argv, capsys):
    with pytest.raises(SystemExit) as stop:
        main(argv)
    return stop.value.code, capsys.readouterr()


def test_unknown_demo_is_an_error_with_the_list(capsys):
    status, out = _exit_status(["nonesuch"], capsys)
    assert status == 2 and "refresh" in out.err and "double-buffer" in out.err


@pytest.mark.parametrize("typed, meant", [("double_buffer", "double-buffer"), ("Refresh", "refresh"),
                                          ("interlaced", "interlace"), ("raster_vs_vectors", "raster-vs-vector")])
def test_an_unknown_name_suggests_the_closest_demo(typed, meant, capsys):
    assert suggestions(typed)[0] == meant
    status, out = _exit_status([typed], capsys)
    assert status == 2 and f"did you mean {meant}" in out.err


@pytest.mark.parametrize("argv, option, allowed", [
    (["--frames", "0"], "--frames", "from 1 to 100000"),
    (["--frames", "2.5"], "--frames", "whole number"),
    (["--seconds", "-1"], "--seconds", "above 0"),
    (["--seconds", "nan"], "--seconds", "above 0"),
    (["--speed", "0"], "--speed", "above 0"),
    (["--speed", "inf"], "--speed", "above 0"),
    (["--fps", "0"], "--fps", "above 0, at most 100"),
    (["--fps", "abc"], "--fps", "above 0"),
    (["--still", "-0.5"], "--still", "from 0"),
    (["--scale", "0"], "--scale", "from 1 to 16"),
    (["--seconds", "4000", "--fps", "100"], "--seconds x --fps", "100000 frames"),
])
def test_a_bad_number_is_one_line_naming_the_option_and_its_range(argv, option, allowed, capsys):
    status, out = _exit_status(["lut", *argv], capsys)
    lines = out.err.strip().splitlines()
    assert status == 2 and len(lines) == 1, out.err
    assert option in lines[0] and allowed in lines[0]


def test_a_bad_number_gives_no_traceback_from_the_command_line():
    run = subprocess.run([sys.executable, "-m", "demos", "lut", "--speed", "0"], cwd=ROOT,
                         env=dict(os.environ, SDL_VIDEODRIVER="dummy"), capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 2 and run.stdout == ""
    assert run.stderr.strip().splitlines() == \
        ["python -m demos: error: --speed must be a number above 0, at most 1000000, got '0'"]


@pytest.mark.parametrize("name", sorted(demos.DEMOS))
def test_demo_help_prints_its_own_description_and_keys(name, capsys):
    status, out = _exit_status([name, "--help"], capsys)
    module = demos.load(name)
    assert status == 0
    assert module.__doc__.strip().splitlines()[0] in out.out
    assert all(key in out.out and text in out.out for key, text in module.Demo.keys.items())
    assert "space" in out.out and "full screen" in out.out     # the window's keys too
    assert "of simulated time, so --seconds 2 covers" in " ".join(out.out.split())


def test_vector_help_says_what_seconds_covers(capsys):
    _, out = _exit_status(["vector", "--help"], capsys)
    assert "--seconds 2 covers 10 ms" in " ".join(out.out.split())


def test_the_console_script_is_main_under_its_own_name(capsys, monkeypatch):
    monkeypatch.setattr(sys, "argv", ["phosphor-demos", "Lut"])
    with pytest.raises(SystemExit):
        console()
    assert capsys.readouterr().err.startswith("phosphor-demos: error: unknown demo 'Lut'; did you mean lut?")
    text = (ROOT / "pyproject.toml").read_text()
    assert 'phosphor-demos = "demos.__main__:console"' in text


def test_every_package_ships_py_typed():
    for package in ("hw", "gfx", "display", "demos"):
        assert (ROOT / package / "py.typed").exists()
    assert '"*" = ["py.typed"]' in (ROOT / "pyproject.toml").read_text()


def test_no_display_means_headless(monkeypatch):
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    assert not display_available()
    monkeypatch.delenv("SDL_VIDEODRIVER")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert display_available() == (not sys.platform.startswith("linux"))


def test_python_m_demos_falls_back_to_headless_without_a_display(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["SDL_VIDEODRIVER"] = "dummy"
    env["PYTHONPATH"] = str(ROOT)
    run = subprocess.run([sys.executable, "-m", "demos", "refresh", "--out", str(tmp_path), "--fps", "10"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert "no display" in run.stdout and str(tmp_path) in run.stdout
    assert len(list(tmp_path.glob("refresh_*.png"))) == 50   # one whole 2 Hz frame at 1/8x and 10 fps: 44, at least 50


def test_seconds_gives_seconds_times_fps_frames(tmp_path, capsys):
    assert main(["interlace", "--seconds", "0.2", "--fps", "10", "--no-gif", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["interlace_0000.png", "interlace_0001.png"]


def test_still_writes_one_picture_at_a_simulated_time(tmp_path, capsys):
    assert main(["lut", "--still", "0.1", "--out", str(tmp_path)]) == 0
    assert [p.name for p in tmp_path.iterdir()] == ["lut.png"]


def test_frames_and_seconds_together_are_refused(capsys):
    status, out = _exit_status(["lut", "--frames", "2", "--seconds", "1"], capsys)
    assert status == 2 and "not both" in out.err


def test_an_output_folder_that_cannot_be_written_fails_before_rendering(tmp_path, capsys, monkeypatch):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    drawn = []
    monkeypatch.setattr(demos.load("lut").Demo, "frame", lambda self, *a: drawn.append(1))
    status, out = _exit_status(["lut", "--frames", "5", "--out", str(blocker / "frames")], capsys)
    assert status == 2 and "--out" in out.err and str(blocker) in out.err
    assert drawn == [] and len(out.err.strip().splitlines()) == 1


def test_the_default_render_covers_one_whole_frame_with_its_vertical_retrace(tmp_path, capsys):
    """The README's first command without a screen: PNG frames and the GIF (every frame one size)."""
    assert main(["refresh", "--headless", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert (tmp_path / "refresh.gif").is_file()
    frame_period = demos.load("refresh").Demo().timing.frame_period
    frames = len(list(tmp_path.glob("refresh_*.png")))
    assert frames * demos.load("refresh").Demo.default_speed / 25 > frame_period
    assert "simulated t = 0 s .. " in out


def _free_display_number() -> int:
    number = 900 + os.getpid() % 90
    while Path(f"/tmp/.X11-unix/X{number}").exists() or Path(f"/tmp/.X{number}-lock").exists():
        number += 1
    return number


def test_a_stale_display_falls_back_to_headless_instead_of_hanging(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("SDL_VIDEODRIVER", "WAYLAND_DISPLAY")}
    env.update(DISPLAY=f":{_free_display_number()}", PYTHONPATH=str(ROOT))
    run = subprocess.run([sys.executable, "-m", "demos", "lut", "--out", str(tmp_path), "--no-gif"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stderr
    assert "no X server answers" in run.stdout and "rendering headless" in run.stdout
    assert len(list(tmp_path.glob("lut_*.png"))) == 50


def test_sdl_falling_back_to_its_offscreen_driver_is_caught_too(tmp_path):
    """No DISPLAY, a WAYLAND_DISPLAY nothing listens on: SDL quietly picks its offscreen driver."""
    env = {k: v for k, v in os.environ.items() if k not in ("SDL_VIDEODRIVER", "DISPLAY")}
    env.update(WAYLAND_DISPLAY=f"phosphor-nowhere-{os.getpid()}", PYTHONPATH=str(ROOT),
               XDG_RUNTIME_DIR=str(tmp_path))
    run = subprocess.run([sys.executable, "-m", "demos", "lut", "--out", str(tmp_path), "--no-gif"],
                         cwd=tmp_path, env=env, capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stderr
    assert "SDL found no display" in run.stdout and "rendering headless" in run.stdout
    assert len(list(tmp_path.glob("lut_*.png"))) == 50
