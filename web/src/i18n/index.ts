// The current language (remembered in localStorage) and the labels of the page.
// Elements carry `data-i18n` (text), `data-i18n-label` (aria-label), `data-i18n-title` (title)
// with the key, and `data-i18n-args` (JSON) for the placeholders; `apply()` relabels them all.

import { type Key, type Lang, STRINGS } from "./strings";

export type { Key, Lang };

const STORAGE_KEY = "impulso.lang";
let current: Lang = initialLang();
const listeners = new Set<(lang: Lang) => void>();

function initialLang(): Lang {
  try {
    const saved = globalThis.localStorage?.getItem(STORAGE_KEY);
    if (saved === "en" || saved === "es") return saved;
  } catch {
    /* storage refused (private mode): fall through */
  }
  const nav = globalThis.navigator?.language ?? "en";
  return nav.toLowerCase().startsWith("es") ? "es" : "en";
}

export function format(template: string, args: Record<string, string | number> = {}): string {
  return template.replace(/\{(\w+)\}/g, (m, k: string) => (k in args ? String(args[k]) : m));
}

export function t(key: Key, args?: Record<string, string | number>, lang: Lang = current): string {
  return format(STRINGS[lang][key] ?? STRINGS.en[key] ?? key, args);
}

export const lang = (): Lang => current;

export function setLang(next: Lang): void {
  if (next === current) return;
  current = next;
  try {
    globalThis.localStorage?.setItem(STORAGE_KEY, next);
  } catch {
    /* not remembered, still switched */
  }
  if (typeof document !== "undefined") {
    document.documentElement.lang = next;
    apply(document.body);
  }
  for (const fn of listeners) fn(next);
}

export function onLang(fn: (lang: Lang) => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

function argsOf(el: Element): Record<string, string | number> | undefined {
  const raw = el.getAttribute("data-i18n-args");
  return raw ? JSON.parse(raw) : undefined;
}

export function apply(root: ParentNode): void {
  root.querySelectorAll("[data-i18n]").forEach((el) => {
    el.textContent = t(el.getAttribute("data-i18n") as Key, argsOf(el));
  });
  root.querySelectorAll("[data-i18n-label]").forEach((el) => {
    el.setAttribute("aria-label", t(el.getAttribute("data-i18n-label") as Key, argsOf(el)));
  });
  root.querySelectorAll("[data-i18n-title]").forEach((el) => {
    el.setAttribute("title", t(el.getAttribute("data-i18n-title") as Key, argsOf(el)));
  });
}
