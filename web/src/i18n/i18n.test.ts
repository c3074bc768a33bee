import { describe, expect, it } from "vitest";
import { format, t } from "./index";
import { STRINGS } from "./strings";

describe("i18n", () => {
  it("has every key in both languages", () => {
    expect(Object.keys(STRINGS.es).sort()).toEqual(Object.keys(STRINGS.en).sort());
  });
  it("keeps the accessible names the browser tests use and the thesis's Spanish words", () => {
    expect(t("duration", {}, "en")).toBe("Duration (s)");
    expect(t("start", { n: 3 }, "en")).toBe("Start time Th3 (s)");
    expect(t("end", { n: 8 }, "en")).toBe("End time Th8 (s)");
    expect(t("play", {}, "en")).toBe("Play orientation");
    expect(t("simTime", {}, "en")).toBe("Simulation time");
    expect(t("duration", {}, "es")).toBe("Tiempo (s)");
    expect(t("thrust", {}, "es")).toBe("Fuerza Thrusters (N)");
    expect(t("mass", {}, "es")).toBe("Masa del Nanosatélite (Kg)");
    expect(t("simulate", {}, "es")).toBe("Simular");
    expect(t("reset", {}, "es")).toBe("Resetear");
    expect(t("play", {}, "es")).toBe("Sim Orientación");
    expect(t("start", { n: 1 }, "es")).toBe("Tiempo Inicial Th1 (s)");
  });
  it("fills placeholders and leaves unknown ones", () => {
    expect(format("Th{n} pulse {p}", { n: 2 })).toBe("Th2 pulse {p}");
  });
});
