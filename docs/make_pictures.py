"""Make every picture in docs/images/ from the demos, so the README shows what they do now.

Run from the project root after a change to a demo's picture, then look at each file:

    python docs/make_pictures.py            # all of them
    python docs/make_pictures.py lut vector # some

Each still is ``python -m demos NAME --still T`` (after the keys listed, pressed at the
start); the animation is ``python -m demos refresh --headless`` with the options below.
The README quotes these commands: change them here and there together.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
IMAGES = ROOT / "docs" / "images"

#: file name -> (demo, simulated time of the still in seconds, keys pressed first)
STILLS = {
    "refresh": ("refresh", 0.3, ""),
    "interlace": ("interlace", 1.1, ""),
    "lut": ("lut", 1.0, ""),
    "double-buffer": ("double-buffer", 0.36, ""),
    "vector": ("vector", 0.1, ""),
    "storage-tube": ("storage-tube", 3.4, ""),     # the graph complete, nothing refreshed but the cursor
    "input": ("input", 8.7, ""),                   # the tour: the light pen has just picked the rectangle
    "raster-vs-vector": ("raster-vs-vector", 0.5, ""),
    "raster-vs-vector-zoom": ("raster-vs-vector", 0.5, "z"),
    "algorithms": ("algorithms", 3.0, ""),
    "clipping": ("clipping", 2.6, ""),          # a line clipped at two edges: a three-step trace
    "curves": ("curves", 2.0, ""),
    "3d": ("3d", 2.0, ""),
    "projections": ("projections", 2.0, ""),
    "hidden-surface": ("hidden-surface", 2.0, ""),
    "fill": ("fill", 2.0, ""),
    "antialias": ("antialias", 2.0, ""),
    "transforms": ("transforms", 2.0, ""),
    "color": ("color", 2.0, ""),
    "halftone": ("halftone", 2.0, ""),
    "displays": ("displays", 1.7, ""),
    "text-mode": ("text-mode", 0.306, ""),
    "bgi-clock": ("bgi-clock", None, ""),     # None: the program's own STILL time (picture complete)
}

#: the README's animation: python -m demos refresh --headless --speed 0.25 --seconds 4.4 --fps 12.5
#: 4.4 s of animation at 1/4 speed = 1.1 simulated seconds: two whole 2 Hz frames, each with
#: its vertical retrace, and the start of a third
ANIMATION = {"name": "refresh", "speed": 0.25, "seconds": 4.4, "fps": 12.5}


def make_still(file_name: str) -> Path:
    import demos
    from display.headless import still

    demo, t, keys = STILLS[file_name]
    module = demos.load(demo)
    scene = module.Demo()
    t = module.STILL if t is None else t
    for key in keys:
        scene.key(key)
    return still(scene, t, IMAGES / f"{file_name}.png")


def make_animation() -> Path:
    import demos
    from display.headless import render_frames, write_gif

    scene = demos.load(ANIMATION["name"]).Demo()
    frames = render_frames(scene, seconds=ANIMATION["seconds"], fps=ANIMATION["fps"], speed=ANIMATION["speed"])
    return write_gif(frames, IMAGES / f"{ANIMATION['name']}.gif", fps=ANIMATION["fps"])


def main(names) -> None:
    sys.path.insert(0, str(ROOT))
    wanted = names or [*STILLS, "refresh.gif"]
    unknown = [n for n in wanted if n not in STILLS and n != "refresh.gif"]
    if unknown:
        sys.exit(f"no picture called {', '.join(unknown)}; pictures: {', '.join(STILLS)}, refresh.gif")
    for name in wanted:
        print(f"wrote {make_animation() if name == 'refresh.gif' else make_still(name)}", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
