"""The orbit after an impulse at radius r (docs/models.md, "The post-impulse orbit"): the
thesis's calculator, corrected.

Inputs are the radius and speed before the impulse, the impulse's magnitude and its angle χ to
the velocity, in the orbit plane (χ > 0 tilts the velocity away from the Earth). The initial
orbit is taken as circular at r (flight-path angle 0), as in the thesis (sections 2.7, 4.4.3).

    Vf = sqrt(V0² + ΔV² + 2 V0 ΔV cos χ)
    γ  = atan2(ΔV sin χ, V0 + ΔV cos χ)       new flight-path angle (the thesis's α)
    ε  = Vf²/2 − μ/r,  a = −μ/(2ε),  h = r Vf cos γ,  e = sqrt(1 + 2 ε h²/μ²)

`e` is evaluated in the algebraically identical form e = |(p/r − 1, v_r h/μ)| (with p = h²/μ),
which has no cancellation when ΔV is tiny. An e ≥ 1 result is an escape: it is reported as such
(no apoapsis, no period), not an error.

`thesis_published=True` reproduces the formulas as printed (thesis eqs. 2-38 to 4-47), to show what
they got wrong: μ = 398600.4 km³/s², α = atan(…) (loses the quadrant), h = r Vf cos χ (should be
cos γ), and e = 1 + 2 ε h²/μ² (missing the square root: it yields e²).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from impulso.constants import MU_EARTH, MU_EARTH_THESIS, R_EARTH


@dataclass(frozen=True)
class PostImpulseOrbit:
    formulas: str  # "corrected" or "thesis_published"
    mu_m3_s2: float
    r_m: float
    v0_m_s: float
    dv_m_s: float
    chi_deg: float
    vf_m_s: float
    gamma_deg: float  # flight-path angle just after the impulse
    energy_J_kg: float
    a_m: float  # negative for a hyperbola, inf for a parabola
    delta_a_m: float  # against the initial orbit's semi-major axis (nan when escaping)
    h_m2_s: float
    e: float
    kind: str  # elliptic, parabolic, hyperbolic
    escape: bool
    apoapsis_radius_m: float  # inf when escaping
    periapsis_radius_m: float
    apogee_altitude_m: float
    perigee_altitude_m: float
    period_s: float  # inf when escaping

    def to_dict(self) -> dict:
        """JSON-ready: infinities become None."""
        out = {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in asdict(self).items()
        }
        out["note"] = self.note
        return out

    @property
    def note(self) -> str:
        if self.escape:
            return f"escape: e = {self.e:.6g} >= 1, the vehicle leaves on a {self.kind} trajectory"
        return ""


def _kind(e: float) -> str:
    if abs(e - 1.0) <= 1e-12:
        return "parabolic"
    return "hyperbolic" if e > 1.0 else "elliptic"


def post_impulse_orbit(
    r_m: float,
    dv_m_s: float,
    chi_rad: float = 0.0,
    *,
    v0_m_s: float | None = None,
    mu: float | None = None,
    body_radius_m: float = R_EARTH,
    thesis_published: bool = False,
) -> PostImpulseOrbit:
    """The osculating orbit right after an impulse `dv_m_s` at angle `chi_rad` to the velocity.

    `v0_m_s` defaults to the circular speed sqrt(mu/r); `mu` to docs/conventions.md's value (or the thesis's
    when `thesis_published`)."""
    if not (r_m > 0 and math.isfinite(r_m)):
        raise ValueError("r_m must be a positive finite number")
    if not (dv_m_s >= 0 and math.isfinite(dv_m_s)):
        raise ValueError("dv_m_s must be a finite number >= 0")
    mu = mu if mu is not None else (MU_EARTH_THESIS if thesis_published else MU_EARTH)
    v0 = v0_m_s if v0_m_s is not None else math.sqrt(mu / r_m)
    dv, chi = dv_m_s, chi_rad
    vf = math.sqrt(v0 * v0 + dv * dv + 2 * v0 * dv * math.cos(chi))
    energy = vf * vf / 2 - mu / r_m
    a = -mu / (2 * energy) if energy != 0 else math.inf
    energy0 = v0 * v0 / 2 - mu / r_m
    a0 = -mu / (2 * energy0) if energy0 != 0 else math.inf

    if thesis_published:
        gamma = math.atan(dv * math.sin(chi) / (v0 + dv * math.cos(chi)))
        h = r_m * vf * math.cos(chi)
        e = 1 + 2 * energy * h * h / (mu * mu)
        e = abs(e)  # as printed it can round below 0; its size is what the app displayed
        ra, rp = a * (1 + e), a * (1 - e)
    else:
        gamma = math.atan2(dv * math.sin(chi), v0 + dv * math.cos(chi))
        h = r_m * vf * math.cos(gamma)
        v_r, v_t = vf * math.sin(gamma), vf * math.cos(gamma)
        # e cos ν = p/r − 1 = (r v_t² − μ)/μ,  e sin ν = v_r h/μ  (same e as sqrt(1 + 2εh²/μ²))
        e = math.hypot((r_m * v_t * v_t - mu) / mu, v_r * h / mu)
        # a(1 ± e) for an ellipse; p/(1 + e) holds for every conic.
        ra, rp = (a * (1 + e), a * (1 - e)) if e < 1 else (math.inf, h * h / mu / (1 + e))
    kind = _kind(e)
    escape = kind != "elliptic"
    if escape:
        ra = math.inf
    period = 2 * math.pi * math.sqrt(a**3 / mu) if not escape and a > 0 else math.inf
    return PostImpulseOrbit(
        formulas="thesis_published" if thesis_published else "corrected",
        mu_m3_s2=mu,
        r_m=r_m,
        v0_m_s=v0,
        dv_m_s=dv,
        chi_deg=math.degrees(chi),
        vf_m_s=vf,
        gamma_deg=math.degrees(gamma),
        energy_J_kg=energy,
        a_m=a,
        delta_a_m=a - a0 if not escape else math.nan,
        h_m2_s=h,
        e=e,
        kind=kind,
        escape=escape,
        apoapsis_radius_m=ra,
        periapsis_radius_m=rp,
        apogee_altitude_m=ra - body_radius_m,
        perigee_altitude_m=rp - body_radius_m,
        period_s=period,
    )


def from_altitude(
    altitude_m: float, dv_m_s: float, chi_rad: float = 0.0, *, thesis_published: bool = False
) -> PostImpulseOrbit:
    """The thesis app's case: an impulse on a circular orbit at `altitude_m` above R_E."""
    return post_impulse_orbit(
        R_EARTH + altitude_m, dv_m_s, chi_rad, thesis_published=thesis_published
    )
