"""Benchmark: display processor + vector CRT (P39, 1024x1024, 60 pictures per simulated second).

Target (issue 9): at least 4,000,000 drawn vectors per wall-clock second for a
10,000-vector file refreshing 60 times a second (issue 4 asked 600,000).  Prints, for files of
1k, 10k and 100k short vectors, the refresh rate their timing gives them, the vectors
drawn per wall second and the real-time factor (the fastest of three runs); then the
cost per vector for three vector lengths (cost should be linear in number and length);
then the same pictures computed the straightforward way (scikit-image ``draw.line`` per
vector into a float buffer, numpy exponential decay per picture) on the same data, and
the ratio.

Run: ``python -m tests.perf.bench_vector`` (or ``python tests/perf/bench_vector.py``).
``--quick`` (and tests/test_benchmarks.py) runs ``check()``: ours and the scikit-image
peer light the same pixels of the same beam, except at most 1 % of the peer's (where
the two round a segment's last pixel differently), and never a pixel the peer leaves dark.
"""

from __future__ import annotations

import math
import os
import sys
import time

import numpy as np

if __package__ in (None, ""):
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

from hw.displayfile import DisplayFile, encode  # noqa: E402
from hw.display_processor import DisplayProcessor  # noqa: E402
from hw.vector_crt import VectorCRT  # noqa: E402
from tests.perf._timing import run  # noqa: E402

SIZE = 1024
FPS = 60


def walk_file(n: int, length: int, seed: int = 1) -> DisplayFile:
    """n connected relative vectors of about ``length`` units (a random walk), then HALT.

    Files longer than 10,000 vectors call a 10,000-vector subroutine several times from
    different starting points (display memory holds 64K words), as display files did.
    """
    rng = np.random.default_rng(seed)
    per_sub = min(n, 10_000)
    angles = rng.uniform(0, 2 * np.pi, per_sub)
    dx = np.round(length * np.cos(angles)).astype(int)
    dy = np.round(length * np.sin(angles)).astype(int)
    dx[1::2], dy[1::2] = -dx[0::2][:len(dx[1::2])], -dy[0::2][:len(dy[1::2])]   # stay near the start
    calls = math.ceil(n / per_sub)
    sub_start = 4 * calls + 1                       # MOVE (2 words) + CALL (2 words) per call, HALT
    main = []
    for k in range(calls):
        main += encode("MOVE", 100 + (k * 97) % 800, 100 + (k * 389) % 800) + encode("CALL", sub_start)
    main += encode("HALT")
    sub = [w for a, b in zip(dx, dy) for w in encode("LINER", int(a), int(b))] + encode("RET")
    return DisplayFile(main + sub)


def simulate(df: DisplayFile, seconds: float = 1.0, phosphor: str = "P39"):
    """Processor + CRT for ``seconds`` of simulated time; returns (wall s, vectors drawn, refresh Hz)."""
    dp = DisplayProcessor(df)
    crt = VectorCRT(SIZE, phosphor=phosphor)
    out = np.empty((SIZE, SIZE, 3), dtype=np.float32)
    crt.deposit(dp.run(1 / FPS))         # compile and warm up outside the timing
    crt.image(dp.time, out=out)
    drawn = 0
    start = time.perf_counter()
    for _ in range(int(round(seconds * FPS))):
        segments = dp.run(1 / FPS)
        drawn += len(segments)
        crt.deposit(segments)
        crt.image(dp.time, out=out)
    return time.perf_counter() - start, drawn, dp.refresh_rate_hz


def best_simulation(df: DisplayFile, seconds: float = 1.0, repeats: int = 3):
    """``simulate`` ``repeats`` times, the fastest run (the machine is shared)."""
    return min(simulate(df, seconds) for _ in range(repeats))


def peer_pictures(df: DisplayFile, frames: int = 3):
    """The straightforward way on the same beam: skimage.draw.line per vector, numpy decay."""
    from skimage.draw import line
    from hw.phosphor import get_phosphor
    tau = get_phosphor("P39").components[0].tau
    dp = DisplayProcessor(df)
    energy = np.zeros((SIZE, SIZE), dtype=np.float32)
    drawn = 0
    start = time.perf_counter()
    for _ in range(frames):
        s = dp.run(1 / FPS)
        energy *= np.float32(math.exp(-1 / FPS / tau))
        for x0, y0, x1, y1, t0, t1 in zip(s.x0, s.y0, s.x1, s.y1, s.t0, s.t1):
            rr, cc = line(int(1023 - round(y0)), int(round(x0)), int(1023 - round(y1)), int(round(x1)))
            ok = (rr >= 0) & (rr < SIZE) & (cc >= 0) & (cc < SIZE)
            energy[rr[ok], cc[ok]] += np.float32((t1 - t0) * 1e8 / max(len(rr), 1))
        _ = np.repeat(energy[..., None], 3, axis=2)
        drawn += len(s)
    return time.perf_counter() - start, drawn


def lit_pixels(df: DisplayFile):
    """One picture of ``df`` (the first refresh): the pixels our CRT lights and the pixels
    skimage.draw.line lights for the same beam segments, as two boolean masks."""
    from skimage.draw import line
    dp = DisplayProcessor(df)
    crt = VectorCRT(SIZE, phosphor="P39")
    segments = dp.run(1 / FPS)
    crt.deposit(segments)
    ours = crt.image(dp.time)[..., 1] > 0
    peer = np.zeros((SIZE, SIZE), dtype=bool)
    for x0, y0, x1, y1 in zip(segments.x0, segments.y0, segments.x1, segments.y1):
        rr, cc = line(int(1023 - round(y0)), int(round(x0)), int(1023 - round(y1)), int(round(x1)))
        ok = (rr >= 0) & (rr < SIZE) & (cc >= 0) & (cc < SIZE)
        peer[rr[ok], cc[ok]] = True
    return ours, peer


def check() -> None:
    """Ours and the peer light the same pixels, to the documented difference."""
    ours, peer = lit_pixels(walk_file(1_000, 10))
    assert peer.sum() > 300
    assert not (ours & ~peer).any(), "the CRT lit pixels no line of the beam crosses"
    assert (peer & ~ours).sum() <= 0.01 * peer.sum(), "the CRT left dark pixels the beam drew"


def main() -> None:
    print(f"display processor + vector CRT: P39, {SIZE}x{SIZE}, {FPS} pictures per simulated second")
    print(f"{'vectors':>8} {'refresh Hz':>10} {'drawn/sim s':>12} {'wall s':>8} {'vectors/wall s':>15} {'x real time':>12}")
    rates = {}
    for n in (1_000, 10_000, 100_000):
        wall, drawn, hz = best_simulation(walk_file(n, 10))
        rates[n] = drawn / wall
        print(f"{n:>8} {hz:>10.1f} {drawn:>12,} {wall:>8.3f} {drawn / wall:>15,.0f} {1 / wall:>12.2f}")
    verdict = "meets" if rates[10_000] >= 4_000_000 else "MISSES"
    print(f"10k-vector file: {rates[10_000]:,.0f} vectors per wall second ({verdict} issue 9's 4,000,000 target; "
          f"load average {os.getloadavg()[0]:.1f})")

    fixed, _, _ = simulate(DisplayFile(encode("HALT")), seconds=0.25)
    print(f"\ncost against vector length (10,000 vectors, 0.25 s simulated; the {fixed / 15 * 1e3:.1f} ms "
          "per picture of an empty screen subtracted):")
    for length in (10, 40, 160):
        wall, drawn, hz = simulate(walk_file(10_000, length), seconds=0.25)
        marginal = max(wall - fixed, 0.0) / drawn
        print(f"  length {length:>3} units: refresh {hz:5.1f} Hz, {marginal * 1e9:8.1f} ns per vector, "
              f"{marginal / length * 1e9:6.2f} ns per beam unit")

    df = walk_file(1_000, 10)
    peer_wall, peer_drawn = min(peer_pictures(df) for _ in range(3))
    ours_wall, ours_drawn, _ = best_simulation(df, seconds=3 / FPS)
    ratio = (ours_drawn / ours_wall) / (peer_drawn / peer_wall)
    print(f"\npeer (skimage.draw.line per vector + numpy decay), 1k vectors: "
          f"{peer_drawn / peer_wall:,.0f} vectors/s; ours {ours_drawn / ours_wall:,.0f} vectors/s; "
          f"ratio {ratio:.1f}x")


if __name__ == "__main__":
    run(main, check)
