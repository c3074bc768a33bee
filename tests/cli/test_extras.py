"""Without an extra installed, the command says what to install, not ModuleNotFoundError."""

from __future__ import annotations

import subprocess
import sys

import pytest

from impulso.errors import ImpulsoError, MissingExtraError
from impulso.extras import EXTRAS, import_extra, require


def run_without(modules: list[str], *args: str) -> subprocess.CompletedProcess:
    """`impulso ARGS` in a fresh interpreter where `modules` cannot be imported."""
    code = (
        "import sys\n"
        f"for m in {modules!r}: sys.modules[m] = None  # import raises ModuleNotFoundError\n"
        "from impulso.cli import main\n"
        f"main({list(args)!r})\n"
    )
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("missing", ["fastapi", "uvicorn", "sse_starlette"])
def test_serve_without_the_server_extra(missing):
    r = run_without([missing], "serve", "--port", "8765", "--no-build")
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr and "ModuleNotFoundError" not in r.stderr
    assert r.stderr.strip() == (
        f"error: the web server needs {missing!r}, which is not installed: pip install 'impulso[server]'"
    )


def test_other_commands_work_without_the_extras():
    r = run_without(
        ["fastapi", "uvicorn", "sse_starlette", "dask", "distributed"], "new", "--preset", "thesis"
    )
    assert r.returncode == 0 and r.stdout.startswith("#"), r.stderr


@pytest.mark.parametrize("extra", sorted(EXTRAS))
def test_a_missing_module_of_each_extra(monkeypatch, extra):
    module = EXTRAS[extra][1][0]
    monkeypatch.setitem(sys.modules, module, None)
    with pytest.raises(MissingExtraError) as e:
        require(extra)
    assert isinstance(e.value, ImpulsoError) and e.value.extra == extra and e.value.module == module
    assert str(e.value).endswith(f"pip install 'impulso[{extra}]'")


def test_present_extras_import():
    assert import_extra("dask", "campaign").__name__ == "dask"
    require("server")


def test_an_unrelated_import_error_is_not_blamed_on_the_extra(monkeypatch, tmp_path):
    # fastapi is there but something it imports is broken: that error stays as it is.
    (tmp_path / "brokenextra.py").write_text("import no_such_module_anywhere\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(ModuleNotFoundError, match="no_such_module_anywhere"):
        import_extra("brokenextra", "server")
