import { describe, expect, it } from "vitest";
import { isNumberText, readNumber, readNumbers } from "./numberText";
import { localIssues } from "./checks";
import { emptyThrusters, formFromScenario, scenarioFromForm, type Scenario } from "./form";
import { controlFromDraft } from "./controlDraft";
import { buildCampaign, DEFAULT_DRAFT } from "./campaignDraft";

describe("numbers typed in the page's language (issue 17, item 3)", () => {
  it("reads the Spanish decimal comma, and the point too", () => {
    expect(readNumber("0,2", "es")).toBe(0.2);
    expect(readNumber(" -1,5e-3 ", "es")).toBe(-1.5e-3);
    expect(readNumber("0.2", "es")).toBe(0.2);
    expect(readNumber("−3,5", "es")).toBe(-3.5);
    expect(isNumberText("1,2,3", "es")).toBe(false);
    expect(isNumberText("1.000,5", "es")).toBe(false);
  });

  it("keeps the comma out of English numbers", () => {
    expect(isNumberText("0,2", "en")).toBe(false);
    expect(readNumber("0.2", "en")).toBe(0.2);
    expect(isNumberText("", "en")).toBe(false);
  });

  it("lists of numbers: a comma and a space separate, a comma between digits is decimal in Spanish", () => {
    expect(readNumbers("5,05 5,1; 5,2", "es")).toEqual([5.05, 5.1, 5.2]);
    expect(readNumbers("1, 3", "es")).toEqual([1, 3]);
    expect(readNumbers("5.05,5.1", "en")).toEqual([5.05, 5.1]);
  });

  it("the form sends 0,2 as 0.2 and finds nothing to say about it", () => {
    const sc = { duration_s: 10, spacecraft: { mass_kg: 5, size_m: [0.1, 0.1, 0.1] }, firings: [] } as unknown as Scenario;
    const form = formFromScenario(sc);
    form.values.lx = "0,2";
    form.thrusters = emptyThrusters();
    form.thrusters[0] = { on: true, pulses: [{ start: "5", end: "5,05" }] };
    expect(localIssues(form, undefined, "es")).toEqual([]);
    const built = scenarioFromForm(form, sc, "es").scenario as unknown as { spacecraft: { size_m: number[] }; firings: { end_s: number }[] };
    expect(built.spacecraft.size_m[0]).toBe(0.2);
    expect(built.firings[0].end_s).toBe(5.05);
    expect(localIssues(form, undefined, "en").map((i) => i.control)).toEqual(["f-lx", "th1-p0-end"]);
  });

  it("the control and campaign forms read it too", () => {
    const c = controlFromDraft({ on: true, rate: "2,5", bandwidth: "0,1", damping: "0,7", modes: [] } as never, "es") as unknown as { rate_hz: number };
    expect(c.rate_hz).toBe(2.5);
    const { body } = buildCampaign({ ...DEFAULT_DRAFT, misalignDeg: "0,25", gridPath: "firings[0].end_s", gridValues: "5,05 5,1" }, 20000, "es");
    expect(body?.dispersions.vary["thrusters.misalignment_deg"]).toEqual({ cone: { half_angle_deg: 0.25 } });
    expect(body?.dispersions.grid).toEqual({ "firings[0].end_s": [5.05, 5.1] });
  });
});
