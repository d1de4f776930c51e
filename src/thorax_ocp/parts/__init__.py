"""Parts a builder can make from a tuned mechanism (docs/model.md §13): materials, spring forms and their checks."""
