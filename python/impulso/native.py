"""The compiled core, imported on first use with a clear error when it has not been built."""

from __future__ import annotations

from impulso.errors import CoreMissingError


def core():
    try:
        from impulso import _core
    except ImportError as e:
        raise CoreMissingError(
            f"the compiled core impulso._core is not available ({e}); build it with `make build`"
        ) from None
    return _core
