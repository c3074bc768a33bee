"""`impulso new --tle FILE`: a scenario at the TLE's orbit and epoch; a bad TLE exits 2."""

from __future__ import annotations

import yaml

ISS = [
    "1 25544U 98067A   24153.17509025  .00020162  00000+0  35104-3 0  9990",
    "2 25544  51.6393  34.6631 0005642 260.2910 238.1766 15.50732314456064",
]


def test_new_from_a_tle_file_runs(cli, tmp_path):
    path = tmp_path / "iss.tle"
    path.write_text("ISS (ZARYA)\n" + "\n".join(ISS) + "\n")
    new = cli("new", "--preset", "cubesat-3u", "--tle", path)
    assert new.exit_code == 0, new.output
    data = yaml.safe_load(new.stdout)
    assert data["name"] == "ISS (ZARYA)" and data["orbit"]["tle"] == ISS
    assert data["orbit"]["epoch"].startswith("2024-06-01T04:12:07")
    r = cli("run", "-", input=new.stdout)
    assert r.exit_code == 0, r.output


def test_a_bad_tle_file_is_bad_input(cli, tmp_path):
    path = tmp_path / "bad.tle"
    path.write_text(ISS[0][:-1] + "1\n" + ISS[1] + "\n")
    r = cli("new", "--tle", path)
    assert r.exit_code == 2 and "orbit.tle[0]: checksum" in r.output
    path.write_text(ISS[0] + "\n")
    r = cli("new", "--tle", path)
    assert r.exit_code == 2 and "two lines" in r.output
