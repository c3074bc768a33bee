"""The optional dependencies (pyproject.toml's extras), imported through one door.

    fastapi = import_extra("fastapi", "server")     # or: require("server") before importing them

A missing one raises `MissingExtraError` (an `ImpulsoError`) that says what to install,
`pip install 'impulso[server]'`, instead of `ModuleNotFoundError: No module named 'fastapi'`.
Every import of the server's framework or of dask outside the modules that need them goes
through here.
"""

from __future__ import annotations

import importlib
from types import ModuleType

from impulso.errors import MissingExtraError

# extra -> (what it gives, the modules it installs)
EXTRAS: dict[str, tuple[str, tuple[str, ...]]] = {
    "server": ("the web server", ("fastapi", "uvicorn", "sse_starlette", "fastapi_offline")),
    "campaign": ("campaigns", ("dask", "distributed")),
    "pandas": ("Result.to_pandas", ("pandas",)),
    "polars": ("Result.to_polars", ("polars",)),
    "xarray": ("Result.to_xarray", ("xarray",)),
}


def import_extra(module: str, extra: str) -> ModuleType:
    """`module`, which `pip install 'impulso[extra]'` provides."""
    what, modules = EXTRAS[extra]
    try:
        return importlib.import_module(module)
    except ImportError as e:
        missing = (getattr(e, "name", None) or module).split(".")[0]
        if missing not in {m.split(".")[0] for m in (*modules, module)}:
            raise  # something else is broken: not ours to explain
        raise MissingExtraError(
            f"{what} needs {module!r}, which is not installed: pip install 'impulso[{extra}]'",
            extra,
            module,
        ) from None


def require(extra: str) -> None:
    """Every module of `extra` imports, or `MissingExtraError` names the first that does not."""
    for module in EXTRAS[extra][1]:
        import_extra(module, extra)


__all__ = ["EXTRAS", "MissingExtraError", "import_extra", "require"]
