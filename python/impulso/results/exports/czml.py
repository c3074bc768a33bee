"""CZML (Cesium Language, https://github.com/AnalyticalGraphicsInc/czml-writer/wiki): the run as
a document packet and one spacecraft packet that Cesium plays back.

- `position`: `cartographicDegrees` [t, lon, lat, h, ...] from the run's WGS84 geodetic columns
  (the ITRF position: what Cesium draws, with no inertial-to-fixed model of its own in between;
  Cesium's INERTIAL frame needs its IAU 2006 tables loaded or falls back to TEME, tens of km off).
- `orientation`: `unitQuaternion` [t, x, y, z, w, ...], scalar LAST, and relative to the
  Earth-fixed axes (Cesium's Entity.orientation is "in respect to Earth-fixed-Earth-centered",
  its Matrix3.fromQuaternion the Hamilton rotation matrix): the quaternion turning body vectors
  into the ITRF, q_itrf←b = q_itrf←gcrf ⊗ q_gcrf←b, with C_itrf←gcrf the core's own
  (docs/models.md, "Time and Earth orientation").
- sample times: seconds after `epoch` (the scenario's UTC epoch); Cesium adds them in TAI, as the
  run counts them, so they stay right across a leap second.
"""

from __future__ import annotations

import json
from typing import TextIO

import numpy as np

from impulso.native import core
from impulso.results.exports import kvn, utc

DEG_DECIMALS = 10  # 1e-10 deg: 0.01 mm on the ground
HEIGHT_DECIMALS = 4  # m
QUATERNION_DECIMALS = 10


def quaternion_from_dcm(m: np.ndarray) -> np.ndarray:
    """Hamilton (w, x, y, z), w ≥ 0, whose rotation matrix is `m` (n×3×3): Shepperd's method
    (largest of the four diagonal combinations first, for precision)."""
    m = np.asarray(m, dtype=float).reshape(-1, 3, 3)
    tr = np.trace(m, axis1=1, axis2=2)
    cand = np.stack([tr, m[:, 0, 0], m[:, 1, 1], m[:, 2, 2]], axis=1)
    pick = np.argmax(cand, axis=1)
    q = np.empty((len(m), 4))
    for k in range(len(m)):
        a = m[k]
        i = pick[k]
        if i == 0:
            w = 0.5 * np.sqrt(1.0 + tr[k])
            q[k] = (
                w,
                (a[2, 1] - a[1, 2]) / (4 * w),
                (a[0, 2] - a[2, 0]) / (4 * w),
                (a[1, 0] - a[0, 1]) / (4 * w),
            )
        elif i == 1:
            x = 0.5 * np.sqrt(1.0 + a[0, 0] - a[1, 1] - a[2, 2])
            q[k] = (
                (a[2, 1] - a[1, 2]) / (4 * x),
                x,
                (a[0, 1] + a[1, 0]) / (4 * x),
                (a[0, 2] + a[2, 0]) / (4 * x),
            )
        elif i == 2:
            y = 0.5 * np.sqrt(1.0 - a[0, 0] + a[1, 1] - a[2, 2])
            q[k] = (
                (a[0, 2] - a[2, 0]) / (4 * y),
                (a[0, 1] + a[1, 0]) / (4 * y),
                y,
                (a[1, 2] + a[2, 1]) / (4 * y),
            )
        else:
            z = 0.5 * np.sqrt(1.0 - a[0, 0] - a[1, 1] + a[2, 2])
            q[k] = (
                (a[1, 0] - a[0, 1]) / (4 * z),
                (a[0, 2] + a[2, 0]) / (4 * z),
                (a[1, 2] + a[2, 1]) / (4 * z),
                z,
            )
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    return q


def hamilton_product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise a ⊗ b of (n, 4) scalar-first quaternions."""
    aw, ax, ay, az = a.T
    bw, bx, by, bz = b.T
    return np.column_stack(
        [
            aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
        ]
    )


def dcm_itrf_from_gcrf(result) -> np.ndarray:
    """C_itrf←gcrf at each row, from the Earth orientation table the run itself used."""
    spec = json.dumps(result.problem["earth_orientation"])
    duration = float(result.scenario.duration_s)
    return np.array(
        [core().dcm_itrf_from_gcrf(spec, duration, float(t)) for t in result.columns["t_s"]]
    )


def q_itrf_from_b(result) -> np.ndarray:
    c = result.columns
    q_gcrf_from_b = np.column_stack([c["qw"], c["qx"], c["qy"], c["qz"]])
    return hamilton_product(quaternion_from_dcm(dcm_itrf_from_gcrf(result)), q_gcrf_from_b)


def document(result) -> list[dict]:
    """The CZML packets (a list of dicts, JSON-ready)."""
    c = result.columns
    s = result.scenario
    t = np.asarray(c["t_s"], dtype=float)
    start, stop = utc.utc_strings(s.orbit.epoch, [t[0], t[-1]])
    epoch = utc.utc_strings(s.orbit.epoch, [0.0])[0] + "Z"
    start, stop = start + "Z", stop + "Z"
    name = kvn.value_text(s.name)
    position: list[float] = []
    for k in range(len(t)):
        position += [
            float(t[k]),
            round(float(c["lon_deg"][k]), DEG_DECIMALS),
            round(float(c["lat_deg"][k]), DEG_DECIMALS),
            round(float(c["height_m"][k]), HEIGHT_DECIMALS),
        ]
    q = q_itrf_from_b(result)
    orientation: list[float] = []
    for k in range(len(t)):
        w, x, y, z = (round(float(v), QUATERNION_DECIMALS) for v in q[k])
        orientation += [float(t[k]), x, y, z, w]  # Cesium: x, y, z, w
    span = float(t[-1] - t[0])
    return [
        {
            "id": "document",
            "name": name,
            "version": "1.0",
            "clock": {
                "interval": f"{start}/{stop}",
                "currentTime": start,
                "multiplier": max(1.0, round(span / 60.0)),
                "range": "LOOP_STOP",
                "step": "SYSTEM_CLOCK_MULTIPLIER",
            },
        },
        {
            "id": "spacecraft",
            "name": name,
            "description": "impulso run: WGS84 position from the ITRF; orientation body to Earth-fixed axes.",
            "availability": f"{start}/{stop}",
            "position": {
                "epoch": epoch,
                "interpolationAlgorithm": "LAGRANGE",
                "interpolationDegree": 5,
                "cartographicDegrees": position,
            },
            "orientation": {
                "epoch": epoch,
                "interpolationAlgorithm": "LINEAR",
                "interpolationDegree": 1,
                "unitQuaternion": orientation,
            },
            "point": {"pixelSize": 8, "color": {"rgba": [255, 200, 0, 255]}},
            "label": {
                "text": name,
                "pixelOffset": {"cartesian2": [12, 0]},
                "horizontalOrigin": "LEFT",
                "scale": 0.5,
            },
            "path": {
                "show": True,
                "width": 2,
                "leadTime": 0,
                "trailTime": span,
                "resolution": 60,
                "material": {"solidColor": {"color": {"rgba": [255, 200, 0, 200]}}},
            },
        },
    ]


def write_czml(result, stream: TextIO, **_) -> None:
    json.dump(document(result), stream, allow_nan=False, separators=(",", ":"))
    stream.write("\n")
