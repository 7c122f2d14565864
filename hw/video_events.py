"""The video controller's events: retrace, scan-line compare and the run loop that fires them.

Hearn & Baker's video controller raises signals as the beam moves: the start of every
horizontal retrace ("hblank"), of the vertical retrace ("vblank") and its sync pulse
("vsync"), the end of a field or frame, and a scan-line compare (the beam reaching a
chosen row, ``on_line``: what raster-bar and split-screen programs hook).  Each is a
periodic ``Schedule`` on the pixel clock; a heap orders them, and ``_run_to`` fires
them in tick order, latching a pending page flip at its tick in between, and lets the
scan-out catch up (``sync``) when the run returns.  A line program (``on_lines``) is
the compiled counterpart of an ``on_line`` callback that writes the lookup table.

``EventScheduler`` is the half of ``hw.video.VideoController`` that does this; it uses
the controller's clock (``_tick``, ``_clock_hz``, ``_field_ticks``, ``_frame_ticks``,
``_h_total``, ``_fields``), its flip latch (``_flip_pending``, ``_flip_tick``,
``_latch_flip``), its line programs (``_programs``, ``_run_programs``) and ``sync``.
"""

from __future__ import annotations

import heapq
import math
from typing import NamedTuple

import numpy as np

from .checks import check_choice, check_int, check_int_array

__all__ = ["Event", "EVENT_KINDS", "MAX_EVENTS_PER_RUN", "EventScheduler", "Schedule"]

EVENT_KINDS = ("hblank", "vblank", "vsync", "field_end", "frame_end")
# Callback events one run call may fire (about two seconds of Python callbacks): a run
# that would fire more is refused up front, naming its argument, instead of spinning for
# a minute (issue 14: one hblank callback and run_for(3600) is 113 million calls).
MAX_EVENTS_PER_RUN = 1_000_000
_new_tuple = tuple.__new__  # builds an Event without NamedTuple's Python-level __new__


class Event(NamedTuple):
    """What happened, when: passed to event callbacks."""

    kind: str
    tick: int
    time: float
    frame: int
    field: int
    row: int | None = None


class Schedule:
    """A periodic event: fires at ``period * k + offset`` for every offset."""

    __slots__ = ("kind", "period", "offsets", "callbacks", "row", "single", "ends")

    def __init__(self, kind, period, offsets, row=None):
        self.kind = kind
        self.period = period
        self.offsets = sorted(offsets)
        self.single = len(self.offsets) == 1
        self.ends = 1 if kind in ("field_end", "frame_end") else 0
        self.callbacks = []
        self.row = row

    def next_after(self, tick: int) -> int:
        if self.single:
            off = self.offsets[0]
            return ((tick - off) // self.period + 1) * self.period + off
        base = (tick // self.period) * self.period
        for off in self.offsets:
            if base + off > tick:
                return base + off
        return base + self.period + self.offsets[0]


class EventScheduler:
    """Subscriptions to the controller's periodic events and the loop that fires them
    (mixed into ``hw.video.VideoController``)."""

    _schedules: dict
    _heap: list

    # ------------------------------------------------------------------ events
    def on(self, kind: str, callback):
        """Call ``callback(event)`` at every event of ``kind``; returns a handle for ``off``.

        Kinds: "hblank" (start of horizontal retrace, every line), "vblank" (start of
        vertical retrace, every field), "vsync" (start of the vertical sync pulse),
        "field_end", "frame_end".
        """
        check_choice(kind, EVENT_KINDS, "kind")
        _check_callback(callback)
        t = self.timing
        offsets_by_kind = {
            "hblank": (self._h_total, [t.h_active]),
            "vblank": (self._frame_ticks, self._vblank_offsets),
            "vsync": (self._frame_ticks, self._vsync_offsets),
            "field_end": (self._field_ticks, [0]),
            "frame_end": (self._frame_ticks, [0]),
        }
        period, offsets = offsets_by_kind[kind]
        return self._subscribe((kind, None), Schedule(kind, period, offsets), callback)

    def on_line(self, row: int, callback):
        """Scan-line compare: call ``callback(event)`` when the beam reaches the start of ``row``."""
        t = self.timing
        row = check_int(row, "row", minimum=0, maximum=t.v_active - 1)
        _check_callback(callback)
        if t.interlaced:
            f = self.field_order.index(row % 2)
            line = int(self._field_first_line[f]) + row // 2
        else:
            line = row
        return self._subscribe(("line", row), Schedule("line", self._frame_ticks, [line * self._h_total], row),
                               callback)

    def _subscribe(self, key, schedule: Schedule, callback):
        existing = self._schedules.get(key)
        if existing is None:
            self._schedules[key] = schedule
            existing = schedule
            self._rebuild_heap()
        existing.callbacks.append(callback)
        return (key, callback)

    def on_lines(self, rows, index: int, levels):
        """A line program: every frame, when the beam reaches the start of ``rows[i]``,
        lookup-table entry ``index`` takes ``levels[i]`` (DAC levels) — the picture,
        the table and its write counts are those of ``on_line(rows[i], lambda e:
        lut.set(index, levels[i]))`` for each i, without a Python call per line (see
        ``hw.line_writes``).  Returns a handle for ``off``.
        """
        if self.lut is None or not self.framebuffer.indexed:
            raise ValueError("on_lines needs an indexed frame buffer with a lookup table")
        t = self.timing
        rows = check_int_array(list(rows) if not isinstance(rows, np.ndarray) else rows, "rows",
                               shape=(None,), minimum=0, maximum=t.v_active - 1)
        index = check_int(index, "index", minimum=0, maximum=self.lut.entries - 1)
        levels = check_int_array(levels, "levels", shape=(len(rows), 3), minimum=0, maximum=self.lut.max_level)
        if t.interlaced:
            first = self._field_first_line[[self.field_order.index(p) for p in rows % 2]]
            lines = first + rows // 2
        else:
            lines = rows
        self.sync()   # the programs so far are brought to now; this one starts after it
        key = ("lines", object())
        # an entry no pixel value addresses is written and counted but never scanned
        rgb8 = np.array(self._to8, dtype=np.uint8)[levels] if index < self._colours else None
        self._programs.add(key, (lines * self._h_total).astype(np.int64), index, levels, rgb8, self._tick)
        return (key, None)

    def off(self, handle) -> None:
        """Remove a callback registered with ``on`` or ``on_line``, or a line program."""
        if not (isinstance(handle, tuple) and len(handle) == 2 and isinstance(handle[0], tuple)):
            raise TypeError(f"handle must be what on(), on_line() or on_lines() returned, got {type(handle).__name__}")
        key, callback = handle
        if key in self._programs.programs:
            self.sync()
            self._programs.remove(key)
            return
        schedule = self._schedules.get(key)
        if schedule is None or callback not in schedule.callbacks:
            raise ValueError("handle: that callback is not registered")
        schedule.callbacks.remove(callback)
        if not schedule.callbacks:
            del self._schedules[key]
            self._rebuild_heap()

    def _rebuild_heap(self) -> None:
        self._heap = [(s.next_after(self._tick), i, s) for i, s in enumerate(self._schedules.values())]
        heapq.heapify(self._heap)

    def _fire(self, schedule: Schedule, tick: int) -> None:
        if self._programs:   # the table as the line programs have left it by now
            self._run_programs(tick)
        fields_done = tick // self._field_ticks - schedule.ends  # an end event names what ended
        event = _new_tuple(Event, (schedule.kind, tick, tick / self._clock_hz,
                                   fields_done // self._fields, fields_done, schedule.row))
        callbacks = schedule.callbacks
        if len(callbacks) == 1:
            callbacks[0](event)
        else:
            for callback in list(callbacks):
                callback(event)

    def _events_until(self, target: int) -> int:
        """Callback events due in (now, target]."""
        tick, total = self._tick, 0
        for schedule in self._schedules.values():
            for off in schedule.offsets:
                total += (target - off) // schedule.period - (tick - off) // schedule.period
        return total

    def check_run(self, target: int, name: str = "target") -> None:
        """Raise ValueError, naming ``name``, if a run to pixel clock ``target`` would be
        refused (more than ``MAX_EVENTS_PER_RUN`` callback events); change nothing.

        A machine sharing a clock with others can ask every device first, so a refused
        run leaves all of them where they were."""
        due = self._events_until(target)
        if due > MAX_EVENTS_PER_RUN:
            per_second = due / ((target - self._tick) / self._clock_hz)
            raise ValueError(f"{name}: that run would fire {due:,} callback events; one run call fires at most "
                             f"{MAX_EVENTS_PER_RUN:,}, so run in steps of at most "
                             f"{MAX_EVENTS_PER_RUN / per_second:.3g} s")

    def _run_to(self, target: int, name: str) -> None:
        self.check_run(target, name)
        fired = 0
        heap = self._heap
        while True:
            best = heap[0][0] if heap else math.inf
            if self._flip_pending and self._flip_tick <= best and self._flip_tick <= target:
                self._tick = self._flip_tick
                self._latch_flip(self._flip_tick)
                continue
            if best > target:
                break
            if len(heap) == 1 and not self._flip_pending:
                fired += self._run_single_schedule(target)
                heap = self._heap
                continue
            _, order, schedule = heap[0]
            self._tick = best
            heapq.heapreplace(heap, (schedule.next_after(best), order, schedule))
            self._fire(schedule, best)
            heap = self._heap  # a callback may have (un)subscribed and rebuilt it
            fired += 1
            if fired > MAX_EVENTS_PER_RUN:   # callbacks that keep subscribing more
                raise RuntimeError(f"more than {MAX_EVENTS_PER_RUN:,} events in one run call: callbacks keep "
                                   "adding events; run in smaller steps")
        self._tick = int(target)
        self.sync()

    def _run_single_schedule(self, target: int) -> int:
        """Fast path for the common case of one event source (e.g. a per-line callback)."""
        heap = self._heap
        tick, order, schedule = heap[0]
        period = schedule.period
        single = schedule.single
        callbacks = schedule.callbacks
        kind, row, ends = schedule.kind, schedule.row, schedule.ends
        field_ticks, fields, clock = self._field_ticks, self._fields, self._clock_hz
        fired = 0
        programs = self._programs
        while tick <= target:
            self._tick = tick
            if programs:
                self._run_programs(tick)
            done = tick // field_ticks - ends
            event = _new_tuple(Event, (kind, tick, tick / clock, done // fields, done, row))
            if len(callbacks) == 1:
                callbacks[0](event)
            else:
                for callback in list(callbacks):
                    callback(event)
            fired += 1
            tick = tick + period if single else schedule.next_after(tick)
            if self._heap is not heap or self._flip_pending or fired > MAX_EVENTS_PER_RUN:
                break
        if self._heap is heap:
            heap[0] = (tick, order, schedule)
        return fired


def _check_callback(callback) -> None:
    if not callable(callback):
        raise TypeError(f"callback must be callable, got {type(callback).__name__}")
