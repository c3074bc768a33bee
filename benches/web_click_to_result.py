"""From Simulate to rendered results, for the `thesis` preset, measured in the browser.

Starts `python -m impulso.server` on a free loopback port with a fresh data directory, opens the
built web app in Debian's chromium (headless), sets the thesis example (thruster 1 from 5 to
5.05 s: the `thesis` preset), waits until the page has loaded Plotly, then presses Simulate
REPEAT times. The page measures each click itself (`window.__impulso.timings()`): the POST, the
progress stream to `done`, fetching the summary and time series, filling in the numbers and the
3D view, and drawing the five plots up to the next frame. Prints the figures; not a test.

    .venv/bin/python benches/web_click_to_result.py [--repeat 15]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from browser import app_page, plots_ms, require_browser


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=15)
    p.add_argument("--width", type=int, default=1280)
    p.add_argument("--height", type=int, default=800)
    args = p.parse_args()
    require_browser()
    with app_page(args.width, args.height) as page:
        page.get_by_label("Preset").select_option("thesis")
        page.wait_for_function(
            "document.querySelector('#th1-switch').getAttribute('aria-checked') === 'true'"
        )
        simulate = page.get_by_role("button", name="Simulate", exact=True)
        outside = []
        for k in range(args.repeat + 1):  # the first click warms caches: not counted
            t0 = time.perf_counter()
            simulate.click()
            page.wait_for_function(f"window.__impulso.timings().length === {k + 1}")
            outside.append((time.perf_counter() - t0) * 1000)
            page.wait_for_timeout(150)
        all_timings = page.evaluate("window.__impulso.timings()")
    cold, timings = all_timings[0], all_timings[1:]
    cold_outside, outside = outside[0], outside[1:]

    def row(name: str, values: list[float]) -> None:
        print(
            f"  {name:<34} median {statistics.median(values):7.1f} ms   min {min(values):7.1f}   max {max(values):7.1f}"
        )

    print(
        f"Simulate -> rendered results, thesis preset, {args.repeat} clicks, {args.width}x{args.height}, "
        "headless chromium (SwiftShader, no GPU)"
    )
    row("total, measured in the page", [t["total_ms"] for t in timings])
    row("  POST /api/runs", [t["post_ms"] for t in timings])
    row("  progress events until done", [t["progress_ms"] for t in timings])
    row("  fetch summary + time series", [t["fetch_ms"] for t in timings])
    row("  numbers and 3D view", [t["numbers_ms"] for t in timings])
    row("  plots (rest of total)", [plots_ms(t) for t in timings])
    row("click to done, seen by Playwright", outside)
    print(
        f"  first click (cold)                  {cold['total_ms']:7.1f} ms in the page, {cold_outside:7.1f} ms seen by Playwright; "
        + ", ".join(f"{k} {v:.1f}" for k, v in cold.items() if k.endswith("_ms"))
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
