// The Spanish of the page (issue 17, item 16): one word for thrusters in running text, one form of
// address (usted), units as SI writes them, pulse labels with their unit, preset titles in
// Spanish; the thesis app's own labels kept as the thesis has them.
import { describe, expect, it } from "vitest";
import { STRINGS, THESIS_LABELS, type Key } from "./strings";
import { PRESETS_TRANSLATED, presetTitle } from "./presetTitles";

const es = STRINGS.es;
const ours = (Object.keys(es) as Key[]).filter((k) => !THESIS_LABELS.includes(k));

describe("the Spanish words", () => {
  it("say propulsores, not thrusters, outside the thesis's labels", () => {
    expect(ours.filter((k) => /thruster/i.test(es[k])).map((k) => `${k}: ${es[k]}`)).toEqual([]);
  });
  it("write kg, never Kg, outside the thesis's labels", () => {
    expect(ours.filter((k) => /\bKg\b/.test(es[k]))).toEqual([]);
  });
  it("address the user as usted throughout", () => {
    const tu = /\b(elige|revisa|pulsa|escribe|cambia|prueba|arrastra|configura|espera|cancélala|puedes|quieres|tienes|tu|tus)\b/i;
    expect(ours.filter((k) => tu.test(es[k])).map((k) => `${k}: ${es[k]}`)).toEqual([]);
  });
  it("give the pulse times their unit", () => {
    for (const k of ["start", "end", "startPulse", "endPulse"] as Key[]) expect(es[k]).toMatch(/\(s\)$/);
  });
  it("keep the thesis app's labels word for word", () => {
    expect([es.duration, es.thrust, es.mass, es.simulate, es.reset, es.play]).toEqual([
      "Tiempo (s)", "Fuerza Thrusters (N)", "Masa del Nanosatélite (Kg)", "Simular", "Resetear", "Sim Orientación",
    ]);
  });
  it("title every preset in Spanish", () => {
    for (const name of ["thesis", "thesis-single", "thesis-opposite", "thesis-collinear", "cubesat-1u", "cubesat-3u", "cubesat-6u", "cubesat-3u-control"]) {
      expect(PRESETS_TRANSLATED).toContain(name);
    }
    expect(presetTitle("thesis", "Thesis app example", "es")).toMatch(/tesis/);
    expect(presetTitle("thesis", "Thesis app example", "en")).toBe("Thesis app example");
    expect(presetTitle("unknown", "Some title", "es")).toBe("Some title");
  });
});
