# The thesis app's defaults and its worked example (thesis sections 5.2, 5.4.2): thruster 1 for 0.05 s at t = 5 s.
# Values: thesis section 4.5.1 (10 s, 1 N, 1000 km circular equatorial, 5 kg, 0.1 m cube, angles 0).
# The thesis: J. A. Gutiérrez Silva, "Cálculo orbital y de actitud de satélites actuados con
# microimpulsores", Trabajo de Fin de Grado, Universidad de Sevilla, 2024.
name: thesis
duration_s: 10.0
output_step_s: 0.01
spacecraft:
  mass_kg: 5.0
  size_m: [0.1, 0.1, 0.1]
thrusters:
  layout: cube8
  thrust_N: 1.0
  isp_s: null          # the thesis assumes no propellant use
firings:
- {thruster: 1, start_s: 5.0, end_s: 5.05}
orbit:
  circular: {altitude_km: 1000.0, inclination_deg: 0.0, raan_deg: 0.0, arg_latitude_deg: 0.0}
  epoch: '2026-01-01T00:00:00Z'
attitude:
  reference: lvlh
  yaw_deg: 0.0
  pitch_deg: 0.0
  roll_deg: 0.0
  rate_rad_s: [0.0, 0.0, 0.0]
environment:
  gravity: point_mass
  gravity_gradient: true
model:
  attitude: nonlinear
integrator:
  method: dop853
  rtol: 1.0e-10
