"""Named blocks of a flat vector.

Every flat vector in the package (model parameters, NLP decision variables,
NLP constraints) is described by one `Layout`. Code never indexes such a
vector by hand: it packs a mapping of named blocks into a vector and unpacks a
vector into named blocks, numeric (NumPy) or symbolic (CasADi) alike.
Matrix blocks are stored column-major, as CasADi does.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import casadi as ca
import numpy as np


def _shape(spec) -> tuple[int, int]:
    if isinstance(spec, int):
        return (spec, 1)
    rows, cols = spec
    return (int(rows), int(cols))


@dataclass(frozen=True)
class Layout:
    """An ordered set of named blocks; each block is a (rows, cols) matrix."""

    blocks: tuple[tuple[str, tuple[int, int]], ...]

    @classmethod
    def of(cls, **blocks) -> "Layout":
        """`Layout.of(a=3, b=(4, 5))`: a 3-vector then a 4x5 matrix."""
        return cls(tuple((name, _shape(spec)) for name, spec in blocks.items()))

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.blocks)

    @property
    def size(self) -> int:
        return sum(r * c for _, (r, c) in self.blocks)

    def shape(self, name: str) -> tuple[int, int]:
        return dict(self.blocks)[name]

    def slice(self, name: str) -> slice:
        start = 0
        for block, (r, c) in self.blocks:
            if block == name:
                return slice(start, start + r * c)
            start += r * c
        raise KeyError(f"no block {name!r} in layout {self.names}")

    def index(self, name: str, row: int = 0, col: int = 0) -> int:
        """Flat index of one entry of a block."""
        r, _ = self.shape(name)
        return self.slice(name).start + col * r + row

    # -- numeric -----------------------------------------------------------
    def pack(self, values: Mapping[str, object], fill: float | None = None) -> np.ndarray:
        """Flat float vector from named blocks; missing blocks take `fill`."""
        out = np.empty(self.size)
        for name, (r, c) in self.blocks:
            if name in values:
                block = np.asarray(values[name], dtype=float)
                block = np.broadcast_to(block if c > 1 or block.shape != (r, 1) else block[:, 0], (r, c) if c > 1 else (r,))
                out[self.slice(name)] = np.reshape(block, r * c, order="F")
            elif fill is not None:
                out[self.slice(name)] = fill
            else:
                raise KeyError(f"missing block {name!r}")
        return out

    def unpack(self, vector) -> dict[str, object]:
        """Named blocks of a flat vector (NumPy, DM, SX or MX); numeric 1x1 blocks are floats."""
        if isinstance(vector, (ca.SX, ca.MX)):
            return {name: ca.reshape(vector[self.slice(name)], r, c)
                    for name, (r, c) in self.blocks}
        flat = np.asarray(vector, dtype=float).ravel()
        if flat.size != self.size:
            raise ValueError(f"vector of size {flat.size} does not fit layout of size {self.size}")
        out = {}
        for name, (r, c) in self.blocks:
            block = flat[self.slice(name)]
            out[name] = (float(block[0]) if r * c == 1 else
                         np.reshape(block, (r, c), order="F") if c > 1 else block.copy())
        return out

    # -- symbolic ----------------------------------------------------------
    def symbols(self, prefix: str = "", kind=ca.SX) -> tuple[object, dict[str, object]]:
        """A flat symbol of this layout and its named blocks."""
        flat = kind.sym(prefix or "v", self.size)
        return flat, self.unpack(flat)

    def concat(self, values: Mapping[str, object]):
        """Flat symbolic vector from named symbolic blocks, in layout order."""
        return ca.vertcat(*[ca.vec(ca.DM(values[name]) if not isinstance(values[name], (ca.SX, ca.MX))
                                   else values[name]) for name in self.names])
