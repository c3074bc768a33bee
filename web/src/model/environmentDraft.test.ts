import { describe, expect, it } from "vitest";
import { DEFAULT_ENVIRONMENT, applyEnvironment, environmentDraft, newPanel } from "./environmentDraft";
import { formFromScenario, scenarioFromForm, type Scenario } from "./form";
import { scenarioDiff } from "./scenarioDiff";

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Json = any;

/** what the page sends for a loaded scenario the user did not touch */
function roundTrip(sc: Json, edit?: (form: ReturnType<typeof formFromScenario>, env: typeof DEFAULT_ENVIRONMENT) => void): Json {
  const form = formFromScenario(sc as Scenario);
  const env = environmentDraft(sc as Scenario);
  edit?.(form, env);
  const built = scenarioFromForm(form, sc as Scenario);
  applyEnvironment(env, built.scenario);
  return built.scenario;
}

// a scenario written by hand: no environment, surface, facets or output keys at all
const BARE = {
  name: "bare",
  duration_s: 10,
  output_step_s: 0.01,
  spacecraft: { mass_kg: 5, size_m: [0.1, 0.1, 0.1] },
  thrusters: { layout: "cube8", thrust_N: 1, isp_s: null },
  firings: [{ thruster: 1, start_s: 5, end_s: 5.05 }],
  orbit: { circular: { altitude_km: 1000, inclination_deg: 0, raan_deg: 0, arg_latitude_deg: 0 } },
  attitude: { reference: "lvlh", yaw_deg: 0, pitch_deg: 0, roll_deg: 0, rate_rad_s: [0, 0, 0] },
  model: { attitude: "nonlinear" },
  integrator: { method: "dop853", rtol: 1e-10 },
};

// GET /api/presets/thesis: every default filled in by the server
const PRESET = {
  name: "thesis", duration_s: 10.0, output_step_s: 0.01,
  spacecraft: { mass_kg: 5.0, size_m: [0.1, 0.1, 0.1], inertia_kgm2: null, surface: { cd: 2.2, specular: 0.1, diffuse: 0.2 }, facets: [] },
  thrusters: { layout: "cube8", thrust_N: 1.0, isp_s: null, custom: null, min_on_time_s: 0.0, ramp_up_s: 0.0, ramp_down_s: 0.0, errors: [], failures: [] },
  firings: [{ thruster: 1, start_s: 5.0, end_s: 5.05 }],
  orbit: { circular: { altitude_km: 1000.0, inclination_deg: 0.0, raan_deg: 0.0, arg_latitude_deg: 0.0 }, keplerian: null, state: null, tle: null, epoch: "2026-01-01T00:00:00Z" },
  attitude: { reference: "lvlh", yaw_deg: 0.0, pitch_deg: 0.0, roll_deg: 0.0, rate_rad_s: [0.0, 0.0, 0.0] },
  environment: { gravity: "point_mass", gravity_gradient: true, third_bodies: [], drag: null, srp: null, magnetic: null, update_s: null, eop: null },
  model: { attitude: "nonlinear" },
  integrator: { method: "dop853", rtol: 1e-10, step_s: null, max_step_s: null },
  control: null,
  output: { forces: false },
};

describe("the environment's round trip", () => {
  it("adds no key to a scenario that had none", () => {
    expect(scenarioDiff(BARE, roundTrip(BARE), [])).toEqual([]);
    expect(roundTrip(BARE)).toEqual(BARE);
  });
  it("gives the server's preset back as it came (its environment, spacecraft and output)", () => {
    const out = roundTrip(PRESET);
    for (const key of ["environment", "spacecraft", "output", "model"]) expect(out[key]).toEqual((PRESET as Json)[key]);
  });
  it("a setting away from its default adds its key alone", () => {
    const out = roundTrip(BARE, (_, env) => (env.sun = true));
    expect(out.environment).toEqual({ third_bodies: ["sun"] });
    expect(out.output).toBeUndefined();
    expect(out.spacecraft).toEqual(BARE.spacecraft);
  });
  it("writes every field, and reads them back", () => {
    const out = roundTrip(PRESET, (form, env) => {
      form.values.gravity = "egm2008";
      form.values.gravityDegree = "20";
      form.values.gravityOrder = "10";
      form.values.model = "none";
      Object.assign(env, {
        sun: true,
        moon: true,
        drag: "nrlmsise00",
        f107: "180",
        f107a: "170",
        ap: "12",
        dragShape: "cannonball",
        dragArea: "0.03",
        dragCd: "2.3",
        srp: "cannonball",
        srpArea: "0.04",
        srpCr: "1.3",
        shadow: "cylindrical",
        magnetic: true,
        dipole: ["0", "0", "0.01"],
        surfaceCd: "2.1",
        update: "0.5",
        forces: true,
        panels: [{ ...newPanel(), area: "0.06", normal: ["0", "1", "0"], centre: ["0", "0.2", "0"] }],
      });
    });
    expect(out.environment).toEqual({
      gravity: { field: "egm2008", degree: 20, order: 10 },
      gravity_gradient: true,
      third_bodies: ["sun", "moon"],
      drag: { atmosphere: "nrlmsise00", space_weather: { f107: 180, f107a: 170, ap: 12 }, shape: { cannonball: { area_m2: 0.03, cd: 2.3 } } },
      srp: { shape: { cannonball: { area_m2: 0.04, cr: 1.3 } }, shadow: "cylindrical" },
      magnetic: { model: "igrf", residual_dipole_A_m2: [0, 0, 0.01] },
      update_s: 0.5,
      eop: null,
    });
    expect(out.model).toEqual({ attitude: "none" });
    expect(out.output).toEqual({ forces: true });
    expect(out.spacecraft.surface).toEqual({ cd: 2.1, specular: 0.1, diffuse: 0.2 });
    expect(out.spacecraft.facets).toEqual([{ area_m2: 0.06, normal_b: [0, 1, 0], centre_m: [0, 0.2, 0], cd: 2.2, specular: 0.1, diffuse: 0.2 }]);
    // and back: the form shows what it sent, and sends it again unchanged
    expect(roundTrip(out)).toEqual(out);
    const form = formFromScenario(out);
    expect([form.values.gravity, form.values.gravityDegree, form.values.gravityOrder, form.values.model]).toEqual(["egm2008", "20", "10", "none"]);
    expect(environmentDraft(out)).toMatchObject({ drag: "nrlmsise00", f107: "180", dragShape: "cannonball", srp: "cannonball", shadow: "cylindrical", magnetic: true, forces: true });
  });
  it("an empty field order is the degree's (null), and a typo goes to the server as typed", () => {
    const out = roundTrip(BARE, (form, env) => {
      form.values.gravity = "egm2008";
      form.values.gravityDegree = "8";
      form.values.gravityOrder = "";
      env.drag = "exponential";
      env.f107 = "lots";
    });
    expect(out.environment.gravity).toEqual({ field: "egm2008", degree: 8, order: null });
    expect(out.environment.drag.space_weather.f107).toBe("lots");
  });
  it("turning a force off leaves null where the scenario had it, and keeps what the form does not show", () => {
    const withDrag = structuredClone(PRESET) as Json;
    withDrag.environment.drag = { atmosphere: "harris_priester", space_weather: { file: "/data/sw.txt" }, shape: "facets", harris_priester_n: 4 };
    const kept = roundTrip(withDrag);
    expect(kept.environment.drag).toEqual(withDrag.environment.drag);
    expect(environmentDraft(withDrag).weatherFile).toBe("/data/sw.txt");
    const off = roundTrip(withDrag, (_, env) => (env.drag = "off"));
    expect(off.environment.drag).toBeNull();
  });
  it("a draft of nothing is the defaults", () => {
    expect(environmentDraft(null)).toEqual(DEFAULT_ENVIRONMENT);
    expect(environmentDraft(PRESET as unknown as Scenario)).toEqual(DEFAULT_ENVIRONMENT);
  });
});
