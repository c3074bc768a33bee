"""The server's messages in the page: one output-row limit in the form's words with the step that
fits as a one-click fix, long times in days, and the common messages in Spanish (issue 8, items
5 and 8). They failed before the messages carried codes."""

from __future__ import annotations

import time

import httpx
from e2ekit import fill_and_leave as _type
from playwright.sync_api import Page, expect

import impulso


def test_output_limit_in_the_users_terms_with_a_one_click_fix(page: Page):
    _type(page, "Duration (s)", "86400")
    err = page.locator("#f-outputStep-err")
    expect(err).to_contain_text(
        "Output step 0.01 s and Duration 1 day give 8,640,001 output rows, "
        "more than the 200,000 allowed: an output step of 0.5 s fits."
    )
    fix = err.get_by_role("button", name="Use 0.5 s")
    fix.click()
    expect(page.get_by_label("Output step (s)", exact=True)).to_have_value("0.5")
    expect(err).to_have_text("")
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.locator("#status")).not_to_have_text("Check the highlighted fields")
    page.get_by_role("button", name="Cancel").click()


def test_long_durations_read_in_days(page: Page):
    page.locator("details.advanced > summary").click()
    _type(page, "Output step (s)", "60")
    _type(page, "Duration (s)", "3000000")
    expect(page.locator("#f-duration-err")).to_have_text("must be at most 30 days")


def test_server_messages_in_spanish(page: Page):
    page.get_by_label("Language").select_option(label="Español")
    _type(page, "Tiempo (s)", "86400")
    err = page.locator("#f-outputStep-err")
    expect(err).to_contain_text(
        "Paso de salida 0,01 s y Tiempo 1 día dan 8.640.001 filas de salida, "
        "más de las 200.000 permitidas: cabe un paso de salida de 0,5 s."
    )
    expect(err.get_by_role("button", name="Usar 0,5 s")).to_be_visible()
    # back to English, the same message is worded again
    page.get_by_label("Language").select_option(label="English")
    expect(err).to_contain_text("Output step 0.01 s and Duration 1 day give")
    page.get_by_label("Language").select_option(label="Español")
    _type(page, "Tiempo (s)", "10")
    _type(page, "Masa del Nanosatélite (Kg)", "0")
    expect(page.locator("#f-mass-err")).to_have_text("debe ser al menos 0,001 kg")
    _type(page, "Masa del Nanosatélite (Kg)", "5")
    _type(page, "Altitud (km)", "50")
    expect(page.locator(".issues li.warning")).to_contain_text(
        "Aviso: Altitud: el perigeo está a 50 km de altura"
    )


def test_the_run_s_own_warning_shows_under_the_results_in_the_page_s_language(page: Page, server):
    """A 3U spun up by a couple under rk4 at 0.1 s: accepted, and warned by the run itself (its step
    turns the body more than a hundredth of a turn), under the results table, in words."""
    d = impulso.presets.get("cubesat-3u").to_dict()
    d.update(
        duration_s=30.0,
        output_step_s=1.0,
        firings=[{"thruster": k, "start_s": 0.0, "end_s": 30.0} for k in (1, 6)],
    )
    d["thrusters"] = {"layout": "cube8", "thrust_N": 0.01}
    d["attitude"]["rate_rad_s"] = [0.0, 0.0, 0.0]
    d["environment"] = {"gravity": {"zonal": 2}, "gravity_gradient": False}
    d["integrator"] = {"method": "rk4", "step_s": 0.1}
    run_id = httpx.post(f"{server.url}/api/runs", json=d).json()["id"]
    deadline = time.monotonic() + 60
    while httpx.get(f"{server.url}/api/runs/{run_id}").json()["status"] != "done":
        assert time.monotonic() < deadline
        time.sleep(0.1)
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server.url}/#/run?run={run_id}")
    page.reload()
    page.wait_for_selector(f'body[data-results="{run_id}"]', state="attached")
    item = page.locator("ul.run-warnings li[data-code=fast_turn]")
    expect(item).to_contain_text("Warning: integrator.step_s: from t = ")
    page.get_by_label("Language").select_option(label="Español")
    expect(item).to_contain_text("el cuerpo gira a")
    page.get_by_label("Language").select_option(label="English")
    assert not errors, errors
