"""At start-up: the runs a previous server left queued are submitted again (their scenario is
stored); one that no longer validates or fits this server's limits is marked failed, saying why.
Runs it left running were marked failed by Store.recover (their work is lost)."""

from __future__ import annotations

import logging
import sqlite3

from impulso.scenario import Scenario
from impulso.server.limits import Limits, check_scenario
from impulso.server.runner import Busy, RunManager
from impulso.server.store import Recovery, Store, is_disk_full

log = logging.getLogger("impulso.server")

NOT_REQUEUED = "not run: queued when the previous server stopped, and {why}; submit it again"


def recover(store: Store) -> Recovery:
    """Store.recover, except that a full disk only postpones it (to the next start), so that the
    server still starts and runs can be deleted to free space."""
    try:
        return store.recover()
    except (OSError, sqlite3.Error) as exc:
        if not is_disk_full(exc):
            raise
        log.warning("the disk is full: the previous server's runs are left as they are (%s)", exc)
        return Recovery(failed=[], queued=[], removed=0)


def requeue(store: Store, manager: RunManager, limits: Limits, recovery: Recovery) -> list[str]:
    """Submit the queued runs again, oldest first. Returns the ids submitted."""
    submitted = []
    for rec in recovery.queued:
        try:
            scenario = Scenario.model_validate(rec.scenario)
            issues = check_scenario(scenario, limits)
            if issues:
                raise ValueError(f"{issues[0]['field']}: {issues[0]['msg']}")
            manager.submit(rec.id, scenario)
        except ValueError as exc:  # pydantic's ValidationError is one
            why = f"its scenario is not valid on this server ({str(exc).splitlines()[0]})"
            store.set_status(rec.id, "failed", error=NOT_REQUEUED.format(why=why))
        except Busy as exc:
            store.set_status(
                rec.id,
                "failed",
                error=NOT_REQUEUED.format(why=f"this server's limit is {exc.limit} runs"),
            )
        else:
            submitted.append(rec.id)
    if recovery.failed or recovery.queued or recovery.removed:
        log.warning(
            "previous server: %d run(s) marked failed, %d requeued, %d partial file(s) removed",
            len(recovery.failed),
            len(submitted),
            recovery.removed,
        )
    return submitted
