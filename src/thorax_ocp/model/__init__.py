"""The thorax model: its equations of motion, aerodynamics and outputs (docs/model.md §1-5), the
named layout of its parameter vector, and the cycle metrics of a periodic orbit (§6)."""
