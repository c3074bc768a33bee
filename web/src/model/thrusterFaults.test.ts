import { describe, expect, it } from "vitest";
import { faultLines } from "./thrusterFaults";

describe("the real thrusters' faults in words (issue 17, item 9)", () => {
  it("says each thruster's thrust error, misalignment and stuck valve", () => {
    const lines = faultLines(
      {
        errors: [
          { thruster: 1, thrust_pct: 13.4123, misalignment_deg: 0.3412, azimuth_deg: 196.5 },
          { thruster: 2, thrust_pct: 0, misalignment_deg: 0 },
        ],
        failures: [{ thruster: 1, stuck: "off", at_s: 3 }],
      },
      "en",
    );
    expect(lines.get(1)).toEqual(["thrust +13.4 %, misaligned 0.34° toward 197°", "stuck off from 3 s"]);
    expect(lines.has(2)).toBe(false);
    expect(faultLines({ errors: [{ thruster: 5, thrust_pct: -5.19 }] }, "es").get(5)).toEqual(["empuje −5,2 %"]);
    expect(faultLines(null, "en").size).toBe(0);
  });
});
