import { describe, expect, it } from "vitest";
import { controlForField, formFromScenario, scenarioFromForm, type Scenario } from "./form";

const thesis = {
  name: "thesis",
  duration_s: 10,
  output_step_s: 0.01,
  spacecraft: { mass_kg: 5, size_m: [0.1, 0.1, 0.1], inertia_kgm2: null },
  thrusters: { layout: "cube8", thrust_N: 1, isp_s: null, custom: null },
  firings: [
    { thruster: 1, start_s: 5, end_s: 5.05 },
    { thruster: 1, start_s: 7, end_s: 7.1 },
    { thruster: 6, start_s: 1, end_s: 2 },
  ],
  orbit: { circular: { altitude_km: 1000, inclination_deg: 0, raan_deg: 0, arg_latitude_deg: 0 }, keplerian: null, state: null, epoch: "2026-01-01T00:00:00Z" },
  attitude: { reference: "lvlh", yaw_deg: 0, pitch_deg: 0, roll_deg: 0, rate_rad_s: [0, 0, 0] },
  environment: { gravity: "point_mass", gravity_gradient: true },
  model: { attitude: "nonlinear" },
  integrator: { method: "dop853", rtol: 1e-10, step_s: null, max_step_s: null },
} as unknown as Scenario;

describe("form <-> scenario", () => {
  it("round-trips the thesis scenario", () => {
    const form = formFromScenario(thesis);
    expect(form.values.duration).toBe("10");
    expect(form.values.altitude).toBe("1000");
    expect(form.thrusters[0]).toEqual({ on: true, pulses: [{ start: "5", end: "5.05" }, { start: "7", end: "7.1" }] });
    expect(form.thrusters[5].on).toBe(true);
    expect(form.thrusters[1].on).toBe(false);
    const { scenario, firings } = scenarioFromForm(form, thesis);
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    const s = scenario as any;
    expect(s.firings).toEqual(thesis.firings);
    expect(firings).toEqual([
      { thruster: 1, pulse: 0 },
      { thruster: 1, pulse: 1 },
      { thruster: 6, pulse: 0 },
    ]);
    expect(s.orbit).toEqual({ circular: thesis.orbit!.circular, epoch: "2026-01-01T00:00:00Z" });
    expect(s.spacecraft.inertia_kgm2).toBeNull(); // fields the form does not show pass through
    expect(s.integrator.step_s).toBeUndefined();
  });
  it("sends what the user typed when it is not a number, for the server to name", () => {
    const form = formFromScenario(thesis);
    form.values.mass = "five";
    form.values.duration = "";
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    const s = scenarioFromForm(form, thesis).scenario as any;
    expect(s.spacecraft.mass_kg).toBe("five");
    expect(s.duration_s).toBe("");
  });
  it("a switched-off thruster sends no firing", () => {
    const form = formFromScenario(thesis);
    form.thrusters[0].on = false;
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    const s = scenarioFromForm(form, thesis).scenario as any;
    expect(s.firings).toEqual([{ thruster: 6, start_s: 1, end_s: 2 }]);
  });
  it("an eccentric orbit becomes keplerian elements", () => {
    const form = formFromScenario(thesis);
    form.values.orbitKind = "keplerian";
    form.values.aKm = "7000";
    form.values.ecc = "0.01";
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    const s = scenarioFromForm(form, thesis).scenario as any;
    expect(s.orbit.keplerian).toMatchObject({ a_km: 7000, e: 0.01 });
    expect(s.orbit.circular).toBeUndefined();
  });
  it("a state vector round-trips, and keeps the epoch", () => {
    const st = { r_m: [7000000, 0, 100], v_m_s: [0, 7500, 10] };
    const withState = { ...thesis, orbit: { state: st, epoch: "2026-01-01T00:00:00Z" } } as unknown as Scenario;
    const form = formFromScenario(withState);
    expect(form.values.orbitKind).toBe("state");
    expect([form.values.rx, form.values.vy]).toEqual(["7000000", "7500"]);
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    const s = scenarioFromForm(form, withState).scenario as any;
    expect(s.orbit).toEqual({ state: st, epoch: "2026-01-01T00:00:00Z" });
    expect(controlForField("orbit.state.v_m_s[2]", scenarioFromForm(form, withState), "state")).toEqual({ kind: "field", id: "vz" });
  });
  it("a TLE runs from its own epoch, unless it came with one", () => {
    const lines = [
      "1 25544U 98067A   24153.17509025  .00020162  00000+0  35104-3 0  9990",
      "2 25544  51.6393  34.6631 0005642 260.2910 238.1766 15.50732314456064",
    ];
    const form = formFromScenario(thesis);
    form.values.orbitKind = "tle";
    form.values.tle1 = lines[0] + "  ";
    form.values.tle2 = lines[1];
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    const s = scenarioFromForm(form, thesis).scenario as any;
    expect(s.orbit).toEqual({ tle: lines });
    const past = { ...thesis, orbit: { tle: lines, epoch: "2024-06-02T00:00:00Z" } } as unknown as Scenario;
    const again = formFromScenario(past);
    expect([again.values.orbitKind, again.values.tle1, again.values.tle2]).toEqual(["tle", ...lines]);
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    expect((scenarioFromForm(again, past).scenario as any).orbit).toEqual({ tle: lines, epoch: "2024-06-02T00:00:00Z" });
    const built = scenarioFromForm(again, past);
    expect(controlForField("orbit.tle[1]", built, "tle")).toEqual({ kind: "field", id: "tle2" });
    expect(controlForField("orbit.tle", built, "tle")).toEqual({ kind: "field", id: "tle1" });
  });
});

describe("controlForField (422 messages to controls)", () => {
  const built = scenarioFromForm(formFromScenario(thesis), thesis);
  it.each([
    ["duration_s", { kind: "field", id: "duration" }],
    ["spacecraft.mass_kg", { kind: "field", id: "mass" }],
    ["spacecraft.size_m[1]", { kind: "field", id: "ly" }],
    ["spacecraft.size_m", { kind: "field", id: "lx" }],
    ["orbit.circular.altitude_km", { kind: "field", id: "altitude" }],
    ["orbit.circular.arg_latitude_deg", { kind: "field", id: "position" }],
    ["attitude.rate_rad_s[2]", { kind: "field", id: "rateZ" }],
    ["integrator.step_s", { kind: "field", id: "step" }],
    ["firings[1].end_s", { kind: "pulse", thruster: 1, pulse: 1, end: "end" }],
    ["firings[2].start_s", { kind: "pulse", thruster: 6, pulse: 0, end: "start" }],
    ["firings[0].thruster", { kind: "thruster", thruster: 1 }],
  ])("%s", (path, expected) => {
    expect(controlForField(path, built)).toEqual(expected);
  });
  it("keplerian inclination", () => {
    expect(controlForField("orbit.keplerian.i_deg", built, "keplerian")).toEqual({ kind: "field", id: "inclination" });
  });
});
