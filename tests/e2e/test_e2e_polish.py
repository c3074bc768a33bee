"""Issue 8, the web app's polish: each defect found by trying the app as a new user would, one
test each (they failed on the app before the fix)."""

from __future__ import annotations

import re

import pytest
from e2ekit import ARTIFACTS, fill_and_leave
from playwright.sync_api import Page, expect
from test_e2e_app import number, thesis_example


def yrange(page: Page, plot: str, axis: str = "yaxis") -> list[float]:
    return page.evaluate(f"document.getElementById('{plot}')._fullLayout.{axis}.range.slice()")


def overlap(a: dict, b: dict) -> bool:
    return not (
        a["x"] + a["width"] <= b["x"]
        or b["x"] + b["width"] <= a["x"]
        or a["y"] + a["height"] <= b["y"]
        or b["y"] + b["height"] <= a["y"]
    )


def boxes(page: Page, selector: str) -> list[dict]:
    return page.evaluate(
        "(sel) => [...document.querySelectorAll(sel)].map((e) => { const r = e.getBoundingClientRect(); "
        "return {x: r.x, y: r.y, width: r.width, height: r.height}; })",
        selector,
    )


# 1 ----------------------------------------------------------------------------------------------


def test_language_switch_keeps_the_plots(page: Page):
    thesis_example(page)
    before = {p: (yrange(page, p, "xaxis"), yrange(page, p)) for p in ["plot-speed", "plot-angles"]}
    assert before["plot-speed"][1][0] > 7000  # m/s: the orbital speed, not [-1, 4]
    for label, title in [("Español", "Velocidad orbital"), ("English", "Orbital speed")]:
        page.get_by_label("Language").select_option(label=label)
        expect(page.locator("#plot-speed .gtitle")).to_have_text(title)
        for plot, (x0, y0) in before.items():
            x, y = yrange(page, plot, "xaxis"), yrange(page, plot)
            assert x == pytest.approx(x0) and y == pytest.approx(y0), (
                f"{plot} rescaled after choosing {label}: {x} {y}"
            )


# 2 ----------------------------------------------------------------------------------------------


@pytest.mark.parametrize("width,height,scale", [(1280, 800, 2), (390, 844, 3)])
def test_high_dpi_canvases_fit_their_column(browser, server, width, height, scale):
    context = browser.new_context(
        viewport={"width": width, "height": height}, device_scale_factor=scale
    )
    page = context.new_page()
    page.goto(server.url + "/")
    page.wait_for_selector("body[data-ready=true]")
    # the resize observers have run once the canvases match their hosts
    page.wait_for_function(
        "() => [...document.querySelectorAll('#view3d canvas, .sketch canvas')].every("
        "c => c.width >= Math.round(c.parentElement.clientWidth * Math.min(3, devicePixelRatio)) - 2)"
    )
    overflow = page.evaluate("document.documentElement.scrollWidth - window.innerWidth")
    for host in ["#view3d", ".sketch"]:
        canvas = page.locator(f"{host} canvas").bounding_box()
        frame = page.locator(host).bounding_box()
        assert canvas["width"] <= frame["width"] + 1, (
            f"{host}'s canvas is {canvas['width']} px in a {frame['width']} px host"
        )
        # drawn at the screen's resolution
        assert (
            page.evaluate(f"document.querySelector('{host} canvas').width")
            >= round(frame["width"] * min(scale, 3)) - 2
        )
    right = page.evaluate("document.querySelector('.simtime').getBoundingClientRect().right")
    assert right <= width + 1, f"Sim time ends at {right} px in a {width} px window"
    context.close()
    assert overflow <= 1, f"the page scrolls sideways by {overflow} px at {width} px, scale {scale}"


# 3 ----------------------------------------------------------------------------------------------


def test_reset_hides_the_download_links(page: Page):
    thesis_example(page)
    expect(page.locator(".downloads")).to_be_visible()
    page.get_by_role("button", name="Reset", exact=True).click()
    expect(page.locator(".downloads")).to_be_hidden()
    expect(page.get_by_role("link", name="CSV")).to_have_count(0)


# 4, 18 -----------------------------------------------------------------------------------------


def test_plot_tools_stay_offline_and_cost_one_tab_stop(page: Page):
    thesis_example(page)
    titles = page.eval_on_selector_all(
        "#panel-plots .modebar-btn", "els => els.map(e => e.getAttribute('data-title'))"
    )
    assert not [t for t in titles if re.search("share|cloud|chart studio|edit", t or "", re.I)], (
        titles
    )
    speed = page.eval_on_selector_all(
        "#plot-speed .modebar-btn", "els => els.map(e => e.getAttribute('data-title'))"
    )
    assert len(speed) == 4, speed  # PNG, SVG, zoom, reset axes
    stops = page.evaluate(
        "() => [...document.querySelectorAll('#panel-plots a[href], #panel-plots button, #panel-plots [tabindex]')]"
        ".filter(e => e.tabIndex >= 0 && !e.disabled && e.getClientRects().length).length"
    )
    assert stops == 5, f"{stops} tab stops in the plots (one tools button per plot)"
    # the keyboard reaches the exports through the tools button
    tools = page.get_by_role("button", name="Plot tools: Orbital speed")
    tools.focus()
    page.keyboard.press("Enter")
    expect(tools).to_have_attribute("aria-expanded", "true")
    with page.expect_download() as svg:
        page.keyboard.press("Tab")  # PNG is focused first: move to SVG
        page.keyboard.press("Enter")
    assert svg.value.suggested_filename.endswith(".svg")
    with page.expect_download() as png:
        page.locator("#plot-angles .modebar-btn[data-title='Download plot as PNG']").click(
            force=True
        )
    assert png.value.suggested_filename.endswith(".png")


def test_print_is_one_clean_page(page: Page):
    thesis_example(page)
    page.emulate_media(media="print")
    expect(page.get_by_role("button", name="Simulate", exact=True)).to_be_hidden()
    expect(page.locator(".params")).to_be_hidden()
    expect(page.locator("[data-result=da]")).to_be_visible()
    expect(page.locator("#plot-angles")).to_be_visible()
    # the plots are redrawn for the paper's columns, the 3D view printed as a picture
    for left, right in [("plot-speed", "plot-radius"), ("plot-angles", "plot-rates")]:
        page.wait_for_function(
            f"() => document.querySelector('#{left} .main-svg').getBoundingClientRect().right"
            f" <= document.querySelector('#{right} .main-svg').getBoundingClientRect().left + 1"
            f" && document.querySelector('#{right} .main-svg').getBoundingClientRect().right <= window.innerWidth + 1"
        )
    assert page.evaluate("document.querySelector('#view3d img.print-snapshot').src").startswith(
        "data:image/png"
    )
    pdf = page.pdf(format="A4", print_background=False)
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    (ARTIFACTS / "print.pdf").write_bytes(pdf)
    pages = len(re.findall(rb"/Type\s*/Page(?!s)", pdf))
    assert pages == 1, f"the report prints on {pages} pages"


# 6 ----------------------------------------------------------------------------------------------


def test_3d_labels_are_not_clipped(page: Page):
    labels = page.evaluate("window.__impulso.sceneLabels ? window.__impulso.sceneLabels() : []")
    texts = {label["text"] for label in labels}
    assert {"y pitch", "x LVLH", "z yaw"} <= texts, texts
    assert all(label["fits"] for label in labels), [label for label in labels if not label["fits"]]


# 7 ----------------------------------------------------------------------------------------------


def test_plots_read_clearly(page: Page):
    thesis_example(page)
    # axis titles clear of their ticks
    for plot, title, ticks in [
        ("plot-speed", ".ytitle", ".yaxislayer-above .ytick text"),
        ("plot-radius", ".y2title", ".yaxislayer-above .y2tick text"),
    ]:
        t = boxes(page, f"#{plot} {title}")[0]
        assert not any(overlap(t, b) for b in boxes(page, f"#{plot} {ticks}")), (
            f"{plot}: the axis title overlaps its ticks"
        )
    alt = page.eval_on_selector_all(
        "#plot-radius .y2tick text", "els => els.map(e => e.textContent)"
    )
    assert len(alt) > 1 and len(set(alt)) == len(alt), f"altitude ticks that read alike: {alt}"
    # coincident traces are told apart and said to coincide
    notes = page.eval_on_selector_all(
        "#plot-radius .annotation-text, #plot-rates .annotation-text",
        "els => els.map(e => e.textContent)",
    )
    assert "Δr and altitude coincide" in notes and "ωy and ωz coincide" in notes, notes
    dashes = page.eval_on_selector_all(
        "#plot-rates .scatterlayer .trace path.js-line",
        "els => els.map(e => e.style.strokeDasharray)",
    )
    assert len(set(dashes)) == 3, dashes
    # Compare: round-off is labelled as such, and the right axis title is clear of its ticks
    page.get_by_role("tab", name="Compare models").click()
    page.get_by_role("button", name="Compare models", exact=True).click()
    chip = page.locator('[data-diff="Δr"]')
    expect(chip).to_have_attribute("data-below-floor", "true", timeout=15000)
    expect(chip).to_contain_text("round-off")
    expect(page.locator("#cmp-orbit .annotation-text").first).to_contain_text("round-off")
    t = boxes(page, "#cmp-orbit .y2title")[0]
    assert not any(overlap(t, b) for b in boxes(page, "#cmp-orbit .y2tick text"))


# 9 ----------------------------------------------------------------------------------------------


def test_a_normal_use_leaves_a_clean_console(browser, server):
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    page = context.new_page()
    messages: list[str] = []
    page.on(
        "console", lambda m: messages.append(f"{m.type}: {m.text}") if m.type == "error" else None
    )
    # the progress stream is read to its end; CDP still reports some streamed text/event-stream
    # bodies as "aborted" after they finished, so /events is left out of this one
    page.on(
        "requestfailed",
        lambda r: (
            messages.append(f"failed: {r.url} {r.failure}")
            if not r.url.endswith("/events")
            else None
        ),
    )
    page.goto(server.url + "/")
    page.wait_for_selector("body[data-ready=true]")
    # live validation of what the server refuses (a mass of 0, too many output rows) says so
    # under the field without a 422 in the console (validate?report=1)
    for label, value, err, said in [
        ("Mass (kg)", "0", "#f-mass-err", "must be at least"),
        ("Mass (kg)", "5", "#f-mass-err", ""),
        ("Duration (s)", "86400", "#f-outputStep-err", "output rows"),
        ("Duration (s)", "10", "#f-outputStep-err", ""),
    ]:
        fill_and_leave(page, label, value)
        expect(page.locator(err)).to_contain_text(said) if said else expect(
            page.locator(err)
        ).to_have_text("")
    thesis_example(page)
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function("window.__impulso.timings().length === 2")
    page.get_by_role("tab", name="History").click()
    expect(page.locator(".history-list li").first).to_be_visible()
    context.close()
    assert not messages, messages


# 10 ---------------------------------------------------------------------------------------------


def test_typed_letters_stay_and_are_named(page: Page):
    mass = page.get_by_label("Mass (kg)", exact=True)
    mass.fill("abc")
    mass.press("Tab")
    expect(mass).to_have_value("abc")
    expect(page.locator("#f-mass-err")).to_have_text("is not a number")
    duration = page.get_by_label("Duration (s)", exact=True)
    duration.fill("1x5")
    duration.press("Tab")
    expect(duration).to_have_value("1x5")
    expect(page.locator("#f-duration-err")).to_have_text("is not a number")
    page.get_by_role("button", name="Simulate", exact=True).click()
    expect(page.locator("#status")).to_have_text("Check the highlighted fields")
    expect(mass).to_have_attribute("aria-invalid", "true")
    mass.fill("5")
    duration.fill("10")
    duration.press("Tab")
    expect(page.locator("#f-mass-err")).to_have_text("")


# 11 ---------------------------------------------------------------------------------------------


def test_skip_link_and_thrusters_in_visual_order(page: Page):
    page.keyboard.press("Tab")
    skip = page.get_by_role("link", name="Skip to Simulate")
    expect(skip).to_be_focused()
    page.keyboard.press("Enter")
    expect(page.get_by_role("button", name="Simulate", exact=True)).to_be_focused()
    page.get_by_role("switch", name="Thruster 1").focus()
    order = []
    for _ in range(60):
        fid = page.evaluate("document.activeElement.id")
        m = re.match(r"th(\d)-switch$", fid)
        if m and (not order or order[-1] != int(m[1])):
            order.append(int(m[1]))
        if len(order) == 8:
            break
        page.keyboard.press("Tab")
    assert order == list(range(1, 9)), f"thrusters are visited {order}"


# 8 ----------------------------------------------------------------------------------------------


def test_spanish_results_history_and_presets(page: Page):
    page.get_by_label("Language").select_option(label="Español")
    preset = page.get_by_label("Escenario predefinido")
    fits = page.evaluate(
        "() => { const s = document.getElementById('preset'); const c = document.createElement('canvas').getContext('2d');"
        " const cs = getComputedStyle(s); c.font = cs.font;"
        " const need = Math.max(...[...s.options].map(o => c.measureText(o.text).width));"
        " return [s.clientWidth, need + parseFloat(cs.paddingLeft) + parseFloat(cs.paddingRight) + 20]; }"
    )
    # the text, the padding and the arrow (about 20 px) must fit: "Valores de la app de la tesi" did not
    assert fits[0] >= fits[1], (
        f"the preset menu is {fits[0]} px for {fits[1]:.0f} px of text, padding and arrow"
    )
    expect(preset).to_be_visible()
    switch = page.get_by_role("switch", name="Propulsor 1")
    switch.click()
    page.get_by_label("Tiempo Inicial Th1 (s)", exact=True).fill("5")
    page.get_by_label("Tiempo Final Th1 (s)", exact=True).fill("5.05")
    page.wait_for_function("window.__impulso.plotlyReady()", timeout=30000)
    page.get_by_role("button", name="Simular", exact=True).click()
    page.wait_for_selector("body[data-results]")
    expect(page.locator("[data-result=apogee] th")).to_have_text("Altura del apogeo (km)")
    expect(page.locator("[data-result=perigee] th")).to_have_text("Altura del perigeo (km)")
    da = page.locator('[data-result="da"] td.sim').inner_text()
    assert re.fullmatch(r"20,\d{3}", da), da  # the locale's decimal comma
    expect(page.locator("#sim-time-value")).to_have_text("10,00 s")
    expect(page.locator("#status")).to_have_text(re.compile(r"^\S.* (\d+ ms|\d+,\d s)$"))
    expect(page.locator(".solver")).to_contain_text("pasos")
    expect(page.locator(".solver")).to_contain_text("evaluaciones")
    assert "steps" not in page.locator(".solver").inner_text()
    page.get_by_role("tab", name="Historial").click()
    row = page.locator(".history-list li").first
    expect(row.locator(".status")).to_have_text("terminada")
    meta = row.locator(".meta").first.inner_text()
    assert not re.search(r"\b(AM|PM)\b", meta) and re.search(r"\d{1,2} \w+ \d{4}", meta), meta
    page.get_by_label("Language").select_option(label="English")


# 14 ---------------------------------------------------------------------------------------------


def test_runs_get_names_a_user_can_tell_apart(page: Page):
    thesis_example(page)
    mass = page.get_by_label("Mass (kg)", exact=True)
    mass.fill("6")
    mass.press("Tab")
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function("window.__impulso.timings().length === 2")
    page.get_by_role("tab", name="History").click()
    names = page.locator(".history-list li .run-name")
    expect(names.first).to_contain_text("m=6")
    first, second = names.nth(0).inner_text(), names.nth(1).inner_text()
    assert first != second
    assert re.fullmatch(r"thesis · Th1 5–5\.05 s · \d\d:\d\d:\d\d", second), second
    assert number(page, "da") > 0
    # a past run opened and run again: named after its preset, not after its old name
    page.locator(".history-list li").nth(1).get_by_role("button", name=re.compile("^Open")).click()
    expect(page.get_by_label("Mass (kg)", exact=True)).to_have_value("5")
    runs = page.evaluate("window.__impulso.timings().length")
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function(f"window.__impulso.timings().length === {runs + 1}")
    page.get_by_role("tab", name="History").click()
    expect(names.first).to_have_text(re.compile(r"^thesis · Th1 5–5\.05 s · \d\d:\d\d:\d\d$"))


# 16 ---------------------------------------------------------------------------------------------


def test_links_reopen_the_run_and_the_unrun_scenario(page: Page, browser, server):
    thesis_example(page)
    run_id = page.evaluate("window.__impulso.loadedRun()")
    page.wait_for_function(f"location.hash.includes('run={run_id}')")
    page.reload()
    page.wait_for_selector(f'body[data-results="{run_id}"]')
    expect(page.get_by_role("switch", name="Thruster 1")).to_have_attribute("aria-checked", "true")
    assert abs(number(page, "da") - 20.076) < 0.5
    # a scenario that has not run yet travels in the link too
    page.get_by_role("button", name="Reset", exact=True).click()
    page.wait_for_function("location.hash.includes('s=') && !location.hash.includes('run=')")
    after_reset = page.evaluate("location.hash")
    mass = page.get_by_label("Mass (kg)", exact=True)
    mass.fill("7")
    mass.press("Tab")
    page.wait_for_function(f"location.hash !== {after_reset!r}")
    link = page.url
    other = browser.new_context(viewport={"width": 1280, "height": 800}).new_page()
    other.goto(link)
    other.wait_for_selector("body[data-ready=true]")
    expect(other.get_by_label("Mass (kg)", exact=True)).to_have_value("7")
    expect(other.get_by_role("switch", name="Thruster 1")).to_have_attribute("aria-checked", "true")
    expect(other.get_by_label("End time Th1 (s)")).to_have_value("5.05")
    assert other.evaluate("window.__impulso.loadedRun()") is None
    other.context.close()


# 15 ---------------------------------------------------------------------------------------------


def test_compare_any_two_runs(page: Page):
    thesis_example(page)
    first = page.evaluate("window.__impulso.loadedRun()")
    mass = page.get_by_label("Mass (kg)", exact=True)
    mass.fill("6")
    mass.press("Tab")
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function(
        f"window.__impulso.loadedRun() && window.__impulso.loadedRun() !== {first!r}"
    )
    second = page.evaluate("window.__impulso.loadedRun()")
    # from History: "Compare" picks the run as A
    page.get_by_role("tab", name="History").click()
    page.locator(f'li[data-run="{first}"]').get_by_role(
        "button", name=re.compile("^Compare")
    ).click()
    expect(page.get_by_role("tab", name="Compare models")).to_have_attribute(
        "aria-selected", "true"
    )
    expect(page.get_by_label("Run A")).to_have_value(first)
    page.get_by_label("Run B").select_option(second)
    page.get_by_role("button", name="Compare runs", exact=True).click()
    expect(page.locator('#pair-diff li[data-path="spacecraft.mass_kg"]')).to_contain_text(
        "5 → 6", timeout=15000
    )
    expect(page.locator("#pair-diff li")).to_have_count(1)  # the names are not a difference
    expect(page.locator("#pair-speed .scatterlayer .trace")).to_have_count(2)
    expect(page.locator("#pair-angles .scatterlayer .trace")).to_have_count(6)
    expect(page.locator("#pair-d-orbit .main-svg").first).to_be_visible()
    expect(page.get_by_label("Run A")).to_have_value(
        first
    )  # the picks stay after the list refreshes
    expect(page.get_by_label("Run B")).to_have_value(second)
    # a run and the current form: the form is run first
    mass.fill("7")
    mass.press("Tab")
    page.get_by_label("Run B").select_option(label="Current form (run it)")
    page.get_by_role("button", name="Compare runs", exact=True).click()
    expect(page.locator('#pair-diff li[data-path="spacecraft.mass_kg"]')).to_contain_text(
        "5 → 7", timeout=15000
    )


# 13 ---------------------------------------------------------------------------------------------


def test_mean_delta_a_beside_the_osculating_one_with_j2(page: Page):
    """On cubesat-3u (J2 on) the table sets the mean Δa beside the impulse estimate; the thesis
    preset (point mass) has no such row."""
    thesis_example(page)
    expect(page.locator('[data-result="da-mean"]')).to_have_count(0)
    page.get_by_label("Preset", exact=True).select_option("cubesat-3u")
    runs = page.evaluate("window.__impulso.timings().length")
    page.get_by_role("button", name="Simulate", exact=True).click()
    page.wait_for_function(f"window.__impulso.timings().length === {runs + 1}", timeout=60000)
    mean = number(page, "da-mean")
    estimate = float(
        page.locator('[data-result="da-mean"] td.analytic')
        .inner_text()
        .replace("−", "-")
        .replace(",", "")
    )
    osculating = number(page, "da")
    assert abs(mean - estimate) < 0.1 * abs(estimate), (mean, estimate)
    assert abs(osculating - estimate) > 1000, (osculating, estimate)


# 12 ---------------------------------------------------------------------------------------------


def test_a_low_orbit_is_warned_about_and_still_runs(page: Page):
    altitude = page.get_by_label("Altitude (km)", exact=True)
    altitude.fill("50")
    altitude.press("Tab")
    warning = page.locator(".issues li.warning")
    expect(warning).to_contain_text("Warning: Altitude: the perigee is 50 km high")
    expect(warning).to_contain_text("no drag")
    thesis_example(page)
    assert number(page, "da") > 0
