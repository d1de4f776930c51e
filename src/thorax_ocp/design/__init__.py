"""Co-design (docs/model.md §7, eqs. 5-7): design variables and the periodic orbits of every
operating point in one NLP, in the full or the reduced space, and the sensitivities of its optimum."""
