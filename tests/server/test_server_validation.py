"""Bad input: 422, each entry naming the scenario field (`firings[0].end_s`), nothing stored."""

from __future__ import annotations

import copy
import json

import pytest


def _fields(r):
    assert r.status_code == 422, r.text
    return {d["field"]: d["msg"] for d in r.json()["detail"]}


@pytest.mark.parametrize(
    "edit, field",
    [
        (
            lambda s: s["firings"].__setitem__(0, {"thruster": 1, "start_s": 5.0, "end_s": 4.0}),
            "firings[0].end_s",
        ),
        (
            lambda s: s["firings"].append({"thruster": 9, "start_s": 1.0, "end_s": 2.0}),
            "firings[1].thruster",
        ),
        (lambda s: s.__setitem__("duration_s", -1), "duration_s"),
        (lambda s: s.__setitem__("duration_s", "ten"), "duration_s"),
        (lambda s: s["spacecraft"].__setitem__("mass_kg", 0), "spacecraft.mass_kg"),
        (lambda s: s["spacecraft"].__setitem__("size_m", [0.1, 0.1]), "spacecraft.size_m"),
        (lambda s: s["spacecraft"].__setitem__("colour", "red"), "spacecraft.colour"),
        (
            lambda s: s["orbit"]["circular"].__setitem__("altitude_km", -5),
            "orbit.circular.altitude_km",
        ),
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
    assert (
        _fields(client.post("/api/runs", json=bad))["firings[0].end_s"]
        == "must be greater than start_s"
    )


def test_not_json(client):
    r = client.post("/api/runs", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 422
    assert "JSON" in r.json()["detail"][0]["msg"]
    r = client.post("/api/runs", json=[1, 2])
    assert r.status_code == 422


def test_validate_ok(client, thesis):
    r = client.post("/api/scenarios/validate", json=thesis)
    assert r.status_code == 200 and r.json() == {"ok": True, "output_points": 1001, "warnings": []}


@pytest.mark.parametrize(
    "edit, field",
    [
        (lambda s: s.__setitem__("duration_s", "10"), "duration_s"),
        (lambda s: s["spacecraft"].__setitem__("mass_kg", "5"), "spacecraft.mass_kg"),
        (lambda s: s["firings"][0].__setitem__("thruster", True), "firings[0].thruster"),
        (lambda s: s["firings"][0].__setitem__("thruster", 1.0), "firings[0].thruster"),
        (
            lambda s: s["spacecraft"].__setitem__("size_m", ["0.1", 0.1, 0.1]),
            "spacecraft.size_m[0]",
        ),
    ],
)
def test_types_are_strict(client, thesis, edit, field):
    bad = copy.deepcopy(thesis)
    edit(bad)
    for path in ("/api/runs", "/api/scenarios/validate", "/api/compare", "/api/scenarios/export"):
        assert field in _fields(client.post(path, json=bad)), path
    assert client.get("/api/runs").json() == []
    # a whole number is a number: 10 for 10.0 is fine
    ok = copy.deepcopy(thesis)
    ok["duration_s"] = 10
    assert client.post("/api/scenarios/validate", json=ok).status_code == 200


def test_duplicate_keys_are_refused_with_their_path(client, thesis):
    text = json.dumps(thesis)
    twice = text.replace('"thruster": 1,', '"thruster": 1, "thruster": 2,', 1)
    assert twice != text
    r = client.post("/api/runs", content=twice, headers={"content-type": "application/json"})
    fields = _fields(r)
    assert "firings[0].thruster" in fields and "twice" in fields["firings[0].thruster"]
    top = text.replace('"duration_s":', '"duration_s": 3, "duration_s":', 1)
    assert "duration_s" in _fields(
        client.post(
            "/api/scenarios/validate", content=top, headers={"content-type": "application/json"}
        )
    )
    r = client.patch(
        "/api/runs/" + "0" * 32,
        content=b'{"name": "a", "name": "b"}',
        headers={"content-type": "application/json"},
    )
    assert "name" in _fields(r)


def test_deep_nesting_and_other_media_types(client):
    deep = b"[" * 100_000 + b"]" * 100_000
    r = client.post("/api/runs", content=deep, headers={"content-type": "application/json"})
    assert r.status_code == 422 and r.json()["detail"][0]["msg"], r.text
    r = client.post("/api/runs", content=b"name: x\n", headers={"content-type": "application/yaml"})
    assert r.status_code == 415 and r.json()["detail"][0]["field"] == "content-type"
    assert "application/json" in r.json()["detail"][0]["msg"]


def test_warnings_come_with_the_validation_and_the_run(client, thesis):
    """A valid scenario the run will not model faithfully (a 50 km orbit: no drag) is accepted,
    and the answer says so, naming the field (docs/scenario.md, "Warnings")."""
    import copy

    sc = copy.deepcopy(thesis)
    sc["orbit"]["circular"]["altitude_km"] = 50.0
    r = client.post("/api/scenarios/validate", json=sc)
    assert r.status_code == 200, r.text
    (w,) = r.json()["warnings"]
    assert w["field"] == "orbit.circular.altitude_km" and "no drag" in w["msg"]
    created = client.post("/api/runs", json=sc)
    assert created.status_code == 202 and created.json()["warnings"] == [w]
    assert client.post("/api/scenarios/validate", json=thesis).json()["warnings"] == []
