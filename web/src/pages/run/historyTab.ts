// The History tab: the server's runs; opening one loads its scenario into the form and its
// results into every panel.

import { type RunInfo, type Scenario, api } from "../../api/client";
import { t } from "../../i18n";
import { HistoryPanel } from "../../ui/history";
import type { RunForm } from "./form";
import { loadRun } from "./runs";
import type { RunStore } from "./state";

export class HistoryTab {
  readonly panel: HistoryPanel;

  constructor(store: RunStore, form: RunForm, compare: (run: RunInfo) => void) {
    this.panel = new HistoryPanel({
      open: async (run: RunInfo) => {
        const detail = await api.run(run.id);
        form.load(detail.scenario as Scenario);
        await loadRun(store, run.id, performance.now());
        await store.set({ tab: "plots" });
        window.scrollTo({ top: 0, behavior: "smooth" });
      },
      compare,
      rename: async (run, name) => {
        await api.rename(run.id, name);
        await this.refresh();
      },
      remove: async (run) => {
        if (!window.confirm(t("deleteConfirm", { name: run.name }))) return;
        await api.remove(run.id);
        if (store.get().loaded?.id === run.id) {
          delete document.body.dataset.results;
          await store.set({ loaded: null });
        }
        await this.refresh();
      },
    });
    store.on(["historyRev"], () => this.refresh());
    store.on(["tab"], (s) => (s.tab === "history" ? this.refresh() : undefined));
    store.on(["lang"], () => this.panel.render());
  }

  async refresh(): Promise<void> {
    try {
      this.panel.set(await api.runs());
    } catch {
      /* the server is away; the list stays as it was */
    }
  }
}
