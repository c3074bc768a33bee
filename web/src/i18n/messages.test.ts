import { describe, expect, it } from "vitest";
import { bareLabel, messageText, siblingPath, timeText, valueText } from "./messages";

const labels: Record<string, string> = {
  duration_s: "Duration",
  output_step_s: "Output step",
  "firings[0].start_s": "Start time Th1",
};
const label = (p: string) => labels[p] ?? null;

describe("server messages in the page's words", () => {
  it("says long times in days and hours, in the language", () => {
    expect(timeText(2592000, "en")).toBe("30 days");
    expect(timeText(2592000, "es")).toBe("30 días");
    expect(timeText(5400, "en")).toBe("1.5 hours");
    expect(timeText(0.5, "es")).toBe("0,5 s");
    expect(valueText(0.001, "spacecraft.mass_kg", "es")).toBe("0,001 kg");
    expect(valueText(10, "attitude.omega0_rad_s[0]", "en")).toBe("10 rad/s");
  });
  it("words the codes, names the fields by their labels and falls back to the English", () => {
    const bound = { field: "duration_s", msg: "must be at most 2592000 s (30 days)", code: "less_than_equal", params: { limit: 2592000 } };
    expect(messageText(bound, label, "en")).toBe("must be at most 30 days");
    expect(messageText(bound, label, "es")).toBe("debe ser como máximo 30 días");
    const after = { field: "firings[0].end_s", msg: "must be greater than start_s", code: "after", params: { other: "start_s" } };
    expect(messageText(after, label, "en")).toBe("must be later than “Start time Th1”");
    expect(messageText(after, label, "es")).toBe("debe ser posterior a «Start time Th1»");
    const rows = {
      field: "output_step_s",
      msg: "…",
      code: "output_rows",
      params: { rows: 8640001, max_rows: 200000, duration_s: 86400, output_step_s: 0.01, fit_step_s: 0.5 },
    };
    expect(messageText(rows, label, "en")).toBe(
      "Output step 0.01 s and Duration 1 day give 8,640,001 output rows, more than the 200,000 allowed: an output step of 0.5 s fits.",
    );
    expect(messageText(rows, label, "es")).toContain("8.640.001 filas de salida, más de las 200.000 permitidas: cabe un paso de salida de 0,5 s");
    expect(messageText({ field: "x", msg: "the English", code: "no_such_code" }, label, "es")).toBe("the English");
    expect(messageText({ field: "x", msg: "the English" }, label, "es")).toBe("the English");
  });
  it("finds a field's sibling and strips a label's unit", () => {
    expect(siblingPath("firings[3].end_s", "start_s")).toBe("firings[3].start_s");
    expect(siblingPath("output_step_s", "duration_s")).toBe("duration_s");
    expect(bareLabel("Output step (s)")).toBe("Output step");
  });
});
