import { describe, expect, it } from "vitest";
import { columnLabel, statusLabel } from "./campaignLabels";

describe("the Campaign page's column names (issue 17, item 11)", () => {
  it("names figures and varied values in words, in the page's language", () => {
    expect(columnLabel("attitude_error_deg", "en").label).toBe("Attitude error (deg)");
    expect(columnLabel("attitude_error_deg", "es").label).toBe("Error de actitud (grados)");
    expect(columnLabel("thrusters.thrust_N[1]", "en").label).toBe("Thrust of Th1 (N)");
    expect(columnLabel("thrusters.thrust_N[1]", "es").label).toBe("Empuje del Th1 (N)");
    expect(columnLabel("firings[0].start_s", "en").label).toBe("Firing 1 start (s)");
    expect(columnLabel("attitude.rate_rad_s[2]", "es").label).toBe("Velocidad angular inicial z (rad/s)");
    expect(columnLabel("something.new", "es")).toEqual({ label: "something.new", scale: 1 });
  });
  it("shows lengths of an orbit in km", () => {
    expect(columnLabel("a_m", "en")).toEqual({ label: "Semi-major axis (km)", scale: 1e-3 });
  });
  it("words the status", () => {
    expect(statusLabel("ok", "es")).toBe("válida");
    expect(statusLabel("invalid", "en")).toBe("invalid");
  });
});
