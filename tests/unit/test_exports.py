"""impulso.results.exports: OEM and AEM (CCSDS KVN) written and read back, the standards' own examples,
the quaternion convention on a known attitude, epochs across a leap second, and CZML."""

from __future__ import annotations

import json
import math
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import pytest

import impulso
from impulso.results.exports import FORMATS, MessageError, read_aem, read_oem
from impulso.results.exports.utc import utc_strings

DATA = Path(__file__).parents[1] / "data" / "ccsds"


def scenario(**changes):
    """The thesis scenario, shortened to `duration_s` at `output_step_s`, with `changes`."""
    d = impulso.presets.get("thesis").to_dict()
    for key, value in changes.items():
        *path, last = key.split(".")
        target = d
        for p in path:
            target = target[p]
        target[last] = value
    return impulso.Scenario.model_validate(d)


@pytest.fixture(scope="module")
def run():
    # A body turning on two axes, so that every quaternion component moves.
    return impulso.simulate(
        scenario(
            **{"duration_s": 60.0, "output_step_s": 0.5, "attitude.rate_rad_s": [0.02, -0.01, 0.03]}
        )
    )


def _hamilton_matrix(w, x, y, z):
    """R(q) of a Hamilton quaternion: v' = q ⊗ v ⊗ q*."""
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _adm_matrix(q1, q2, q3, qc):
    """The ADM's direction cosine matrix of (Q1, Q2, Q3, QC) from frame A to frame B: coordinates
    in A to coordinates in B (CCSDS 504.0-B-2, annex on attitude representations)."""
    return np.array(
        [
            [q1**2 - q2**2 - q3**2 + qc**2, 2 * (q1 * q2 + q3 * qc), 2 * (q1 * q3 - q2 * qc)],
            [2 * (q1 * q2 - q3 * qc), -(q1**2) + q2**2 - q3**2 + qc**2, 2 * (q2 * q3 + q1 * qc)],
            [2 * (q1 * q3 + q2 * qc), 2 * (q2 * q3 - q1 * qc), -(q1**2) - q2**2 + q3**2 + qc**2],
        ]
    )


# ------------------------------------------------------------------------------------- OEM


def test_oem_round_trip_to_the_printed_precision(run, tmp_path):
    path = run.export("oem", tmp_path / "run.oem")
    oem = read_oem(path)
    assert oem.version == "3.0" and oem.header["ORIGINATOR"] == "impulso"
    (seg,) = oem.segments
    m = seg.metadata
    assert (m["CENTER_NAME"], m["REF_FRAME"], m["TIME_SYSTEM"], m["OBJECT_NAME"]) == (
        "EARTH",
        "GCRF",
        "UTC",
        "thesis",
    )
    assert (
        (m["START_TIME"], m["STOP_TIME"])
        == (seg.epochs[0], seg.epochs[-1])
        == ("2026-01-01T00:00:00.000000", "2026-01-01T00:01:00.000000")
    )
    c = run.columns
    assert seg.states.shape == (len(run), 6)
    # km to 6 decimals and km/s to 9: half a unit of the last digit, plus the double's own rounding.
    r = np.column_stack([c["x_m"], c["y_m"], c["z_m"]])
    v = np.column_stack([c["vx_m_s"], c["vy_m_s"], c["vz_m_s"]])
    assert np.abs(seg.states[:, :3] * 1000.0 - r).max() <= 0.5e-3 + 1e-8
    assert np.abs(seg.states[:, 3:] * 1000.0 - v).max() <= 0.5e-6 + 1e-11
    # Epochs to the microsecond, counted from the scenario's epoch.
    since = run.scenario.orbit.epoch
    assert np.abs(seg.elapsed_s(since) - c["t_s"]).max() <= 0.5e-6 + 1e-9


def test_oem_epochs_across_a_leap_second(tmp_path):
    """2016-12-31 ended with 23:59:60 (IERS Bulletin C 52): the run's SI seconds land one UTC
    second earlier on the calendar after it than a naive calendar sum would put them."""
    s = scenario(
        **{"orbit.epoch": "2016-12-31T23:59:50Z", "duration_s": 20.0, "output_step_s": 1.0}
    )
    result = impulso.simulate(s)
    seg = read_oem(result.export("oem", tmp_path / "leap.oem")).segments[0]
    assert len(seg.epochs) == 21
    assert seg.epochs[9] == "2016-12-31T23:59:59.000000"
    assert seg.epochs[10] == "2016-12-31T23:59:60.000000"
    assert seg.epochs[11] == "2017-01-01T00:00:00.000000"
    assert seg.epochs[20] == "2017-01-01T00:00:09.000000"  # naive: 00:00:10
    assert seg.metadata["STOP_TIME"] == "2017-01-01T00:00:09.000000"
    np.testing.assert_allclose(seg.elapsed_s(s.orbit.epoch), result.columns["t_s"], atol=1e-6)
    # And fractions inside the inserted second.
    epoch = datetime(2016, 12, 31, 23, 59, 59, tzinfo=timezone.utc)
    assert utc_strings(epoch, [1.25, 2.5]) == [
        "2016-12-31T23:59:60.250000",
        "2017-01-01T00:00:00.500000",
    ]


def test_the_standards_oem_examples_parse():
    g11 = read_oem(DATA / "oem_example_g11.txt")
    assert [len(s.epochs) for s in g11.segments] == [4, 4]
    first, second = g11.segments
    assert (
        first.metadata["CENTER_NAME"] == "MARS BARYCENTER"
        and first.metadata["INTERPOLATION_DEGREE"] == "7"
    )
    np.testing.assert_array_equal(
        first.states[0], [2789.619, -280.045, -1746.755, 4.73372, -2.49586, -1.04195]
    )
    assert second.states[0, 1] == -63.042  # printed "-063.042"
    assert len(first.comments) == 2 and "TCM-3" in second.comments[0]
    np.testing.assert_allclose(first.elapsed_s()[:3], [0.0, 60.0, 120.0], atol=1e-6)

    g12 = read_oem(DATA / "oem_example_g12.txt")
    assert g12.segments[0].states.shape == (2, 9) and g12.segments[0].states[0, 8] == -0.159
    assert g12.comments == ["OEM WITH OPTIONAL ACCELERATIONS"]

    g13 = read_oem(DATA / "oem_example_g13.txt")
    cov = g13.segments[0].covariances
    assert [c["epoch"] for c in cov] == ["2019-12-28T21:29:07.267", "2019-12-29T21:00:00"]
    m = cov[0]["matrix"]
    assert (
        m[0, 0] == 3.3313494e-04
        and m[1, 0] == m[0, 1] == 4.6189273e-04
        and m[5, 5] == 6.2244443e-10
    )
    assert cov[0]["ref_frame"] == "EME2000"


def _broken(name: str, old: str, new: str) -> str:
    text = (DATA / name).read_text()
    assert old in text
    return text.replace(old, new, 1)


@pytest.mark.parametrize(
    ("old", "new", "line", "words"),
    [
        ("-280.045", "-28O.045", 21, "not a number"),
        ("4.73372 -2.49586 -1.04195", "4.73372 -2.49586", 21, "6 or 9 numbers"),
        ("2019-12-18T12:01:00.331", "2019-12-18T12:61:00.331", 22, "out of range"),
        (
            "2019-12-18T12:02:00.331",
            "2019-12-18T23:59:60.000",
            23,
            "not a UTC date",
        ),  # no leap second that day
        ("2019-12-18T12:02:00.331", "2019-12-18T11:02:00.331", 23, "must increase"),
        ("REF_FRAME           = EME2000\n", "", 16, "lacks the mandatory REF_FRAME"),
        (
            "CENTER_NAME         = MARS BARYCENTER",
            "CENTRE_NAME = MARS",
            8,
            "not an OEM metadata keyword",
        ),
        ("META_STOP\n", "", 20, "not an OEM metadata keyword"),
    ],
)
def test_a_malformed_oem_names_its_line(old, new, line, words):
    with pytest.raises(MessageError) as e:
        read_oem(_broken("oem_example_g11.txt", old, new))
    assert e.value.line == line and words in str(e.value) and f"line {line}:" in str(e.value)


# ------------------------------------------------------------------------------------- AEM


def test_aem_round_trip_to_the_printed_precision(run, tmp_path):
    aem = read_aem(run.export("aem", tmp_path / "run.aem"))
    assert aem.version == "2.0"
    (seg,) = aem.segments
    m = seg.metadata
    assert (m["REF_FRAME_A"], m["REF_FRAME_B"], m["ATTITUDE_TYPE"], m["TIME_SYSTEM"]) == (
        "GCRF",
        "SC_BODY_1",
        "QUATERNION",
        "UTC",
    )
    assert "QUATERNION_TYPE" not in m and "ATTITUDE_DIR" not in m  # version 2.0 keywords only
    c = run.columns
    q = np.column_stack([c["qx"], c["qy"], c["qz"], c["qw"]])
    assert np.ptp(q, axis=0).min() > 0.05  # every component moves
    assert np.abs(seg.quaternions_a_to_b() - q).max() <= 0.5e-10 + 1e-15
    np.testing.assert_allclose(seg.elapsed_s(run.scenario.orbit.epoch), c["t_s"], atol=1e-6)


def test_aem_quaternion_of_a_body_turned_90_deg_about_z(tmp_path):
    """Yaw 90° from the GCRF: the body's x axis is the GCRF's y. The standard's matrix of the
    written quaternion must take the GCRF coordinates of body x, (0, 1, 0), to (1, 0, 0)."""
    s = scenario(
        **{
            "attitude.reference": "eci",
            "attitude.yaw_deg": 90.0,
            "firings": [],
            "duration_s": 1.0,
            "output_step_s": 0.5,
        }
    )
    result = impulso.simulate(s)
    c = result.columns
    # Our own quaternion first: it turns body x into GCRF y.
    r = _hamilton_matrix(c["qw"][0], c["qx"][0], c["qy"][0], c["qz"][0])
    np.testing.assert_allclose(r @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    text = (result.export("aem", tmp_path / "yaw.aem")).read_text()
    line = text.split("DATA_START\n")[1].splitlines()[0]
    assert line == "2026-01-01T00:00:00.000000 0.0000000000 0.0000000000 0.7071067812 0.7071067812"
    q = read_aem(text).segments[0].quaternions_a_to_b()[0]
    m = _adm_matrix(*q)
    np.testing.assert_allclose(m @ [0, 1, 0], [1, 0, 0], atol=1e-9)
    np.testing.assert_allclose(m @ [-1, 0, 0], [0, 1, 0], atol=1e-9)  # body y is GCRF −x
    np.testing.assert_allclose(m, r.T, atol=1e-9)


def test_aem_version_1_keywords_are_undone():
    """1.0: QUATERNION_TYPE = FIRST puts QC first, ATTITUDE_DIR = B2A reverses the rotation."""
    v2 = (DATA / "aem_example_g4.txt").read_text()
    head, rest = v2.split("DATA_START\n", 1)
    first_block, _ = rest.split("DATA_STOP\n", 1)
    rows = [ln.split() for ln in first_block.splitlines()]
    v1_rows = "\n".join(f"{r[0]} {r[4]} {-float(r[1])} {-float(r[2])} {-float(r[3])}" for r in rows)
    v1 = (
        head.split("META_START", 1)[0]
        .replace("CCSDS_AEM_VERS = 2.0", "CCSDS_AEM_VERS = 1.0")
        .replace("MESSAGE_ID = A7015Z3\n", "")
        + "META_START\n"
        + head.split("META_START", 1)[1].replace(
            "META_STOP", "ATTITUDE_DIR = B2A\nQUATERNION_TYPE = FIRST\nMETA_STOP"
        )
        + f"DATA_START\n{v1_rows}\nDATA_STOP\n"
    )
    want = read_aem(v2).segments[0].quaternions_a_to_b()
    np.testing.assert_allclose(read_aem(v1).segments[0].quaternions_a_to_b(), want, atol=1e-12)


def test_the_standards_aem_examples_parse():
    g4 = read_aem(DATA / "aem_example_g4.txt")
    assert [s.data.shape for s in g4.segments] == [(4, 4), (4, 4)]
    np.testing.assert_array_equal(
        g4.segments[0].quaternions_a_to_b()[0], [0.56748, 0.03146, 0.45689, 0.68427]
    )
    assert g4.header["MESSAGE_ID"] == "A7015Z3" and len(g4.segments[0].comments) == 3
    np.testing.assert_allclose(g4.segments[0].elapsed_s()[:3], [0.0, 2336.3, 2337.3], atol=1e-6)
    g5 = read_aem(DATA / "aem_example_g5.txt")  # SPIN, day-of-year epochs
    seg = g5.segments[0]
    assert seg.metadata["ATTITUDE_TYPE"] == "SPIN" and seg.data.shape == (8, 4)
    np.testing.assert_allclose(seg.elapsed_s(), np.arange(8) * 0.125, atol=1e-6)
    np.testing.assert_allclose(
        seg.elapsed_s(datetime(2006, 3, 31, 5, tzinfo=timezone.utc))[0], 0.071, atol=1e-6
    )
    with pytest.raises(ValueError, match="no quaternion"):
        seg.quaternions_a_to_b()


@pytest.mark.parametrize(
    ("old", "new", "line", "words"),
    [
        ("0.56748  0.03146  0.45689  0.68427", "0.56748  0.03146  0.45689", 26, "4 numbers"),
        (
            "ATTITUDE_TYPE   = QUATERNION\nINTERPOLATION",
            "ATTITUDE_TYPE   = QUATERNIONS\nINTERPOLATION",
            23,
            "ATTITUDE_TYPE",
        ),
        ("DATA_STOP\n", "", 31, "DATA_STOP expected"),
        ("\nDATA_START\n1996-11-28", "\n1996-11-28", 25, "DATA_START expected"),
        ("1996-11-28T22:08:04.5555", "1996-11-28T22:08:02.5555", 28, "must increase"),
        ("CREATION_DATE = 2002-11-04T17:22:31\n", "", 5, "lacks the mandatory CREATION_DATE"),
    ],
)
def test_a_malformed_aem_names_its_line(old, new, line, words):
    with pytest.raises(MessageError) as e:
        read_aem(_broken("aem_example_g4.txt", old, new))
    assert e.value.line == line and words in str(e.value), str(e.value)


# ------------------------------------------------------------------------------------ CZML


def test_czml_samples_position_and_orientation(run, tmp_path):
    from impulso.native import core

    doc = json.loads(run.export("czml", tmp_path / "run.czml").read_text())
    assert [p["id"] for p in doc] == ["document", "spacecraft"] and doc[0]["version"] == "1.0"
    sc = doc[1]
    n = len(run)
    c = run.columns
    assert sc["availability"] == "2026-01-01T00:00:00.000000Z/2026-01-01T00:01:00.000000Z"
    pos = np.array(sc["position"]["cartographicDegrees"]).reshape(-1, 4)
    quat = np.array(sc["orientation"]["unitQuaternion"]).reshape(-1, 5)
    assert (
        len(sc["position"]["cartographicDegrees"]) == 4 * n
        and len(sc["orientation"]["unitQuaternion"]) == 5 * n
    )
    np.testing.assert_array_equal(pos[:, 0], c["t_s"])
    np.testing.assert_array_equal(quat[:, 0], c["t_s"])
    assert sc["position"]["epoch"] == sc["orientation"]["epoch"] == "2026-01-01T00:00:00.000000Z"
    spec = json.dumps(run.problem["earth_orientation"])
    worst_m = worst_axis = 0.0
    for k in range(0, n, 7):
        dcm = np.array(core().dcm_itrf_from_gcrf(spec, run.scenario.duration_s, float(c["t_s"][k])))
        r_itrf = dcm @ [c["x_m"][k], c["y_m"][k], c["z_m"][k]]
        lon, lat, h = pos[k, 1:]
        got = np.array(core().itrf_from_geodetic(math.radians(lat), math.radians(lon), h))
        worst_m = max(worst_m, float(np.linalg.norm(got - r_itrf)))
        # Cesium's (x, y, z, w) turns body vectors into Earth-fixed axes.
        x, y, z, w = quat[k, 1:]
        assert abs(x * x + y * y + z * z + w * w - 1.0) < 1e-9
        want = dcm @ _hamilton_matrix(c["qw"][k], c["qx"][k], c["qy"][k], c["qz"][k])
        worst_axis = max(worst_axis, float(np.abs(_hamilton_matrix(w, x, y, z) - want).max()))
    assert worst_m < 1e-3
    assert worst_axis < 1e-9


def test_every_format_has_a_writer_and_names_the_others_when_unknown(run, tmp_path):
    assert FORMATS == ("oem", "aem", "czml")
    with pytest.raises(ValueError, match="oem, aem, czml"):
        run.export("xml", tmp_path / "x")
    assert not list(tmp_path.iterdir())
