"""CelesTrak's CSSI space-weather file into the core's `space_weather.table`
(python/impulso/environment/space_weather.py), and what the core reads from it at a time
(crates/impulso-core/src/environment/space_weather.rs): the previous day's observed F10.7, the
centred 81-day average and the seven-element Ap history. The file is an excerpt of
SpaceWeather-All-v1.2.txt (tests/data/reference/README.md): 2026-01-15 to 2026-03-15 observed,
then 45 days predicted."""

import json
from pathlib import Path

import pytest

from impulso.environment.space_weather import (
    SpaceWeatherError,
    parse_space_weather,
    read_space_weather,
)
from impulso.errors import ImpulsoError

EXCERPT = Path(__file__).parents[1] / "data" / "reference" / "SpaceWeather-excerpt-v1.2.txt"
MJD_2026_03_14 = 61113


def _text():
    return EXCERPT.read_text()


def test_the_daily_sections_are_read_in_order():
    sw = read_space_weather(EXCERPT)
    assert sw.first_mjd == MJD_2026_03_14 - 58  # 2026-01-15
    assert len(sw.ap) == 60 + 45 and sw.ap_3h.shape == (105, 8)
    assert sw.first_predicted_mjd == MJD_2026_03_14 + 2
    k = MJD_2026_03_14 - sw.first_mjd
    # 2026 03 14 ... Ap 80 67 39 32 48 22 12 22, daily 40, observed F10.7 111.6, centred 126.4
    assert sw.ap_3h[k].tolist() == [80, 67, 39, 32, 48, 22, 12, 22]
    assert (sw.ap[k], sw.f107[k], sw.f107a[k]) == (40.0, 111.6, 126.4)
    assert read_space_weather(EXCERPT) is sw  # parsed once per version of the file


def test_the_core_reads_the_previous_day_and_the_ap_history():
    from impulso.native import core

    sw = read_space_weather(EXCERPT)
    epoch = MJD_2026_03_14 + 4.5 / 24.0  # 04:30 UTC, the second 3-hour interval
    spec = sw.table_spec(epoch, epoch + 1.0)
    assert spec["table"]["first_mjd"] == MJD_2026_03_14 - 3
    f107, f107a, ap, history = core().space_weather_at(json.dumps(spec), epoch, 86400.0, 0.0)
    assert history and f107 == 120.3 and f107a == 126.4  # 2026-03-13's flux, the 14th's average
    # daily; 03-14 interval 1, 0; 03-13 intervals 7, 6; means of the eight before each (by hand
    # from the file's lines of 03-11, 03-12 and 03-13)
    assert ap == [
        40.0,
        67.0,
        80.0,
        67.0,
        15.0,
        (18 + 27 + 9 + 32 + 6 + 9 + 7 + 5) / 8,
        (9 + 9 + 5 + 4 + 7 + 7 + 6 + 6) / 8,
    ]
    # a day on: 03-15 23:00 reads 03-15 interval 7 (22), its daily Ap (16) and 03-14's flux
    f107, _, ap, _ = core().space_weather_at(
        json.dumps(spec), epoch, 86400.0, 86400.0 + 18.5 * 3600.0
    )
    assert (f107, ap[0], ap[1]) == (111.6, 16.0, 22.0)


def test_a_run_outside_the_file_is_refused_naming_it():
    sw = read_space_weather(EXCERPT)
    with pytest.raises(
        SpaceWeatherError,
        match=r"SpaceWeather-excerpt-v1.2.txt: covers 2026-01-15 to 2026-04-29 .* needs 2026-01-13",
    ):
        sw.table_spec(MJD_2026_03_14 - 57, MJD_2026_03_14)
    with pytest.raises(SpaceWeatherError, match="needs 2026-03-11 to 2026-04-30"):
        sw.table_spec(MJD_2026_03_14, MJD_2026_03_14 + 47.5)
    assert sw.covers(MJD_2026_03_14, MJD_2026_03_14 + 46.9)


def _broken(old: str, new: str) -> str:
    text = _text()
    assert old in text
    return text.replace(old, new, 1)


def _line(start: str) -> str:
    return next(line for line in _text().splitlines() if line.startswith(start))


LINE_0314 = "2026 03 14 2626 18 60 57 47 43 50 37 27 37 357  80  67  39  32  48  22  12  22  40"


@pytest.mark.parametrize(
    ("text", "rule"),
    [
        (lambda: "DATATYPE Other\n", r"x.txt: line 1: is not a CSSI space-weather file"),
        (
            lambda: _broken(_line(LINE_0314), LINE_0314[:40]),
            r"x.txt: line 82: is 39 characters long; a daily line of the CSSI format has 130",
        ),
        (
            lambda: _broken(LINE_0314, LINE_0314.replace(" 80  67", " 80  x7")),
            r"x.txt: line 82: Ap2 \(columns 51-54\) must be a number \(got 'x7'\)",
        ),
        (
            lambda: _broken(LINE_0314, LINE_0314.replace(" 80  67", " 80 467")),
            r"x.txt: line 82: Ap2 is 467; ap is between 0 and 400",
        ),
        (
            lambda: _broken(LINE_0314, LINE_0314.replace("2026 03 14", "2026 03 16")),
            r"x.txt: line 82: the days must follow one another: 2026-03-13 is followed by 2026-03-16",
        ),
        (
            lambda: _broken(LINE_0314, LINE_0314.replace("2026 03 14", "2026 02 30")),
            r"x.txt: line 82: 2026-02-30 is not a date",
        ),
        (
            lambda: _broken(" 111.6 126.4", "   0.0 126.4"),
            r"x.txt: line 82: the observed F10.7 is 0 sfu; it must be greater than 0",
        ),
        (
            lambda: _broken("NUM_OBSERVED_POINTS 60", "NUM_OBSERVED_POINTS 61"),
            r"x.txt: NUM_OBSERVED_POINTS says 61 lines; the section OBSERVED has 60",
        ),
        (
            lambda: _broken("END DAILY_PREDICTED", ""),
            r"x.txt: line \d+: BEGIN MONTHLY_PREDICTED inside the section DAILY_PREDICTED",
        ),
        (
            lambda: "DATATYPE CssiSpaceWeather\nVERSION 1.2\n",
            r"x.txt: has no OBSERVED or DAILY_PREDICTED lines",
        ),
    ],
)
def test_a_malformed_file_names_the_line_and_the_rule(text, rule):
    with pytest.raises(SpaceWeatherError, match=rule) as e:
        parse_space_weather(text(), "x.txt")
    assert isinstance(e.value, ImpulsoError) and isinstance(e.value, ValueError)


def test_files_that_cannot_be_read(tmp_path):
    with pytest.raises(SpaceWeatherError, match=r"nope.txt: no such file"):
        read_space_weather(tmp_path / "nope.txt")
    with pytest.raises(SpaceWeatherError, match="is not a file"):
        read_space_weather(tmp_path)
    binary = tmp_path / "b.txt"
    binary.write_bytes(b"DATATYPE CssiSpaceWeather\n\xff\xfe")
    with pytest.raises(SpaceWeatherError, match="is not a text file"):
        read_space_weather(binary)
