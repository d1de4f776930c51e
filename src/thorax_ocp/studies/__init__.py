"""Studies: a problem's study run and its result document, one module a study kind."""
