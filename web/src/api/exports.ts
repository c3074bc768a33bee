// The CCSDS OEM and AEM and the CZML of a done run (docs/exports.md): their URLs and labels.
// The formats are the server's own, from the generated OpenAPI types: a format the server drops
// or renames fails the type check.

import type { Key } from "../i18n";
import type { operations } from "./types.gen";

export type ExportFormat = operations["run_export_api_runs__run_id__export__fmt__get"]["parameters"]["path"]["fmt"];

export const EXPORT_FORMATS: readonly ExportFormat[] = ["oem", "aem", "czml"];

export const EXPORT_LABELS: Record<ExportFormat, Key> = { oem: "dlOem", aem: "dlAem", czml: "dlCzml" };

export function exportUrl(id: string, fmt: ExportFormat): string {
  return `/api/runs/${encodeURIComponent(id)}/export/${fmt}`;
}

export function exportUrls(id: string): Record<ExportFormat, string> {
  return { oem: exportUrl(id, "oem"), aem: exportUrl(id, "aem"), czml: exportUrl(id, "czml") };
}
