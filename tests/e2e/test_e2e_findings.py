"""Issue 17, section 6: the web app's findings in Chromium, one test each (each failed on the app
before its fix)."""

from __future__ import annotations

import base64
import itertools
import json
import re
import zlib

import httpx
import pytest
from e2ekit import fill_and_leave
from playwright.sync_api import Page, expect
from test_e2e_app import thesis_example

pytestmark = pytest.mark.timeout(300)
R_EARTH = 6378137.0


def long_run(page: Page) -> None:
    """A run of a few seconds whose progress streams many events (rk4, a small step, 20000 s)."""
    page.locator("details.advanced > summary").click()
    page.get_by_label("Duration (s)", exact=True).fill("20000")
    page.get_by_label("Output step (s)").fill("10")
    page.get_by_label("Integrator").select_option("rk4")
    page.get_by_label("Step (s)", exact=True).fill("0.002")


# 1 ----------------------------------------------------------------------------------------------


def test_a_refused_simulate_says_why(page: Page, server):
    before = len(httpx.get(f"{server.url}/api/runs").json())
    page.get_by_label("Preset", exact=True).select_option("thesis")
    expect(page.get_by_label("End time Th1 (s)")).to_have_value("5.05")
    page.get_by_label("Thruster force (N)", exact=True).fill("1000")
    page.get_by_role("button", name="Simulate", exact=True).click()
    # the rule is about the whole schedule (`firings`): it is listed under Simulate, named
    item = page.locator("#status ~ .issues li.issue")
    expect(item).to_contain_text("Firings: ")
    expect(item).to_contain_text("at most 100 m/s²")
    expect(page.locator("#status")).to_have_text("Not run: see the message below")
    assert (
        item.is_visible() and page.get_by_role("button", name="Simulate", exact=True).is_visible()
    )
    assert len(httpx.get(f"{server.url}/api/runs").json()) == before  # nothing was queued


# 3 ----------------------------------------------------------------------------------------------


def test_spanish_decimal_comma_is_a_number(page: Page):
    page.get_by_label("Language").select_option(label="Español")
    fill_and_leave(page, "Longitud Eje X (m)", "0,2")
    page.wait_for_function("document.querySelector('.params').dataset.validated !== undefined")
    expect(page.locator("#f-lx-err")).to_have_text("")
    assert page.evaluate("window.__impulso.scenario().spacecraft.size_m[0]") == 0.2
    page.get_by_role("switch", name="Propulsor 1").click()
    page.get_by_label("Tiempo Inicial Th1 (s)", exact=True).fill("5")
    page.get_by_label("Tiempo Final Th1 (s)", exact=True).fill("5,05")
    page.get_by_role("button", name="Simular", exact=True).click()
    page.wait_for_selector("body[data-results]")
    assert page.evaluate("window.__impulso.scenario().firings[0].end_s") == 5.05
    page.get_by_label("Language").select_option(label="English")


# 7 ----------------------------------------------------------------------------------------------


def test_results_are_marked_out_of_date_when_the_form_changes(page: Page):
    thesis_example(page)
    note = page.locator("#results-stale")
    expect(note).to_be_hidden()
    fill_and_leave(page, "Mass (kg)", "6")
    expect(note).to_be_visible()
    expect(note).to_contain_text("Out of date")
    expect(page.locator("section.results")).to_have_attribute("data-stale", "true")
    fill_and_leave(page, "Mass (kg)", "5")  # back to the run's scenario
    expect(note).to_be_hidden()
    fill_and_leave(page, "Mass (kg)", "6")
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function("window.__impulso.timings().length === 2")
    expect(note).to_be_hidden()


# 13 ---------------------------------------------------------------------------------------------


def test_keyboard_simulate_keeps_the_focus_and_the_slider_speaks(page: Page):
    page.get_by_role("switch", name="Thruster 1").click()
    page.get_by_label("Start time Th1 (s)").fill("5")
    page.get_by_label("End time Th1 (s)").fill("5.05")
    simulate = page.get_by_role("button", name="Simulate", exact=True)
    simulate.focus()
    page.keyboard.press("Enter")
    page.wait_for_selector("body[data-results]")
    expect(simulate).to_be_focused()
    slider = page.get_by_role("slider", name="Simulation time")
    expect(slider).to_have_attribute("aria-valuetext", "10.00 s of 10.00 s")
    slider.fill("5")
    expect(slider).to_have_attribute("aria-valuetext", "5.00 s of 10.00 s")
    page.locator("details.advanced > summary").click()
    levels = page.evaluate(
        "[...document.querySelectorAll('h1,h2,h3,h4,h5,h6')].map(e => +e.tagName[1])"
    )
    skips = [(a, b) for a, b in itertools.pairwise(levels) if b > a + 1]
    assert not skips, f"headings skip a level: {skips} in {levels}"


# 15 ---------------------------------------------------------------------------------------------


def test_the_orbits_satellite_follows_the_slider(page: Page):
    thesis_example(page)
    page.get_by_role("tab", name="Orbit").click()
    host = page.locator("#orbit3d")
    page.wait_for_function("document.getElementById('orbit3d').dataset.satellite !== undefined")
    raw_end = host.get_attribute("data-satellite")
    end = json.loads(raw_end)
    page.get_by_role("slider", name="Simulation time").fill("0")
    page.wait_for_function(
        f"document.getElementById('orbit3d').dataset.satellite !== {json.dumps(raw_end)}"
    )
    start = json.loads(host.get_attribute("data-satellite"))
    # the thesis's orbit starts at 1000 km on ECI x
    assert start == pytest.approx([(R_EARTH + 1e6) / R_EARTH, 0, 0], abs=1e-6)
    assert end[1] > 0.005  # 10 s later it has moved along track (75 km)


# 18 ---------------------------------------------------------------------------------------------


def test_a_session_leaves_a_clean_console(browser, server):
    """A run whose progress streams for seconds, a refused Simulate and a campaign: no console
    error, no request failed or aborted (the /events streams included)."""
    context = browser.new_context(viewport={"width": 1280, "height": 720})
    problems: list[str] = []

    def watched():
        pg = context.new_page()
        pg.on(
            "console",
            lambda m: problems.append(f"{m.type}: {m.text}") if m.type == "error" else None,
        )
        pg.on("requestfailed", lambda r: problems.append(f"failed: {r.url} {r.failure}"))
        pg.on("pageerror", lambda e: problems.append(f"page error: {e}"))
        return pg

    page = watched()
    page.goto(server.url + "/")
    page.wait_for_selector("body[data-ready=true]")
    long_run(page)
    simulate = page.get_by_role("button", name="Simulate", exact=True)
    simulate.click()
    page.wait_for_function("window.__impulso.timings().length === 1", timeout=120_000)
    page.get_by_label("Thruster force (N)", exact=True).fill("1000")
    page.get_by_role("switch", name="Thruster 1").click()
    page.get_by_label("Start time Th1 (s)").fill("5")
    page.get_by_label("End time Th1 (s)").fill("5.05")
    simulate.click()
    page.wait_for_function(
        "['statusRefused', 'statusInvalid'].includes(document.getElementById('status').dataset.state)"
    )
    page.close()
    page = watched()
    page.goto(server.url + "/#/campaign")
    page.wait_for_selector("body[data-ready=true]")
    page.get_by_label("Base scenario").select_option("thesis")
    page.get_by_label("Samples (per grid value)").fill("20")
    page.get_by_role("button", name="Start campaign").click()
    page.wait_for_selector("main[data-results=shown]", timeout=180_000)
    page.wait_for_timeout(500)
    context.close()
    assert not problems, problems


# 5 ----------------------------------------------------------------------------------------------


def test_plot_files_are_dark_on_white_and_named_by_run_and_plot(page: Page, tmp_path):
    from PIL import Image

    thesis_example(page)
    run_name = page.evaluate("document.getElementById('main').dataset.exportName")
    assert run_name.startswith("thesis")
    stem = "impulso-" + re.sub(r"[^\w.-]+", "-", run_name).strip("-")

    def download(plot: str, title: str, fmt: str):
        tools = page.get_by_role("button", name=f"Plot tools: {title}")
        tools.click()
        with page.expect_download() as d:
            page.locator(f"#plot-{plot}-menu").get_by_role(
                "button", name=f"Download plot as {fmt.upper()}"
            ).click()
        path = tmp_path / d.value.suggested_filename
        d.value.save_as(path)
        return d.value.suggested_filename, path

    name, png = download("speed", "Orbital speed", "png")
    assert name == f"{stem}-speed.png"
    img = Image.open(png).convert("RGB")
    w, h = img.size
    assert img.getpixel((2, 2)) == (255, 255, 255) and img.getpixel((w - 3, h - 3)) == (
        255,
        255,
        255,
    )
    dark = sum(1 for px in img.getdata() if sum(px) < 200)
    assert dark > 200, "no dark text on the white"
    name, svg = download("angles", "Roll, pitch, yaw relative to LVLH", "svg")
    assert name == f"{stem}-angles.svg"
    text = svg.read_text()
    assert "rgb(27, 31, 41)" in text  # the text is dark
    assert "rgb(216, 221, 232)" not in text  # not the page's light grey


# 6 ----------------------------------------------------------------------------------------------


def test_a_phone_has_simulate_at_hand_and_plot_titles_clear(browser, server):
    context = browser.new_context(viewport={"width": 390, "height": 844}, device_scale_factor=3)
    page = context.new_page()
    page.goto(server.url + "/")
    page.wait_for_selector("body[data-ready=true]")
    box = page.get_by_role("button", name="Simulate", exact=True).bounding_box()
    assert box["y"] >= 0 and box["y"] + box["height"] <= 844, f"Simulate is at {box['y']:.0f} px"
    thesis_example(page)
    page.locator("#plot-speed").scroll_into_view_if_needed()
    page.locator("#plot-speed").hover()
    title = page.locator("#plot-speed .gtitle").bounding_box()
    for bar in page.locator("#plot-speed .modebar").all():
        b = bar.bounding_box()
        if b and b["width"] > 0:
            assert (
                b["x"] >= title["x"] + title["width"] or b["y"] >= title["y"] + title["height"]
            ), "the toolbar covers the title"
    tools = page.get_by_role("button", name="Plot tools: Orbital speed").bounding_box()
    assert (
        tools["y"] >= title["y"] + title["height"] - 1 or tools["x"] >= title["x"] + title["width"]
    )
    overflow = page.evaluate("document.documentElement.scrollWidth - window.innerWidth")
    context.close()
    assert overflow <= 1


# 9, 10 ------------------------------------------------------------------------------------------


def fits(page: Page, selector: str) -> list[str]:
    """The controls under `selector` whose text is cut: a select's chosen option or an input's value."""
    return page.evaluate(
        """(sel) => { const c = document.createElement('canvas').getContext('2d'); const out = [];
        for (const e of document.querySelectorAll(sel)) {
          if (!e.getClientRects().length) continue;
          const cs = getComputedStyle(e); c.font = cs.font;
          const text = e.tagName === 'SELECT' ? e.options[e.selectedIndex]?.text ?? '' : e.value;
          const room = e.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) - (e.tagName === 'SELECT' ? 20 : 0);
          if (c.measureText(text).width > room + 0.5) out.push(`${e.id}: ${text}`);
        } return out; }""",
        selector,
    )


@pytest.mark.parametrize("lang", ["English", "Español"])
def test_the_advanced_part_shows_choices_and_numbers_whole(page: Page, lang):
    page.get_by_label("Language").select_option(label=lang)
    page.locator("details.advanced > summary").click()
    page.locator("#f-rateX").fill("-0.0011067353259375954")
    cut = []
    for select in page.locator(".params select").all():
        if not select.is_visible():
            continue
        for value in select.evaluate("s => [...s.options].map(o => o.value)"):
            select.select_option(value)
            cut += fits(page, f"#{select.get_attribute('id')}")
        select.select_option(index=0)
    cut += fits(page, ".params input.num")
    assert not cut, cut


def test_a_campaign_sample_shows_its_thruster_errors_and_whole_times(page: Page, server):
    sc = httpx.get(f"{server.url}/api/presets/thesis").json()
    sc["firings"][0].update(start_s=5.000325622037492, end_s=5.050325622037492)
    sc["thrusters"]["errors"] = [
        {"thruster": 1, "thrust_pct": 13.4, "misalignment_deg": 0.34, "azimuth_deg": 197.0}
    ]
    # as "Open as a run" does: the scenario in the link, deflated, base64url (web/src/model/packed.ts)
    raw = zlib.compressobj(9, zlib.DEFLATED, -15)
    packed = (
        base64.urlsafe_b64encode(raw.compress(json.dumps(sc).encode()) + raw.flush())
        .decode()
        .rstrip("=")
    )
    page.goto(f"{server.url}/#/run?s={packed}")
    page.reload()
    page.wait_for_selector("body[data-ready=true]")
    expect(page.locator("#th1-faults")).to_have_text("thrust +13.4 %, misaligned 0.34° toward 197°")
    expect(page.get_by_label("Start time Th1 (s)")).to_have_value("5.000325622037492")
    assert not fits(page, ".thrusters input.num"), fits(page, ".thrusters input.num")


# 14 ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("width,height", [(1280, 720), (390, 844)])
def test_3d_labels_are_legible_and_the_orbits_named_in_view(browser, server, width, height):
    context = browser.new_context(viewport={"width": width, "height": height})
    page = context.new_page()
    page.goto(server.url + "/")
    page.wait_for_selector("body[data-ready=true]")
    labels = page.evaluate("window.__impulso.sceneLabels()")
    small = [label for label in labels if label["px"] < 12]
    assert labels and not small, small
    thesis_example(page)
    page.get_by_role("tab", name="Orbit").click()
    legend = page.locator("#orbit-legend li")
    expect(legend).to_have_count(2)
    for item in legend.all():
        b = item.bounding_box()
        assert b["x"] >= 0 and b["x"] + b["width"] <= width + 1, (
            f"{item.inner_text()!r} is cut at {b}"
        )
        assert float(item.evaluate("e => getComputedStyle(e).fontSize").rstrip("px")) >= 12
    expect(legend.first).to_contain_text("initial orbit: perigee 1000.0 km")
    context.close()


# 4, 11, 12 --------------------------------------------------------------------------------------


def test_the_campaign_page_in_spanish_says_true_counts_and_times_in_words(page: Page, server):
    import time

    page.goto(server.url + "/#/campaign")
    page.wait_for_selector("body[data-ready=true]")
    page.get_by_label("Language").select_option(label="Español")
    page.get_by_label("Escenario base").select_option("thesis")
    page.get_by_label("Muestras (por valor de la rejilla)").fill("20")
    t0 = time.monotonic()
    page.get_by_role("button", name="Iniciar campaña").click()
    status = page.locator("#campaign-status")
    expect(status).to_contain_text(
        "Terminada: 20 válidas, 0 inválidas, 0 fallidas en ", timeout=180_000
    )
    waited = time.monotonic() - t0  # from the click to the word "done" (the plots draw after)
    page.wait_for_selector("main[data-results=shown]", timeout=60_000)
    m = re.search(r" en (\d+(?:,\d+)?) (s|ms)$", status.inner_text())
    shown = float(m[1].replace(",", ".")) * (1e-3 if m[2] == "ms" else 1)
    # the server counts from the request's arrival to done: the click's preset fetch before it, and
    # the page's poll (300 ms) and fetch of the results after it, are not in it
    assert waited - 1.5 <= shown <= waited + 0.1, f"'{status.inner_text()}' after {waited:.1f} s"
    expect(page.locator("#campaign-progress")).to_contain_text("20 de 20 muestras")
    # the results' heading and the files' label differ
    heading = page.locator("#campaign-results-title").inner_text()
    files = page.locator(".campaign-results .downloads span").first.inner_text()
    assert heading != files, heading
    # the plots, the choices and the table in words, the orbit in km
    page.wait_for_function("window.__impulso.histograms() > 0")
    titles = page.evaluate(
        "[...document.querySelectorAll('.campaign-histogram')].map(e => [e.dataset.figure, e.layout.title.text])"
    )
    named = dict(titles)
    assert named["attitude_error_deg"] == "Error de actitud (grados)", named
    if "a_m" in named:
        assert named["a_m"] == "Semieje mayor (km)"
    raw = [t for _, t in titles if re.search(r"_(deg|m|s|N|kg|rad_s)\b|\[\d\]", t)]
    assert not raw, raw
    options = page.locator("#campaign-scatter-x option").all_inner_texts()
    assert "Empuje del Th1 (N)" in options and not [o for o in options if "thrusters." in o], (
        options
    )
    statuses = set(page.locator("#campaign-table tbody td[data-status]").all_inner_texts())
    assert statuses == {"válida"}, statuses
    # the same page reopened shows the campaign's own sample count, and English words again
    page.reload()
    page.wait_for_selector("main[data-results=shown]", timeout=60_000)
    expect(page.get_by_label("Muestras (por valor de la rejilla)")).to_have_value("20")
    page.get_by_label("Language").select_option(label="English")
    expect(page.locator("#campaign-progress")).to_contain_text("20 of 20 samples")
    expect(status).to_contain_text("Done: 20 ok, 0 invalid, 0 failed in ")
