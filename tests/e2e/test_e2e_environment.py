"""The real environment in the page (docs/web.md, "The real environment"): the Advanced part's
environment fields build the scenario the server validates, its messages go under those fields,
presets come back unchanged; the time plots shade the Earth's shadow and show the environment's
columns; the ground track is drawn beside the 3D orbit and follows the time on show.

The core's environment forces land separately: until they do a run does not return the new
columns, so the eclipse bands and the environment's plots are tested on a real run's time
series with those columns added in the browser (a routed response), and the ground track on a
run without the environment (its latitude and longitude are there already)."""

from __future__ import annotations

import math
import os
import time

import httpx
import pytest
from e2ekit import ROOT, fill_and_leave
from playwright.sync_api import Page, expect
from test_e2e_app import thesis_example


def advanced(page: Page) -> None:
    page.locator("details.advanced > summary").click()
    expect(page.get_by_label("Atmospheric drag", exact=True)).to_be_visible()


def scenario(page: Page) -> dict:
    return page.evaluate("window.__impulso.scenario()")


def validated_after(page: Page, edit) -> None:
    """Make an edit and wait until the page shows the server's answer about the form after it."""
    before = int(page.locator(".params").get_attribute("data-form-rev") or 0)
    edit()
    page.wait_for_function(
        f"() => {{ const d = document.querySelector('.params').dataset;"
        f" return +d.formRev > {before} && d.validated === d.formRev; }}"
    )


def validate(server, body: dict) -> dict:
    return httpx.post(f"{server.url}/api/scenarios/validate?report=1", json=body).json()


def test_environment_fields_build_a_scenario_the_server_accepts(page: Page, server):
    advanced(page)
    page.get_by_label("Gravity model", exact=True).select_option(
        label="EGM2008 field (Earth-fixed)"
    )
    fill_and_leave(page, "Field degree", "12")
    fill_and_leave(page, "Field order", "8")
    page.get_by_label("Sun (third body)", exact=True).check()
    page.get_by_label("Moon (third body)", exact=True).check()
    page.get_by_label("Atmospheric drag", exact=True).select_option(label="NRLMSISE-00")
    fill_and_leave(page, "F10.7 solar flux (sfu)", "180")
    fill_and_leave(page, "Ap geomagnetic index", "7")
    page.get_by_label("Drag acts on", exact=True).select_option(label="A sphere (cannonball)")
    fill_and_leave(page, "Drag area (m²)", "0.03")
    fill_and_leave(page, "Drag coefficient Cd", "2.4")
    page.get_by_label("Solar radiation pressure", exact=True).select_option(
        label="The box's faces and the panels"
    )
    page.get_by_label("Earth's shadow", exact=True).select_option(label="Cylindrical (umbra only)")
    page.get_by_label("Magnetic field", exact=True).select_option(label="IGRF-14")
    fill_and_leave(page, "Residual dipole z (A·m²)", "0.01")
    fill_and_leave(page, "Faces' specular fraction", "0.3")
    page.get_by_role("button", name="Add panel", exact=True).click()
    fill_and_leave(page, "Panel 1 area (m²)", "0.06")
    fill_and_leave(page, "Panel 1 centre y (m)", "0.2")
    page.get_by_role("button", name="Add panel", exact=True).click()
    page.get_by_role("button", name="Remove panel 2", exact=True).click()
    fill_and_leave(page, "Fields updated every (s; blank: automatic)", "0.5")
    validated_after(
        page,
        lambda: page.get_by_label(
            "One acceleration column per force in the output", exact=True
        ).check(),
    )

    s = scenario(page)
    env = s["environment"]
    assert env["gravity"] == {"field": "egm2008", "degree": 12, "order": 8}
    assert env["third_bodies"] == ["sun", "moon"]
    assert env["drag"]["atmosphere"] == "nrlmsise00"
    assert env["drag"]["space_weather"] == {"f107": 180, "f107a": 150, "ap": 7}
    assert env["drag"]["shape"] == {"cannonball": {"area_m2": 0.03, "cd": 2.4}}
    assert env["srp"] == {"shape": "facets", "shadow": "cylindrical"}
    assert env["magnetic"] == {"model": "igrf", "residual_dipole_A_m2": [0, 0, 0.01]}
    assert env["update_s"] == 0.5
    assert s["spacecraft"]["surface"] == {"cd": 2.2, "specular": 0.3, "diffuse": 0.2}
    assert s["spacecraft"]["facets"] == [
        {
            "area_m2": 0.06,
            "normal_b": [0, 1, 0],
            "centre_m": [0, 0.2, 0],
            "cd": 2.2,
            "specular": 0.1,
            "diffuse": 0.2,
        }
    ]
    assert s["output"] == {"forces": True}
    answer = validate(server, s)
    assert answer["ok"] is True, answer
    # the page's own validation agrees: no message under any field
    expect(page.locator(".params .error:not(:empty)")).to_have_count(0)

    # the orbit alone: the facets' SRP needs the attitude, a cannonball does not
    page.get_by_label("Attitude model", exact=True).select_option(
        label="None: the orbit alone (3 DOF)"
    )
    page.get_by_label("Solar radiation pressure", exact=True).select_option(
        label="A sphere (cannonball)"
    )
    fill_and_leave(page, "SRP area (m²)", "0.02")
    s = scenario(page)
    assert s["model"]["attitude"] == "none"
    assert s["environment"]["srp"] == {
        "shape": {"cannonball": {"area_m2": 0.02, "cr": 1.5}},
        "shadow": "cylindrical",
    }
    assert validate(server, s)["ok"] is True


def test_environment_messages_go_under_their_fields(page: Page):
    advanced(page)
    page.get_by_label("Atmospheric drag", exact=True).select_option(label="NRLMSISE-00")
    fill_and_leave(page, "F10.7 solar flux (sfu)", "20")
    expect(page.locator("#env-f107-err")).to_have_text("must be at least 50")
    expect(page.get_by_label("F10.7 solar flux (sfu)", exact=True)).to_have_attribute(
        "aria-invalid", "true"
    )
    # a choice between shapes: the message of the branch sent, not "must be one of 'facets'"
    page.get_by_label("Solar radiation pressure", exact=True).select_option(
        label="A sphere (cannonball)"
    )
    fill_and_leave(page, "Radiation coefficient Cr", "3")
    expect(page.locator("#env-srp-cr-err")).to_have_text("must be at most 2")
    expect(page.locator("#env-srp-err")).to_have_text("")
    page.get_by_label("Language").select_option(label="Español")
    expect(page.locator("#env-f107-err")).to_have_text("debe ser al menos 50")
    expect(page.get_by_label("Flujo solar F10.7 (sfu)", exact=True)).to_be_visible()
    page.get_by_label("Language").select_option(label="English")
    fill_and_leave(page, "F10.7 solar flux (sfu)", "150")
    expect(page.locator("#env-f107-err")).to_have_text("")
    # the order of a field beyond its degree, under the gravity model's order
    page.get_by_label("Gravity model", exact=True).select_option(
        label="EGM2008 field (Earth-fixed)"
    )
    fill_and_leave(page, "Field degree", "4")
    fill_and_leave(page, "Field order", "6")
    expect(page.locator("#f-gravityOrder-err")).to_have_text("must be at most the degree (4)")


@pytest.mark.parametrize("preset", ["thesis", "cubesat-3u-control"])
def test_presets_come_back_unchanged(page: Page, server, preset):
    page.get_by_label("Preset").select_option(preset)
    expect(page.get_by_label("Run name", exact=True)).to_have_value(preset)
    given = httpx.get(f"{server.url}/api/presets/{preset}").json()
    sent = scenario(page)
    for key in ["environment", "spacecraft", "output", "model"]:
        assert sent[key] == given[key], key


def _run(server, body: dict) -> str:
    run_id = httpx.post(f"{server.url}/api/runs", json=body).json()["id"]
    deadline = time.monotonic() + 120
    while (status := httpx.get(f"{server.url}/api/runs/{run_id}").json()["status"]) != "done":
        assert status in ("queued", "running"), status
        assert time.monotonic() < deadline, "the run did not finish"
        time.sleep(0.2)
    return run_id


def _two_orbits(server) -> str:
    """Two revolutions of an ISS-like orbit, two thrusters firing together for a minute: a track that crosses
    the antimeridian."""
    body = httpx.get(f"{server.url}/api/presets/thesis").json()
    body["name"] = "ground track"
    body["duration_s"] = 12000.0
    body["output_step_s"] = 20.0
    body["orbit"]["circular"].update(altitude_km=420.0, inclination_deg=51.6, raan_deg=30.0)
    # two collinear thrusters: a push without a spin
    body["firings"] = [{"thruster": k, "start_s": 3000.0, "end_s": 3060.0} for k in (1, 2)]
    body["integrator"]["rtol"] = 1e-9
    return _run(server, body)


def _doc_picture(locator, name: str) -> None:
    """e2ekit.doc_screenshot's rule (taken when missing or IMPULSO_UPDATE_SCREENSHOT is set) at
    CSS pixels: this page is at device scale 2, and the docs need no 1 MB picture."""
    path = ROOT / "docs" / "img" / name
    if not path.exists() or os.environ.get("IMPULSO_UPDATE_SCREENSHOT"):
        locator.screenshot(path=str(path), scale="css")


def _canvas_pixel(page: Page, lat: float, lon: float) -> list[int]:
    return page.evaluate(
        """([lat, lon]) => { const c = document.querySelector('#ground-track canvas');
        const x = Math.round((lon + 180) / 360 * c.width), y = Math.round((90 - lat) / 180 * c.height);
        return [...c.getContext('2d').getImageData(x, y, 1, 1).data]; }""",
        [lat, lon],
    )


@pytest.fixture(scope="module")
def two_orbits(server) -> str:
    return _two_orbits(server)


@pytest.mark.parametrize("width,height,scale", [(1280, 900, 2), (390, 844, 3)])
def test_ground_track_draws_and_follows_the_time(browser, server, two_orbits, width, height, scale):
    run_id = two_orbits
    context = browser.new_context(
        viewport={"width": width, "height": height}, device_scale_factor=scale
    )
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server.url}/#/run?run={run_id}")
    page.wait_for_selector(f'body[data-results="{run_id}"]')
    page.get_by_role("tab", name="Orbit").click()
    track = page.locator("#ground-track")
    expect(track).to_have_attribute("data-map", "loaded", timeout=15000)
    page.wait_for_function("+document.querySelector('#ground-track').dataset.trackPoints > 500")
    # two revolutions cross the antimeridian: the track is in pieces, none drawn across the map
    assert int(track.get_attribute("data-track-pieces")) >= 2
    assert int(track.get_attribute("data-firing-pieces")) >= 1
    # sized by its column, drawn at the screen's resolution
    page.wait_for_function(
        "() => { const c = document.querySelector('#ground-track canvas');"
        " return c.width >= Math.round(c.parentElement.clientWidth * Math.min(3, devicePixelRatio)) - 2; }"
    )
    box, frame = page.locator("#ground-track canvas").bounding_box(), track.bounding_box()
    assert box["width"] <= frame["width"] + 1 and abs(box["height"] - frame["width"] / 2) <= 2
    assert page.evaluate("document.documentElement.scrollWidth - window.innerWidth") <= 1
    # the start is marked green where the run began
    lat0, lon0 = (float(x) for x in track.get_attribute("data-start").split(","))
    series = httpx.get(
        f"{server.url}/api/runs/{run_id}/timeseries?format=json&columns=lat_deg,lon_deg"
    ).json()["data"]
    assert (
        abs(lat0 - series["lat_deg"][0]) < 1e-3
        and abs(math.remainder(lon0 - series["lon_deg"][0], 360)) < 1e-3
    )
    page.wait_for_function("+document.querySelector('#ground-track').dataset.draws > 0")
    r, g, b, a = _canvas_pixel(page, lat0, lon0)
    assert g > 120 and g > r + 40 and g > b + 20, (r, g, b, a)  # the start's green (#30a46c)
    # the ring follows the replay's time
    slider = page.get_by_role("slider", name="Simulation time")
    slider.fill("0")
    expect(track).to_have_attribute("data-current", track.get_attribute("data-start"))
    slider.fill("6000")
    page.wait_for_function(
        f"document.querySelector('#ground-track').dataset.current !== '{lat0:.4f},{lon0:.4f}'"
    )
    lat, lon = (float(x) for x in track.get_attribute("data-current").split(","))
    k = round(6000 / 20)
    assert (
        abs(lat - series["lat_deg"][k]) < 0.05
        and abs(math.remainder(lon - series["lon_deg"][k], 360)) < 0.05
    )
    if width >= 1000:
        _doc_picture(page.locator(".orbit-views"), "ground-track.png")
    context.close()
    assert not errors, errors


def _with_environment_columns(route):
    """A real run's time series with the environment's columns added: in the shadow (umbra)
    from 2 to 4 s and in the penumbra from 4 to 5 s; a density, a field, two forces (the page
    reads the Arrow IPC stream: the columns are added to it)."""
    import pyarrow as pa

    response = route.fetch()
    table = pa.ipc.open_stream(response.body()).read_all()
    t = table.column("t_s").to_pylist()
    cols = {
        "eclipse": [1.0 if 2 <= x < 4 else 0.5 if 4 <= x < 5 else 0.0 for x in t],
        "density_kg_m3": [3e-15 * (1 + 0.01 * x) for x in t],
        "b_x_T": [2e-5] * len(t),
        "b_y_T": [0.0] * len(t),
        "b_z_T": [-1.5e-5] * len(t),
        "acc_drag_x_m_s2": [-1e-9] * len(t),
        "acc_drag_y_m_s2": [0.0] * len(t),
        "acc_drag_z_m_s2": [0.0] * len(t),
        "acc_srp_x_m_s2": [1e-8] * len(t),
        "acc_srp_y_m_s2": [1e-8] * len(t),
        "acc_srp_z_m_s2": [0.0] * len(t),
    }
    for name, values in cols.items():
        table = table.append_column(pa.field(name, pa.float64()), pa.array(values, pa.float64()))
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, table.schema) as writer:
        writer.write_table(table)
    route.fulfill(response=response, body=sink.getvalue().to_pybytes())


def test_eclipse_bands_and_environment_plots(page: Page):
    page.route("**/api/runs/*/timeseries?format=arrow*", _with_environment_columns)
    thesis_example(page)
    page.wait_for_function(
        "document.querySelector('#plot-speed')._fullLayout?.shapes?.length === 2"
    )
    for plot in [
        "plot-speed",
        "plot-radius",
        "plot-angles",
        "plot-rates",
        "plot-thrusters",
        "plot-density",
        "plot-field",
        "plot-forces",
    ]:
        page.wait_for_function(
            f"document.querySelector('#{plot}')._fullLayout?.shapes?.length === 2"
        )
        shapes = page.evaluate(
            f"document.querySelector('#{plot}').layout.shapes.map(s => [s.name, s.x0, s.x1, s.fillcolor])"
        )
        (umbra, x0, x1, dark), (penumbra, p0, p1, light) = shapes
        assert (umbra, penumbra) == ("umbra", "penumbra"), shapes
        assert (
            x0 == pytest.approx(1.995)
            and x1 == pytest.approx(3.995)
            and (p0, p1) == (x1, pytest.approx(4.995))
        ), shapes
        assert dark != light
    expect(page.locator("#eclipse-caption")).to_be_visible()
    expect(page.locator("#plot-density")).to_be_visible()
    expect(page.locator("#plot-field .gtitle")).to_have_text("Magnetic field strength |B|")
    # |B| in nT: 25 000 nT
    assert page.evaluate("document.querySelector('#plot-field').data[0].y[0]") == pytest.approx(
        25000
    )
    names = page.evaluate("document.querySelector('#plot-forces').data.map(d => d.name)")
    assert names == ["drag", "srp"]
    page.get_by_role("button", name="Reset", exact=True).click()
    expect(page.locator("#eclipse-caption")).to_be_hidden()
    expect(page.locator("#plot-density")).to_be_hidden()
