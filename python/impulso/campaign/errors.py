"""A dispersions file that breaks a rule: a `ScenarioError` (the commands exit 2 with it) whose
field is the entry of the dispersions file (`vary.spacecraft.mass_kg`), not of the scenario."""

from __future__ import annotations

from impulso.errors import FieldIssue, ImpulsoError, ScenarioError


class DispersionError(ScenarioError):
    """`code` and `params` name the rule for a client that words it itself (docs/web.md,
    "Message codes"); `reason` is the English."""

    def __init__(self, where: str, reason: str, code: str = "", params: dict | None = None):
        super().__init__(FieldIssue(where, reason, code, params or {}))


class CampaignDirError(ScenarioError):
    """The output directory cannot take this campaign (another campaign is there, or nothing to resume)."""

    def __init__(self, reason: str, code: str = "", params: dict | None = None):
        super().__init__(FieldIssue("--out", reason, code, params or {}))


class ChunkError(ImpulsoError):
    """A chunk that the cluster could not run (its task raised, or it killed worker after worker):
    the campaign stops, the chunks saved stay for `--resume`."""
