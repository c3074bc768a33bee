# A 3U CubeSat that detumbles, holds LVLH and slews 90° in yaw with its own thrusters (closed loop).
# Vehicle: CDS rev. 13 3U: 100 x 100 x 340.5 mm, 4 kg; the cube8 layout at 10 mN, Isp 60 s, valves
# that open for at least 10 ms (the minimum impulse bit).
# Orbit: 500 km circular at 51.64°, J2 and gravity gradient. It starts tumbling at 10°/s per axis.
# Control at 10 Hz, quaternion-feedback PD at 0.016 Hz bandwidth (docs/control.md): detumble, hold
# LVLH from 60 s, slew to yaw 90° at 1.5°/s from 150 s and hold it there.
name: cubesat-3u-control
duration_s: 400.0
output_step_s: 0.5
spacecraft:
  mass_kg: 4.0
  size_m: [0.1, 0.1, 0.34]
thrusters:
  layout: cube8
  thrust_N: 0.01
  isp_s: 60.0
  min_on_time_s: 0.01
orbit:
  circular: {altitude_km: 500.0, inclination_deg: 51.64, raan_deg: 0.0, arg_latitude_deg: 0.0}
  epoch: '2026-01-01T00:00:00Z'
attitude:
  reference: lvlh
  yaw_deg: 0.0
  pitch_deg: 0.0
  roll_deg: 0.0
  rate_rad_s: [0.1745, -0.1745, 0.1745]
environment:
  gravity: {zonal: 2}
  gravity_gradient: true
model:
  attitude: nonlinear
integrator:
  method: dop853
  rtol: 1.0e-10
control:
  rate_hz: 10.0
  law: pd
  gains: {bandwidth_hz: 0.016, damping: 0.9}
  modes:
  - {at_s: 0.0, mode: detumble}
  - {at_s: 60.0, mode: hold, reference: lvlh, yaw_deg: 0.0, pitch_deg: 0.0, roll_deg: 0.0}
  - {at_s: 150.0, mode: slew, reference: lvlh, yaw_deg: 90.0, pitch_deg: 0.0, roll_deg: 0.0, max_rate_deg_s: 1.5}
