"""Branches of periodic orbits: pseudo-arclength continuation, special points, the bench sweeps
up and down a branch, and the sweep solver."""
