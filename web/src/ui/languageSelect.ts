// The Language control: English or Español, remembered by the i18n module.

import { type Lang, lang, onLang, setLang } from "../i18n";
import { h } from "./dom";

export function languageSelect(): HTMLSelectElement {
  const select = h(
    "select",
    { "aria-label": "Language", id: "language" },
    h("option", { value: "en", lang: "en" }, "English"),
    h("option", { value: "es", lang: "es" }, "Español"),
  );
  select.value = lang();
  select.addEventListener("change", () => setLang(select.value as Lang));
  onLang((l) => void (select.value = l));
  return select;
}
