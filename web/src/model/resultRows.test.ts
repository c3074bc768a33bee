import { describe, expect, it } from "vitest";
import { RESULT_ROWS, deltaVs } from "./resultRows";
import { t } from "../i18n";

// cubesat-3u-control's couples: two opposite thrusters at once push the orbit by nothing, yet
// each spends its own Δv (issue 17, section 5)
const newSummary = { delta_v_m_s: 3e-5, delta_v_gross_m_s: 0.06185, delta_v_eci_m_s: [3e-5, 0, 0], analytic: { dv_m_s: 3e-5 } };
const oldSummary = { delta_v_m_s: 0.06185, delta_v_eci_m_s: [0, 3e-5, 4e-5], analytic: { dv_m_s: 3e-5 } };

const row = (key: string) => RESULT_ROWS.find((r) => r.key === key)!;

describe("the Δv rows", () => {
  it("show the net Δv beside the analytic one and the gross one apart", () => {
    expect(deltaVs(newSummary)).toEqual({ net: 3e-5, gross: 0.06185 });
    expect(row("dv").sim(newSummary, 0, "en")).toBe("0.00003");
    expect(row("dv").analytic!(newSummary, 0, "en")).toBe("0.00003");
    expect(row("dv-gross").sim(newSummary, 0, "en")).toBe("0.06185");
    expect(row("dv-gross").analytic).toBeUndefined();
    expect(t("rDv", {}, "en")).toBe("Δv (net) (m/s)");
    expect(t("rDvGross", {}, "es")).toContain("bruto");
  });

  it("read a summary written before delta_v_gross_m_s: net from the vector, gross from delta_v_m_s", () => {
    expect(deltaVs(oldSummary)).toEqual({ net: 5e-5, gross: 0.06185 });
    expect(row("dv").sim(oldSummary, 0, "es")).toBe("0,00005");
    expect(row("dv-gross").when!({ delta_v_eci_m_s: [0, 0, 0] })).toBe(false);
  });

  it("leave out the mean Δa when the mean theory gave none", () => {
    expect(row("da-mean").when!({ mean: null })).toBe(false);
    expect(row("da-mean").when!({ mean: { delta_a_m: 0.002 } })).toBe(true);
  });
});
