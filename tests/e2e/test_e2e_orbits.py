"""The Advanced panel's TLE and state-vector orbits: a bad value is named on its own input, a
good one runs (docs/web.md, docs/scenario.md)."""

from __future__ import annotations

from playwright.sync_api import Page, expect
from test_e2e_app import number

ISS = [
    "1 25544U 98067A   24153.17509025  .00020162  00000+0  35104-3 0  9990",
    "2 25544  51.6393  34.6631 0005642 260.2910 238.1766 15.50732314456064",
]


def test_a_tle_orbit_from_the_advanced_panel(page: Page):
    page.locator("details.advanced summary").click()
    page.locator("#f-orbitKind").select_option(label="Two-line elements (TLE)")
    expect(page.get_by_label("Inclination (deg)")).to_be_hidden()
    page.get_by_label("TLE line 1").fill(ISS[0])
    page.get_by_label("TLE line 2").fill(ISS[1][:-1] + "5")  # the checksum of line 2 is 4
    page.wait_for_function("window.__impulso.plotlyReady()", timeout=30000)
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.locator("#f-tle2-err")).to_contain_text("checksum")
    expect(page.get_by_label("TLE line 2")).to_have_attribute("aria-invalid", "true")
    page.get_by_label("TLE line 2").fill(ISS[1])
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.get_by_role("progressbar", name="Simulation progress")).to_have_attribute(
        "aria-valuenow", "100"
    )
    page.wait_for_selector("body[data-results]")
    assert abs(number(page, "i") - 51.7) < 0.1  # the ISS's plane (osculating, GCRF)
    assert 400 < number(page, "perigee") < 430


def test_a_state_vector_orbit_from_the_advanced_panel(page: Page):
    page.locator("details.advanced summary").click()
    page.locator("#f-orbitKind").select_option(label="State vector (GCRF)")
    expect(page.get_by_label("Inclination (deg)")).to_be_hidden()
    for label, value in [
        ("Position x (m)", "6000000"),
        ("Position y (m)", "0"),
        ("Position z (m)", "0"),
        ("Velocity x (m/s)", "0"),
        ("Velocity y (m/s)", "0"),
        ("Velocity z (m/s)", "7668.56"),
    ]:
        page.get_by_label(label).fill(value)
    page.wait_for_function("window.__impulso.plotlyReady()", timeout=30000)
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.locator("#f-rx-err")).to_contain_text("below the Earth's surface")
    page.get_by_label("Position x (m)").fill("6778137")
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.get_by_role("progressbar", name="Simulation progress")).to_have_attribute(
        "aria-valuenow", "100"
    )
    page.wait_for_selector("body[data-results]")
    assert abs(number(page, "i") - 90.0) < 1e-6  # a polar orbit: v along z
