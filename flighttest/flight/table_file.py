"""A measured-run file's cells: its header and its rows as text (CSV, read in chunks) or numbers
(Parquet), each sample's line in the file, and the caps on its size, rows, columns and cells checked
before it is read whole. What the cells mean is :mod:`.measured`'s contract."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Callable, Iterator

from ..errors import InputError

__all__ = ["open_table", "SampleLines", "MAX_BYTES", "MAX_ROWS", "MAX_COLUMNS", "MAX_SAMPLES_IN_ALL"]

#: Caps, checked before the file is read whole: its size, its samples (a 20-minute record at 1 kHz;
#: a cut is a minute at most), its header line and its columns (an export of a test point's parameters).
MAX_BYTES = 256 * 2**20
MAX_ROWS = 1_000_000
MAX_HEADER_BYTES = 2**20
MAX_COLUMNS = 2000
#: Most samples of all the measured-run files of a campaign (a file read by several flights counted
#: once): a test day's hundred cuts of a minute at 100 Hz have 600,000; each million takes about 10 s
#: to read, so that a thousand flights of a million samples each would be read for hours.
MAX_SAMPLES_IN_ALL = 10_000_000
#: Text cells read at a time from a CSV file (each is a Python string until it is read as a number).
CHUNK_CELLS = 2_000_000
#: Most bytes the channels read from a Parquet file hold uncompressed, and the longest text of one of
#: its cells: a compressed Parquet file is small on disk whatever it holds (277 kB of 200 MB texts
#: repeated took 16 GB to read); a million samples of 16 channels hold 128 MB, a number's text 30 characters.
MAX_PARQUET_BYTES = 4 * MAX_BYTES
MAX_CELL_CHARACTERS = 100

def open_table(path: Path, file: str, earlier: int) -> tuple[list, Callable[[list[str]], Iterator], SampleLines]:
    """The header cells of a measured-run file (CSV or Parquet by its extension), its reader of the
    columns it is given (frames of text cells; a Parquet file's number columns as numbers) and the line
    of each sample. The file's existence, :data:`MAX_BYTES` and a Parquet file's rows (from its metadata)
    are checked here, a CSV file's rows (:data:`MAX_ROWS`, :data:`MAX_SAMPLES_IN_ALL` with the
    ``earlier`` samples of the campaign's files) as they are read, in chunks."""
    parquet = path.suffix.lower() in (".parquet", ".pq")
    if not path.is_file():
        raise InputError.single(file, "measured-run file not found (or not a regular file)")
    size = path.stat().st_size
    if size > MAX_BYTES:
        raise InputError.single(file, f"the file is {size / 2**20:,.0f} MiB; flighttest reads measured-run files of "
                                      f"at most {MAX_BYTES // 2**20} MiB ({MAX_ROWS:,} samples): export the cut "
                                      "(a minute or so around it), not the whole flight", line=1)
    lines = SampleLines(path, parquet)
    cap = _RowCap(file, earlier)
    headers, chunks = _parquet(path, file, cap) if parquet else _csv(path, file, lines, cap)
    return headers, chunks, lines


class SampleLines:
    """The line of a sample in its file (CSV: the file's line, the header being line 1, blank lines
    counted as pandas skips them; Parquet: the data row), found by reading the file again only when a
    problem is reported."""

    def __init__(self, path: Path, parquet: bool):
        self.path, self.parquet = path, parquet

    def __call__(self, i: int) -> int:
        """The line of sample ``i`` (0-based)."""
        if self.parquet:
            return i + 1
        line, k = 1, -1
        with open(self.path, "rb") as f:
            f.readline()  # the header
            for line, raw in enumerate(f, start=2):
                if raw.strip():
                    k += 1
                    if k == i:
                        return line
        return line + 1


class _RowCap:
    """The most samples a file may have: :data:`MAX_ROWS`, or fewer when the campaign's files read
    before it (``earlier`` samples) leave less of :data:`MAX_SAMPLES_IN_ALL`."""

    def __init__(self, file: str, earlier: int):
        self.file, self.earlier = file, earlier
        self.rows = min(MAX_ROWS, MAX_SAMPLES_IN_ALL - earlier)

    def error(self, line: int) -> InputError:
        if self.rows == MAX_ROWS:
            return InputError.single(self.file, f"the file has more than {MAX_ROWS:,} samples; flighttest reads at "
                                     f"most {MAX_ROWS:,} (a 20-minute record at 1 kHz): export the cut (a minute or "
                                     "so around it), or resample it", line=line)
        return InputError.single(self.file, f"with this file the campaign's measured-run files have more than "
                                 f"{MAX_SAMPLES_IN_ALL:,} samples in all ({self.earlier:,} in the files before it), "
                                 f"more than flighttest reads: split the campaign, or export each cut (a minute or so "
                                 "around it)", line=line)


def _parquet(path: Path, file: str, cap: _RowCap):
    """The header cells of a Parquet file and its reader of the channels it is given (one
    text-or-number frame), the row count checked in the file's metadata before the data are read,
    and the channels' uncompressed size and text cells before they are turned into Python objects."""
    import pyarrow as pa
    import pyarrow.compute as pc
    import pyarrow.parquet as pq

    try:
        table = pq.ParquetFile(path)
        rows, headers = table.metadata.num_rows, list(table.schema_arrow.names)
        types = {f.name: f.type for f in table.schema_arrow}
    except Exception as exc:  # pyarrow: ArrowInvalid, OSError, ...
        raise InputError.single(file, f"cannot read the table: {exc}".strip()) from None
    if rows > cap.rows:
        raise cap.error(cap.rows + 1)
    if len(headers) > MAX_COLUMNS:
        raise InputError.single(file, f"the file has {len(headers):,} columns, more than the {MAX_COLUMNS:,} "
                                      "flighttest reads: export the channels of the cut", line=1)

    def chunks(wanted: list[str]):
        meta = table.metadata
        size = sum(meta.row_group(g).column(k).total_uncompressed_size for g in range(meta.num_row_groups)
                   for k in range(meta.num_columns) if meta.row_group(g).column(k).path_in_schema in wanted)
        if size > MAX_PARQUET_BYTES:
            raise InputError.single(file, f"the channels hold {size / 2**20:,.0f} MiB uncompressed; flighttest reads "
                                          f"at most {MAX_PARQUET_BYTES // 2**20:,} MiB: export the cut's channels as "
                                          "numbers", line=1)
        text = [h for h in wanted if _is_text(types[h].value_type if pa.types.is_dictionary(types[h]) else types[h])]
        try:  # text columns as read, dictionary encoded: a text repeated in every row is held once
            data = pq.ParquetFile(path, read_dictionary=text).read(columns=wanted)
            for header in text:
                for part in data.column(header).chunks:
                    cells = part.dictionary if pa.types.is_dictionary(part.type) else part
                    longest = pc.max(pc.binary_length(cells)).as_py() or 0
                    if longest > MAX_CELL_CHARACTERS:
                        raise InputError.single(file, f"a cell of {longest:,} characters; expected a number (at most "
                                                      f"{MAX_CELL_CHARACTERS} characters)", field=header, line=1)
            frame = data.to_pandas()
        except InputError:
            raise
        except Exception as exc:
            raise InputError.single(file, f"cannot read the table: {exc}".strip()) from None
        frame.columns = wanted
        yield frame

    return headers, chunks


def _is_text(kind) -> bool:
    """Whether an Arrow type holds text (strings or bytes)."""
    import pyarrow as pa

    return any(test(kind) for test in (pa.types.is_string, pa.types.is_large_string, pa.types.is_binary,
                                       pa.types.is_large_binary))


def _csv(path: Path, file: str, lines: SampleLines, cap: _RowCap):
    """The header cells of a CSV file and its data in chunks of text cells (:data:`CHUNK_CELLS`)."""
    import pandas as pd

    options = dict(dtype=str, keep_default_na=False, skipinitialspace=True, encoding="utf-8")
    with open(path, "rb") as f:
        head = f.readline(MAX_HEADER_BYTES + 1)
    if len(head) > MAX_HEADER_BYTES:
        raise InputError.single(file, f"the header line is longer than {MAX_HEADER_BYTES // 2**10} kiB: not a "
                                      "table of channels (one header row, then one row per sample)", line=1)
    try:
        headers = list(pd.read_csv(path, nrows=0, **options).columns)
    except Exception as exc:
        raise _csv_error(exc, path, file) from None
    if len(headers) > MAX_COLUMNS:
        raise InputError.single(file, f"the file has {len(headers):,} columns, more than the {MAX_COLUMNS:,} "
                                      "flighttest reads: export the channels of the cut", line=1)

    def chunks(wanted: list[str]):  # every column is read (the text is parsed as it is read)
        try:
            reader = pd.read_csv(path, chunksize=max(1, CHUNK_CELLS // max(len(headers), 1)), nrows=cap.rows + 1,
                                 **options)
            rows = 0
            for chunk in reader:
                rows += len(chunk)
                if rows > cap.rows:
                    raise cap.error(lines(cap.rows))
                yield chunk
        except InputError:
            raise
        except Exception as exc:  # pandas: ParserError, EmptyDataError, UnicodeDecodeError, ...
            raise _csv_error(exc, path, file, headers) from None

    return headers, chunks


def _csv_error(exc: Exception, path: Path, file: str, headers: list | None = None) -> InputError:
    """The problem of a CSV file pandas cannot read, at its line (and, for a byte that is not UTF-8,
    the column of ``headers`` it is in)."""
    if isinstance(exc, UnicodeDecodeError):
        line, byte, k = _undecodable(path)
        column = str(headers[k]) if line > 1 and headers and k < len(headers) else ""
        return InputError.single(file, f"byte {byte} is not UTF-8: save the file as UTF-8", line=line, field=column)
    return InputError.single(file, f"cannot read the table: {exc}".strip(), line=_line_in(str(exc)) or 1)


def _undecodable(path: Path) -> tuple[int, str, int]:
    """The first line of ``path`` that is not UTF-8, its first bad byte (as ``0xe9``) and the index of
    the cell it is in (the commas before it)."""
    with open(path, "rb") as f:
        for line, raw in enumerate(f, start=1):
            try:
                raw.decode("utf-8")
            except UnicodeDecodeError as exc:
                return line, f"0x{raw[exc.start]:02x}", raw[:exc.start].count(b",")
    return 1, "?", 0


def _line_in(message: str) -> int | None:
    """The line number a pandas parser error names ("... in line 7 ..."), or None."""
    match = re.search(r"line (\d+)", message)
    return int(match.group(1)) if match else None
