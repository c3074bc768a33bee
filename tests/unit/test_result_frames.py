"""A run's time series in pandas, polars and xarray: the same values, units from the names; and
Result.plot's panels drawn from the same columns."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from impulso.errors import MissingExtraError
from impulso.results import COLUMNS, CONTROL_COLUMNS
from impulso.results.column_units import unit_of


def _same(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True)


def test_pandas_polars_and_xarray_hold_the_same_values(preset_result):
    res = preset_result("thesis")
    pd_df, pl_df, ds = res.to_pandas(), res.to_polars(), res.to_xarray()
    assert list(pd_df.columns) == list(pl_df.columns) == list(COLUMNS)
    assert _same(ds["t_s"].values, res["t_s"]) and ds.sizes["t_s"] == len(res)
    for c in COLUMNS:
        assert _same(pd_df[c].to_numpy(), res[c]), c
        assert _same(pl_df[c].to_numpy(), res[c]), c
        if c != "t_s":
            assert _same(ds[c].values, res[c]), c
            assert ds[c].dims == ("t_s",)
    # And across them: xarray's own table and polars' pandas are pandas' table.
    back = ds.to_dataframe().reset_index()[list(COLUMNS)]
    assert all(_same(back[c].to_numpy(), pd_df[c].to_numpy()) for c in COLUMNS)
    assert pl_df.to_pandas().equals(pd_df)


def test_xarray_units_come_from_the_column_names(preset_result):
    ds = preset_result("thesis").to_xarray()
    expected = {
        "t_s": "s",
        "x_m": "m",
        "vx_m_s": "m/s",
        "wx_rad_s": "rad/s",
        "roll_deg": "deg",
        "mass_kg": "kg",
        "e": "1",
        "qw": "1",
        "a_m": "m",
        "speed_m_s": "m/s",
    }
    for name, unit in expected.items():
        assert (ds[name].attrs if name != "t_s" else ds.t_s.attrs)["units"] == unit, name
    assert (
        "units" not in ds["thrusters_on"].attrs
        and "thruster k" in ds["thrusters_on"].attrs["description"]
    )


def test_every_column_but_the_coded_ones_has_a_unit():
    assert [c for c in (*COLUMNS, *CONTROL_COLUMNS) if unit_of(c) is None] == [
        "thrusters_on",
        "mode",
    ]
    assert unit_of("torque_cmd_x_N_m") == "N m" and unit_of("force_given_x_N") == "N"
    assert unit_of("rate_error_deg_s") == "deg/s" and unit_of("energy_J_kg") == "J/kg"


def test_a_missing_extra_names_it(preset_result, monkeypatch):
    res = preset_result("thesis")
    for module, method in (("polars", res.to_polars), ("xarray", res.to_xarray)):
        monkeypatch.setitem(sys.modules, module, None)  # import fails as if not installed
        with pytest.raises(MissingExtraError, match=rf"pip install 'impulso\[{module}\]'"):
            method()


@pytest.mark.parametrize("kind, panels", [("rates", 1), ("angles", 1), ("orbit", 2)])
def test_plot_draws_the_columns_of_its_panel(preset_result, kind, panels):
    res = preset_result("thesis")
    fig = res.plot(kind)
    axes = [a for a in fig.axes if a.lines]
    assert len(axes) == panels
    y = axes[0].lines[0].get_ydata()
    first = {
        "rates": np.degrees(res["wx_rad_s"]),
        "angles": res["roll_deg"],
        "orbit": res["radius_m"] - res["radius_m"][0],
    }[kind]
    np.testing.assert_array_equal(y, first)
    assert any(c.get_label() == "firing" for c in axes[0].collections)  # the pulse shaded


def test_plot_control_needs_a_controlled_run(preset_result):
    with pytest.raises(ValueError, match="control"):
        preset_result("thesis").plot("control")
    with pytest.raises(ValueError, match="one of rates, angles, orbit, control"):
        preset_result("thesis").plot("thrust")
    fig = preset_result("cubesat-3u-control").plot("control")
    torque_ax, error_ax = fig.axes[:2]
    res = preset_result("cubesat-3u-control")
    np.testing.assert_allclose(
        torque_ax.lines[0].get_ydata() * 1e-3,
        res["torque_cmd_x_N_m"][: len(torque_ax.lines[0].get_ydata())],
    )
    assert error_ax.get_yscale() == "log"


def test_a_comparison_displays_its_largest_differences(preset_result):
    import impulso

    cmp = impulso.compare(impulso.presets.get("thesis-single"), "thesis_linear")
    html = cmp._repr_html_()
    m = cmp.max_abs()
    assert (
        html.startswith("<table>")
        and f"{m['roll_deg']:.4g} deg" in html
        and "thesis_linear − nonlinear" in html
    )
