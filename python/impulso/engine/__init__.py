"""The engine: a valid scenario turned into the core's problem, judged and run.

`compile` (the one translation into the core's problem), `cost` (what the run will cost the
core, refused or warned before it runs), `warnings` (what a valid scenario still gets wrong),
`checks` (the model's checks that need the core or the layout, installed into
`impulso.scenario.checks` on import).
"""

from impulso.engine import checks as _checks  # noqa: F401  (installs the scenario's hooks)
