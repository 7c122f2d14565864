"""Frame buffer: the refresh memory of a raster-scan system.

Hearn & Baker (Computer Graphics, ch. 2, "Raster-Scan Systems") describe the frame
buffer as the memory that holds the intensity of every screen point, scanned one row
at a time by the video controller.  This module models exactly that memory:

* ``width x height`` pixels of ``depth`` bits each, stored as a numpy array indexed
  ``[y, x]`` with ``y`` the scan line counted from the top (the order the beam scans);
* indexed depths 1, 2, 4 and 8 (the value is a colour-table index) and direct-colour
  depths 15 (5-5-5), 16 (5-6-5) and 24 (8-8-8), packed as ``0xRRGGBB``;
* a bit-plane view: plane ``k`` is bit ``k`` of every pixel, as the textbooks draw a
  frame buffer of ``depth`` one-bit planes feeding the colour table;
* ``memory_bytes``: ``width * height * depth / 8`` per page (rounded up), times pages;
* pages for double buffering: an *active* page that drawing goes into and a *visual*
  page that the video controller scans.

Writes made through the methods are checked (a value that does not fit in ``depth``
bits, or a pixel outside memory, raises ValueError, a value of the wrong type
TypeError, and memory is left untouched) and announced to listeners first, so a video controller can scan the
picture up to the beam before it changes.  ``pixels`` is the raw zero-copy array for
numpy work; raw writes are not checked and are seen from the controller's next sync.

Example
-------
>>> fb = FrameBuffer(640, 480, 8)
>>> fb.memory_bytes            # 640 * 480 * 8 / 8
307200
>>> fb.write(3, 2, 0b101)
>>> [int(fb.bit_planes()[k, 2, 3]) for k in range(3)]
[1, 0, 1]
"""

from __future__ import annotations

import numbers

import numpy as np

from .checks import check_choice, check_count, check_int

__all__ = ["FrameBuffer", "FrameBufferError", "INDEXED_DEPTHS", "DIRECT_DEPTHS", "MAX_PIXELS", "MAX_BYTES"]

INDEXED_DEPTHS = (1, 2, 4, 8)
DIRECT_DEPTHS = (15, 16, 24)
MAX_PIXELS = 1 << 26   # 67 M pixels per page: far beyond any real refresh memory
MAX_BYTES = 1 << 28    # 256 MiB of refresh memory in all pages (as stored here)


class FrameBufferError(ValueError):
    """A frame-buffer operation that its depth does not allow (bit planes of a
    direct-colour buffer, RGB packing of an indexed one)."""


def _dtype_for(depth: int):
    if depth <= 8:
        return np.uint8
    if depth <= 16:
        return np.uint16
    return np.uint32


def _integers(value, name: str, maximum: int, as_int64: bool = True) -> np.ndarray:
    """``value`` (an int or an array of ints) as an int64 array within 0..maximum (in its
    own integer dtype with ``as_int64=False``).

    Floats, bools and other types raise TypeError (a pixel value or an address is a
    whole number); integers out of range, even ones too large for int64, ValueError.
    """
    arr = value if isinstance(value, np.ndarray) else np.asarray(value)
    if arr.dtype == object:
        flat = arr.ravel().tolist()
        if not all(isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in flat):
            raise TypeError(f"{name} must be integers, got {_short(value)}")
        bad = next(v for v in flat if not 0 <= v <= maximum)   # object ints: beyond int64
        raise ValueError(f"{name} holds {bad}, outside 0..{maximum}")
    if arr.dtype.kind not in "iu":
        raise TypeError(f"{name} must be integers, got {arr.dtype.name} {_short(value)}")
    if arr.size:
        low, high = (0 if arr.dtype.kind == "u" else arr.min()), arr.max()
        if low < 0 or high > maximum:
            raise ValueError(f"{name} holds {int(low if low < 0 else high)}, outside 0..{maximum}")
    return arr.astype(np.int64, copy=False) if as_int64 else arr


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


class FrameBuffer:
    """Refresh memory of ``pages`` pages, each ``width x height`` pixels of ``depth`` bits.

    Parameters
    ----------
    width, height : int
        Pixels per scan line and scan lines per page.
    depth : int
        Bits per pixel: 1, 2, 4, 8 (indexed) or 15, 16, 24 (direct colour).
    pages : int
        Number of pages (2 for double buffering).
    """

    def __init__(self, width: int, height: int, depth: int = 8, pages: int = 1):
        width = check_count(width, "width", maximum=MAX_PIXELS)
        height = check_count(height, "height", maximum=MAX_PIXELS)
        if width * height > MAX_PIXELS:
            raise ValueError(f"width x height must be at most {MAX_PIXELS:,} pixels per page, "
                             f"got {width}x{height}")
        depth = check_choice(check_int(depth, "depth"), INDEXED_DEPTHS + DIRECT_DEPTHS, "depth")
        pages = check_count(pages, "pages")
        page_size = width * height * np.dtype(_dtype_for(depth)).itemsize
        if pages * page_size > MAX_BYTES:
            raise ValueError(f"pages must be at most {MAX_BYTES // page_size:,} for {width}x{height} pixels of "
                             f"{depth} bits (refresh memory is limited to {MAX_BYTES >> 20} MiB), got {pages:,}")
        self.width, self.height, self.depth, self.pages = width, height, depth, pages
        self.max_value = (1 << self.depth) - 1
        self._memory = np.zeros((self.pages, self.height, self.width), dtype=_dtype_for(self.depth))
        self._active = 0
        self._visual = 0
        self._listeners: list = []
        self.generation = 0  # counts checked writes; renderers use it to skip unchanged frames

    # ------------------------------------------------------------------ geometry
    def __repr__(self) -> str:
        return (f"FrameBuffer({self.width}x{self.height}, depth={self.depth}, pages={self.pages}, "
                f"active={self._active}, visual={self._visual})")

    @property
    def indexed(self) -> bool:
        """True for colour-table (indexed) depths 1, 2, 4, 8."""
        return self.depth in INDEXED_DEPTHS

    @property
    def color_count(self) -> int:
        """Number of distinct pixel values: 2 ** depth (the colours an indexed page can show at once)."""
        return 1 << self.depth

    @property
    def page_bytes(self) -> int:
        """Bytes of one page as the textbook computes it: width*height*depth/8, rounded up."""
        return -(-self.width * self.height * self.depth // 8)

    @property
    def memory_bytes(self) -> int:
        """Bytes of refresh memory for all pages (``pages * page_bytes``)."""
        return self.pages * self.page_bytes

    # ------------------------------------------------------------------ pages
    @property
    def pixels(self) -> np.ndarray:
        """The active page as a zero-copy array indexed [y, x]."""
        return self._memory[self._active]

    def page(self, index: int) -> np.ndarray:
        """Page ``index`` as a zero-copy array indexed [y, x]."""
        return self._memory[self._check_page(index, "page")]

    @property
    def visual_pixels(self) -> np.ndarray:
        """The visual page (the one being scanned) as a zero-copy array."""
        return self._memory[self._visual]

    @property
    def active_page(self) -> int:
        """Index of the page that drawing goes into."""
        return self._active

    @active_page.setter
    def active_page(self, index: int) -> None:
        self._active = self._check_page(index, "active_page")

    @property
    def visual_page(self) -> int:
        """Index of the page the video controller scans.

        Setting it switches at once (mid-frame, like writing the display start address
        register without waiting for retrace); ``VideoController.flip`` latches the
        switch at vertical retrace instead.
        """
        return self._visual

    @visual_page.setter
    def visual_page(self, index: int) -> None:
        index = self._check_page(index, "visual_page")
        if index != self._visual:
            self._announce(index)
            self._announce(self._visual)
            self._visual = index
            self.generation += 1

    def _check_page(self, index, name: str) -> int:
        return check_int(index, name, minimum=0, maximum=self.pages - 1)

    # ------------------------------------------------------------------ listeners
    def add_write_listener(self, callback) -> None:
        """Call ``callback(page)`` before every checked write to ``page``."""
        if not callable(callback):
            raise TypeError(f"callback must be callable, got {type(callback).__name__}")
        self._listeners.append(callback)

    def remove_write_listener(self, callback) -> None:
        self._listeners.remove(callback)

    def _announce(self, page: int) -> None:
        for callback in self._listeners:
            callback(page)

    def touch(self, page: int | None = None) -> None:
        """Announce a write you are about to make through the raw ``pixels`` array.

        Call it before a raw numpy write made in the middle of a frame, so the video
        controller scans everything before the beam with the old contents first.
        """
        self._announce(self._active if page is None else self._check_page(page, "page"))
        self.generation += 1

    # ------------------------------------------------------------------ checks
    def _check_value(self, value, name: str = "value", as_int64: bool = True):
        try:
            return _integers(value, name, self.max_value, as_int64)
        except ValueError as error:
            raise ValueError(f"{error}: it does not fit in {self.depth} bits") from None

    def _check_coords(self, xs, ys, names=("x", "y")):
        xs = _integers(xs, names[0], self.width - 1)
        ys = _integers(ys, names[1], self.height - 1)
        if xs.shape != ys.shape:
            raise ValueError(f"{names[0]} and {names[1]} must have the same shape, got {xs.shape} and {ys.shape}")
        return xs, ys

    def _page_arg(self, page):
        return self._active if page is None else self._check_page(page, "page")

    # ------------------------------------------------------------------ access
    def _check_pixel(self, x, y) -> tuple[int, int]:
        return (check_int(x, "x", minimum=0, maximum=self.width - 1),
                check_int(y, "y", minimum=0, maximum=self.height - 1))

    def read(self, x: int, y: int, page: int | None = None) -> int:
        """Value of pixel (x, y) (y counted from the top)."""
        x, y = self._check_pixel(x, y)
        return int(self._memory[self._page_arg(page), y, x])

    def write(self, x: int, y: int, value: int, page: int | None = None) -> None:
        """Set pixel (x, y) to ``value`` (checked against the depth)."""
        x, y = self._check_pixel(x, y)
        value = check_int(value, "value", minimum=0, maximum=self.max_value)
        p = self._page_arg(page)
        self._announce(p)
        self._memory[p, y, x] = value
        self.generation += 1

    def read_many(self, xs, ys, page: int | None = None) -> np.ndarray:
        """Values of many pixels at once."""
        xs, ys = self._check_coords(xs, ys)
        return self._memory[self._page_arg(page)][ys, xs]

    def write_many(self, xs, ys, values, page: int | None = None) -> None:
        """Bulk write: ``values`` (scalar or one per pixel) at pixels (xs[i], ys[i]).

        Everything is checked before anything is written.
        """
        xs, ys = self._check_coords(xs, ys)
        values = self._check_value(values, "values")
        if values.ndim and values.shape != xs.shape:
            raise ValueError(f"values must be a scalar or shaped like x {xs.shape}, got {values.shape}")
        p = self._page_arg(page)
        self._announce(p)
        self._memory[p][ys, xs] = values
        self.generation += 1

    def fill(self, value: int, page: int | None = None) -> None:
        """Set every pixel of a page to ``value``."""
        value = check_int(value, "value", minimum=0, maximum=self.max_value)
        p = self._page_arg(page)
        self._announce(p)
        self._memory[p].fill(value)
        self.generation += 1

    def clear(self, page: int | None = None) -> None:
        """Set every pixel of a page to 0."""
        self.fill(0, page)

    def load(self, array, page: int | None = None) -> None:
        """Copy a whole (height, width) array of pixel values into a page (checked)."""
        array = self._check_value(array, "array", as_int64=False)    # checked in range: copied as it is
        if array.shape != (self.height, self.width):
            raise ValueError(f"array must have shape {(self.height, self.width)}, got {array.shape}")
        p = self._page_arg(page)
        self._announce(p)
        self._memory[p][...] = array
        self.generation += 1

    # ------------------------------------------------------------------ bit planes
    def _require_indexed(self, what: str) -> None:
        if not self.indexed:
            raise FrameBufferError(f"depth {self.depth} is direct colour: {what} exists only for indexed depths "
                                   f"{INDEXED_DEPTHS}")

    def bit_planes(self, page: int | None = None) -> np.ndarray:
        """Planes as a (depth, height, width) uint8 array of 0/1: plane k = bit k of every pixel."""
        self._require_indexed("the bit-plane view")
        mem = self._memory[self._page_arg(page)]
        shifts = np.arange(self.depth, dtype=np.uint8).reshape(-1, 1, 1)
        return ((mem[None, :, :] >> shifts) & 1).astype(np.uint8)

    def plane(self, k: int, page: int | None = None) -> np.ndarray:
        """Bit plane k as a (height, width) uint8 array of 0/1."""
        self._require_indexed("the bit-plane view")
        k = self._check_plane(k)
        return ((self._memory[self._page_arg(page)] >> k) & 1).astype(np.uint8)

    def _check_plane(self, k) -> int:
        return check_int(k, "k", minimum=0, maximum=self.depth - 1)

    def _check_bits(self, bits, shape, name: str) -> np.ndarray:
        bits = np.asarray(bits)
        if bits.dtype == bool:
            bits = bits.astype(np.uint8)
        bits = _integers(bits, name, 1)
        if bits.shape != shape:
            raise ValueError(f"{name} must have shape {shape}, got {bits.shape}")
        return bits.astype(self._memory.dtype)

    def set_plane(self, k: int, bits, page: int | None = None) -> None:
        """Replace bit plane k with a (height, width) array of 0/1."""
        self._require_indexed("the bit-plane view")
        k = self._check_plane(k)
        bits = self._check_bits(bits, (self.height, self.width), "bits")
        p = self._page_arg(page)
        self._announce(p)
        mem = self._memory[p]
        mem &= np.array(~(1 << k) & self.max_value, dtype=mem.dtype)
        mem |= bits << np.array(k, dtype=mem.dtype)
        self.generation += 1

    def set_bit_planes(self, planes, page: int | None = None) -> None:
        """Replace all planes from a (depth, height, width) array of 0/1."""
        self._require_indexed("the bit-plane view")
        planes = self._check_bits(planes, (self.depth, self.height, self.width), "planes")
        shifts = np.arange(self.depth, dtype=self._memory.dtype).reshape(-1, 1, 1)
        p = self._page_arg(page)
        self._announce(p)
        self._memory[p][...] = np.bitwise_or.reduce(planes << shifts, axis=0)
        self.generation += 1

    # ------------------------------------------------------------------ packed memory
    def packed(self, page: int | None = None) -> bytes:
        """The page as the hardware stores it: row-major, sub-byte pixels MSB first.

        ``len(fb.packed()) == fb.page_bytes``.  15/16-bit pixels are little-endian
        words; 24-bit pixels are three bytes R, G, B.
        """
        mem = self._memory[self._page_arg(page)].ravel()
        if self.depth < 8:
            per_byte = 8 // self.depth
            padded = np.zeros(-(-mem.size // per_byte) * per_byte, dtype=np.uint8)
            padded[:mem.size] = mem
            groups = padded.reshape(-1, per_byte).astype(np.uint16)
            shifts = (self.depth * np.arange(per_byte - 1, -1, -1)).astype(np.uint16)
            return (groups << shifts).sum(axis=1).astype(np.uint8).tobytes()
        if self.depth == 8:
            return mem.tobytes()
        if self.depth in (15, 16):
            return mem.astype("<u2").tobytes()
        rgb = np.stack([(mem >> 16) & 0xFF, (mem >> 8) & 0xFF, mem & 0xFF], axis=1)
        return rgb.astype(np.uint8).tobytes()

    # ------------------------------------------------------------------ direct colour
    def encode_rgb(self, r: int, g: int, b: int) -> int:
        """Pack 8-bit r, g, b into a direct-colour pixel value for this depth."""
        if self.indexed:
            raise FrameBufferError(f"depth {self.depth} is indexed: write a colour-table index instead")
        r, g, b = (check_int(v, n, minimum=0, maximum=255) for v, n in ((r, "r"), (g, "g"), (b, "b")))
        if self.depth == 24:
            return (r << 16) | (g << 8) | b
        if self.depth == 16:
            return ((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3)
        return ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3)

    def decode_rgb(self, values) -> np.ndarray:
        """Direct-colour pixel values -> (..., 3) uint8 RGB (5/6-bit fields expanded)."""
        if self.indexed:
            raise FrameBufferError(f"depth {self.depth} is indexed: colours come from the lookup table")
        return decode_direct(_integers(values, "values", self.max_value), self.depth)


def decode_direct(values: np.ndarray, depth: int) -> np.ndarray:
    """Unpack 15/16/24-bit direct-colour pixels to (..., 3) uint8 RGB."""
    v = values.astype(np.uint32)
    if depth == 24:
        r, g, b = (v >> 16) & 0xFF, (v >> 8) & 0xFF, v & 0xFF
    elif depth == 16:
        r, g, b = (v >> 11) & 0x1F, (v >> 5) & 0x3F, v & 0x1F
        r, g, b = (r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)
    elif depth == 15:
        r, g, b = (v >> 10) & 0x1F, (v >> 5) & 0x1F, v & 0x1F
        r, g, b = (r << 3) | (r >> 2), (g << 3) | (g >> 2), (b << 3) | (b >> 2)
    else:
        raise FrameBufferError(f"depth {depth} is not a direct-colour depth {DIRECT_DEPTHS}")
    return np.stack([r, g, b], axis=-1).astype(np.uint8)
