"""The Advanced panel's TLE orbit: a corrupted line is named on its own input, a good pair runs
from the TLE's epoch (docs/web.md, docs/scenario.md)."""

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
    expect(page.get_by_role("progressbar", name="Simulation progress")).to_have_attribute("aria-valuenow", "100")
    page.wait_for_selector("body[data-results]")
    assert abs(number(page, "i") - 51.7) < 0.1  # the ISS's plane (osculating, GCRF)
    assert 400 < number(page, "perigee") < 430
