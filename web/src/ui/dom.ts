// A tiny element builder: h("button", { class: "x", onclick }, "text", child, ...).
// `i18n: key` (with `args`) labels an element in the current language and keeps it relabelled.

import { type Key, t } from "../i18n";

type Attrs = Record<string, unknown>;
type Child = Node | string | number | null | undefined | false;

export function h<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Attrs = {}, ...children: Child[]): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith("on") && typeof v === "function") {
      el.addEventListener(k.slice(2), v as EventListener);
    } else if (k === "class") {
      el.className = String(v);
    } else if (k === "dataset") {
      Object.assign(el.dataset, v);
    } else if (k === "i18n") {
      el.setAttribute("data-i18n", String(v));
    } else if (k === "args") {
      el.setAttribute("data-i18n-args", JSON.stringify(v));
    } else if (v === true) {
      el.setAttribute(k, "");
    } else {
      el.setAttribute(k, String(v));
    }
  }
  const args = el.getAttribute("data-i18n-args");
  const parsed = args ? JSON.parse(args) : undefined;
  const key = el.getAttribute("data-i18n");
  if (key && children.length === 0) el.textContent = t(key as Key, parsed);
  const labelKey = el.getAttribute("data-i18n-label");
  if (labelKey) el.setAttribute("aria-label", t(labelKey as Key, parsed));
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

let counter = 0;
export const uid = (prefix: string) => `${prefix}-${++counter}`;

export function clear(el: Element): void {
  while (el.firstChild) el.removeChild(el.firstChild);
}
