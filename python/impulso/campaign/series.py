"""Full runs of chosen samples beside a campaign (`impulso mc --series`): each one's realised
scenario run as `impulso run` would, its timeseries.parquet, summary.json and report.png in
OUT/series/sample-K/. The campaign keeps only figures; these are for the cases worth a look."""

from __future__ import annotations

from pathlib import Path

from impulso.campaign.sampling import Plan
from impulso.errors import ImpulsoError, ScenarioError
from impulso.simulate import simulate


def write_series(plan: Plan, out_dir: Path, samples: list[int]) -> list[tuple[int, str]]:
    """Write each sample's run; return (sample, why) for those that have none (invalid, failed)."""
    skipped = []
    for k in samples:
        try:
            _, s = plan.scenario_of(k)
            simulate(s).save(Path(out_dir) / "series" / f"sample-{k}")
        except ScenarioError as e:
            skipped.append((k, f"not a valid scenario: {e.issues[0]}"))
        except ImpulsoError as e:
            skipped.append((k, f"{type(e).__name__}: {e}"))
    return skipped
