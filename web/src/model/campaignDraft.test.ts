import { describe, expect, it } from "vitest";
import {
  draftFromCampaign,
  DEFAULT_DRAFT,
  buildCampaign,
  draftFieldOf,
  finite,
  pairs,
  parseNumbers,
  progressOf,
  variedColumns,
  varyingFigures,
  worstFirst,
  type CampaignDraft,
} from "./campaignDraft";

const draft = (over: Partial<CampaignDraft> = {}): CampaignDraft => ({ ...DEFAULT_DRAFT, ...over });

describe("buildCampaign", () => {
  it("turns the default form into the dispersions of docs/campaigns.md, in the form's order", () => {
    const { body, issues } = buildCampaign(draft());
    expect(issues).toEqual([]);
    expect(body).toEqual({
      dispersions: {
        vary: {
          "thrusters.thrust_N": { normal: { sigma_pct: 5 } },
          "thrusters.misalignment_deg": { cone: { half_angle_deg: 0.5 } },
          "firings[*].start_s": { jitter: { sigma_s: 0.002 } },
          "attitude.rate_rad_s": { normal: { sigma: 0.001 } },
        },
      },
      samples: 100,
      seed: 0,
    });
    // the order of vary: decides the draws (docs/campaigns.md, "Seeds"): it must not depend on anything else
    expect(Object.keys(body!.dispersions.vary)).toEqual(["thrusters.thrust_N", "thrusters.misalignment_deg", "firings[*].start_s", "attitude.rate_rad_s"]);
  });

  it("leaves out what is empty, takes a (Spanish) decimal comma, names thrusters one by one, adds mass and a grid", () => {
    const { body } = buildCampaign(draft({ thrustPct: "2,5", thrustWhich: "1, 3 3", misalignDeg: "", jitterS: "", rateSigma: "", massPct: "1", gridPath: "firings[0].end_s", gridValues: "5.05, 5.1 5.2", samples: "10", seed: "7" }), undefined, "es"); // the decimal comma is Spanish
    expect(body).toEqual({
      dispersions: {
        vary: {
          "thrusters.thrust_N[1]": { normal: { sigma_pct: 2.5 } },
          "thrusters.thrust_N[3]": { normal: { sigma_pct: 2.5 } },
          "spacecraft.mass_kg": { normal: { sigma_pct: 1 } },
        },
        grid: { "firings[0].end_s": [5.05, 5.1, 5.2] },
      },
      samples: 10,
      seed: 7,
    });
  });

  it("names each field that is wrong", () => {
    const fields = (d: Partial<CampaignDraft>) => buildCampaign(draft(d)).issues.map((i) => [i.field, i.key]);
    expect(fields({ thrustPct: "-1" })).toEqual([["thrustPct", "campaignNeedPositive"]]);
    expect(fields({ misalignDeg: "abc" })).toEqual([["misalignDeg", "campaignNeedPositive"]]);
    expect(fields({ thrustWhich: "0" })).toEqual([["thrustWhich", "campaignNeedThrusters"]]);
    expect(fields({ thrustWhich: "1.5" })).toEqual([["thrustWhich", "campaignNeedThrusters"]]);
    expect(fields({ samples: "0" })).toEqual([["samples", "campaignNeedInteger"]]);
    expect(fields({ samples: "20001" })).toEqual([["samples", "campaignNeedInteger"]]);
    expect(fields({ samples: "2.5" })).toEqual([["samples", "campaignNeedInteger"]]);
    expect(fields({ seed: "-3" })).toEqual([["seed", "campaignNeedInteger"]]);
    expect(fields({ gridPath: "firings[0].end_s" })).toEqual([["gridValues", "campaignNeedValues"]]);
    expect(fields({ gridValues: "1 2" })).toEqual([["gridPath", "campaignNeedPath"]]);
    expect(fields({ gridPath: "x", gridValues: "1 two" })).toEqual([["gridValues", "campaignNeedValues"]]);
    expect(fields({ gridPath: "x", gridValues: "1 2 3", samples: "10000" })).toEqual([["samples", "campaignTooMany"]]);
    expect(fields({ thrustPct: "", misalignDeg: "", jitterS: "", rateSigma: "" })).toEqual([["thrustPct", "campaignNothingVaried"]]);
    expect(buildCampaign(draft({ samples: "0" })).body).toBeNull();
  });

  it("a grid alone is a sweep (no draws)", () => {
    const { body } = buildCampaign(draft({ thrustPct: "", misalignDeg: "", jitterS: "", rateSigma: "", gridPath: "thrusters.thrust_N", gridValues: "0.5 1 2", samples: "1" }));
    expect(body?.dispersions).toEqual({ vary: {}, grid: { "thrusters.thrust_N": [0.5, 1, 2] } });
  });
});

describe("the rest", () => {
  it("parses lists of numbers", () => {
    expect(parseNumbers("1, 2;3  4")).toEqual([1, 2, 3, 4]);
    expect(parseNumbers("1 x")).toBeNull();
    expect(parseNumbers("")).toEqual([]);
  });

  it("puts a server issue at the form's field", () => {
    expect(draftFieldOf("dispersions.vary.thrusters.thrust_N[3]")).toBe("thrustPct");
    expect(draftFieldOf("dispersions.vary.firings[*].start_s")).toBe("jitterS");
    expect(draftFieldOf("dispersions.vary.spacecraft.mass_kg.normal.sigma_pct")).toBe("massPct");
    expect(draftFieldOf("dispersions.grid.firings[0].end_s")).toBe("gridPath");
    expect(draftFieldOf("samples")).toBe("samples");
    expect(draftFieldOf("scenario.firings[0].end_s")).toBeNull();
  });

  const table = {
    columns: ["sample", "thrusters.thrust_N[1]", "attitude_error_deg", "rate_rad_s", "status", "error"],
    data: {
      sample: [0, 1, 2, 3],
      "thrusters.thrust_N[1]": [1.01, 0.98, 1.03, 1.0],
      attitude_error_deg: [0.2, 0.5, null, 0.1],
      rate_rad_s: [1, 2, 3, 4],
      status: ["ok", "ok", "failed", "ok"],
      error: [null, null, "ReentryError", null],
    },
  };

  it("tells the varied columns from the figures, and the figures that vary", () => {
    expect(variedColumns(table, ["attitude_error_deg", "rate_rad_s"])).toEqual(["thrusters.thrust_N[1]"]);
    expect(varyingFigures({ figures: { a: { count: 10, std: 0.1 }, b: { count: 10, std: 0 }, c: { count: 1, std: 0 } } })).toEqual(["a"]);
  });

  it("pairs finite values with their sample, and sorts the worst first (failures at the top)", () => {
    expect(pairs(table, "thrusters.thrust_N[1]", "attitude_error_deg")).toEqual({ x: [1.01, 0.98, 1.0], y: [0.2, 0.5, 0.1], k: [0, 1, 3] });
    expect(finite(table, "attitude_error_deg")).toEqual([0.2, 0.5, 0.1]);
    expect(worstFirst(table, "attitude_error_deg")).toEqual([2, 1, 0, 3]);
    expect(worstFirst(table, "attitude_error_deg", 2)).toEqual([2, 1]);
  });

  it("gives the fraction done and the time left", () => {
    expect(progressOf(5, 20, 2.5)).toEqual({ fraction: 0.25, etaS: 6 });
    expect(progressOf(20, 20, 2.5)).toEqual({ fraction: 1, etaS: null });
    expect(progressOf(0, 0, null)).toEqual({ fraction: 0, etaS: null });
  });
});

describe("a reopened campaign's form (issue 17, item 12)", () => {
  it("shows the campaign's own samples, seed and dispersions", () => {
    const d = { ...DEFAULT_DRAFT, thrustPct: "2.5", thrustWhich: "1, 3", misalignDeg: "", jitterS: "0.01", samples: "4000", seed: "9", gridPath: "firings[0].end_s", gridValues: "5.05 5.1" };
    const { body } = buildCampaign(d);
    const back = draftFromCampaign({ dispersions: body!.dispersions as never, samples: 4000, seed: 9 });
    expect(back.samples).toBe("4000");
    expect(back.thrustWhich).toBe("1, 3");
    expect(back.misalignDeg).toBe("");
    expect(buildCampaign(back).body).toEqual(body);
  });
});
