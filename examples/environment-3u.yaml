# A 3U CubeSat with two deployed panels over an orbit at 500 km with every force of the real
# environment on (docs/environment.md), tumbling slowly: what drag, sunlight and the geomagnetic
# field do to its attitude and orbit.
#   impulso run examples/environment-3u.yaml --out out/env
name: 3U with panels, real environment
duration_s: 5700.0
output_step_s: 10.0
spacecraft:
  mass_kg: 4.0
  size_m: [0.1, 0.1, 0.34]
  surface: {cd: 2.2, specular: 0.1, diffuse: 0.2}
  facets:
    - {area_m2: 0.03, normal_b: [0, 1, 0], centre_m: [0, 0.2, 0], cd: 2.2, specular: 0.05, diffuse: 0.1}
    - {area_m2: 0.03, normal_b: [0, -1, 0], centre_m: [0, -0.2, 0], cd: 2.2, specular: 0.05, diffuse: 0.1}
orbit:
  epoch: 2026-03-20T00:00:00Z
  circular: {altitude_km: 500.0, inclination_deg: 97.4}
attitude:
  reference: lvlh
  rate_rad_s: [0.001, 0.002, -0.001]
environment:
  gravity: {field: egm2008, degree: 20, order: 20}
  gravity_gradient: true
  third_bodies: [sun, moon]
  drag:
    atmosphere: nrlmsise00
    space_weather: {f107: 150, f107a: 150, ap: 15}
    shape: facets
  srp: {shape: facets, shadow: conical}
  magnetic: {model: igrf, residual_dipole_A_m2: [0.0, 0.0, 0.02]}
model:
  attitude: nonlinear
integrator:
  method: dop853
  rtol: 1.0e-10
output:
  forces: true
