# A 3U CubeSat (long axis along body z) with eight cold-gas thrusters.
# Vehicle: CDS rev. 13 3U: 100 x 100 x 340.5 mm, at most 4 kg.
# Thrusters: 10 mN, Isp 40 s: representative of R-236fa cold-gas CubeSat systems (10-25 mN, Isp about 40 s).
# Orbit: 500 km circular at the ISS's 51.64° inclination, J2 and gravity gradient; the body starts
# held in LVLH (rate -n about body y, n = 1.106783e-3 rad/s at 500 km).
# Plan: a pitch slew (1+6, 0.2 s), stopped 20 s later (2+5, 0.2 s), then a 60 s along-track burn (1+2).
name: cubesat-3u
duration_s: 300.0
output_step_s: 0.1
spacecraft:
  mass_kg: 4.0
  size_m: [0.1, 0.1, 0.34]
thrusters:
  layout: cube8
  thrust_N: 0.01
  isp_s: 40.0
firings:
- {thruster: 1, start_s: 10.0, end_s: 10.2}
- {thruster: 6, start_s: 10.0, end_s: 10.2}
- {thruster: 2, start_s: 30.0, end_s: 30.2}
- {thruster: 5, start_s: 30.0, end_s: 30.2}
- {thruster: 1, start_s: 60.0, end_s: 120.0}
- {thruster: 2, start_s: 60.0, end_s: 120.0}
orbit:
  circular: {altitude_km: 500.0, inclination_deg: 51.64, raan_deg: 0.0, arg_latitude_deg: 0.0}
  epoch: '2026-01-01T00:00:00Z'
attitude:
  reference: lvlh
  yaw_deg: 0.0
  pitch_deg: 0.0
  roll_deg: 0.0
  rate_rad_s: [0.0, -1.106783e-3, 0.0]
environment:
  gravity: {zonal: 2}
  gravity_gradient: true
model:
  attitude: nonlinear
integrator:
  method: dop853
  rtol: 1.0e-10
