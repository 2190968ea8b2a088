"""netpbm PBM / PGM / PPM (P1..P6), plain (ASCII) and raw (binary).

Follows the netpbm format pages (pbm(5), pgm(5), ppm(5)) and libnetpbm's
reader (lib/fileio.c ``pm_getc`` / ``pm_getuint``):

* header: magic, width, height and (not for PBM) maxval, separated by any
  whitespace (space, TAB, CR, LF, VT, FF); a comment runs from ``#`` to the
  next CR or LF and may sit anywhere a delimiter may. As in ``pm_getc``, a
  comment reads as the end-of-line that closes it, so it also delimits, and
  a comment right after the last header token *is* that token's single
  delimiting whitespace (``"255#x\\n"`` then the raster).
* binary rasters follow exactly one delimiter character; samples are one byte
  when maxval < 256, else two bytes big-endian. P4 packs 8 pixels a byte,
  most significant bit first, each row padded to a whole byte.
* plain rasters: decimal samples separated by whitespace, comments allowed
  (libnetpbm reads them with ``pm_getuint``, which calls ``pm_getc``); P1
  samples are single ``0``/``1`` characters and need no separators.
* PBM: 1 = black. Here a bit image becomes a one-channel image with maxval 1
  in the usual grey sense (0 = black, 1 = white), so P1/P4 and a P2/P5 with
  maxval 1 read alike.
* several images may follow one another (whitespace between them is
  skipped, as ``pm_nextimage`` does; so, more leniently, are comments).

This reader is stricter than libnetpbm in one way: a token must end in
whitespace, a comment or the end of the file (libnetpbm would read "12x3"
as 12 then 3). Sample values above maxval are errors (the format pages call
them invalid).
"""
from __future__ import annotations

import os
import re

import numpy as np

from . import MAX_RASTER_BYTES, Image, ImageFileError

__all__ = [
    "read_netpbm",
    "read_netpbm_all",
    "decode_netpbm",
    "decode_netpbm_all",
    "encode_netpbm",
    "write_netpbm",
    "is_netpbm_magic",
]

# magic -> (channels, binary, bit image)
_KINDS = {
    b"P1": (1, False, True),
    b"P2": (1, False, False),
    b"P3": (3, False, False),
    b"P4": (1, True, True),
    b"P5": (1, True, False),
    b"P6": (3, True, False),
}
_WHITESPACE = b" \t\n\r\v\f"
_IS_WS = np.zeros(256, dtype=bool)
_IS_WS[list(_WHITESPACE)] = True
# Whitespace and complete comments (a comment must be closed by CR or LF).
_SKIP = re.compile(rb"(?:[ \t\n\r\v\f]+|#[^\n\r]*[\n\r])*")
_COMMENT = re.compile(rb"#[^\n\r]*[\n\r]")
# Between images: whitespace and comments (an unclosed one may end the file).
_BETWEEN = re.compile(rb"(?:[ \t\n\r\v\f]+|#[^\n\r]*(?:[\n\r]|\Z))*")
_DIGITS = re.compile(rb"[0-9]+")
_TOKEN = re.compile(rb"[^ \t\n\r\v\f#]{1,20}")


def is_netpbm_magic(head: bytes) -> bool:
    """True when ``head`` starts with a P1..P6 magic number."""
    return head[:2] in _KINDS


def _token_text(data: bytes, pos: int) -> str:
    m = _TOKEN.match(data, pos)
    return repr(m.group().decode("latin-1")) if m else repr(data[pos : pos + 1])


def _header_uint(data: bytes, pos: int, src, what: str, where: str):
    """Read one header integer at ``pos`` and its single delimiter.

    Returns ``(value, position after the delimiter)``.
    """
    pos = _SKIP.match(data, pos).end()
    if pos >= len(data):
        raise ImageFileError(src, f"truncated header{where}: file ends before {what}")
    if data[pos] == 0x23:  # '#' left unmatched by _SKIP: a comment never closed
        raise ImageFileError(
            src, f"truncated header{where}: comment runs to end of file before {what}"
        )
    m = _DIGITS.match(data, pos)
    if m is None:
        if data[pos] == 0x2D:  # '-'
            raise ImageFileError(
                src, f"negative number {_token_text(data, pos)} for {what} in header{where}"
            )
        raise ImageFileError(
            src, f"non-numeric token {_token_text(data, pos)} for {what} in header{where}"
        )
    end = m.end()
    digits = m.group().lstrip(b"0")
    if len(digits) > 12:  # far beyond any valid value; keeps int() cheap
        raise ImageFileError(src, f"{what} {m.group()[:20].decode()}... is absurdly large{where}")
    value = int(digits or b"0")
    if end >= len(data):
        raise ImageFileError(src, f"truncated header{where}: file ends after {what}")
    c = data[end]
    if c in _WHITESPACE:
        return value, end + 1
    if c == 0x23:
        # pm_getc: a comment reads as the CR/LF that ends it, and that
        # character is the delimiter consumed with the token.
        m = _COMMENT.match(data, end)
        if m is None:
            raise ImageFileError(
                src, f"truncated header{where}: comment after {what} runs to end of file"
            )
        return value, m.end()
    raise ImageFileError(
        src, f"non-numeric token {_token_text(data, pos)} for {what} in header{where}"
    )


def _parse_header(data: bytes, pos: int, src, where: str):
    """Return ``(magic, width, height, maxval, raster position)``."""
    magic = data[pos : pos + 2]
    if magic not in _KINDS:
        if len(data) - pos < 2:
            raise ImageFileError(src, f"truncated header{where}: no magic number")
        hint = ""
        if magic == b"P7":
            hint = " (PAM is not supported)"
        elif magic in (b"PF", b"Pf"):
            hint = " (PFM is not supported)"
        raise ImageFileError(
            src, f"wrong magic number {magic!r}{where}: expected P1..P6{hint}"
        )
    channels, binary, bits = _KINDS[magic]
    pos += 2
    width, pos = _header_uint(data, pos, src, "width", where)
    height, pos = _header_uint(data, pos, src, "height", where)
    if bits:
        maxval = 1
    else:
        maxval, pos = _header_uint(data, pos, src, "maxval", where)
        if not 1 <= maxval <= 65535:
            raise ImageFileError(src, f"maxval {maxval} is out of range 1..65535{where}")
    if width == 0 or height == 0:
        raise ImageFileError(src, f"image size {width}x{height} is empty{where}")
    nbytes = 1 if maxval < 256 else 2
    if width * height * channels * nbytes > MAX_RASTER_BYTES:
        raise ImageFileError(
            src,
            f"image size {width}x{height}x{channels} of {nbytes}-byte samples exceeds "
            f"{MAX_RASTER_BYTES} bytes{where}",
        )
    return magic, width, height, maxval, pos


def _check_max(values: np.ndarray, maxval: int, width: int, channels: int, src, where):
    """Refuse samples above maxval, naming the first offender's place."""
    full = 255 if maxval < 256 else 65535
    if maxval == full:
        return
    bad = values > maxval
    if bad.any():
        i = int(np.argmax(bad.reshape(-1)))
        v = int(values.reshape(-1)[i])
        raise ImageFileError(
            src,
            f"sample value {v} exceeds maxval {maxval} at "
            f"{_place(i, (maxval, width, channels))}{where}",
        )


def _comment_mask(buf: np.ndarray) -> np.ndarray:
    """True for bytes inside a comment: from '#' up to (not including) CR/LF."""
    hashes = np.flatnonzero(buf == 0x23)
    if hashes.size == 0:
        return np.zeros(buf.shape, dtype=bool)
    eols = np.flatnonzero((buf == 0x0A) | (buf == 0x0D))
    # Each comment ends at the first EOL after its '#'; comments nested in
    # comments share that EOL, so the union of the intervals is right.
    k = np.searchsorted(eols, hashes)
    ends = np.where(k < eols.size, eols[np.minimum(k, eols.size - 1)], buf.size)
    diff = np.zeros(buf.size + 1, dtype=np.int32)
    np.add.at(diff, hashes, 1)
    np.add.at(diff, ends, -1)
    return np.cumsum(diff[:-1]) > 0


def _scan_plain(data, start, stop, count, bits, src, where, shape):
    """Read ``count`` plain samples from ``data[start:stop]``.

    Returns ``(values, end)`` or ``None`` when the window may be too short.
    """
    buf = np.frombuffer(data, dtype=np.uint8, count=stop - start, offset=start)
    at_eof = stop == len(data)
    in_comment = _comment_mask(buf)
    if not at_eof and in_comment[-1]:
        return None  # a comment is still open at the window's edge
    visible = ~in_comment & ~_IS_WS[buf]
    if bits:
        # P1: every visible character is one sample, '0' or '1'.
        where_ = np.flatnonzero(visible)[:count]
        if where_.size < count:
            if not at_eof:
                return None
            raise ImageFileError(
                src, f"truncated raster{where}: {where_.size} of {count} samples present"
            )
        chars = buf[where_]
        bad = (chars != 0x30) & (chars != 0x31)
        if bad.any():
            i = int(np.argmax(bad))
            raise ImageFileError(
                src,
                f"invalid character {bytes([chars[i]])!r} in plain PBM raster at byte "
                f"{start + int(where_[i])}{where}: expected 0 or 1",
            )
        return (chars - 0x30).astype(np.uint8), start + int(where_[-1]) + 1

    digit = visible & (buf >= 0x30) & (buf <= 0x39)
    before = np.concatenate(([False], digit[:-1]))
    after = np.concatenate((digit[1:], [False]))
    starts = np.flatnonzero(digit & ~before)[:count]
    if starts.size < count and not at_eof:
        return None
    ends = np.flatnonzero(digit & ~after)[: starts.size] + 1
    last = int(ends[-1]) if ends.size else 0
    if starts.size == count and last == buf.size and not at_eof:
        return None  # the last token may go on past the window
    # Anything visible that is not a digit, before the last sample or right
    # after it (the delimiter), is junk.
    limit = min(last + 1, buf.size) if starts.size == count else buf.size
    junk = np.flatnonzero(visible[:limit] & ~digit[:limit])
    if junk.size:
        j = int(junk[0])
        what = "negative number" if buf[j] == 0x2D else "non-numeric token"
        raise ImageFileError(
            src, f"{what} {_token_text(data, start + j)} in plain raster at byte "
            f"{start + j}{where}",
        )
    if starts.size < count:
        raise ImageFileError(
            src, f"truncated raster{where}: {starts.size} of {count} samples present"
        )
    # Decimal values without a Python loop over samples: add the k-th digit
    # from each token's end times 10**k, for k = 0..4 (65535 has 5 digits).
    lengths = ends - starts
    values = np.zeros(count, dtype=np.int64)
    for k in range(min(int(lengths.max()), 5)):
        idx = ends - 1 - k
        ok = idx >= starts
        d = buf[np.where(ok, idx, starts)].astype(np.int64) - 0x30
        values += np.where(ok, d, 0) * 10**k
    long = np.flatnonzero(lengths > 5)
    if long.size:
        # Longer tokens are over 65535 (so over maxval) unless every digit
        # before their last five is a leading zero.
        mark = np.zeros(buf.size + 1, dtype=np.int32)
        np.add.at(mark, starts[long], 1)
        np.add.at(mark, ends[long] - 5, -1)
        big = np.flatnonzero((np.cumsum(mark[:-1]) > 0) & (buf != 0x30))
        if big.size:
            t = int(np.searchsorted(starts, big[0], side="right")) - 1
            raise ImageFileError(
                src, f"sample value {_token_text(data, start + int(starts[t]))} exceeds "
                f"maxval {shape[0]} at {_place(t, shape)}{where}",
            )
    return values, start + last


def _place(i: int, shape) -> str:
    """'row r, column c[, channel k]' of flat sample index ``i``."""
    _, width, channels = shape
    pix, ch = divmod(i, channels)
    row, col = divmod(pix, width)
    return f"row {row}, column {col}" + (f", channel {ch}" if channels > 1 else "")


def _read_plain(data, pos, count, bits, shape, src, where):
    """Plain raster of ``count`` samples at ``pos``: ``(values, end)``."""
    remaining = len(data) - pos
    need = count if bits else 2 * count - 1  # each sample >= 1 char + separators
    if remaining < need:
        raise ImageFileError(
            src, f"truncated raster{where}: {count} plain samples need at least {need} "
            f"bytes, {remaining} left in file",
        )
    cell = (1 if bits else len(str(shape[0]))) + 1
    window = min(len(data), pos + count * cell + 4096)
    while True:
        got = _scan_plain(data, pos, window, count, bits, src, where, shape)
        if got is not None:
            return got
        window = min(len(data), pos + 2 * (window - pos))


def _decode_one(data: bytes, pos: int, src, index: int):
    """Decode the image at ``pos``: ``(Image, position after its raster)``."""
    where = "" if index == 0 else f" (image {index + 1}, at byte {pos})"
    magic, width, height, maxval, pos = _parse_header(data, pos, src, where)
    channels, binary, bits = _KINDS[magic]
    count = width * height * channels
    dtype = np.uint8 if maxval < 256 else np.uint16
    if binary and bits:
        row_bytes = (width + 7) // 8
        need = row_bytes * height
        _need(data, pos, need, src, where)
        packed = np.frombuffer(data, np.uint8, count=need, offset=pos)
        black = np.unpackbits(packed.reshape(height, row_bytes), axis=1)[:, :width]
        pixels = (1 - black).astype(np.uint8)  # PBM 1 = black -> grey 0
        end = pos + need
    elif binary:
        size = 1 if maxval < 256 else 2
        need = count * size
        _need(data, pos, need, src, where)
        raw = np.frombuffer(data, np.uint8 if size == 1 else ">u2", count=count, offset=pos)
        _check_max(raw, maxval, width, channels, src, where)
        pixels = raw.astype(dtype)  # native byte order, and a private copy
        end = pos + need
    else:
        values, end = _read_plain(data, pos, count, bits, (maxval, width, channels), src, where)
        if bits:
            pixels = 1 - values
        else:
            _check_max(values, maxval, width, channels, src, where)
            pixels = values.astype(dtype)
    pixels = pixels.reshape(height, width, channels)
    return Image(pixels, maxval, src, magic.decode()), end


def _need(data, pos, need, src, where):
    left = len(data) - pos
    if left < need:
        raise ImageFileError(
            src, f"truncated raster{where}: needs {need} bytes, {max(left, 0)} left in file"
        )


def decode_netpbm(data: bytes, source=None) -> Image:
    """Decode the first netpbm image in ``data`` (bytes of a file).

    Parameters
    ----------
    data : bytes
        The file's contents. Anything after the first image is ignored.
    source : str, optional
        Name used in error messages (and ``Image.source``).

    Raises
    ------
    ImageFileError
    """
    return _decode_one(bytes(data), 0, source, 0)[0]


def decode_netpbm_all(data: bytes, source=None) -> list[Image]:
    """Decode every netpbm image in ``data``, back to back.

    Whitespace and comments between images are skipped; anything else after
    an image must be another image, or ImageFileError is raised (nothing partial is
    returned).
    """
    data = bytes(data)
    images, pos = [], 0
    while True:
        image, pos = _decode_one(data, pos, source, len(images))
        images.append(image)
        pos = _BETWEEN.match(data, pos).end()
        if pos >= len(data):
            return images


def read_netpbm(path) -> Image:
    """Read the first image of a netpbm file (P1..P6).

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    Image
        ``pixels`` uint8 when maxval < 256, else uint16 (native order), rows
        top first; ``maxval`` as in the file (PBM: 1, with 0 = black).

    Raises
    ------
    ImageFileError
        Bad magic, truncated header or raster, maxval 0 or > 65535,
        non-numeric or negative tokens, samples above maxval, empty or
        absurdly large sizes.
    """
    with open(path, "rb") as f:
        data = f.read()
    return _decode_one(data, 0, os.fspath(path), 0)[0]


def read_netpbm_all(path) -> list[Image]:
    """Read every image of a multi-image netpbm file (see :func:`decode_netpbm_all`)."""
    with open(path, "rb") as f:
        data = f.read()
    return decode_netpbm_all(data, os.fspath(path))


# --- writing ---------------------------------------------------------------


def _plain_raster(samples: np.ndarray, per_row: int, digits: int, spaced: bool) -> bytes:
    """Format samples as decimal text, lines at most 70 characters.

    Each sample becomes a fixed ``digits``-wide cell plus one separator, then
    leading-zero cells are dropped with a mask: no Python loop per sample.
    """
    v = samples.reshape(-1).astype(np.int64)
    n = v.size
    cells = np.zeros((n, digits + 1), dtype=np.uint8)  # 0 marks "drop"
    t = v.copy()
    for k in range(digits - 1, -1, -1):
        cells[:, k] = t % 10 + 0x30
        t //= 10
    for k in range(digits - 1):  # leading zeros (never the last digit)
        cells[v < 10 ** (digits - 1 - k), k] = 0
    per_line = max(1, 70 // (digits + (1 if spaced else 0)))
    j = np.arange(n) % per_row
    newline = ((j + 1) % per_line == 0) | (j == per_row - 1)
    cells[:, digits] = np.where(newline, 0x0A, 0x20 if spaced else 0)
    flat = cells.reshape(-1)
    return flat[flat != 0].tobytes()


def encode_netpbm(array, *, binary=True, maxval=None, comment=None, pbm=False) -> bytes:
    """Encode an array (or :class:`Image`) as netpbm bytes; see :func:`write_netpbm`."""
    if isinstance(array, Image):
        if maxval is None and not pbm:
            maxval = array.maxval
        array = array.pixels
    a = np.asarray(array)
    if a.ndim == 3 and a.shape[2] in (1, 3):
        channels = a.shape[2]
    elif a.ndim == 2:
        channels = 1
    else:
        raise ValueError(
            f"netpbm holds (height, width), (height, width, 1) or (height, width, 3) "
            f"arrays; got shape {a.shape} (drop alpha, or save PNG with Pillow)"
        )
    height, width = a.shape[:2]
    if height < 1 or width < 1:
        raise ValueError(f"cannot write an empty image of shape {a.shape}")
    if a.dtype.kind not in "uib":
        raise ValueError(f"netpbm samples must be integers; got dtype {a.dtype}")
    if pbm and channels != 1:
        raise ValueError("a PBM (bit) image has one channel")
    if maxval is None:
        maxval = 1 if pbm or a.dtype == bool else (255 if a.dtype.itemsize == 1 else 65535)
    if isinstance(maxval, bool) or not isinstance(maxval, (int, np.integer)):
        raise ValueError(f"maxval must be an integer; got {maxval!r}")
    maxval = int(maxval)
    if not 1 <= maxval <= 65535:
        raise ValueError(f"maxval {maxval} is out of range 1..65535")
    if pbm and maxval != 1:
        raise ValueError(f"a PBM (bit) image has maxval 1; got {maxval}")
    lo, hi = int(a.min()), int(a.max())
    if lo < 0:
        raise ValueError(f"sample value {lo} is negative")
    if hi > maxval:
        raise ValueError(f"sample value {hi} exceeds maxval {maxval}")

    if pbm:
        magic = "P4" if binary else "P1"
    elif channels == 1:
        magic = "P5" if binary else "P2"
    else:
        magic = "P6" if binary else "P3"
    lines = [magic]
    if comment is not None:
        text = comment.decode("latin-1") if isinstance(comment, bytes) else str(comment)
        lines += ["#" + (" " + line if line else "") for line in text.splitlines() or [""]]
    lines.append(f"{width} {height}")
    if not pbm:
        lines.append(str(maxval))
    header = ("\n".join(lines) + "\n").encode("utf-8")

    samples = a.reshape(height, width * channels)
    if pbm:
        black = (samples == 0).astype(np.uint8)  # grey 0 -> PBM 1 (black)
        if binary:
            raster = np.packbits(black, axis=1).tobytes()  # pads each row
        else:
            raster = _plain_raster(black, width, 1, spaced=False)
    elif binary:
        raster = samples.astype(np.uint8 if maxval < 256 else ">u2").tobytes()
    else:
        raster = _plain_raster(samples, width * channels, len(str(maxval)), spaced=True)
    return header + raster


def write_netpbm(path, array, *, binary=True, maxval=None, comment=None, pbm=False) -> None:
    """Write a PGM / PPM (or, with ``pbm=True``, PBM) file.

    Parameters
    ----------
    path : str or os.PathLike
    array : numpy.ndarray or Image
        Shape (height, width) or (height, width, 1) -> PGM, (height, width, 3)
        -> PPM; rows top first (file order). Integer (or bool) samples in
        0..maxval. An :class:`Image` gives its pixels and maxval.
    binary : bool, default True
        Raw (P4/P5/P6) or plain ASCII (P1/P2/P3). Plain lines stay within 70
        characters.
    maxval : int, optional
        1..65535; samples take two big-endian bytes when it exceeds 255.
        Default: 1 for PBM or a bool array, else 255 for 1-byte dtypes,
        65535 for wider ones.
    comment : str, optional
        Written as ``# ...`` lines after the magic number (one per line of
        text).
    pbm : bool, default False
        Write a bit image: one channel, maxval 1, sample 0 = black (written
        as PBM bit 1), 1 = white.

    Raises
    ------
    ValueError
        Wrong shape or dtype, maxval out of range, negative samples or
        samples above maxval. Nothing is written then.
    """
    data = encode_netpbm(array, binary=binary, maxval=maxval, comment=comment, pbm=pbm)
    with open(path, "wb") as f:
        f.write(data)
