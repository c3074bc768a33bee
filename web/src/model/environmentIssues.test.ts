import { describe, expect, it } from "vitest";
import type { ValidationIssue } from "../api/client";
import { environmentInputId, isEnvironmentPath, pruneBranches, stripBranches } from "./environmentIssues";

const issue = (field: string, msg: string, code = ""): ValidationIssue => ({ loc: [], field, msg, type: "value_error", code, params: {} }) as unknown as ValidationIssue;

describe("the environment's messages", () => {
  it("keep the union branch the form sent (the server's answers, verbatim)", () => {
    // environment.srp.shape = {cannonball: {area_m2: 0.01, cr: 3}}
    const srp = pruneBranches([
      issue("environment.srp.shape", "must be one of 'facets'", "one_of"),
      issue("environment.srp.shape.SrpCannonball.cannonball.cr", "must be at most 2", "less_than_equal"),
    ]);
    expect(srp.map((i) => [i.field, i.msg])).toEqual([["environment.srp.shape.cannonball.cr", "must be at most 2"]]);
    // space_weather = {f107: 20, f107a: 150, ap: 15}
    const weather = pruneBranches([
      issue("environment.drag.space_weather.SpaceWeatherConstant.f107", "must be at least 50", "greater_than_equal"),
      issue("environment.drag.space_weather.SpaceWeatherFile.file", "is required", "required"),
      issue("environment.drag.space_weather.SpaceWeatherFile.f107", "unknown field", "unknown_field"),
    ]);
    expect(weather.map((i) => i.field)).toEqual(["environment.drag.space_weather.f107"]);
  });
  it("keep a literal's message when nothing lies deeper, and issues without branches", () => {
    const kept = pruneBranches([issue("environment.drag.shape", "must be one of 'facets'", "one_of"), issue("environment.update_s", "must be at most 60")]);
    expect(kept.map((i) => i.field)).toEqual(["environment.drag.shape", "environment.update_s"]);
  });
  it("strip branch names only", () => {
    expect(stripBranches("environment.drag.shape.DragCannonball.cannonball.area_m2")).toBe("environment.drag.shape.cannonball.area_m2");
    expect(stripBranches("spacecraft.facets[0].normal_b")).toBe("spacecraft.facets[0].normal_b");
  });
  it.each([
    ["environment.third_bodies", "env-sun"],
    ["environment.third_bodies[1]", "env-sun"],
    ["environment.drag.space_weather.ap", "env-ap"],
    ["environment.drag.shape.DragCannonball.cannonball.cd", "env-drag-cd"],
    ["environment.srp.shape.cannonball.area_m2", "env-srp-area"],
    ["environment.srp.shadow", "env-shadow"],
    ["environment.magnetic.residual_dipole_A_m2", "env-dipole-0"],
    ["environment.magnetic.residual_dipole_A_m2[2]", "env-dipole-2"],
    ["environment.update_s", "env-update"],
    ["spacecraft.surface.diffuse", "env-surf-diffuse"],
    ["spacecraft.facets", "env-panel-add"],
    ["spacecraft.facets[0]", "env-p0-area"],
    ["spacecraft.facets[3].diffuse", "env-p3-diffuse"],
    ["spacecraft.facets[1].normal_b", "env-p1-normal-0"],
    ["spacecraft.facets[1].centre_m[2]", "env-p1-centre-2"],
    ["output.forces", "env-forces"],
  ])("%s -> %s", (path, id) => {
    expect(isEnvironmentPath(path)).toBe(true);
    expect(environmentInputId(path)).toBe(id);
  });
  it("leave the gravity model's and the other fields to the form", () => {
    for (const p of ["environment.gravity", "environment.gravity.order", "environment.gravity_gradient", "spacecraft.mass_kg", "outputs", "duration_s"]) {
      expect(isEnvironmentPath(p)).toBe(false);
    }
  });
});
