"""Bad TLEs and EOP files are rejected with the field and the rule; good ones reach the compiled
problem; the schema and the columns carry the new fields (docs/scenario.md)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from impulso import COLUMNS
from impulso.errors import ScenarioError
from impulso.scenario import Scenario, load
from impulso.scenario.tle import checksum

ROOT = Path(__file__).parents[2]
DATA = ROOT / "tests" / "data" / "eop"
ISS = [
    "1 25544U 98067A   24153.17509025  .00020162  00000+0  35104-3 0  9990",
    "2 25544  51.6393  34.6631 0005642 260.2910 238.1766 15.50732314456064",
]


def with_checksum(line: str) -> str:
    return line[:68] + str(checksum(line))


def issues(data: dict) -> list[tuple[str, str]]:
    with pytest.raises(ScenarioError) as e:
        Scenario.from_dict(data)
    return [(i.field, i.reason) for i in e.value.issues]


def only_issue(data: dict) -> tuple[str, str]:
    found = issues(data)
    assert len(found) == 1, found
    return found[0]


def test_a_corrupted_line_names_its_checksum():
    bad = [ISS[0], ISS[1][:20] + "9" + ISS[1][21:]]
    field, reason = only_issue({"orbit": {"tle": bad}})
    assert field == "orbit.tle[1]" and "checksum" in reason


@pytest.mark.parametrize(
    "lines,field,words",
    [
        ([ISS[0]], "orbit.tle", "two lines"),
        ([ISS[0][:60], ISS[1]], "orbit.tle[0]", "69 characters"),
        ([ISS[1], ISS[0]], "orbit.tle[0]", "line number 1"),
        (
            [ISS[0], with_checksum(ISS[1][:2] + "25545" + ISS[1][7:])],
            "orbit.tle[1]",
            "different satellites",
        ),
        (
            [ISS[0], with_checksum(ISS[1][:8] + "191.0000" + ISS[1][16:])],
            "orbit.tle[1]",
            "inclination",
        ),
        (
            [ISS[0], with_checksum(ISS[1][:52] + " 0.00000000" + ISS[1][63:])],
            "orbit.tle[1]",
            "mean motion",
        ),
    ],
)
def test_malformed_tles(lines, field, words):
    f, reason = only_issue({"orbit": {"tle": lines}})
    assert f == field and words in reason, (f, reason)


def test_a_tle_that_sgp4_puts_inside_the_earth():
    # 18 revolutions a day: a semi-major axis of 6,150 km.
    low = with_checksum(ISS[1][:52] + "18.00000000" + ISS[1][63:])
    field, reason = only_issue({"orbit": {"tle": [ISS[0], low]}})
    assert field == "orbit.tle" and ("SGP4" in reason), reason


def test_exactly_one_orbit_form():
    field, reason = only_issue({"orbit": {"tle": ISS, "circular": {"altitude_km": 500}}})
    assert (
        field == "orbit"
        and "circular, keplerian, state, tle" in reason
        and "circular and tle" in reason
    )


def test_a_tles_epoch_is_the_default_and_stays_on_a_round_trip():
    s = Scenario.from_dict({"orbit": {"tle": ISS}})
    again = Scenario.from_dict(s.to_dict())
    assert again.orbit.epoch == s.orbit.epoch and again.compile()["r_eci"] == s.compile()["r_eci"]


def test_eop_errors_name_the_field(tmp_path):
    field, reason = only_issue({"environment": {"eop": str(tmp_path / "missing.all")}})
    assert field == "environment.eop" and "no such file" in reason
    junk = tmp_path / "junk.txt"
    junk.write_text("hello world\n")
    field, reason = only_issue({"environment": {"eop": str(junk)}})
    assert field == "environment.eop" and "finals2000A" in reason and "hello" not in reason
    big = tmp_path / "big.all"
    with big.open("wb") as f:
        f.truncate(17 * 1024 * 1024)
    field, reason = only_issue({"environment": {"eop": str(big)}})
    assert field == "environment.eop" and "at most" in reason
    # A file of 2004 for a run in 2026.
    field, reason = only_issue({"environment": {"eop": str(DATA / "finals2000A-2004-04.txt")}})
    assert field == "environment.eop" and "MJD 53090 to 53115" in reason


def test_gaps_and_impossible_values_in_an_eop_file(tmp_path):
    lines = (DATA / "finals2000A-2004-04.txt").read_text().splitlines()
    gap = tmp_path / "gap.all"
    gap.write_text("\n".join(lines[:5] + lines[6:]) + "\n")
    assert "follow one another" in only_issue({"environment": {"eop": str(gap)}})[1]
    wild = tmp_path / "wild.all"
    wild.write_text("\n".join([lines[0][:58] + " 3.0000000" + lines[0][68:]] + lines[1:]) + "\n")
    assert "UT1-UTC is 3 s" in only_issue({"environment": {"eop": str(wild)}})[1]


def test_an_eop_file_reaches_the_problem_relative_to_the_scenario(tmp_path):
    (tmp_path / "eop").mkdir()
    (tmp_path / "eop" / "finals.all").write_text((DATA / "finals2000A-2004-04.txt").read_text())
    path = tmp_path / "run.yaml"
    path.write_text(
        "duration_s: 60\noutput_step_s: 10\norbit:\n  circular: {altitude_km: 500}\n"
        "  epoch: 2004-04-06T07:51:28Z\nenvironment:\n  eop: eop/finals.all\n"
    )
    s = load(path)
    assert Path(s.environment.eop) == (tmp_path / "eop" / "finals.all").resolve()
    eo = s.compile()["earth_orientation"]
    assert all(x != 0.0 for x in eo["xp"])
    assert eo["ut1_minus_tt"][0] == pytest.approx(-0.44 - 32 - 32.184, abs=0.01)
    json.dumps(eo)  # plain numbers for the core


def test_the_c04_format_is_read():
    s = Scenario.from_dict(
        {
            "duration_s": 60,
            "output_step_s": 10,
            "orbit": {"circular": {}, "epoch": "2004-04-06T07:51:28Z"},
            "environment": {"eop": str(DATA / "eopc04-2004-04.txt")},
        }
    )
    assert s.compile()["earth_orientation"]["xp"][0] != 0.0


def test_schema_and_columns_carry_the_new_fields():
    schema = json.loads((ROOT / "schema" / "scenario.schema.json").read_text())
    defs = schema["$defs"]
    assert "tle" in defs["Orbit"]["properties"] and "eop" in defs["Environment"]["properties"]
    assert {"lat_deg", "lon_deg", "height_m"} <= set(COLUMNS)


def test_compiled_earth_orientation_keys_are_the_cores():
    text = "".join(
        p.read_text() for p in sorted((ROOT / "crates/impulso-core/src/spec").glob("*.rs"))
    )
    body = text.split("pub struct EarthOrientationSpec {", 1)[1].split("\n}", 1)[0]
    fields = {
        ln.split(":")[0].split()[-1] for ln in body.splitlines() if ln.strip().startswith("pub ")
    }
    assert set(Scenario().compile()["earth_orientation"]) == fields


def test_a_tle_far_from_its_epoch_is_warned():
    s = Scenario.from_dict({"orbit": {"tle": ISS, "epoch": "2024-07-01T00:00:00Z"}})
    assert [w.field for w in s.warnings()] == ["orbit.epoch"]
    assert Scenario.from_dict({"orbit": {"tle": ISS}}).warnings() == []


def test_a_run_on_predicted_eop_is_warned():
    eop = str(DATA / "finals2000A-2026-12.txt")  # observed to MJD 61370, predictions from 61371
    base = {"duration_s": 60, "output_step_s": 10, "environment": {"eop": eop}}
    late = Scenario.from_dict({**base, "orbit": {"circular": {}, "epoch": "2026-12-20T00:00:00Z"}})
    assert [w.field for w in late.warnings()] == ["environment.eop"]
    final = {**base, "environment": {"eop": str(DATA / "finals2000A-2004-04.txt")}}
    assert (
        Scenario.from_dict(
            {**final, "orbit": {"circular": {}, "epoch": "2004-04-06T00:00:00Z"}}
        ).warnings()
        == []
    )


@pytest.mark.parametrize("name", ["finals2000A-2004-04", "finals2000A-2026-12"])
def test_the_iers_csv_layout_reads_as_the_fixed_width_one(name):
    from impulso.environment.eop import read_eop

    a, b = read_eop(DATA / f"{name}.txt"), read_eop(DATA / f"{name}.csv")
    for col in ("mjd", "ut1_minus_utc_s", "xp_arcsec", "yp_arcsec"):
        assert list(getattr(a, col)) == list(getattr(b, col)), col
    assert a.first_predicted_mjd == b.first_predicted_mjd


def test_a_csv_without_the_columns_is_named(tmp_path):
    bad = tmp_path / "eop.csv"
    bad.write_text("MJD;Year;Month;Day;x;y\n53090;2004;03;26;0.1;0.2\n")
    field, reason = only_issue({"environment": {"eop": str(bad)}})
    assert field == "environment.eop" and "x_pole, y_pole, UT1-UTC" in reason
