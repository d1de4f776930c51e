"""Calibration: model parameters fitted to measured frequency responses, and the statistics of the
fit (docs/model.md §9)."""
