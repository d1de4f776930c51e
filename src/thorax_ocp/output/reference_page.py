"""The reference of problem files, result files and the command line (docs/problem-files.md).

:func:`markdown` renders it: the problem-file keys are read from the pydantic
models of :mod:`thorax_ocp.problem` (key path, type and allowed values, unit,
default, description); the result-file keys, which no model declares, are
declared once in :data:`thorax_ocp.result_keys.RESULT_KEYS` (tests compare them with real
result files); the command line is read from the click group passed in. The output
depends on nothing but these, so it can be regenerated and compared.
"""
from __future__ import annotations

import json
import re
from typing import Annotated, Any, Literal, Union, get_args, get_origin

import annotated_types as at
from pydantic import BaseModel

from thorax_ocp.output.result_keys import RESULT_KEYS, Key, documented_keys
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.problem.study_sections import STUDY_KINDS

__all__ = ["Key", "RESULT_KEYS", "problem_rows", "documented_keys", "markdown"]

COMMAND = "thorax-ocp schema --markdown"


# ---------------------------------------------------------------------------
# Problem files: read off the pydantic models
# ---------------------------------------------------------------------------

_UNIT_ATOM = r"(?:kg|m|N|s|rad|deg|Hz|W|gf|J)(?:\^\d)?"
_UNIT = re.compile(rf"^(?:1|{_UNIT_ATOM}(?:/{_UNIT_ATOM})?(?: {_UNIT_ATOM}(?:/{_UNIT_ATOM})?)*)$")
_SUFFIX_UNITS = {"_deg": "deg", "_hz": "Hz", "_gf": "gf", "_W": "W"}


def _split_unit(name: str, description: str) -> tuple[str, str]:
    """(unit, description without it): a trailing ``(unit)`` or ``, unit``, else the key's suffix."""
    m = re.search(r"\s*\(([^()]*)\)$", description) or re.search(r",\s*([^,]*)$", description)
    if m and _UNIT.match(m.group(1)):
        return m.group(1), description[:m.start()]
    return next((u for suffix, u in _SUFFIX_UNITS.items() if name.endswith(suffix)), ""), description


def _unwrap(annotation: Any, metadata: list) -> tuple[Any, list]:
    while get_origin(annotation) is Annotated:
        annotation, *extra = get_args(annotation)
        metadata = [*metadata, *extra]
    return annotation, metadata


def _is_model(a: Any) -> bool:
    return isinstance(a, type) and issubclass(a, BaseModel)


def _type(annotation: Any, metadata: list = ()) -> str:
    annotation, metadata = _unwrap(annotation, list(metadata))
    origin, args = get_origin(annotation), get_args(annotation)
    if origin is Union:
        members = [a for a in args if a is not type(None)]
        text = " \\| ".join(_type(a) for a in members)
        return text + (" \\| null" if len(members) < len(args) else "")
    if origin is Literal:
        return args[0] if len(args) == 1 else "one of: " + ", ".join(str(a) for a in args)
    if origin is list:
        text = f"list of {_type(args[0])}"
    elif origin is dict:
        key = _type(args[0]).replace("one of: ", "")
        text = f"mapping {{{key}}} of {_type(args[1])}"
    elif _is_model(annotation):
        text = "mapping"
    else:
        text = {float: "number", int: "integer", str: "string", bool: "true/false"}.get(annotation, "any value")
    for m in metadata:
        for attr, op in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<=")):
            if isinstance(m, getattr(at, attr.capitalize())):
                text += f"{' and' if text[-1].isdigit() else ''} {op} {getattr(m, attr):g}"
        if isinstance(m, at.MinLen):
            text += f", at least {m.min_length} items"
        if isinstance(m, at.MaxLen):
            text += f", at most {m.max_length} characters"
    return text


def _submodels(annotation: Any) -> list[tuple[str, type[BaseModel]]]:
    """(path suffix, model) of every model a field holds: itself, in a list (`[]`) or mapping (`.<name>`)."""
    annotation, _ = _unwrap(annotation, [])
    origin, args = get_origin(annotation), get_args(annotation)
    if _is_model(annotation):
        return [("", annotation)]
    if origin is Union:
        return [s for a in args for s in _submodels(a)]
    if origin is list:
        return [("[]" + suffix, m) for suffix, m in _submodels(args[0])]
    if origin is dict:
        return [(".<name>" + suffix, m) for suffix, m in _submodels(args[1])]
    return []


def _value(v: Any) -> str:
    if isinstance(v, BaseModel):
        return "(the defaults below)"
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, str) and v:
        return v
    return json.dumps(v)


def _default(field) -> str:
    if field.is_required():
        return "required"
    value = field.default_factory() if field.default_factory is not None else field.default
    return _value(value)


def _doc(model: type[BaseModel]) -> str:
    """The first paragraph of a model's docstring, on one line."""
    return " ".join((model.__doc__ or "").strip().split("\n\n")[0].split())


def problem_rows(model: type[BaseModel], prefix: str = "") -> list[tuple[str, str, str, str, str]]:
    """(key path, type, unit, default, description) of every key of `model`, nested keys after their parent."""
    rows = []
    for name, field in model.model_fields.items():
        path = f"{prefix}.{name}" if prefix else name
        subs = _submodels(field.annotation)
        if name == "study" and model is ProblemSpec:      # one section per study kind
            rows.append((path, "mapping", "", f"kind: {field.default.kind}", "the study: kind "
                         + " | ".join(STUDY_KINDS) + ", each with its own keys (sections below)"))
            continue
        description = field.description or " ".join(_doc(m) for _, m in subs if _doc(m))
        unit, description = _split_unit(name, description)
        rows.append((path, _type(field.annotation, field.metadata), unit, _default(field), description))
        for suffix, sub in subs:
            rows += problem_rows(sub, path + suffix)
    return rows


# ---------------------------------------------------------------------------
# Markdown
# ---------------------------------------------------------------------------

def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\\\\|", "\\|").replace("\n", " ") or " "


def _table(header: tuple[str, ...], rows) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for row in rows:
        cells = [f"`{row[0]}`", *(_cell(c) for c in row[1:])]
        lines.append("| " + " | ".join(cells) + " |")
    return lines + [""]


def _problem_section() -> list[str]:
    out = ["## Problem file", "",
           "A YAML mapping; unknown keys are errors. Units are SI, angles in degrees only under keys "
           "ending in `_deg`. Nested keys are written as dotted paths (`model.wing.span`); `[]` is an "
           "item of a list, `<name>` any key of a mapping. Limits of the file itself: UTF-8, at most "
           "1 MiB, nested at most 50 levels, plain YAML values only (no tags such as `!!python/object`), "
           "each key once.", ""]
    header = ("key", "type", "unit", "default", "description")
    rows = problem_rows(ProblemSpec)
    sections = {"": [r for r in rows if "." not in r[0]]}
    for r in rows:
        if "." in r[0]:
            sections.setdefault(r[0].split(".")[0], []).append(r)
    out += ["### Top level", "", *_table(header, sections.pop(""))]
    for name, section in sections.items():
        out += [f"### `{name}`", "", *_table(header, section)]
    for kind, cls in STUDY_KINDS.items():
        out += [f"### `study` of kind `{kind}`", "", _doc(cls), "", *_table(header, problem_rows(cls, "study"))]
    return out


_RESULT_INTRO = {
    "orbit": "`<name>.yaml` of study kind `orbit`.",
    "drive": "`<name>.yaml` of study kind `drive`: the crank-rocker's links and kinematics (no orbit); "
             "`<name>.png` draws the linkage and theta_e.",
    "sweep": "`<name>.yaml` of study kind `sweep`: the branch in `orbits` (no `orbit` block).",
    "codesign": "`<name>.yaml` of study kind `codesign`; the tuned mechanism is written beside it as "
                "`<name>.spec.yaml`.",
    "fit": "`<name>.yaml` of study kind `fit`; the fitted model is written beside it as `<name>.fitted.yaml`.",
    "ensemble": "`<name>.yaml` of study kind `ensemble`. The samples are written beside it as "
                "`<name>.samples.parquet` (or `.csv`), one row a sample, in sample order: `sample_id`; the "
                "inputs (each sampled key path, each group's factor `group:<name>` and the paths it scales); "
                "`success`; `status` (ok, solver_failed, exception, worker_lost, timeout); `message`; "
                "`stable`; `attracting` (an orbit base with `startup`: whether start-up from rest ends on "
                "its orbit, the one reported; null otherwise); the base study's metrics (NaN where it failed; an orbit's in result-file units, "
                "a sweep's `peak_*`, `jumps`, `first_jump_sweeping_up`, "
                "`first_jump_sweeping_down`, `hysteresis_width` (swept parameter units), a co-design's `cost`, `design.<variable>`, `point<k>.<metric>`); "
                "`meets_<requirement>` and `meets_requirements`; `worker`; `attempts` (runs of its task, "
                "retries after a worker died included); `warm_from` (the sample whose orbit started it, "
                "null for none); `start` (predicted, warm, cold, start-up, sweep, codesign); `floquet_from` (event_mesh: "
                "the collocation monodromy of its event mesh, cvodes: the variational equations) and `wall_s`.",
    "fitted": "`<name>.fitted.yaml`, written by a fit study: a problem file (study kind `orbit`).",
    "spec": "`<name>.spec.yaml`, written by a codesign study: a problem file (study kind `orbit`) plus "
            "`mechanism`.",
}


def _result_section() -> list[str]:
    out = ["## Result files", "",
           "Written whole or not at all. Keys marked *(optional)* appear only where the study produces "
           "them (e.g. `samples` when study.samples > 0).", ""]
    for kind, keys in RESULT_KEYS.items():
        title = {"spec": "`<name>.spec.yaml` (codesign)", "fitted": "`<name>.fitted.yaml` (fit)"}.get(
            kind, f"Study kind `{kind}`")
        rows = [(k.path, k.unit, k.meaning + (" *(optional)*" if k.optional else "")) for k in keys]
        out += [f"### {title}", "", _RESULT_INTRO[kind], "", *_table(("key", "unit", "meaning"), rows)]
    return out


EXIT_STATUS = [("0", "success"),
               ("1", "the study ran but did not succeed; the result file says why"),
               ("2", "invalid input: the message names the key path, the value given and what was expected; "
                     "nothing is written")]


def _cli_section(group) -> list[str]:
    out = ["## Command line", "", "`thorax-ocp --version` prints the version; `-h` or `--help` after any "
           "command prints its usage.", ""]
    for name in sorted(group.commands):
        cmd = group.commands[name]
        args = " ".join(p.human_readable_name + ("..." if p.nargs == -1 else "")
                        for p in cmd.params if p.param_type_name == "argument")
        out += [f"### `thorax-ocp {name}`", "", "```", f"thorax-ocp {name} [OPTIONS] {args}".rstrip(), "```", "",
                " ".join((cmd.help or "").split()), ""]
        options = []
        for p in cmd.params:
            if p.param_type_name != "option":
                continue
            flags = " / ".join(", ".join(o) for o in (p.opts, p.secondary_opts) if o)
            default = p.default
            if p.is_flag and not p.secondary_opts:
                default = False              # click's own sentinel for an unset flag
            default = (str(default).lower() if isinstance(default, bool) else
                       str(default) if isinstance(default, (str, int, float)) else "")
            options.append((flags, "required" if p.required else default, p.help or ""))
        if options:
            out += _table(("option", "default", "meaning"), options)
    out += ["### Exit status", "", *_table(("status", "meaning"), EXIT_STATUS)]
    return out


def markdown(group=None) -> str:
    """docs/problem-files.md: problem keys, result keys and (given the click group) the command line."""
    lines = ["# Problem files and result files", "",
             f"Generated by `{COMMAND}` from the package's own declarations; do not edit by hand, "
             "regenerate. The model and every metric are defined in docs/model.md.", ""]
    lines += _problem_section() + _result_section()
    if group is not None:
        lines += _cli_section(group)
    while lines and lines[-1] == "":
        lines.pop()
    return "\n".join(lines) + "\n"
