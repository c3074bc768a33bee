"""Bad input: 422, each entry naming the scenario field (`firings[0].end_s`), nothing stored."""

from __future__ import annotations

import copy

import pytest


def _fields(r):
    assert r.status_code == 422, r.text
    return {d["field"]: d["msg"] for d in r.json()["detail"]}


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda s: s["firings"].__setitem__(0, {"thruster": 1, "start_s": 5.0, "end_s": 4.0}), "firings[0].end_s"),
        (lambda s: s["firings"].append({"thruster": 9, "start_s": 1.0, "end_s": 2.0}), "firings[1].thruster"),
        (lambda s: s.__setitem__("duration_s", -1), "duration_s"),
        (lambda s: s.__setitem__("duration_s", "ten"), "duration_s"),
        (lambda s: s["spacecraft"].__setitem__("mass_kg", 0), "spacecraft.mass_kg"),
        (lambda s: s["spacecraft"].__setitem__("size_m", [0.1, 0.1]), "spacecraft.size_m"),
        (lambda s: s["spacecraft"].__setitem__("colour", "red"), "spacecraft.colour"),
        (lambda s: s["orbit"]["circular"].__setitem__("altitude_km", -5), "orbit.circular.altitude_km"),
        (lambda s: s["integrator"].__setitem__("method", "euler"), "integrator.method"),
    ],
)
def test_422_names_the_field(client, thesis, edit, field):
    bad = copy.deepcopy(thesis)
    edit(bad)
    for path in ("/api/runs", "/api/scenarios/validate", "/api/compare"):
        r = client.post(path, json=bad)
        fields = _fields(r)
        assert field in fields, (path, fields)
        entry = next(d for d in r.json()["detail"] if d["field"] == field)
        assert entry["msg"] and entry["loc"][0] == "body"
    assert client.get("/api/runs").json() == []  # nothing was stored


def test_message_is_the_scenarios_own(client, thesis):
    bad = copy.deepcopy(thesis)
    bad["firings"][0]["end_s"] = 4.0
    assert _fields(client.post("/api/runs", json=bad))["firings[0].end_s"] == "must be greater than start_s"


def test_not_json(client):
    r = client.post("/api/runs", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 422
    assert "JSON" in r.json()["detail"][0]["msg"]
    r = client.post("/api/runs", json=[1, 2])
    assert r.status_code == 422


def test_validate_ok(client, thesis):
    r = client.post("/api/scenarios/validate", json=thesis)
    assert r.status_code == 200 and r.json() == {"ok": True, "output_points": 1001}
