"""Files: reading problem files, writing YAML results whole or not at all.

- :func:`load_problem_file` reads a problem file (docs/problem-files.md) into a validated
  :class:`~thorax_ocp.problem.ProblemSpec`; every failure (missing file, YAML
  syntax, duplicate keys, invalid content) is a :class:`ProblemError`.
- :func:`to_builtin` / :func:`dump_yaml` turn results (numpy, dataclasses,
  pydantic models, complex numbers) into plain YAML.
- :func:`atomic_write_text` / :func:`atomic_write_bytes` write through a
  temporary file and ``os.replace``, so a crash or Ctrl-C never leaves a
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

from .problem import ProblemError, ProblemSpec, parse_problem

__all__ = ["load_problem_file", "load_yaml_file", "to_builtin", "dump_yaml",
           "atomic_write_text", "atomic_write_bytes"]


# ---------------------------------------------------------------------------
# Reading
# ---------------------------------------------------------------------------

def _check_duplicate_keys(loader: yaml.SafeLoader, node: yaml.Node, path: str, seen: set) -> None:
    """Raise ProblemError for a key given twice in one mapping (walks the node tree)."""
    if id(node) in seen:  # aliases: each node once
        return
    seen.add(id(node))
    if isinstance(node, yaml.MappingNode):
        first_line: dict = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else "?"
            sub = f"{path}.{key}" if path else str(key)
            ident = (key_node.tag, key)
            if isinstance(key_node, yaml.ScalarNode) and ident in first_line:
                value = loader.construct_object(value_node, deep=True)
                raise ProblemError([(sub, value, f"each key once (duplicate key: line "
                                     f"{key_node.start_mark.line + 1}, first given on line "
                                     f"{first_line[ident]})")])
            first_line[ident] = key_node.start_mark.line + 1
            _check_duplicate_keys(loader, value_node, sub, seen)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            _check_duplicate_keys(loader, item, f"{path}[{i}]", seen)


def _yaml_error(path: Path, text: str, exc: yaml.YAMLError) -> ProblemError:
    if isinstance(exc, yaml.reader.ReaderError):  # bad character: only a position
        pos = exc.position
        line, column = text.count("\n", 0, pos), pos - text.rfind("\n", 0, pos) - 1
        problem = f"unacceptable character #x{exc.character:04x}"
    else:
        mark = getattr(exc, "problem_mark", None)
        line, column = (mark.line, mark.column) if mark is not None else (None, None)
        problem = getattr(exc, "problem", None) or str(exc)
    where = f"line {line + 1}, column {column + 1}: " if line is not None else ""
    return ProblemError([("<file>", str(path), f"valid YAML ({where}{problem})")])


def load_problem_file(path: str | os.PathLike) -> ProblemSpec:
    """Read and validate a problem file; raises ProblemError on any problem."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ProblemError([("<file>", str(path), "a UTF-8 text file (YAML)")]) from None
    except OSError as exc:
        raise ProblemError([("<file>", str(path), f"an existing readable file ({exc.strerror})")]) from None
    loader = None
    try:
        loader = yaml.SafeLoader(text)
        node = loader.get_single_node()
        if node is None:  # empty file
            data = None
        else:
            _check_duplicate_keys(loader, node, "", set())
            data = loader.construct_document(node)
    except yaml.YAMLError as exc:
        raise _yaml_error(path, text, exc) from None
    finally:
        if loader is not None:
            loader.dispose()
    return parse_problem(data)


def load_yaml_file(path: str | os.PathLike) -> Any:
    """Read a YAML file (e.g. a result file) with ``yaml.safe_load``."""
    with open(path, encoding="utf-8") as f:
        return yaml.load(f, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


# ---------------------------------------------------------------------------
# Writing
# ---------------------------------------------------------------------------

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


def dump_yaml(data: Any) -> str:
    """YAML text of `data` (converted with to_builtin; key order kept)."""
    return yaml.safe_dump(to_builtin(data), sort_keys=False, default_flow_style=None, width=100,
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
