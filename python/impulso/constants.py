"""Default physical constants (docs/conventions.md, "Units and constants"), the same values as
`impulso-core`'s `constants.rs`.

The Python layer needs them to validate a scenario (is the orbit above the surface?) and to
compile it (circular speed); the compiled problem carries its own copies to the core.
"""

MU_EARTH = 3.986004418e14  # m³/s², EGM96
R_EARTH = 6378137.0  # m, equatorial radius
J_EARTH = (1.08262668e-3, -2.53265649e-6, -1.61962159e-6, -2.27296083e-7, 5.40681239e-7)  # J2..J6
OMEGA_EARTH = 7.2921159e-5  # rad/s
G0 = 9.80665  # m/s², standard gravity for Isp

# The thesis's value (its section 2.7.1: 398600.4 km³/s²), used only to reproduce its published formulas.
MU_EARTH_THESIS = 3.986004e14
