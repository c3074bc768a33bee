"""Monte Carlo campaigns and parameter sweeps on dask.distributed (docs/campaigns.md).

`load_dispersions(file)` reads what to vary, `build_plan(scenario, dispersions)` checks it against
the scenario, `run_campaign(...)` runs it on a LocalCluster or an existing scheduler. The only
package of impulso that imports dask (and only `runner.py` does).
"""

from impulso.campaign.dispersions import Dispersions, load_dispersions
from impulso.campaign.sampling import Plan, build_plan

__all__ = ["Dispersions", "Plan", "build_plan", "load_dispersions", "run_campaign"]


def run_campaign(*args, **kwargs):
    from impulso.campaign.runner import (
        run_campaign as run,  # dask (the campaign extra) on first use
    )

    return run(*args, **kwargs)
