# A 3U CubeSat with four custom thrusters on its -z face, canted 10° outward (the layout of many
# CubeSat cold-gas modules), on a slightly eccentric orbit. Thrusters 1+3 (and 2+4) are opposite
# corners: fired together they push along +z with no torque; 1 alone also tilts the vehicle.
name: custom-thrusters-3u
duration_s: 120.0
output_step_s: 0.1
spacecraft:
  mass_kg: 4.0
  size_m: [0.1, 0.1, 0.34]
thrusters:
  custom:
  - {id: 1, position_m: [0.04, 0.04, -0.17], direction: [-0.1228, -0.1228, 0.9848], thrust_N: 0.01, isp_s: 40}
  - {id: 2, position_m: [-0.04, 0.04, -0.17], direction: [0.1228, -0.1228, 0.9848], thrust_N: 0.01, isp_s: 40}
  - {id: 3, position_m: [-0.04, -0.04, -0.17], direction: [0.1228, 0.1228, 0.9848], thrust_N: 0.01, isp_s: 40}
  - {id: 4, position_m: [0.04, -0.04, -0.17], direction: [-0.1228, 0.1228, 0.9848], thrust_N: 0.01, isp_s: 40}
firings:
- {thruster: 1, start_s: 10.0, end_s: 40.0}
- {thruster: 3, start_s: 10.0, end_s: 40.0}
- {thruster: 1, start_s: 60.0, end_s: 61.0}
orbit:
  keplerian: {a_km: 6978.137, e: 0.001, i_deg: 97.8, raan_deg: 30.0, argp_deg: 90.0, nu_deg: 0.0}
  epoch: '2026-03-20T12:00:00Z'
attitude:
  reference: lvlh
  pitch_deg: 90.0      # body +z along the velocity: the thrusters push along-track
  rate_rad_s: [0.0, 0.0, 0.0]
environment:
  gravity: {zonal: 4}
  gravity_gradient: true
model:
  attitude: nonlinear
integrator:
  method: dop853
  rtol: 1.0e-10
