import { describe, expect, it } from "vitest";
import { t } from "../i18n";
import { STRINGS } from "../i18n/strings";
import { EXPORT_FORMATS, EXPORT_LABELS, exportUrl, exportUrls } from "./exports";

describe("exports", () => {
  it("points each format at the server's export endpoint", () => {
    expect(exportUrl("0123abcd", "oem")).toBe("/api/runs/0123abcd/export/oem");
    expect(exportUrls("ff")).toEqual({ oem: "/api/runs/ff/export/oem", aem: "/api/runs/ff/export/aem", czml: "/api/runs/ff/export/czml" });
  });
  it("offers the three formats, each labelled in both languages", () => {
    expect([...EXPORT_FORMATS]).toEqual(["oem", "aem", "czml"]);
    for (const fmt of EXPORT_FORMATS) {
      const key = EXPORT_LABELS[fmt];
      expect(STRINGS.en[key]).toMatch(new RegExp(fmt.toUpperCase()));
      expect(STRINGS.es[key]).toMatch(new RegExp(fmt.toUpperCase()));
    }
    expect(t("dlAem", {}, "es")).toBe("AEM (actitud CCSDS)");
    expect(t("dlOem", {}, "en")).toBe("OEM (CCSDS orbit)");
  });
});
