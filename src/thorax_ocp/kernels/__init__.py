"""Compiled numerical kernels: C code generated from CasADi functions and the shipped C sources,
built once per machine into a cache."""
