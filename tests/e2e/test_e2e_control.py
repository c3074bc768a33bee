"""The Control panel (issue 9, item 8, the web part): a preset's control section is shown and
edited in the page, the run takes it, and the control columns are plotted."""

from __future__ import annotations

import httpx
from e2ekit import doc_screenshot, fill_and_leave
from playwright.sync_api import Page, expect


def test_control_panel_sets_the_section_and_its_plots_show(page: Page, server):
    on = page.get_by_label("Closed-loop attitude control with the thrusters")
    expect(on).not_to_be_checked()
    expect(page.locator("#plot-torque")).to_be_hidden()
    page.get_by_label("Preset").select_option("cubesat-3u-control")
    expect(on).to_be_checked()
    expect(page.get_by_label("Control rate (Hz)")).to_have_value("10")
    expect(page.get_by_label("Bandwidth (Hz)")).to_have_value("0.016")
    expect(page.get_by_label("Mode 3", exact=True)).to_have_value("slew")
    expect(page.get_by_label("Mode 3 slew rate limit (deg/s)")).to_have_value("1.5")
    # a loop too fast for its rate is named under its field as you type
    fill_and_leave(page, "Bandwidth (Hz)", "5")
    expect(page.locator("#ctl-bandwidth-err")).to_contain_text("too fast for rate_hz")
    fill_and_leave(page, "Bandwidth (Hz)", "0.02")
    expect(page.locator("#ctl-bandwidth-err")).to_have_text("")
    # a fourth mode: point the x axis at nadir from 300 s
    page.get_by_role("button", name="Add mode").click()
    page.get_by_label("Mode 4", exact=True).select_option("point")
    fill_and_leave(page, "Mode 4 start (s)", "300")
    page.get_by_label("Mode 4 points it toward").select_option("nadir")
    page.wait_for_function("window.__impulso.plotlyReady()", timeout=30000)
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_selector("body[data-results]", timeout=60000)
    run_id = page.evaluate("window.__impulso.loadedRun()")
    control = httpx.get(f"{server.url}/api/runs/{run_id}").json()["scenario"]["control"]
    assert control["gains"]["bandwidth_hz"] == 0.02
    assert [m["mode"] for m in control["modes"]] == ["detumble", "hold", "slew", "point"]
    assert control["modes"][3]["at_s"] == 300.0 and control["modes"][3]["toward"] == "nadir"
    # the control columns, plotted
    expect(page.locator("#plot-torque .main-svg").first).to_be_visible()
    assert page.evaluate("document.getElementById('plot-torque').data.length") == 3
    assert page.evaluate("document.getElementById('plot-atterror').data.length") == 2
    modes = page.evaluate(
        "document.getElementById('plot-atterror').data[1].y.filter((v) => v !== null)"
    )
    assert set(modes) == {0, 1, 2, 3}
    doc_screenshot(page.locator(".panel.control"), "control-panel.png")
    doc_screenshot(page.locator(".control-plots"), "control-plots.png")
    # control off: the run has no control section, and no control plots
    on.uncheck()
    expect(page.get_by_label("Control rate (Hz)")).to_be_hidden()
    runs = page.evaluate("window.__impulso.timings().length")
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function(f"window.__impulso.timings().length === {runs + 1}", timeout=60000)
    run_id = page.evaluate("window.__impulso.loadedRun()")
    assert httpx.get(f"{server.url}/api/runs/{run_id}").json()["scenario"]["control"] is None
    expect(page.locator("#plot-torque")).to_be_hidden()


def test_control_panel_in_spanish(page: Page):
    page.get_by_label("Language").select_option(label="Español")
    page.get_by_label("Control de actitud en lazo cerrado con los propulsores").check()
    expect(page.get_by_label("Frecuencia de control (Hz)")).to_have_value("10")
    expect(page.get_by_label("Modo 1", exact=True)).to_have_value("detumble")
    expect(page.get_by_label("Modo 1", exact=True).locator("option:checked")).to_have_text(
        "Frenar la rotación"
    )
    fill_and_leave(page, "Frecuencia de control (Hz)", "0")
    expect(page.locator("#ctl-rate-err")).to_have_text("debe ser mayor que 0")
