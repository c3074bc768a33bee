"""A run's output: the `Result` (columns, summary, provenance, saving), its column units and
summary rows, the run's own warnings, report figures (plots) and exports (OEM, AEM, CZML).

`Result`, `Comparison`, `COLUMNS` and `CONTROL_COLUMNS` are importable from here.
"""

from impulso.results.result import COLUMNS, CONTROL_COLUMNS, Comparison, Result

__all__ = ["COLUMNS", "CONTROL_COLUMNS", "Comparison", "Result"]
