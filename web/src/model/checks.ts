// What the page can tell about the form before asking the server: a number field holding text
// that is not a number, and a pulse that ends before it starts. Saying these in the page keeps
// what was typed on screen (a number input would drop "abc") and spares a request that can only
// come back 422.

import { THRUSTER_IDS } from "./layout";
import type { Lang } from "../i18n";
import { type FieldId, type FormState, BASIC_FIELDS, ADVANCED_FIELDS } from "./form";
import { isNumberText as isNumberIn, readNumber } from "./numberText";

/** the fields that hold text or a choice, not a number */
const NOT_NUMERIC = new Set<FieldId>(["name", "orbitKind", "tle1", "tle2", "reference", "gravity", "gravityGradient", "model", "method"]);
export const NUMERIC_FIELDS: FieldId[] = [...BASIC_FIELDS, ...ADVANCED_FIELDS].filter((f) => !NOT_NUMERIC.has(f));

export type LocalIssue =
  | { control: string; kind: "notNumber"; field?: FieldId }
  | { control: string; kind: "endBeforeStart" };

export const isNumberText = (text: string, lang?: Lang): boolean => isNumberIn(text, lang);

/** the form's problems that need no server; `control` is the id of the input they belong to */
/** fields the form hides, and does not send, with the choice it has: the field's degree and
 * order beside any gravity model but EGM2008 */
function unused(form: FormState, id: FieldId): boolean {
  return (id === "gravityDegree" || id === "gravityOrder") && form.values.gravity !== "egm2008";
}

export function localIssues(form: FormState, shown: (id: FieldId) => boolean = () => true, lang?: Lang): LocalIssue[] {
  const isNumberText = (text: string) => isNumberIn(text, lang);
  const out: LocalIssue[] = [];
  for (const id of NUMERIC_FIELDS) {
    if (unused(form, id)) continue;
    const text = form.values[id] ?? "";
    // empty optional fields (Isp, step) mean "the default"; the server names required ones
    if (text.trim() !== "" && !isNumberText(text) && shown(id)) out.push({ control: `f-${id}`, kind: "notNumber", field: id });
  }
  THRUSTER_IDS.forEach((n, k) => {
    const th = form.thrusters[k];
    if (!th?.on) return;
    th.pulses.forEach((p, j) => {
      for (const which of ["start", "end"] as const) {
        if (!isNumberText(p[which])) out.push({ control: `th${n}-p${j}-${which}`, kind: "notNumber" });
      }
      if (isNumberText(p.start) && isNumberText(p.end) && readNumber(p.end, lang) <= readNumber(p.start, lang)) {
        out.push({ control: `th${n}-p${j}-end`, kind: "endBeforeStart" });
      }
    });
  });
  return out;
}
