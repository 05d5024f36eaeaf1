"""File output that never leaves a half-written file or folder where a finished one would be.

- :func:`atomic_path`: one file, written beside its place and renamed onto it;
- :func:`atomic_folder`: a whole results folder, written as a hidden sibling and swapped in at
  the end, so that a failed run leaves the previous results untouched and no partial folder,
  and files of an earlier run never mix with the new ones;
- :func:`check_output_folder`: the place checked before any work (a file in the way, a read-only
  or missing parent), so that a run does not fail at its end;
- :func:`write_json`: strict JSON (NaN and infinities as null).
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from .errors import ParameterError

__all__ = [
    "atomic_folder",
    "atomic_path",
    "check_output_folder",
    "json_text",
    "strict_json",
    "write_json",
    "write_text",
]


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path``, renamed onto it when the block ends without error.

    The temporary file keeps the final suffix, so that writers that look at it (matplotlib,
    numpy) choose the right format. On error it is removed and ``path`` is left as it was.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, name = tempfile.mkstemp(
        prefix=f".{target.stem}-", suffix=target.suffix, dir=target.parent
    )
    os.close(handle)
    temporary = Path(name)
    try:
        yield temporary
        # mkstemp makes the file private (0600): give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, target)
    finally:
        if temporary.exists():
            temporary.unlink()


def write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically."""
    with atomic_path(path) as temporary:
        temporary.write_text(text, encoding="utf-8")
    return Path(path)


def strict_json(value: Any) -> Any:
    """``value`` with every NaN or infinite float replaced by None (null), recursively, and numpy
    scalars and arrays as plain Python: what strict JSON parsers accept."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: strict_json(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [strict_json(item) for item in value]
    if hasattr(value, "tolist") and callable(value.tolist):  # numpy scalars and arrays
        return strict_json(value.tolist())
    return value


def json_text(data: Any, **options: Any) -> str:
    """Strict JSON text of ``data`` (:func:`strict_json`; never a bare NaN)."""
    return json.dumps(strict_json(data), allow_nan=False, **options)


def write_json(path: str | Path, data: Any) -> Path:
    """Write ``data`` as indented strict JSON to ``path`` atomically."""
    return write_text(path, json_text(data, indent=2) + "\n")


def check_output_folder(path: str | Path) -> Path:
    """Check, before any work, that a results folder can be written at ``path``.

    Raises
    ------
    ParameterError
        If a file (not a folder) is in the way, or the parent folder cannot be created or is not
        writable (read-only, ``/dev/null/x``), naming the place and why.
    """
    target = Path(path)
    if target.exists() and not target.is_dir():
        raise ParameterError(f"output {str(target)!r} is a file, not a folder: give a folder")
    parent = target.absolute().parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        probe = tempfile.mkdtemp(prefix=f".{target.name}.probe-", dir=parent)
        os.rmdir(probe)
    except OSError as error:
        reason = error.strerror or str(error)
        raise ParameterError(f"output {str(target)!r} cannot be written: {reason}") from error
    return target


@contextlib.contextmanager
def atomic_folder(path: str | Path) -> Iterator[Path]:
    """A hidden sibling folder of ``path`` to write into, swapped in for ``path`` when the block
    ends without error (the folder there before, if any, removed); on error it is removed and
    ``path`` is left as it was."""
    target = check_output_folder(path)
    temporary = Path(
        tempfile.mkdtemp(prefix=f".{target.name}.partial-", dir=target.absolute().parent)
    )
    try:
        yield temporary
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o777 & ~umask)
        if target.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=temporary.parent))
            os.rmdir(old)
            os.replace(target, old)
            os.replace(temporary, target)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(temporary, target)
    finally:
        if temporary.exists():
            shutil.rmtree(temporary, ignore_errors=True)
