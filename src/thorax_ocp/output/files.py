"""Result files written whole or not at all: results (numpy arrays, dataclasses, pydantic models,
complex numbers) as plain YAML (`to_builtin`, `dump_yaml`), and writes through a temporary file
and `os.replace` (`atomic_write_text`, `atomic_write_bytes`), so a crash or Ctrl-C never leaves a
half-written file.
"""
from __future__ import annotations

import contextlib
import dataclasses
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from pydantic import BaseModel


def to_builtin(obj: Any) -> Any:
    """Recursively convert `obj` to plain Python types that ``yaml.safe_dump`` accepts.

    numpy scalars and arrays, tuples and sets become lists/scalars, dataclasses
    and pydantic models become dicts, complex numbers ``[re, im]``, paths strings.
    """
    if obj is None or isinstance(obj, bool):
        return obj
    if isinstance(obj, np.generic):
        return to_builtin(obj.item())
    if isinstance(obj, int):
        return int(obj)
    if isinstance(obj, float):
        return float(obj)
    if isinstance(obj, str):
        return str(obj)
    if isinstance(obj, complex):
        return [obj.real, obj.imag]
    if isinstance(obj, np.ndarray):
        return to_builtin(obj.tolist())
    if isinstance(obj, os.PathLike):
        return os.fspath(obj)
    if isinstance(obj, BaseModel):
        return to_builtin(obj.model_dump(mode="python"))
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        # shallow walk: dataclasses.asdict would deep-copy numpy arrays
        return {f.name: to_builtin(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, dict):
        return {to_builtin(k): to_builtin(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, set, frozenset)):
        return [to_builtin(v) for v in obj]
    raise TypeError(f"cannot convert {type(obj).__name__} to a YAML value")


_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)     # libyaml's emitter: the same text, 4x faster


def dump_yaml(data: Any) -> str:
    """YAML text of `data` (converted with to_builtin; key order kept)."""
    return yaml.dump(to_builtin(data), Dumper=_DUMPER, sort_keys=False, default_flow_style=None, width=100,
                     allow_unicode=True)


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write `data` to `path` whole or not at all (temp file + os.replace)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = tempfile.NamedTemporaryFile(delete=False, dir=path.parent, prefix=".tmp-")
    try:
        with tmp:
            tmp.write(data)
            tmp.flush()
            os.fsync(tmp.fileno())
        os.chmod(tmp.name, _file_mode(path))  # NamedTemporaryFile makes it 0600
        os.replace(tmp.name, path)
    except BaseException:  # including KeyboardInterrupt
        with contextlib.suppress(OSError):
            os.unlink(tmp.name)
        raise


def atomic_write_text(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> None:
    """Write `text` to `path` whole or not at all."""
    atomic_write_bytes(path, text.encode(encoding))


def _file_mode(path: Path) -> int:
    """Mode for the new file: the old file's, else 0666 minus the umask."""
    try:
        return path.stat().st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask
