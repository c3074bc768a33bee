"""The output-row limit and the round step offered to fit it."""

from __future__ import annotations

import pytest

from impulso.scenario.output_rows import MAX_OUTPUT_ROWS, fitting_step, output_rows, too_many_rows


@pytest.mark.parametrize(
    "duration_s", [10.0, 2000.0, 2000.02, 86400.0, 7 * 86400.0, 30 * 86400.0, 123.456]
)
def test_fitting_step_is_the_smallest_round_step_that_fits(duration_s):
    step = fitting_step(duration_s)
    assert output_rows(duration_s, step) <= MAX_OUTPUT_ROWS
    mantissa = float(f"{step:e}".split("e")[0])
    assert mantissa in (1.0, 2.0, 5.0)
    smaller = {1.0: step / 2, 2.0: step / 2, 5.0: step * 2 / 5}[mantissa]
    assert output_rows(duration_s, smaller) > MAX_OUTPUT_ROWS or smaller < 1e-6


def test_rows_count_both_ends_and_a_short_last_step():
    assert output_rows(10.0, 0.01) == 1001
    assert output_rows(10.0, 3.0) == 5  # 0 3 6 9 10


def test_the_limit_is_inclusive():
    assert output_rows(1999.99, 0.01) == MAX_OUTPUT_ROWS and too_many_rows(1999.99, 0.01) is None
    rule = too_many_rows(2000.0, 0.01)
    assert (
        rule is not None
        and rule.code == "output_rows"
        and rule.params["rows"] == MAX_OUTPUT_ROWS + 1
    )
