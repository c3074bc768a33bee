"""What the browser benchmarks share: a fresh server and the built web app open in Debian's
headless chromium (tests/e2e/e2ekit.py), ready for a click."""

from __future__ import annotations

import sys
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "e2e"))

from e2ekit import ARGS, CHROMIUM, Server, _static_ready


def require_browser() -> None:
    """Exit with the reason when the benchmark cannot run here (no chromium, no built app)."""
    reason = (
        f"needs Debian's chromium at {CHROMIUM}" if not Path(CHROMIUM).exists() else _static_ready()
    )
    if reason:
        print(reason)
        sys.exit(1)


@contextmanager
def app_page(width: int = 1280, height: int = 800) -> Iterator:
    """The app's page, loaded, with Plotly ready, on a server of its own."""
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        server = Server(Path(tmp))
        server.start()
        try:
            with sync_playwright() as pw:
                browser = pw.chromium.launch(executable_path=CHROMIUM, args=ARGS)
                page = browser.new_page(viewport={"width": width, "height": height})
                page.goto(server.url + "/")
                page.wait_for_selector("body[data-ready=true]")
                page.wait_for_function("window.__impulso.plotlyReady()", timeout=30000)
                try:
                    yield page
                finally:
                    browser.close()
        finally:
            server.stop()


def plots_ms(timing: dict) -> float:
    """The plots' part of a click's timing: what is left of the total after the rest."""
    return (
        timing["total_ms"]
        - timing["post_ms"]
        - timing["progress_ms"]
        - timing["fetch_ms"]
        - timing["numbers_ms"]
    )
