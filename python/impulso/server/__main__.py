"""`python -m impulso.server [--host H] [--port P] [--data-dir D] [--no-build] [--allow-host NAME]...
[--scheduler tcp://HOST:PORT] [--campaign-workers N]`:
the web app (exit 1 when the data directory is in use or the address cannot be bound)."""

from __future__ import annotations

import argparse

from impulso.server.limits import Limits


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(prog="python -m impulso.server", description="impulso's web app")
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default: loopback only)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument(
        "--data-dir", default=None, help="runs and results (default: the user's data directory)"
    )
    p.add_argument(
        "--no-build", action="store_true", help="do not build the web app if it is missing"
    )
    p.add_argument(
        "--workers", type=int, default=0, help="runs at once (default: one per CPU, at least 2)"
    )
    p.add_argument("--max-active-runs", type=int, default=Limits.max_active_runs)
    p.add_argument(
        "--allow-host",
        action="append",
        default=[],
        metavar="NAME",
        help="also answer to this host name (repeatable; '*' for any); loopback names always",
    )
    p.add_argument(
        "--scheduler", default=None, help="run campaigns on this dask scheduler, tcp://HOST:PORT"
    )
    p.add_argument(
        "--campaign-workers",
        type=int,
        default=0,
        help="a campaign's local cluster: worker processes (default: one per core)",
    )
    args = p.parse_args(argv)
    if args.scheduler is not None:
        from impulso.campaign.address import check_scheduler_address

        why = check_scheduler_address(args.scheduler)
        if why is not None:
            p.error(f"--scheduler: {why}")  # exit 2
    from impulso.server import serve

    serve(
        host=args.host,
        port=args.port,
        data_dir=args.data_dir,
        build=not args.no_build,
        allow_hosts=args.allow_host,
        scheduler=args.scheduler,
        limits=Limits(
            workers=args.workers,
            max_active_runs=args.max_active_runs,
            campaign_workers=args.campaign_workers,
        ),
    )


if __name__ == "__main__":
    main()
