// The page state in the URL: the open run (#/run?run=ID) and a scenario that has not run yet
// (&s=packed), so a link or a reload opens the same page. Written with replaceState: editing
// the form does not fill the Back button.

import { type Scenario, api } from "../../api/client";
import { pack, unpack } from "../../model/packed";
import type { RunForm } from "./form";
import { loadRun } from "./runs";
import type { RunStore } from "./state";

export class UrlState {
  private timer = 0;
  /** the form as last loaded: a form still equal to it needs no `s` */
  private loadedRev = -1;
  private restoring = false;

  constructor(
    private store: RunStore,
    private form: RunForm,
  ) {
    store.on(["loaded"], (s) => {
      this.loadedRev = s.formRev;
      this.write();
    });
    store.on(["formRev"], () => {
      clearTimeout(this.timer);
      this.timer = window.setTimeout(() => this.write(), 300);
    });
  }

  /** open what the URL names; false when it names nothing (or nothing that still exists) */
  async restore(): Promise<boolean> {
    const q = new URLSearchParams(location.hash.split("?")[1] ?? "");
    const run = q.get("run");
    const packed = q.get("s");
    if (!run && !packed) return false;
    this.restoring = true;
    try {
      if (run) {
        try {
          const detail = await api.run(run);
          this.form.load(detail.scenario as Scenario);
          if (detail.status === "done") await loadRun(this.store, run, performance.now());
        } catch {
          /* the run was deleted: open the rest */
        }
      }
      if (packed) {
        try {
          this.form.load(await unpack<Scenario>(packed));
        } catch {
          /* a link cut short: keep what we have */
        }
      }
    } finally {
      this.restoring = false;
    }
    this.write();
    return true;
  }

  private async write(): Promise<void> {
    if (this.restoring) return;
    const s = this.store.get();
    const q = new URLSearchParams();
    if (s.loaded) q.set("run", s.loaded.id);
    // the form edited since the run was opened (or with no run): the scenario goes along
    if (!s.loaded || s.formRev !== this.loadedRev) q.set("s", await pack(this.form.built().scenario));
    const hash = `#/run?${q.toString()}`;
    if (location.hash !== hash) history.replaceState(null, "", hash);
  }
}
