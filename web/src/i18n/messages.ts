// The server's validation messages in the page's language and the form's words. Each issue and
// warning carries a stable `code` and its `params` beside the English `msg` (docs/web.md,
// "Message codes"); a code this file does not know, or none, falls back to the English.

import { type Key, type Lang, t } from "./index";
import { fmtCount, localeOf } from "../model/format";
import { ruleText } from "./ruleMessages";

export interface CodedMessage {
  field: string;
  msg: string;
  code?: string;
  params?: Record<string, unknown>;
}

/** the form's label of a scenario path ("duration_s" -> "Duration"), null when it has none */
export type Labeler = (path: string) => string | null;

/** a label without its unit: "Duration (s)" -> "Duration", to sit inside a sentence */
export const bareLabel = (label: string): string => label.replace(/\s*\([^)]*\)\s*$/, "");

/** the path of a field beside `path`: ("firings[0].end_s", "start_s") -> "firings[0].start_s" */
export function siblingPath(path: string, name: string): string {
  const cut = path.lastIndexOf(".");
  return cut < 0 ? name : `${path.slice(0, cut)}.${name}`;
}

const UNITS: [RegExp, string][] = [
  [/_km$/, " km"],
  [/_kg$/, " kg"],
  [/_deg$/, "°"],
  [/_N$/, " N"],
  [/_rad_s$/, " rad/s"],
  [/_m_s$/, " m/s"],
  [/_m$/, " m"],
];

function number(x: number, lang: Lang): string {
  return new Intl.NumberFormat(localeOf(lang), { maximumSignificantDigits: 6 }).format(x);
}

/** a time as people say it: 0.5 s, 90 s, 2 hours, 30 days (in the language) */
export function timeText(seconds: number, lang: Lang): string {
  for (const [unit, size] of [
    ["day", 86400],
    ["hour", 3600],
  ] as const) {
    if (Math.abs(seconds) >= size) {
      return new Intl.NumberFormat(localeOf(lang), { style: "unit", unit, unitDisplay: "long", maximumFractionDigits: 2 }).format(
        seconds / size,
      );
    }
  }
  return `${number(seconds, lang)} s`;
}

/** a value of the field at `path`, with the unit its name carries */
export function valueText(x: number, path: string, lang: Lang): string {
  const name = path.replace(/\[\d+\]$/, "");
  if (/_s$/.test(name) && !/_m_s$|_rad_s$/.test(name)) return timeText(x, lang);
  const unit = UNITS.find(([re]) => re.test(name))?.[1] ?? "";
  return number(x, lang) + unit;
}

const num = (x: unknown): number => (typeof x === "number" ? x : Number(x));

/** the message of one issue or warning, in `lang`; `label` names the fields it refers to */
export function messageText(m: CodedMessage, label: Labeler, lang: Lang): string {
  const p = m.params ?? {};
  const name = (path: string) => label(path) ?? path;
  switch (m.code) {
    case "required":
    case "unknown_field":
    case "not_a_number":
    case "not_finite":
    case "not_an_integer":
      return t(`msg_${m.code}` as Key, {}, lang);
    case "greater_than":
    case "greater_than_equal":
    case "less_than":
    case "less_than_equal":
      return t(`msg_${m.code}` as Key, { limit: valueText(num(p.limit), m.field, lang) }, lang);
    case "after":
    case "at_most_field":
      return t(`msg_${m.code}` as Key, { other: name(siblingPath(m.field, String(p.other))) }, lang);
    case "below_field":
      return ruleText(m.code, { ...p, other: siblingPath(m.field, String(p.other)) }, name, lang) ?? m.msg;
    case "output_rows":
      return t(
        "msg_output_rows",
        {
          step: name("output_step_s"),
          stepValue: timeText(num(p.output_step_s), lang),
          duration: name("duration_s"),
          durationValue: timeText(num(p.duration_s), lang),
          rows: fmtCount(num(p.rows), localeOf(lang)),
          max: fmtCount(num(p.max_rows), localeOf(lang)),
          fit: timeText(num(p.fit_step_s), lang),
        },
        lang,
      );
    case "low_perigee":
      return t("msg_low_perigee", { perigee: number(num(p.perigee_km), lang), limit: number(num(p.limit_km), lang) }, lang);
    default:
      return ruleText(m.code, p, name, lang) ?? m.msg;
  }
}
