# A 3U CubeSat released at 400 km from the ISS's inclination: how long until it reenters?
#   impulso lifetime examples/lifetime-3u.yaml --out out/lifetime
name: 3U from 400 km
spacecraft:
  mass_kg: 4.0
  size_m: [0.1, 0.1, 0.34]
orbit:
  epoch: 2026-03-20T00:00:00Z
  circular: {altitude_km: 400.0, inclination_deg: 51.6}
environment:
  gravity: {field: egm2008, degree: 2, order: 0}
  drag:
    atmosphere: nrlmsise00
    space_weather: {f107: 150, f107a: 150, ap: 15}
    # Tumbling: the mean cross-section of the 0.1 x 0.1 x 0.34 m box is a quarter of its area.
    shape: {cannonball: {area_m2: 0.039, cd: 2.2}}
model:
  attitude: none
integrator:
  method: dop853
  rtol: 1.0e-9
