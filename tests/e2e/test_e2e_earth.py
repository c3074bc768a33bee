"""The Earth as it is (issue 8, item 17): the orbit view's Earth is NASA's Blue Marble, shipped
with the app (no request leaves the origin), turned by Greenwich sidereal time at the scenario's
epoch, with the initial and final orbits labelled with their heights."""

from __future__ import annotations

import json
import re
import time

import httpx
from e2ekit import doc_screenshot
from playwright.sync_api import expect

# Vallado, Fundamentals of Astrodynamics and Applications, example 3-5: 1992-08-20 12:14 UT1
EPOCH = "1992-08-20T12:14:00Z"
GMST_DEG = 152.578787810
EARTH_DEG_PER_S = 360.98564736629 / 86400  # the sidereal rate, degrees of GMST a second of UT1


def _run_at_epoch(server) -> str:
    scenario = httpx.get(f"{server.url}/api/presets/thesis").json()
    scenario["orbit"]["epoch"] = EPOCH
    run_id = httpx.post(f"{server.url}/api/runs", json=scenario).json()["id"]
    deadline = time.monotonic() + 60
    while httpx.get(f"{server.url}/api/runs/{run_id}").json()["status"] != "done":
        assert time.monotonic() < deadline, "the run did not finish"
        time.sleep(0.1)
    return run_id


def test_textured_earth_turned_by_sidereal_time(browser, server):
    run_id = _run_at_epoch(server)
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    page = context.new_page()
    requests: list[str] = []
    page.on("request", lambda r: requests.append(r.url))
    images = []
    page.on(
        "response",
        lambda r: (
            images.append((r.url, r.status, r.headers.get("content-type")))
            if r.url.endswith(".jpg")
            else None
        ),
    )
    page.goto(f"{server.url}/#/run?run={run_id}")
    page.wait_for_selector(f'body[data-results="{run_id}"]')
    page.get_by_role("tab", name="Orbit").click()
    view = page.locator("#orbit3d")
    expect(view).to_have_attribute("data-earth-texture", "loaded", timeout=15000)
    # the image came from the app itself, and nothing else went elsewhere
    assert [(status, kind) for _, status, kind in images] == [(200, "image/jpeg")], images
    foreign = [
        u for u in requests if not (u.startswith(server.url) or u.startswith(("data:", "blob:")))
    ]
    assert not foreign, foreign
    # the rotation is GMST at the epoch plus the time on show, to 0.1°
    t_s = page.evaluate("window.__impulso.simTime()")
    shown = float(view.get_attribute("data-earth-rotation-deg"))
    expected = (GMST_DEG + EARTH_DEG_PER_S * t_s) % 360
    assert abs(shown - expected) < 0.1, (shown, expected, t_s)
    # moving through the run turns it with the time
    page.get_by_role("slider", name="Simulation time").fill("0")
    expect(view).to_have_attribute("data-earth-rotation-deg", re.compile(r"^152\.5"))
    assert abs(float(view.get_attribute("data-earth-rotation-deg")) - GMST_DEG) < 0.1
    # the two orbits named with their heights
    labels = json.loads(view.get_attribute("data-orbit-labels"))
    assert labels[0] == "initial orbit: perigee 1000.0 km · apogee 1000.0 km", labels
    assert re.fullmatch(r"final orbit: perigee 1000\.0 km · apogee 1000\.\d km", labels[1]), labels
    page.locator("#orbit-exaggeration").select_option("10000")
    page.wait_for_timeout(300)
    doc_screenshot(view, "orbit-earth.png")
    page.get_by_label("Language").select_option(label="Español")
    expect(view).to_have_attribute(
        "data-orbit-labels", re.compile("órbita inicial: perigeo 1000,0 km · apogeo 1000,0 km")
    )
    context.close()
