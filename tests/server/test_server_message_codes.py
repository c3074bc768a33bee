"""Each issue and warning carries a stable code and its parameters beside the English message,
so that the web app words it in the page's language (docs/web.md, "Message codes"); with
?report=1 the validate endpoint answers 200 with the issues (no 422 in a browser's console)."""

from __future__ import annotations

import copy

import pytest

from impulso.scenario.output_rows import MAX_OUTPUT_ROWS


def _entry(r, field):
    return next(e for e in r.json()["detail"] if e["field"] == field)


@pytest.mark.parametrize(
    "edit, field, code, params",
    [
        (
            lambda s: s.__setitem__("duration_s", 3e6),
            "duration_s",
            "less_than_equal",
            {"limit": 2592000.0},
        ),
        (
            lambda s: s["spacecraft"].__setitem__("mass_kg", 0),
            "spacecraft.mass_kg",
            "greater_than_equal",
            {"limit": 0.001},
        ),
        (
            lambda s: s["firings"].__setitem__(0, {"thruster": 1, "start_s": 5.0, "end_s": 4.0}),
            "firings[0].end_s",
            "after",
            {"other": "start_s"},
        ),
        (
            lambda s: s.__setitem__("output_step_s", 20.0),
            "output_step_s",
            "at_most_field",
            {"other": "duration_s"},
        ),
        (
            lambda s: s["spacecraft"].__setitem__("colour", "red"),
            "spacecraft.colour",
            "unknown_field",
            {},
        ),
        (lambda s: s.__setitem__("duration_s", "ten"), "duration_s", "not_a_number", {}),
        (
            lambda s: s.update(duration_s=86400.0),
            "output_step_s",
            "output_rows",
            {
                "rows": 8640001,
                "max_rows": MAX_OUTPUT_ROWS,
                "duration_s": 86400.0,
                "output_step_s": 0.01,
                "fit_step_s": 0.5,
            },
        ),
    ],
)
def test_issue_codes(client, thesis, edit, field, code, params):
    bad = copy.deepcopy(thesis)
    edit(bad)
    e = _entry(client.post("/api/scenarios/validate", json=bad), field)
    assert (e["code"], e["params"]) == (code, params)
    assert e["msg"]  # the English wording stays for the command line and API users


def test_long_durations_in_days(client, thesis):
    bad = copy.deepcopy(thesis)
    bad["duration_s"] = 3e6
    assert (
        _entry(client.post("/api/runs", json=bad), "duration_s")["msg"]
        == "must be at most 2592000 s (30 days)"
    )


def test_the_fitting_step_fits(client, thesis):
    sc = copy.deepcopy(thesis)
    sc["duration_s"] = 86400.0
    e = _entry(client.post("/api/scenarios/validate", json=sc), "output_step_s")
    assert (
        "8,640,001 output rows over 86400 s (1 day); at most 200,000: an output step of 0.5 s fits"
        in e["msg"]
    )
    sc["output_step_s"] = e["params"]["fit_step_s"]
    r = client.post("/api/scenarios/validate", json=sc)
    assert r.status_code == 200 and r.json()["output_points"] <= MAX_OUTPUT_ROWS


def test_warning_code(client, thesis):
    low = copy.deepcopy(thesis)
    low["orbit"] = {"circular": {"altitude_km": 50.0}}
    w = client.post("/api/scenarios/validate", json=low).json()["warnings"][0]
    assert (w["code"], w["params"]) == ("low_perigee", {"perigee_km": 50.0, "limit_km": 150.0})


def test_report_mode_answers_200(client, thesis):
    bad = copy.deepcopy(thesis)
    bad["firings"][0]["end_s"] = 4.0
    assert (
        client.post("/api/scenarios/validate", json=bad).status_code == 422
    )  # the default is unchanged
    r = client.post("/api/scenarios/validate?report=1", json=bad)
    assert r.status_code == 200
    body = r.json()
    assert body["ok"] is False and body["output_points"] is None
    assert [(i["field"], i["code"]) for i in body["issues"]] == [("firings[0].end_s", "after")]
    r = client.post("/api/scenarios/validate?report=1", json=thesis)
    assert r.status_code == 200 and r.json() == {
        "ok": True,
        "output_points": 1001,
        "warnings": [],
        "issues": [],
    }
    # a body that is not JSON is reported the same way; a wrong media type is still a 415
    r = client.post(
        "/api/scenarios/validate?report=1",
        content=b"{no",
        headers={"content-type": "application/json"},
    )
    assert r.status_code == 200 and r.json()["issues"][0]["type"] == "json_invalid"
    r = client.post(
        "/api/scenarios/validate?report=1", content=b"x", headers={"content-type": "text/csv"}
    )
    assert r.status_code == 415
