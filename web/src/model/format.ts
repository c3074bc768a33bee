// Numbers for people: fixed digits where the physics needs them (Δa of 20 m on 7378 km).

export function fmt(x: number | null | undefined, digits = 3, locale = "en"): string {
  if (x === null || x === undefined || Number.isNaN(x)) return "—";
  if (!Number.isFinite(x)) return x > 0 ? "∞" : "−∞";
  const text = x.toFixed(digits).replace("-", "−");
  // the locale's decimal mark, no grouping: columns of figures stay aligned and copyable
  return decimalMark(locale) === "." ? text : text.replace(".", decimalMark(locale));
}

export function decimalMark(locale: string): string {
  return new Intl.NumberFormat(locale).formatToParts(1.5).find((p) => p.type === "decimal")?.value ?? ".";
}

/** a count in the locale (12,345 / 12.345) */
export function fmtCount(n: number | null | undefined, locale = "en"): string {
  return n === null || n === undefined ? "?" : new Intl.NumberFormat(locale).format(n);
}

/** a date and time in the locale */
export function fmtDate(epochSeconds: number, locale = "en"): string {
  return new Intl.DateTimeFormat(locale, { dateStyle: "medium", timeStyle: "medium" }).format(new Date(epochSeconds * 1000));
}

/** small numbers (eccentricity) in scientific notation */
export function fmtSci(x: number | null | undefined, digits = 4, locale = "en"): string {
  if (x === null || x === undefined || Number.isNaN(x)) return "—";
  if (!Number.isFinite(x)) return x > 0 ? "∞" : "−∞";
  if (x === 0) return "0";
  const text = Math.abs(x) >= 1e-2 && Math.abs(x) < 1e4 ? x.toPrecision(digits + 1) : x.toExponential(digits);
  const mark = decimalMark(locale);
  return text.replace("-", "−").replace(".", mark);
}

export function fmtDuration(seconds: number, locale = "en"): string {
  if (!Number.isFinite(seconds)) return "—";
  if (seconds < 1) return `${Math.round(seconds * 1000)} ms`;
  if (seconds < 120) return `${fmt(seconds, 1, locale)} s`;
  return `${Math.floor(seconds / 60)} min ${Math.round(seconds % 60)} s`;
}

/** the simulation time shown beside the slider */
export function fmtSimTime(t: number, total: number, locale = "en"): string {
  const digits = total <= 100 ? 2 : total <= 10000 ? 1 : 0;
  return `${fmt(t, digits, locale)} s`;
}

/** the locale tag Intl gets for the app's language */
export const localeOf = (lang: string): string => (lang === "es" ? "es-ES" : "en-US");
