"""From Simulate to rendered results, measured in the browser, for three scenarios: the `thesis`
preset, `cubesat-3u-control` (one orbit of closed-loop LVLH hold) and examples/environment-3u.yaml
(every force of the real environment).

Starts `python -m impulso.server` on a free loopback port with a fresh data directory, opens the
built web app in Debian's chromium (headless), loads the scenario into the form, waits until the
page has loaded Plotly and checked the form, then presses Simulate REPEAT times. The page
measures each click itself (`window.__impulso.timings()`): the POST (the form's check and the
run's creation), the progress stream to `done` (the run), fetching the summary and the time series
(Arrow IPC), the numbers table and the 3D view, the first plot, and the other plots up to the next
frame. Prints the median and the 90th percentile of each stage and of the whole; not a test.

    .venv/bin/python benches/web_click_to_result.py [--repeat 15] [--case thesis|control|environment]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import yaml
from browser import app_page, require_browser

ROOT = Path(__file__).resolve().parents[1]
CASES = {
    "thesis": ("preset", "thesis"),
    "control": ("preset", "cubesat-3u-control"),
    "environment": ("file", str(ROOT / "examples" / "environment-3u.yaml")),
}


def p90(values: list[float]) -> float:
    s = sorted(values)
    return s[min(len(s) - 1, round(0.9 * (len(s) - 1)))]


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def run_case(page, case: str, repeat: int) -> None:
    kind, what = CASES[case]
    if kind == "preset":
        page.get_by_label("Preset").select_option(what)
    else:
        page.evaluate("(s) => window.__impulso.load(s)", yaml.safe_load(Path(what).read_text()))
    # the form's own check of the loaded scenario has come back (Simulate reuses its answer)
    page.wait_for_timeout(600)
    simulate = page.get_by_role("button", name="Simulate", exact=True)
    before = page.evaluate("window.__impulso.timings().length")
    outside = []
    for k in range(repeat + 1):  # the first click warms caches: not counted
        t0 = time.perf_counter()
        simulate.click()
        page.wait_for_function(
            f"window.__impulso.timings().length === {before + k + 1}", timeout=120000
        )
        outside.append((time.perf_counter() - t0) * 1000)
        page.wait_for_timeout(150)
    timings = page.evaluate("window.__impulso.timings()")[before + 1 :]
    outside = outside[1:]

    def row(name: str, values: list[float], total: list[float] | None = None) -> None:
        share = (
            f"   {100 * statistics.median(values) / statistics.median(total):4.0f} %"
            if total
            else ""
        )
        print(
            f"  {name:<36} median {statistics.median(values):7.1f} ms   p90 {p90(values):7.1f}{share}"
        )

    total = [t["total_ms"] for t in timings]
    first = [t["first_plot_ms"] for t in timings if t.get("first_plot_ms") is not None]
    print(f"{case}: {repeat} clicks")
    row("total, measured in the page", total)
    row("  submit (form check + POST /runs)", [t["post_ms"] for t in timings], total)
    row("  run (progress events until done)", [t["progress_ms"] for t in timings], total)
    row("  fetch summary + time series", [t["fetch_ms"] for t in timings], total)
    row("  table and 3D view", [t["numbers_ms"] for t in timings], total)
    if first:
        after_numbers = [
            f - t["post_ms"] - t["progress_ms"] - t["fetch_ms"] - t["numbers_ms"]
            for f, t in zip(first, timings)
        ]
        row("  first plot", after_numbers, total)
        row("  the other plots", [t["total_ms"] - f for f, t in zip(first, timings)], total)
        row("click to first plot drawn", first)
    row("click to done, seen by Playwright", outside)


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=15)
    p.add_argument("--case", choices=[*CASES, "all"], default="all")
    p.add_argument("--width", type=int, default=1280)
    p.add_argument("--height", type=int, default=800)
    args = p.parse_args()
    require_browser()
    print(
        f"Simulate -> rendered results, {args.width}x{args.height}, headless chromium (SwiftShader, no GPU); "
        f"{cpu_model()}, load average {os.getloadavg()[0]:.2f}"
    )
    with app_page(args.width, args.height) as page:
        for case in CASES if args.case == "all" else [args.case]:
            run_case(page, case, args.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
