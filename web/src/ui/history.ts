// Run history: every run the server keeps, newest first; open, rename, delete.

import type { RunInfo } from "../api/client";
import { type Key, lang, t } from "../i18n";
import { fmtDate, localeOf } from "../model/format";
import { clear, h } from "./dom";

export interface HistoryActions {
  open(run: RunInfo): void;
  rename(run: RunInfo, name: string): Promise<void>;
  remove(run: RunInfo): Promise<void>;
  /** pick the run for "Compare two runs" */
  compare(run: RunInfo): void;
}

export class HistoryPanel {
  readonly el: HTMLElement;
  private list: HTMLElement;
  private runs: RunInfo[] = [];
  private editing: string | null = null;

  constructor(private actions: HistoryActions) {
    this.list = h("ul", { class: "history-list" });
    this.el = h("div", { class: "history" }, this.list);
    this.render();
  }

  set(runs: RunInfo[]): void {
    this.runs = runs;
    this.render();
  }

  render(): void {
    clear(this.list);
    if (!this.runs.length) {
      this.list.append(h("li", { class: "empty", i18n: "historyEmpty" }, t("historyEmpty")));
      return;
    }
    for (const run of this.runs) {
      const when = fmtDate(run.created_at, localeOf(lang()));
      const status = h("span", { class: `status status-${run.status}`, "data-status": run.status }, t(`run_${run.status}` as Key));
      // a cancelled run's error is the word "cancelled" again: the status says it already
      const error = run.error && run.status !== "cancelled" && run.error.trim().toLowerCase() !== run.status ? run.error : null;
      const nameCell =
        this.editing === run.id
          ? this.editor(run)
          : h("span", { class: "run-name" }, run.name);
      const li = h(
        "li",
        { "data-run": run.id, class: run.group_id ? "grouped" : "" },
        h("div", { class: "run-main" }, nameCell, h("span", { class: "meta" }, `${when} · ${run.model ?? ""}${run.group_id ? " · " + t("historyCompareGroup") : ""}`), error ? h("span", { class: "meta error-text" }, error) : null),
        status,
        h(
          "div",
          { class: "run-actions" },
          h("button", { type: "button", class: "secondary", disabled: run.status !== "done", "aria-label": `${t("historyOpen")} ${run.name}`, onclick: () => this.actions.open(run) }, t("historyOpen")),
          h("button", { type: "button", class: "secondary", disabled: run.status !== "done", "aria-label": `${t("historyCompare")} ${run.name}`, onclick: () => this.actions.compare(run) }, t("historyCompare")),
          h("button", { type: "button", class: "secondary", "aria-label": `${t("historyRename")} ${run.name}`, onclick: () => this.startEdit(run) }, t("historyRename")),
          h("button", { type: "button", class: "danger", "aria-label": `${t("historyDelete")} ${run.name}`, onclick: () => this.actions.remove(run) }, t("historyDelete")),
        ),
      );
      this.list.append(li);
    }
  }

  private startEdit(run: RunInfo): void {
    this.editing = run.id;
    this.render();
    (this.list.querySelector(`li[data-run="${run.id}"] input`) as HTMLInputElement | null)?.focus();
  }

  private editor(run: RunInfo): HTMLElement {
    const input = h("input", { type: "text", value: run.name, "aria-label": t("historyName", { name: run.name }), maxlength: 200 });
    const save = async () => {
      const name = input.value.trim();
      this.editing = null;
      if (name && name !== run.name) await this.actions.rename(run, name);
      else this.render();
    };
    input.addEventListener("keydown", (e) => {
      if (e.key === "Enter") {
        e.preventDefault();
        void save();
      } else if (e.key === "Escape") {
        this.editing = null;
        this.render();
      }
    });
    return h("span", { class: "rename" }, input, h("button", { type: "button", onclick: () => void save() }, t("historySave")));
  }
}
