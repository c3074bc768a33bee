"""A one-day run at a 10 s output step (8 641 rows): how long the page takes to draw its plots.

The `thesis` preset stretched to 86 400 s with a 10 s output step, Simulate REPEAT times in the
built web app (headless chromium, benches/browser.py). The page measures each click itself
(`window.__impulso.timings()`); the plots' part is what is left of the total after the POST, the
progress stream, the fetch of the summary and time series, and the numbers and 3D view: the five
plots drawn up to the next frame. Prints the figures; not a test. Issue 8 asks under 1 s.

    .venv/bin/python benches/web_plot_render.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import statistics
import sys

from browser import app_page, plots_ms, require_browser


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args()
    require_browser()
    with app_page() as page:
        page.get_by_label("Preset").select_option("thesis")
        page.wait_for_function(
            "document.querySelector('#th1-switch').getAttribute('aria-checked') === 'true'"
        )
        page.locator("details.advanced > summary").click()
        for label, value in (("Output step (s)", "10"), ("Duration (s)", "86400")):
            page.get_by_label(label, exact=True).fill(value)
            page.get_by_label(label, exact=True).press("Tab")
        simulate = page.get_by_role("button", name="Simulate", exact=True)
        for k in range(args.repeat + 1):  # the first click warms caches: not counted
            simulate.click()
            page.wait_for_function(f"window.__impulso.timings().length === {k + 1}", timeout=120000)
            page.wait_for_timeout(150)
        timings = page.evaluate("window.__impulso.timings()")[1:]
    plots = [plots_ms(t) for t in timings]
    print(
        f"one day at a 10 s output step (8 641 rows), thesis preset, {args.repeat} clicks, "
        "1280x800, headless chromium (SwiftShader, no GPU)"
    )
    print(
        f"  plots drawn             median {statistics.median(plots):7.1f} ms   min {min(plots):7.1f}   max {max(plots):7.1f}"
    )
    total = [t["total_ms"] for t in timings]
    print(
        f"  click to results, all   median {statistics.median(total):7.1f} ms   min {min(total):7.1f}   max {max(total):7.1f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
