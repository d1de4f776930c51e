"""Output: result files written whole or not at all, the keys of every result file, the
problem-file reference page and the figures."""
