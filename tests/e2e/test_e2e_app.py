"""What the thesis's section 5.4.2 does, in the browser, and the rest of the app."""

from __future__ import annotations

import os
import re
import shutil

from e2ekit import ARTIFACTS, ROOT
from playwright.sync_api import Page, expect


def quaternion(page: Page) -> list[float]:
    return page.evaluate("window.__impulso.sceneQuaternion()")


def angle_deg(a: list[float], b: list[float]) -> float:
    import math

    d = abs(sum(x * y for x, y in zip(a, b)))
    return math.degrees(2 * math.acos(min(1.0, d)))


def number(page: Page, key: str) -> float:
    text = page.locator(f'[data-result="{key}"] td.sim').inner_text()
    return float(text.replace("−", "-"))


def thesis_example(page: Page) -> None:
    """Default parameters, thruster 1 on from 5 to 5.05 s, Simulate (thesis §5.4.2)."""
    switch = page.get_by_role("switch", name="Thruster 1")
    expect(switch).to_have_attribute("aria-checked", "false")
    switch.click()
    expect(switch).to_have_attribute("aria-checked", "true")
    page.get_by_label("Start time Th1 (s)").fill("5")
    page.get_by_label("End time Th1 (s)").fill("5.05")
    page.wait_for_function(
        "window.__impulso.plotlyReady()", timeout=30000
    )  # as after a person's typing
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.get_by_role("progressbar", name="Simulation progress")).to_have_attribute(
        "aria-valuenow", "100"
    )
    page.wait_for_selector("body[data-results]")


def test_thesis_example(page: Page):
    # the thesis app's defaults (thesis section 5.2)
    for label, value in [
        ("Duration (s)", "10"),
        ("Thruster force (N)", "1"),
        ("Altitude (km)", "1000"),
        ("Mass (kg)", "5"),
        ("Length X (m)", "0.1"),
        ("Length Y (m)", "0.1"),
        ("Length Z (m)", "0.1"),
        ("Initial yaw (deg)", "0"),
        ("Initial pitch (deg)", "0"),
        ("Initial roll (deg)", "0"),
        ("Initial orbit position (deg)", "0"),
    ]:
        expect(page.get_by_label(label, exact=True)).to_have_value(value)
    for n in range(1, 9):
        expect(page.get_by_role("switch", name=f"Thruster {n}", exact=True)).to_have_attribute(
            "aria-checked", "false"
        )
    expect(page.get_by_role("img", name="Thruster 1 disabled")).to_be_visible()
    thesis_example(page)
    expect(page.get_by_role("img", name="Thruster 1 enabled")).to_be_visible()
    # the orbit grew by about 20 m (docs/validation.md, the thesis's numbers: 20.076 m); pitch and yaw turned negative
    assert abs(number(page, "da") - 20.076) < 0.5
    assert number(page, "pitch") < 0 and number(page, "yaw") < 0
    assert abs(number(page, "apogee") - 1000.0402) < 1e-3
    expect(page.locator("#plot-angles .main-svg").first).to_be_visible()
    expect(page.locator("#plot-thrusters .main-svg").first).to_be_visible()
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shot = ARTIFACTS / "app-thesis-example.png"
    page.screenshot(path=str(shot), full_page=False)
    # the README's picture: refreshed when missing or asked for, so tests leave the tree clean
    readme_img = ROOT / "docs" / "img" / "app.png"
    if not readme_img.exists() or os.environ.get("IMPULSO_UPDATE_SCREENSHOT"):
        readme_img.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(shot, readme_img)


def test_slider_and_play_move_the_view(page: Page):
    thesis_example(page)
    slider = page.get_by_role("slider", name="Simulation time")
    end = quaternion(page)  # the view opens at the last instant
    slider.fill("0")
    start = quaternion(page)
    assert angle_deg(start, [1, 0, 0, 0]) < 1e-3  # initially aligned with LVLH
    assert angle_deg(start, end) > 30
    expect(page.locator("#sim-time-value")).to_have_text(re.compile(r"^0\.00 s$"))
    slider.fill("4")
    assert angle_deg(quaternion(page), start) < 0.5  # nothing fired before 5 s: only LVLH's turn
    slider.fill("7.5")
    mid = quaternion(page)
    assert (
        angle_deg(mid, start) > 10 and angle_deg(mid, end) > 10
    )  # thesis Figure 59: three different instants
    slider.fill("0")
    play = page.get_by_role("button", name="Play orientation", exact=True)
    play.click()
    expect(play).to_have_attribute("aria-pressed", "true")
    page.wait_for_function("window.__impulso.simTime() > 6")
    assert angle_deg(quaternion(page), start) > 10
    expect(page.locator("#sim-time-value")).not_to_have_text("0.00 s")
    page.wait_for_function("window.__impulso.simTime() >= 10", timeout=15000)
    expect(play).to_have_attribute("aria-pressed", "false")
    assert angle_deg(quaternion(page), end) < 1e-3


def test_reset_clears_the_results(page: Page):
    thesis_example(page)
    expect(page.locator("[data-result=da]")).to_be_visible()
    page.get_by_role("button", name="Reset", exact=True).click()
    expect(page.locator("[data-result=da]")).to_have_count(0)
    expect(
        page.get_by_text("Set the parameters and thrusters, then press Simulate.")
    ).to_be_visible()
    expect(page.get_by_role("progressbar", name="Simulation progress")).to_have_attribute(
        "aria-valuenow", "0"
    )
    expect(page.locator("#plot-speed .scatterlayer .trace")).to_have_count(
        0
    )  # empty plots, as before a run
    expect(page.locator("#plot-speed .main-svg").first).to_be_visible()
    expect(page.get_by_role("slider", name="Simulation time")).to_be_disabled()
    assert angle_deg(quaternion(page), [1, 0, 0, 0]) < 1e-6


def test_bad_values_show_their_messages(page: Page):
    # as you type: the server's message under the field once it loses focus
    duration = page.get_by_label("Duration (s)", exact=True)
    duration.fill("-5")
    duration.press("Tab")
    expect(page.locator("#f-duration-err")).to_have_text("must be at least 0.001 s")
    duration.fill("10")
    duration.press("Tab")
    expect(page.locator("#f-duration-err")).to_have_text("")
    # on Simulate: every message, each at its field
    mass = page.get_by_label("Mass (kg)", exact=True)
    mass.fill("-1")
    page.get_by_role("switch", name="Thruster 2").click()
    page.get_by_label("Start time Th2 (s)").fill("3")
    page.get_by_label("End time Th2 (s)").fill("2")
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(mass).to_have_attribute("aria-invalid", "true")
    expect(page.locator("#f-mass-err")).to_have_text("must be at least 0.001 kg")
    end = page.get_by_label("End time Th2 (s)")
    expect(end).to_have_attribute("aria-invalid", "true")
    expect(page.locator("#th2-p0-end-err")).to_have_text("must be later than the start time")
    expect(page.get_by_role("status").first).to_have_text("Check the highlighted fields")
    # fixing the value clears its message
    mass.fill("5")
    expect(page.locator("#f-mass-err")).to_have_text("")


def test_spanish_labels_and_remembered(page: Page, server):
    page.get_by_label("Language").select_option(label="Español")
    for label in [
        "Tiempo (s)",
        "Fuerza Thrusters (N)",
        "Altitud (km)",
        "Masa del Nanosatélite (Kg)",
        "Longitud Eje X (m)",
        "Yaw inicial (grados)",
        "Trayectoria inicial (grados)",
        "Tiempo Inicial Th1 (s)",
        "Tiempo Final Th8 (s)",
    ]:
        expect(page.get_by_label(label, exact=True)).to_be_visible()
    for name in ["Simular", "Resetear", "Sim Orientación"]:
        expect(page.get_by_role("button", name=name, exact=True)).to_be_visible()
    expect(page.get_by_role("heading", name="Parámetros de Nanosatélite y Órbita")).to_be_visible()
    expect(page.get_by_role("heading", name="Uso de Thrusters")).to_be_visible()
    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    expect(page.get_by_role("button", name="Simular", exact=True)).to_be_visible()
    assert page.evaluate("document.documentElement.lang") == "es"
    page.get_by_label("Language").select_option(label="English")
    expect(page.get_by_role("button", name="Simulate", exact=True)).to_be_visible()


def test_keyboard_only(page: Page):
    sw = page.get_by_role("switch", name="Thruster 1")
    sw.focus()
    page.keyboard.press("Space")
    expect(sw).to_have_attribute("aria-checked", "true")
    page.get_by_label("Start time Th1 (s)").focus()
    page.keyboard.press("Control+A")
    page.keyboard.type("5")
    page.keyboard.press("Tab")
    page.keyboard.press("Control+A")
    page.keyboard.type("5.05")
    page.get_by_role("button", name="Simulate", exact=True).focus()
    page.keyboard.press("Enter")
    page.wait_for_selector("body[data-results]")
    assert abs(number(page, "da") - 20.076) < 0.5
    tab = page.get_by_role("tab", name="Plots")
    tab.focus()
    page.keyboard.press("ArrowRight")
    expect(page.get_by_role("tab", name="Orbit")).to_have_attribute("aria-selected", "true")


def test_compare_models(page: Page):
    page.get_by_role("switch", name="Thruster 1").click()
    page.get_by_label("Start time Th1 (s)").fill("5")
    page.get_by_label("End time Th1 (s)").fill("5.05")
    page.get_by_role("switch", name="Thruster 8").click()
    page.get_by_label("Start time Th8 (s)").fill("6")
    page.get_by_label("End time Th8 (s)").fill("6.05")
    page.get_by_role("tab", name="Compare models").click()
    page.get_by_role("button", name="Compare models", exact=True).click()
    chip = page.locator('[data-diff="Δroll"]')
    expect(chip).to_be_visible(timeout=15000)
    # the thesis's linear model drifts in roll once pitch and yaw are both non-zero (docs/models.md, deviation 1)
    assert float(chip.inner_text().split()[1].rstrip("°")) > 0.01
    expect(page.locator("#cmp-angles .main-svg").first).to_be_visible()


def test_history_survives_a_restart(page: Page, server):
    thesis_example(page)
    run_id = page.evaluate("window.__impulso.loadedRun()")
    page.get_by_role("tab", name="History").click()
    row = page.locator(f'li[data-run="{run_id}"]')
    expect(row).to_be_visible()
    row.get_by_role("button", name=re.compile("^Rename")).click()
    name = row.get_by_role("textbox")
    name.fill("burn one")
    name.press("Enter")
    expect(row.locator(".run-name")).to_have_text("burn one")
    server.restart()
    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    page.get_by_role("tab", name="History").click()
    row = page.locator(f'li[data-run="{run_id}"]')
    expect(row.locator(".run-name")).to_have_text("burn one")
    row.get_by_role("button", name=re.compile("^Open")).click()
    page.wait_for_selector(f'body[data-results="{run_id}"]')
    assert abs(number(page, "da") - 20.076) < 0.5
    expect(page.get_by_role("switch", name="Thruster 1")).to_have_attribute("aria-checked", "true")
    page.once("dialog", lambda d: d.accept())
    # Opening a run ends by showing the plots: wait for that before going back to History, or
    # the page's own switch to Plots can land after the click and hide the list.
    expect(page.get_by_role("tab", name="Plots")).to_have_attribute("aria-selected", "true")
    page.get_by_role("tab", name="History").click()
    expect(page.get_by_role("tab", name="History")).to_have_attribute("aria-selected", "true")
    page.locator(f'li[data-run="{run_id}"]').get_by_role(
        "button", name=re.compile("^Delete")
    ).click()
    expect(page.locator(f'li[data-run="{run_id}"]')).to_have_count(0)


def test_narrow_window(browser, server):
    context = browser.new_context(viewport={"width": 400, "height": 860})
    page = context.new_page()
    page.goto(server.url + "/")
    page.wait_for_selector("body[data-ready=true]")
    thesis_example(page)
    overflow = page.evaluate("document.documentElement.scrollWidth - window.innerWidth")
    assert overflow <= 1, f"the page scrolls sideways by {overflow} px"
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(ARTIFACTS / "app-narrow.png"), full_page=True)
    context.close()


def test_progress_and_cancel_a_long_run(page: Page):
    """A run of a few seconds (rk4, small step, long arc): the bar moves, Cancel stops it."""
    page.get_by_text("Advanced").click()
    page.get_by_label("Duration (s)", exact=True).fill("10000")
    page.get_by_label("Output step (s)").fill("10")
    page.get_by_label("Integrator").select_option("rk4")
    page.get_by_label("Step (s)", exact=True).fill("0.0005")
    page.get_by_role("button", name="Simulate", exact=True).click()
    bar = page.get_by_role("progressbar", name="Simulation progress")
    page.wait_for_function(
        "() => { const v = +document.querySelector('#progress').getAttribute('aria-valuenow'); return v > 0 && v < 100; }"
    )
    cancel = page.get_by_role("button", name="Cancel", exact=True)
    expect(cancel).to_be_enabled()
    cancel.click()
    expect(page.locator("#status")).to_have_text("Cancelled")
    assert int(bar.get_attribute("aria-valuenow")) < 100
    expect(page.get_by_role("button", name="Simulate", exact=True)).to_be_enabled()
    page.get_by_role("tab", name="History").click()
    row = page.locator(".history-list li").first
    expect(row.locator(".status")).to_have_text("cancelled")
    text = row.inner_text()
    assert text.lower().count("cancelled") == 1, f"the row says cancelled more than once: {text!r}"
