"""The `impulso` command (typer + rich). Entry point: `impulso.cli:main`."""

from __future__ import annotations

import sys

import typer

from impulso.cli import burn_plan, commands, layout, mc, sil
from impulso.cli.lifetime import lifetime
from impulso.cli.run import run

app = typer.Typer(
    name="impulso",
    help="Orbit and attitude of small satellites actuated by micro-thrusters.",
    no_args_is_help=True,
    # `impulso --install-completion` (bash, zsh, fish, PowerShell) and `--show-completion`.
    add_completion=True,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)
app.command("new")(commands.new)
app.command("presets")(commands.presets_cmd)
app.command("run")(run)
app.command("maneuver")(commands.maneuver)
app.command("validate")(commands.validate)
app.command("layout")(layout.layout)
app.command("plan")(burn_plan.plan)
app.command("sil")(sil.sil)
app.command("mc")(mc.mc)
app.command("lifetime")(lifetime)
app.command("serve")(commands.serve)


@app.callback(invoke_without_command=True)
def _root(
    version: bool = typer.Option(
        False,
        "--version",
        help="Print the version, the core's build and the git revision, and exit.",
        is_eager=True,
    ),
) -> None:
    if version:
        from impulso.build_info import version_lines

        typer.echo("\n".join(version_lines()))
        raise typer.Exit(0)


def main(argv: list[str] | None = None) -> None:
    # Every command maps its errors (common.handle_errors); this catches what escapes them
    # (an import, typer itself), so that no traceback reaches the user.
    try:
        app(args=argv if argv is not None else sys.argv[1:], prog_name="impulso")
    except (SystemExit, KeyboardInterrupt):
        raise
    except BaseException as e:
        import os

        from impulso.cli.common import FAILURE, fail, unexpected

        if os.environ.get("IMPULSO_DEBUG"):
            raise
        raise SystemExit(fail(unexpected(e), FAILURE).exit_code) from None
