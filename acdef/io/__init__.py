"""Files out: atomic writes (and, beside them, the CSV and plot writers of runs)."""
