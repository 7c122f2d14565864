"""Passive-matrix LCD: row-at-a-time addressing, slow liquid crystal, crosstalk.

A passive matrix has no switch at the cell: row electrodes on one glass plate, column
electrodes on the other, and a cell is the liquid crystal where they cross.  Rows are
selected one at a time (multiplexed) while the columns carry the selected row's data,
so every cell sees its own select pulse for 1/N of the frame and the other rows' data
for the rest.  The liquid crystal is slow on purpose and answers the RMS voltage over
the frame; grey levels come from frame-rate control (on in a fraction of the frames),
which the RMS averages the same way.  What follows, in this model:

* Alt and Pleshko's limit: with the best select voltage (sqrt(N) times the data
  voltage) the RMS voltages of an "on" and an "off" cell differ only by the ratio
  ``sqrt((sqrt(N) + 1) / (sqrt(N) - 1))`` (1.067 for N = 240), so the liquid crystal's
  transmission curve must rise from threshold to saturation within that ratio.  A TN
  cell (``liquid_crystal="TN"``, saturation/threshold ~1.39) is fully on only up to
  about 10 rows; the steeper super-twisted nematic (STN, ~1.06) allows a 240-row
  section, so a 480-line laptop screen was driven as two halves ("dual scan", DSTN):
  ``multiplex`` = rows per section.
* slow response: STN/FSTN cells take ~350 ms to switch, TN segment cells ~200 ms
  (Phoenix Display's technical notes), so a moving bar leaves a long smear and a mouse
  pointer "submarines".
* crosstalk: real electrodes are not ideal.  The select pulse on a row sags in
  proportion to how many of its cells are on (row electrode resistance carrying the
  load of the switching columns: *horizontal* crosstalk: bright cells in a busy row come
  out dimmer), and a column's waveform leaks into the cells it does not address in
  proportion to how many of its cells are on (*vertical* crosstalk: the dark cells
  above and below a bright object glow faintly).  Both show as faint streaks along the rows and columns of a
  bright object, the "ghosting" of passive screens.  The two coefficients are this
  model's, sized to be visible, not measured figures.
* contrast: STN ~10:1, colour STN ~25:1 (Phoenix Display): ``contrast`` sets the
  leakage of a black cell.

Example
-------
>>> import hw
>>> m = hw.Machine(timing=hw.timing.TEACHING_16x12, depth=4, pages=1)
>>> stn = hw.PassiveMatrixLCD(m)
>>> stn.multiplex, round(stn.selection_ratio, 4)       # 12 rows, two sections of 6
(6, 1.5427)
>>> round(hw.PassiveMatrixLCD(m, dual_scan=False, liquid_crystal="TN").on_level, 3)
0.965
"""

from __future__ import annotations

import math

import numpy as np

from .checks import check_bool, check_choice, check_real
from .hold_panel import HoldPanel

__all__ = ["PassiveMatrixLCD", "LIQUID_CRYSTALS"]

#: name -> (saturation / threshold voltage of the transmission curve, 90 %-90 % switching
#: time in seconds, contrast ratio); Kent State LCI's STN notes and Phoenix Display's tables.
LIQUID_CRYSTALS = {
    "STN": (1.06, 0.35, 10.0),
    "TN": (1.39, 0.20, 9.0),
}


def _smoothstep(u):
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def _ratio(select: float, rows: int) -> float:
    """V_on / V_off (RMS) of a select pulse ``select`` times the data voltage on ``rows`` rows."""
    return math.sqrt(((select + 1.0) ** 2 + rows - 1) / ((select - 1.0) ** 2 + rows - 1))


def _select_voltage(rows: int, steepness: float) -> float:
    """The select pulse (in data voltages) the driver uses: Alt and Pleshko's sqrt(N),
    which gives the largest on/off ratio; or, when that ratio is more than the liquid
    crystal needs, the lower pulse that puts "on" just at saturation, so grey levels
    (frame-rate control) spread over the whole transmission curve."""
    best = math.sqrt(rows)
    if rows < 2 or _ratio(best, rows) <= steepness:
        return best
    low, high = 1.0, best               # _ratio grows with the pulse up to sqrt(N)
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if _ratio(mid, rows) < steepness else (low, mid)
    return high


class PassiveMatrixLCD(HoldPanel):
    """A passive-matrix (multiplexed) LCD on a machine's scan-out.

    Parameters
    ----------
    machine : hw.Machine
    liquid_crystal : str
        ``"STN"`` (default) or ``"TN"``: the steepness of the transmission curve, the
        response time and the contrast (``LIQUID_CRYSTALS``).
    dual_scan : bool
        Drive the top and bottom halves as two sections at once (DSTN; default True),
        halving the multiplex ratio.
    response_time : float or None
        Override the liquid crystal's switching time (seconds, 10-90 %).
    horizontal_crosstalk, vertical_crosstalk : float
        Model coefficients (0 for an ideal matrix).
    history : int
        Records kept per row.
    """

    technology = "passive-matrix LCD"
    content_dtype = np.uint16         # the levels cells settle to (they depend on the whole frame), /65535

    def __init__(self, machine, *, liquid_crystal: str = "STN", dual_scan: bool = True,
                 response_time: float | None = None, horizontal_crosstalk: float = 0.03,
                 vertical_crosstalk: float = 0.25, history: int = 8):
        liquid_crystal = check_choice(liquid_crystal, tuple(LIQUID_CRYSTALS), "liquid_crystal")
        dual_scan = check_bool(dual_scan, "dual_scan")
        steepness, switching, contrast = LIQUID_CRYSTALS[liquid_crystal]
        if response_time is not None:
            switching = check_real(response_time, "response_time", minimum=1e-6, maximum=100.0)
        self.horizontal_crosstalk = check_real(horizontal_crosstalk, "horizontal_crosstalk", minimum=0.0,
                                               maximum=0.5)
        self.vertical_crosstalk = check_real(vertical_crosstalk, "vertical_crosstalk", minimum=0.0, maximum=0.5)
        super().__init__(machine, rise_time=switching, fall_time=switching, black=1.0 / contrast,
                         history=history)
        self.liquid_crystal, self.steepness, self.contrast = liquid_crystal, steepness, contrast
        self.dual_scan = dual_scan and self.height >= 2
        self.multiplex = (self.height + 1) // 2 if self.dual_scan else self.height
        self.select_voltage = _select_voltage(self.multiplex, self.steepness)

    @property
    def selection_ratio(self) -> float:
        """Alt-Pleshko: the largest V_on / V_off (RMS) that ``multiplex`` rows allow."""
        return _ratio(math.sqrt(self.multiplex), self.multiplex) if self.multiplex > 1 else math.inf

    @property
    def on_level(self) -> float:
        """Transmission of a fully driven cell in an ideal matrix (1.0 when the liquid
        crystal saturates within the selection ratio)."""
        return float(_smoothstep((self.selection_ratio - 1.0) / (self.steepness - 1.0)))

    def _mapping(self):
        return 0.0, 1.0 / 65535.0

    def _source(self, rows, beam_rgb):
        return self._targets(rows, beam_rgb), np.arange(rows.size)

    def _targets(self, rows, beam_rgb):
        """Transmission each cell of ``rows`` settles to: the RMS voltage over a frame
        (select pulse, the other rows' data, crosstalk) through the liquid crystal's curve."""
        from ._hold_kernel import multiplexed_targets

        return multiplexed_targets(rows, beam_rgb, self.multiplex, self.select_voltage, self.dual_scan,
                                   self.horizontal_crosstalk, self.vertical_crosstalk, self.steepness, self.black)
