# A 1U CubeSat with eight MEMS cold-gas micro-thrusters.
# Vehicle: CubeSat Design Specification (Cal Poly CDS rev. 13): 100 x 100 x 113.5 mm, at most 1.33 kg.
# Thrusters: 1 mN, Isp 60 s: representative of MEMS butane cold-gas thrusters (0.01-1 mN, Isp 50-75 s).
# Orbit: 500 km circular at the ISS's 51.64° inclination, J2 and gravity gradient; the body starts
# held in LVLH (rate -n about body y, n = 1.106783e-3 rad/s at 500 km).
# Plan: a pitch slew (1+6, 0.2 s), stopped 20 s later (2+5, 0.2 s), then a 60 s along-track burn (1+2).
name: cubesat-1u
duration_s: 300.0
output_step_s: 0.1
spacecraft:
  mass_kg: 1.33
  size_m: [0.1, 0.1, 0.1135]
thrusters:
  layout: cube8
  thrust_N: 0.001
  isp_s: 60.0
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
