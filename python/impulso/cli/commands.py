"""The small commands: new, presets, maneuver, validate, serve."""

from __future__ import annotations

import importlib
import json
import math
from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from impulso.cli.common import BAD_INPUT, FAILURE, fail, handle_errors, out


@handle_errors
def new(
    preset: str = typer.Option(
        "thesis", "--preset", "-p", help="Preset to start from (see `impulso presets`)."
    ),
    name: str | None = typer.Option(None, "--name", help="Give the scenario this name."),
    tle: Path | None = typer.Option(
        None,
        "--tle",
        help="Start from this TLE file's orbit (two lines, or three with the name first) at its epoch.",
    ),
) -> None:
    """Print a scenario (YAML) to start from."""
    from impulso import presets

    text = presets.text(preset)
    if name is not None or tle is not None:
        data = presets.get(preset).to_dict()
        if tle is not None:
            title, lines = _read_tle(tle)
            data["orbit"] = {"tle": lines}
            data["name"] = title or data["name"]
        if name is not None:
            data["name"] = name
        text = presets.get(preset).from_dict(data).to_yaml()
    typer.echo(text, nl=not text.endswith("\n"))


def _read_tle(path: Path) -> tuple[str | None, list[str]]:
    """(the name line or None, the two element lines) of a TLE file."""
    limit = 64 * 1024
    try:
        with open(path, "rb") as f:
            data = f.read(limit + 1)  # a device such as /dev/zero stops here
        if len(data) > limit:
            raise fail(
                f"{path}: a TLE file is a few lines, not more than {limit:,} bytes", BAD_INPUT
            )
        text = data.decode("ascii")
    except (OSError, UnicodeDecodeError) as e:
        raise fail(
            f"{path}: cannot be read ({getattr(e, 'strerror', None) or e})", BAD_INPUT
        ) from None
    lines = [ln.rstrip() for ln in text.splitlines() if ln.strip()]
    if len(lines) == 3 and not lines[0].startswith("1 "):
        return lines[0].removeprefix("0 ").strip()[:120] or None, lines[1:]
    if len(lines) != 2:
        raise fail(
            f"{path}: a TLE file has two lines, or three with the name first (got {len(lines)})",
            BAD_INPUT,
        )
    return None, lines


@handle_errors
def presets_cmd() -> None:
    """List the presets."""
    from impulso import presets

    t = Table(title="presets (impulso new --preset NAME)", show_lines=True)
    t.add_column("name", no_wrap=True)
    t.add_column("what it is")
    for n in presets.names():
        s = presets.get(n)
        sc, th, o = s.spacecraft, s.thrusters, s.orbit
        size = " × ".join(f"{x:g}" for x in sc.size_m)
        thr = (
            f"cube8 {th.thrust_N:g} N" + (f", Isp {th.isp_s:g} s" if th.isp_s else "")
            if th.custom is None
            else f"{len(th.custom)} custom thrusters"
        )
        if o.circular is not None:
            orbit = f"{o.circular.altitude_km:g} km circular, i {o.circular.inclination_deg:g}°"
        elif o.keplerian is not None:
            orbit = f"a {o.keplerian.a_km:g} km, e {o.keplerian.e:g}"
        elif o.tle is not None:
            orbit = f"TLE of satellite {o.tle[0][2:7].strip()}"
        else:
            orbit = "state vector"
        details = f"{s.duration_s:g} s · {sc.mass_kg:g} kg, {size} m · {thr} · {orbit} · {len(s.firings)} firings"
        t.add_row(n, f"{escape(presets.description(n))}\n[dim]{escape(details)}[/]")
    out().print(t)


@handle_errors
def maneuver(
    altitude_km: float = typer.Option(
        1000.0, "--altitude-km", help="Altitude of the circular orbit, km."
    ),
    dv_m_s: float = typer.Option(0.01, "--dv-m-s", help="Impulse magnitude, m/s."),
    angle_deg: float = typer.Option(
        0.0,
        "--angle-deg",
        help="Angle χ of the impulse to the velocity, in the orbit plane, deg (+: away from Earth).",
    ),
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table."),
) -> None:
    """The orbit after an impulse (docs/models.md, corrected), beside the thesis's formulas as published."""
    from impulso.engine.maneuver import from_altitude

    for flag, value, ok, rule in (
        ("--altitude-km", altitude_km, altitude_km > 0, "must be greater than 0"),
        ("--dv-m-s", dv_m_s, dv_m_s >= 0, "must not be negative"),
        ("--angle-deg", angle_deg, True, ""),
    ):
        if not math.isfinite(value):
            raise fail(f"{flag}: must be a finite number", BAD_INPUT)
        if not ok:
            raise fail(f"{flag}: {rule}", BAD_INPUT)
    fixed = from_altitude(altitude_km * 1e3, dv_m_s, math.radians(angle_deg))
    thesis = from_altitude(
        altitude_km * 1e3, dv_m_s, math.radians(angle_deg), thesis_published=True
    )
    if as_json:
        typer.echo(
            json.dumps(
                {"corrected": fixed.to_dict(), "thesis_published": thesis.to_dict()}, indent=2
            )
        )
        return
    t = Table(
        title=f"impulse of {dv_m_s:g} m/s at {angle_deg:g}° on a {altitude_km:g} km circular orbit"
    )
    t.add_column("quantity")
    t.add_column("corrected (docs/models.md)", justify="right")
    t.add_column("thesis as published", justify="right")

    def f(x, spec, scale=1.0):
        return "∞" if not math.isfinite(x) else f"{x * scale:{spec}}"

    for label, key, spec, scale in (
        ("initial speed V0 (m/s)", "v0_m_s", ".4f", 1.0),
        ("final speed Vf (m/s)", "vf_m_s", ".4f", 1.0),
        ("flight-path angle γ (deg)", "gamma_deg", ".6g", 1.0),
        ("semi-major axis a (km)", "a_m", ".6f", 1e-3),
        ("Δa (m)", "delta_a_m", ".6g", 1.0),
        ("eccentricity e", "e", ".6g", 1.0),
        ("apogee altitude (km)", "apogee_altitude_m", ".4f", 1e-3),
        ("perigee altitude (km)", "perigee_altitude_m", ".4f", 1e-3),
        ("period T (s)", "period_s", ".3f", 1.0),
    ):
        t.add_row(label, f(getattr(fixed, key), spec, scale), f(getattr(thesis, key), spec, scale))
    t.add_row("orbit", fixed.kind, thesis.kind)
    console = out()
    console.print(t)
    if fixed.escape:
        console.print(fixed.note, markup=False)
    console.print(
        "thesis as published: μ = 398600.4 km³/s², h = r·Vf·cos χ (should be cos γ), "
        "e = 1 + 2εh²/μ² (should be its square root).",
        markup=False,
    )


@handle_errors
def validate(
    as_json: bool = typer.Option(False, "--json", help="Print JSON instead of a table."),
) -> None:
    """Run the closed-form validation cases; exit 1 if any fails."""
    from impulso.analysis.validation import run_cases

    checks = run_cases()
    if as_json:
        typer.echo(json.dumps([c.to_dict() for c in checks], indent=2))
    else:
        t = Table(title="validation against closed-form answers (docs/validation.md)")
        for col, just in (
            ("case", "left"),
            ("expected", "right"),
            ("got", "right"),
            ("|error|", "right"),
            ("tolerance", "right"),
            ("unit", "left"),
            ("pass", "center"),
        ):
            t.add_column(col, justify=just, overflow="fold")
        for c in checks:
            t.add_row(
                escape(c.name),
                f"{c.expected:.8g}",
                f"{c.got:.8g}",
                f"{c.error:.2g}",
                f"{c.tolerance:.2g}",
                escape(c.unit),
                "[green]yes[/]" if c.passed else "[bold red]NO[/]",
            )
        out().print(t)
    failed = [c for c in checks if not c.passed]
    if failed:
        raise fail(
            f"{len(failed)} of {len(checks)} checks failed: {', '.join(c.name for c in failed)}",
            FAILURE,
        )


@handle_errors
def serve(
    host: str = typer.Option(
        "127.0.0.1", "--host", help="Interface to listen on (loopback by default)."
    ),
    port: int = typer.Option(8000, "--port", help="TCP port."),
    data_dir: Path | None = typer.Option(
        None,
        "--data-dir",
        help="Where runs and results are kept (default: the user's data directory).",
    ),
    build: bool = typer.Option(
        True, "--build/--no-build", help="Build the front end first if it is missing."
    ),
    allow_host: list[str] = typer.Option(
        [],
        "--allow-host",
        metavar="NAME",
        help="Also answer to this host name (repeatable; '*' for any). Loopback names always.",
    ),
    scheduler: str | None = typer.Option(
        None,
        "--scheduler",
        help="Run campaigns on this dask scheduler, tcp://HOST:PORT (default: a local cluster per campaign).",
    ),
) -> None:
    """Serve the web app and its HTTP API."""
    from impulso.extras import require

    if not 0 < port < 65536:
        raise fail("--port: must be from 1 to 65535", BAD_INPUT)
    require("server")  # a missing extra says what to install, not ModuleNotFoundError
    server = importlib.import_module("impulso.server")
    extra = {"allow_hosts": allow_host} if allow_host else {}
    if scheduler is not None:
        from impulso.campaign.address import check_scheduler_address

        why = check_scheduler_address(scheduler)
        if why is not None:
            raise fail(f"--scheduler: {why}", BAD_INPUT)
        require("campaign")
        extra["scheduler"] = scheduler
    server.serve(host=host, port=port, data_dir=data_dir, build=build, **extra)
