// Tabs (WAI-ARIA tabs pattern): arrow keys move between them, one tab stop for the list.

import type { Key } from "../i18n";
import { h } from "./dom";

export interface TabSpec<Id extends string> {
  id: Id;
  key: Key;
  panel: HTMLElement;
}

export class Tabs<Id extends string> {
  readonly el: HTMLElement;
  private buttons = new Map<Id, HTMLButtonElement>();
  private panels = new Map<Id, HTMLElement>();

  constructor(
    private tabs: TabSpec<Id>[],
    onSelect: (id: Id) => void,
  ) {
    const list = h("div", { class: "tablist", role: "tablist" });
    const panels = h("div", { class: "tabpanels" });
    tabs.forEach((tab, k) => {
      const btn = h("button", { type: "button", role: "tab", id: `tab-${tab.id}`, "aria-controls": `panel-${tab.id}`, i18n: tab.key, onclick: () => onSelect(tab.id) });
      btn.addEventListener("keydown", (e) => {
        if (e.key !== "ArrowRight" && e.key !== "ArrowLeft") return;
        const next = tabs[(k + (e.key === "ArrowRight" ? 1 : tabs.length - 1)) % tabs.length];
        onSelect(next.id);
        this.buttons.get(next.id)?.focus();
        e.preventDefault();
      });
      this.buttons.set(tab.id, btn);
      list.append(btn);
      const panel = h("div", { role: "tabpanel", id: `panel-${tab.id}`, "aria-labelledby": `tab-${tab.id}`, class: "tabpanel" }, tab.panel);
      this.panels.set(tab.id, panel);
      panels.append(panel);
    });
    this.el = h("div", { class: "tabs" }, list, panels);
  }

  show(id: Id): void {
    for (const tab of this.tabs) {
      const on = tab.id === id;
      const btn = this.buttons.get(tab.id)!;
      btn.setAttribute("aria-selected", String(on));
      btn.setAttribute("tabindex", on ? "0" : "-1");
      this.panels.get(tab.id)!.hidden = !on;
    }
  }
}
