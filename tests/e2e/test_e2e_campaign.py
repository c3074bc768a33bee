"""The Campaign page (docs/campaigns.md, "From the web app and the API"): a 20-sample campaign of
the thesis preset through the page, its histograms, scatter and sample table, and a sample opened
as a normal run on the Run page; the Run page's scenario carried to the Campaign page; the form's
own errors at their fields."""

from __future__ import annotations

import httpx
import pytest
from playwright.sync_api import Page, expect
from test_e2e_app import thesis_example

pytestmark = pytest.mark.timeout(300)


def open_campaign_page(page: Page, server) -> None:
    page.goto(server.url + "/#/campaign")
    page.wait_for_selector("body[data-ready=true]")
    expect(page.get_by_role("heading", name="Monte Carlo campaign")).to_be_visible()


def test_a_20_sample_campaign_through_the_page(page: Page, server):
    open_campaign_page(page, server)
    page.get_by_label("Base scenario").select_option("thesis")
    page.get_by_label("Samples (per grid value)").fill("20")
    page.get_by_label("Seed").fill("3")
    page.get_by_role("button", name="Start campaign").click()
    expect(page.get_by_role("progressbar", name="Campaign progress")).to_have_attribute(
        "aria-valuenow", "100", timeout=180_000
    )
    page.wait_for_selector("main[data-results=shown]", timeout=60_000)
    expect(page.locator("#campaign-status")).to_contain_text("Done: 20 ok, 0 invalid, 0 failed")
    expect(page.locator("#campaign-progress")).to_contain_text("20 of 20 samples")

    # the histograms: one per figure that varies, each of bars holding the 20 samples
    page.wait_for_function("window.__impulso.histograms() > 0")
    first = page.locator("#campaign-hist-0")
    expect(first.locator(".bars path").first).to_be_attached()
    counts = page.evaluate("document.getElementById('campaign-hist-0').data[0].y")
    assert sum(counts) == 20
    figures = page.evaluate(
        "[...document.querySelectorAll('.campaign-histogram')].map(e => e.dataset.figure)"
    )
    assert "attitude_error_deg" in figures
    # no network buttons in Plotly's toolbar (the Run page's config)
    assert (
        page.locator(
            "#campaign-hist-0 .modebar-btn[data-title*='Chart Studio'], #campaign-hist-0 .modebar-btn--logo"
        ).count()
        == 0
    )

    # the scatter: a figure against a varied value, one point per sample
    expect(page.locator("#campaign-scatter .scatterlayer .point").first).to_be_attached()
    assert page.evaluate("document.getElementById('campaign-scatter').data[0].x.length") == 20
    page.get_by_role("combobox", name="Varied value").select_option("thrusters.thrust_N[1]")
    page.wait_for_function(
        "document.getElementById('campaign-scatter').layout.xaxis.title.text === 'Thrust of Th1 (N)'"
    )

    # in Spanish, the plots and the page are redrawn in its words, keeping the scatter's choice
    page.get_by_label("Language").select_option(label="Español")
    page.wait_for_function(
        "document.getElementById('campaign-hist-0').layout.yaxis.title.text === 'Muestras'"
    )
    expect(page.get_by_role("button", name="Iniciar campaña")).to_be_visible()
    expect(page.get_by_role("combobox", name="Valor variado")).to_have_value(
        "thrusters.thrust_N[1]"
    )
    page.get_by_label("Language").select_option(label="English")
    page.wait_for_function(
        "document.getElementById('campaign-hist-0').layout.yaxis.title.text === 'Samples'"
    )

    # the sample table, worst first; a sample opens on the Run page as a run not yet run
    rows = page.locator("#campaign-table tbody tr")
    expect(rows).to_have_count(20)
    k = int(rows.first.get_attribute("data-sample"))
    cid = page.evaluate("window.__impulso.campaign().id")
    want = httpx.get(f"{server.url}/api/campaigns/{cid}/samples/{k}/scenario").json()
    page.get_by_role("button", name=f"Open sample {k} as a run").click()
    page.wait_for_url("**/#/run?s=*")
    page.wait_for_selector("body[data-ready=true]")
    expect(page.get_by_label("Start time Th1 (s)")).not_to_have_value("5")
    got = page.evaluate("window.__impulso.scenario()")
    assert got["firings"][0]["start_s"] == pytest.approx(want["firings"][0]["start_s"], abs=1e-12)
    assert got["attitude"]["rate_rad_s"] == pytest.approx(want["attitude"]["rate_rad_s"], abs=1e-15)
    assert got["thrusters"]["errors"] == want["thrusters"]["errors"]


def test_the_campaign_link_carries_the_run_pages_scenario(page: Page, server):
    thesis_example(page)
    page.get_by_label("Mass (kg)", exact=True).fill("4.5")
    page.get_by_role("link", name="Campaign").click()
    page.wait_for_url("**/#/campaign?s=*")
    page.wait_for_selector("body[data-ready=true]")
    expect(page.get_by_label("Base scenario")).to_have_value("@run")
    expect(page.get_by_role("link", name="Campaign")).to_have_attribute("aria-current", "page")


def test_the_forms_errors_are_at_their_fields_before_any_request(page: Page, server):
    open_campaign_page(page, server)
    before = httpx.get(f"{server.url}/api/campaigns").json()
    page.get_by_label("Samples (per grid value)").fill("0")
    page.get_by_label("Thrust magnitude σ (% of each thruster's)").fill("-2")
    page.get_by_role("button", name="Start campaign").click()
    expect(page.locator("#campaign-samples-error")).to_have_text(
        "must be a whole number from 1 to 20000"
    )
    expect(page.locator("#campaign-thrustPct-error")).to_have_text(
        "must be a positive number, or empty"
    )
    expect(page.get_by_label("Samples (per grid value)")).to_have_attribute("aria-invalid", "true")
    assert httpx.get(f"{server.url}/api/campaigns").json() == before
    # the server's own rules come back at the field too: a grid path the scenario does not have
    page.get_by_label("Samples (per grid value)").fill("2")
    page.get_by_label("Thrust magnitude σ (% of each thruster's)").fill("5")
    page.get_by_label("Field path").fill("spacecraft.mas_kg")
    page.get_by_label("Values").fill("4 5")
    page.get_by_role("button", name="Start campaign").click()
    expect(page.locator("#campaign-issues")).to_contain_text("Field path «spacecraft.mas_kg»")
    expect(page.locator("#campaign-gridPath-error")).to_contain_text("mas_kg")


def test_cancel_then_resume_through_the_page(page: Page, server):
    open_campaign_page(page, server)
    page.get_by_label("Base scenario").select_option("thesis")
    page.get_by_label("Samples (per grid value)").fill("2000")
    page.get_by_role("button", name="Start campaign").click()
    page.wait_for_function("(window.__impulso.campaign()?.done ?? 0) > 0", timeout=120_000)
    page.get_by_role("button", name="Cancel campaign").click()
    expect(page.locator("#campaign-status")).to_contain_text("Cancelled:", timeout=60_000)
    done = page.evaluate("window.__impulso.campaign().done")
    assert 0 < done < 2000
    expect(page.get_by_role("button", name="Start campaign")).to_be_enabled()
    page.get_by_role("button", name="Resume campaign").click()
    expect(page.locator("#campaign-status")).to_contain_text("Done: 2,000 ok", timeout=180_000)
    expect(page.get_by_role("button", name="Resume campaign")).to_be_hidden()
    page.wait_for_function("window.__impulso.histograms() > 0")
