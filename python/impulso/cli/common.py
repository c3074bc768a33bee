"""What every command shares: consoles, scenario loading, and the error policy.

Exit codes (README.md, "The command line"): 0 ok, 2 bad input (the message names the field and
the rule), 1 anything else. No traceback reaches the user unless IMPULSO_DEBUG=1, not even for a
panic in the core (PyO3's PanicException is a BaseException).
"""

from __future__ import annotations

import functools
import os
import sys
from collections.abc import Callable

import typer
from rich.console import Console

from impulso.errors import (
    CancelledError,
    CoreMissingError,
    ImpulsoError,
    IntegrationError,
    ReentryError,
    ScenarioError,
    SpecError,
)

BAD_INPUT = 2
FAILURE = 1


def out() -> Console:
    return Console(highlight=False)


def err() -> Console:
    return Console(stderr=True, highlight=False)


def fail(message: str, code: int) -> typer.Exit:
    err().print(f"error: {message}", markup=False, soft_wrap=True)
    return typer.Exit(code)


def handle_errors(fn: Callable) -> Callable:
    """Map every exception to a message and an exit code."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return _mapped(fn, *args, **kwargs)
        except BaseException as e:
            if not (isinstance(e, typer.Exit) and e.exit_code == 0):
                _remove_made_dirs()  # a failed command leaves no empty --out behind
            raise
        finally:
            _MADE.clear()

    return wrapper


def _mapped(fn: Callable, *args, **kwargs):
    """`fn`, with every exception mapped to a message and an exit code."""
    try:
        return fn(*args, **kwargs)
    except (typer.Exit, typer.Abort, SystemExit):
        raise
    except ScenarioError as e:
        console = err()
        for issue in e.issues:
            console.print(f"error: {issue}", markup=False, soft_wrap=True)
        raise typer.Exit(BAD_INPUT) from None
    except SpecError as e:
        raise fail(
            f"problem.{e.field}: {e.reason}" if getattr(e, "field", None) else str(e), BAD_INPUT
        ) from None
    except CancelledError as e:
        raise fail(f"cancelled at t = {getattr(e, 't', float('nan')):.6g} s", FAILURE) from None
    except ReentryError as e:
        raise fail(
            f"reentry at t = {e.t:.6g} s: altitude {getattr(e, 'altitude_m', float('nan')):.6g} m is below the surface",
            FAILURE,
        ) from None
    except IntegrationError as e:
        raise fail(f"integration failed: {e}", FAILURE) from None
    except CoreMissingError as e:
        raise fail(str(e), FAILURE) from None
    except ImpulsoError as e:
        raise fail(str(e), FAILURE) from None
    except KeyboardInterrupt:
        raise fail("interrupted", FAILURE) from None
    except OSError as e:  # the machine refused a file: a full disk, a path that cannot be made
        where = f"{e.filename}: " if getattr(e, "filename", None) else ""
        raise fail(f"{where}{e.strerror or e}", FAILURE) from None
    except BaseException as e:  # a bug: say so, briefly
        # BaseException too: PyO3's PanicException (a panic in the core) derives from it.
        if os.environ.get("IMPULSO_DEBUG") or isinstance(e, GeneratorExit):
            raise
        raise fail(unexpected(e), FAILURE) from None


def unexpected(e: BaseException) -> str:
    """One line for an error that is a bug of ours: its type and first line, and what to do."""
    first = str(e).strip().splitlines()[0] if str(e).strip() else ""
    what = f"{type(e).__name__}: {first}" if first else type(e).__name__
    return f"internal error ({what}); please report it (set IMPULSO_DEBUG=1 for the traceback)"


# The directories output_dir made for the command running: removed again, if still empty, when
# it fails (a cancelled run leaves no empty --out behind).
_MADE: list = []


def _remove_made_dirs() -> None:
    for d in reversed(_MADE):
        try:
            d.rmdir()  # only if empty
        except OSError:
            pass


def output_dir(path, option: str = "--out"):
    """The directory a command writes into, made before any work is done: a path that is a
    file, cannot be made or cannot be written is bad input naming the option (None stays None).
    If the command then fails, the directories made here are removed again while empty."""
    if path is None:
        return None
    from pathlib import Path

    path = Path(path)
    if path.exists() and not path.is_dir():
        raise fail(f"{option}: {path} is a file, not a directory", BAD_INPUT)
    missing = []
    p = path.absolute()
    while not p.exists() and p != p.parent:
        missing.append(p)
        p = p.parent
    try:
        path.mkdir(parents=True, exist_ok=True)
        _MADE.extend(reversed(missing))
    except OSError as e:
        raise fail(
            f"{option}: cannot make the directory {path} ({e.strerror or e})", BAD_INPUT
        ) from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise fail(f"{option}: cannot write into {path} (permission denied)", BAD_INPUT)
    return path


def load_scenario(source: str):
    """A scenario from a file path, or from standard input when `source` is '-'."""
    from impulso.scenario import Scenario
    from impulso.scenario.io import read_stream, scenario_from_text

    if source == "-":
        return scenario_from_text(read_stream(sys.stdin.buffer), source="<stdin>")
    return Scenario.from_file(source)
