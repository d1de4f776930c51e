"""Files: reading problem files, writing YAML results whole or not at all.

- :func:`load_problem_file` reads a problem file (docs/problem-files.md) into a validated
  :class:`~thorax_ocp.problem.ProblemSpec`; every failure (missing file, not
  UTF-8, too large, YAML syntax, nesting deeper than MAX_DEPTH, aliases that
  expand too far, tags other than the plain YAML types, duplicate keys, invalid
  content) is a :class:`ProblemError`. :func:`load_yaml_file` reads other YAML
  files (result files) the same way.
- :func:`to_builtin` / :func:`dump_yaml` turn results (numpy, dataclasses,
  pydantic models, complex numbers) into plain YAML.
- :func:`atomic_write_text` / :func:`atomic_write_bytes` write through a
  temporary file and ``os.replace``, so a crash or Ctrl-C never leaves a
  half-written file.
"""
from __future__ import annotations

import contextlib
import os
import re
from pathlib import Path
from typing import Any

import yaml

from thorax_ocp.problem.fields import ProblemError
from thorax_ocp.problem.schema import ProblemSpec, parse_problem

__all__ = ["load_problem_file", "load_yaml_file"]


#: limits of what a problem file may be (a problem file is a few kB, a handful of levels deep)
MAX_PROBLEM_BYTES = 1 << 20


MAX_RESULT_BYTES = 256 << 20    # a result file read back (`thorax-ocp compare`)


MAX_DEPTH = 50                  # levels of nested lists and mappings, the innermost value included


#: values once aliases are expanded: at most this many, or ALIAS_GROWTH times the values written
#: (a billion-laughs file stops here)
MAX_EXPANDED = 100_000


ALIAS_GROWTH = 4


_STANDARD_TAGS = {"tag:yaml.org,2002:" + t for t in ("null", "bool", "int", "float", "str", "seq", "map",
                                                     "merge")}


class _TooDeep(yaml.YAMLError):
    def __init__(self, mark):
        self.problem_mark = mark
        self.problem = f"nested more than {MAX_DEPTH} levels deep"


class _Loader(yaml.SafeLoader):
    """yaml.SafeLoader that refuses nesting deeper than MAX_DEPTH (the composer recurses once per
    level; the scanner's work grows with the square of the depth of ``[[[...``), counts the nodes
    it composes and leaves dates as strings (only the JSON types are plain values)."""

    yaml_implicit_resolvers = {
        first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:timestamp"]
        for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0
        self.composed = 0

    def fetch_flow_collection_start(self, TokenClass):
        if self.flow_level >= MAX_DEPTH:
            raise _TooDeep(self.get_mark())
        super().fetch_flow_collection_start(TokenClass)

    def compose_node(self, parent, index):
        self._depth += 1
        self.composed += 1
        try:
            if self._depth > MAX_DEPTH:
                raise _TooDeep(self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


# 1e-3, 1.5e3, 1e999 are numbers, as in YAML 1.2 (YAML 1.1 wants a point and a signed exponent)
_Loader.add_implicit_resolver("tag:yaml.org,2002:float",
                              re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
                              list("-+.0123456789"))


def _check_nodes(loader: _Loader, root: yaml.Node) -> None:
    """Check the composed node tree before anything is built from it: at most MAX_DEPTH levels and
    MAX_EXPANDED (or ALIAS_GROWTH times the composed) values with aliases expanded (so no alias bomb or recursive alias gets through),
    only standard tags (no ``!!python/...``), scalars that their tag can build, each key once.

    Raises ProblemError naming the key path."""
    max_nodes = max(MAX_EXPANDED, ALIAS_GROWTH * loader.composed)
    count = 0
    checked: set = set()           # nodes whose own keys and scalars are already checked
    stack = [(root, "", 1, frozenset())]      # depth counted as in _Loader.compose_node
    while stack:
        node, path, depth, above = stack.pop()
        where = path or "(top level)"
        count += 1
        if count > max_nodes:
            raise ProblemError([(where, "(an alias, repeated)", f"at most {max_nodes} values in all with "
                                 "anchors and aliases expanded; write the values out instead of aliasing them")])
        if id(node) in above:
            raise ProblemError([(where, "(an alias)", "no alias inside the node it refers to "
                                 "(a recursive alias)")])
        if depth > MAX_DEPTH:
            raise ProblemError([(where, "(nested values)", f"at most {MAX_DEPTH} levels of nesting "
                                 "with aliases expanded")])
        if node.tag not in _STANDARD_TAGS:
            raise ProblemError([(where, _tag(node),
                                 "a plain YAML value: number, string, true/false, null, list or "
                                 "mapping (no tags such as !!python/object or !!binary)")])
        first_check = id(node) not in checked
        checked.add(id(node))
        if isinstance(node, yaml.ScalarNode):
            if first_check and node.tag != "tag:yaml.org,2002:merge":
                try:
                    loader.construct_object(node)
                except Exception:      # e.g. `!!float abc`, an integer of 5000 digits
                    raise ProblemError([(where, node.value, f"a value its tag can build ({_tag(node)})")]) from None
            continue
        children = []
        if isinstance(node, yaml.MappingNode):
            first_line: dict = {}
            for key_node, value_node in node.value:
                key = key_node.value if isinstance(key_node, yaml.ScalarNode) else "?"
                sub = f"{path}.{key}" if path else str(key)
                ident = (key_node.tag, key)
                if first_check and isinstance(key_node, yaml.ScalarNode) and ident in first_line:
                    value = "(a list or mapping)"
                    if isinstance(value_node, yaml.ScalarNode):
                        value = value_node.value
                        with contextlib.suppress(Exception):
                            value = loader.construct_object(value_node)
                    raise ProblemError([(sub, value, f"each key once (duplicate key: line "
                                         f"{key_node.start_mark.line + 1}, first given on line "
                                         f"{first_line[ident]})")])
                first_line[ident] = key_node.start_mark.line + 1
                children += [(key_node, f"{sub} (key)"), (value_node, sub)]
        else:
            children = [(item, f"{path}[{i}]") for i, item in enumerate(node.value)]
        inner = above | {id(node)}
        stack.extend((child, sub, depth + 1, inner) for child, sub in reversed(children))


def _tag(node: yaml.Node) -> str:
    return node.tag.replace("tag:yaml.org,2002:", "!!", 1)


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


def _read_text(path: Path, max_bytes: int) -> str:
    """The file's text, at most `max_bytes` of UTF-8; ProblemError otherwise."""
    try:
        if path.is_dir():
            raise ProblemError([("<file>", str(path), "a file, not a directory")])
        with open(path, "rb") as f:
            data = f.read(max_bytes + 1)
    except OSError as exc:
        raise ProblemError([("<file>", str(path), f"an existing readable file ({exc.strerror})")]) from None
    if len(data) > max_bytes:
        raise ProblemError([("<file>", str(path), f"a file of at most {max_bytes // 1024} kB")])
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise ProblemError([("<file>", str(path), f"a UTF-8 text file (YAML); byte 0x{data[exc.start]:02x} "
                             f"on line {line} is not UTF-8")]) from None


def _load_yaml(path: Path, max_bytes: int) -> Any:
    """The data of a one-document YAML file, read within the limits; ProblemError on any problem."""
    text = _read_text(path, max_bytes)
    loader = None
    try:
        loader = _Loader(text)        # checks the characters
        node = loader.get_single_node()
        if node is None:  # empty file
            return None
        _check_nodes(loader, node)
        return loader.construct_document(node)
    except yaml.YAMLError as exc:
        raise _yaml_error(path, text, exc) from None
    finally:
        if loader is not None:
            loader.dispose()


def load_problem_file(path: str | os.PathLike) -> ProblemSpec:
    """Read and validate a problem file; raises ProblemError on any problem."""
    return parse_problem(_load_yaml(Path(path), MAX_PROBLEM_BYTES))


def load_yaml_file(path: str | os.PathLike) -> Any:
    """Read a YAML file (e.g. a result file) as a problem file is read, up to MAX_RESULT_BYTES;
    raises ProblemError on any problem."""
    return _load_yaml(Path(path), MAX_RESULT_BYTES)
