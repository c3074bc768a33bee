# One day of a 6U on a sun-synchronous orbit (i = 97.8° at 600 km): J2 turns the orbit plane
# eastward by about 0.9856°/day to follow the Sun. No firings; output once a minute.
name: sun-synchronous-day
duration_s: 86400.0
output_step_s: 60.0
spacecraft:
  mass_kg: 10.0
  size_m: [0.1, 0.2263, 0.366]
orbit:
  circular: {altitude_km: 600.0, inclination_deg: 97.8, raan_deg: 0.0, arg_latitude_deg: 0.0}
attitude:
  reference: lvlh
  rate_rad_s: [0.0, -1.0e-3, 0.0]
environment:
  gravity: {zonal: 2}
  gravity_gradient: true
