# Opposite pair (thesis Figs. 36-38): 1+6 turn the vehicle in pitch only with no net force; 2+5 stop the turn.
# Thesis section 4.5.1: its Simulink experiments, with its app's defaults (see thesis.yaml).
name: thesis-opposite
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
- {thruster: 1, start_s: 2.0, end_s: 2.05}
- {thruster: 6, start_s: 2.0, end_s: 2.05}
- {thruster: 2, start_s: 3.0, end_s: 3.05}
- {thruster: 5, start_s: 3.0, end_s: 3.05}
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
