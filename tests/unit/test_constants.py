"""The Python layer's constants (used before the core is loaded) are the core's."""

from impulso import _core, constants


def test_constants_match_the_core():
    assert constants.MU_EARTH == _core.MU_EARTH
    assert constants.R_EARTH == _core.R_EARTH
    assert list(constants.J_EARTH) == list(_core.J_EARTH)
    assert constants.OMEGA_EARTH == _core.OMEGA_EARTH
    assert constants.G0 == _core.G0
