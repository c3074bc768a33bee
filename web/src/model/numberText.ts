// Numbers as a person types them in the page's language: the locale's decimal mark is the one the
// page prints (0,2 in Spanish), so it is the one it reads; the point is read too (a scenario's
// own values are written with it). No grouping marks: "1.000" is one, never a thousand.

import { type Lang, lang as currentLang } from "../i18n";

/** the decimal comma of a Spanish number, with at most one and no point beside it */
const DECIMAL_COMMA = /^[+-]?(\d+,\d*|,\d+)([eE][+-]?\d+)?$/;

/** `text` as JavaScript reads numbers: the locale's decimal comma made a point, a typographic
 * minus (as the results print it) made "-"; other text comes back trimmed, for Number to refuse */
export function normalizeNumber(text: string, lang: Lang = currentLang()): string {
  const t = text.trim().replace(/^\u2212/, "-");
  return lang === "es" && DECIMAL_COMMA.test(t) ? t.replace(",", ".") : t;
}

/** the number typed, or NaN when the text is none (empty included) */
export function readNumber(text: string, lang: Lang = currentLang()): number {
  const t = normalizeNumber(text, lang);
  return t === "" ? NaN : Number(t);
}

export function isNumberText(text: string, lang: Lang = currentLang()): boolean {
  return Number.isFinite(readNumber(text, lang));
}

/** "5.05 5.1" or, in Spanish, "5,05 5,1": numbers between spaces or semicolons, or commas
 * followed by a space (in English any comma separates); null when any item is not a number */
export function readNumbers(text: string, lang: Lang = currentLang()): number[] | null {
  const items = text.split(lang === "es" ? /[\s;]+|,(?=\s)/ : /[\s,;]+/).filter(Boolean);
  const out = items.map((s) => readNumber(s, lang));
  return out.every(Number.isFinite) ? out : null;
}
