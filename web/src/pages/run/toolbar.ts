// The run page's tools in the top bar: the preset menu, YAML import and export.

import { InvalidScenario, type PresetInfo, type Scenario, api } from "../../api/client";
import { lang } from "../../i18n";
import { presetTitle } from "../../i18n/presetTitles";
import { h } from "../../ui/dom";
import type { ActionsPanel } from "./actions";
import type { RunForm } from "./form";
import type { RunStore } from "./state";

export class Toolbar {
  readonly el: HTMLElement;
  private presets: PresetInfo[] = [];
  private presetSelect = h("select", { id: "preset", "data-i18n-label": "preset" }, h("option", { value: "", i18n: "presetDefaults" }));

  constructor(
    store: RunStore,
    private form: RunForm,
    private actions: ActionsPanel,
  ) {
    const fileInput = h("input", { type: "file", accept: ".yaml,.yml,.json,application/yaml,application/json", hidden: true, id: "import-file" });
    fileInput.addEventListener("change", () => {
      const file = fileInput.files?.[0];
      if (file) void this.importFile(file);
      fileInput.value = "";
    });
    this.presetSelect.addEventListener("change", async () => {
      const name = this.presetSelect.value;
      if (!name) return this.form.restoreDefaults();
      this.form.load(await api.preset(name), name);
    });
    store.on(["preset"], (s) => void (this.presetSelect.value = s.preset));
    store.on(["lang"], () => this.relabelPresets());
    this.el = h(
      "div",
      { class: "tools" },
      this.presetSelect,
      h("button", { type: "button", class: "secondary", i18n: "importYaml", onclick: () => fileInput.click() }),
      fileInput,
      h("button", { type: "button", class: "secondary", i18n: "exportYaml", onclick: () => void this.exportYaml() }),
      h("button", { type: "button", class: "secondary", i18n: "printReport", id: "print", onclick: () => window.print() }),
    );
  }

  async listPresets(): Promise<void> {
    this.presets = await api.presets();
    for (const p of this.presets) this.presetSelect.append(h("option", { value: p.name, "data-preset": p.name }, this.presetText(p)));
  }

  /** "thesis · Thesis app example: …", the title in the page's language */
  private presetText(p: PresetInfo): string {
    const title = presetTitle(p.name, p.title ?? "", lang());
    return title ? `${p.name} · ${title}` : p.name;
  }

  private relabelPresets(): void {
    for (const p of this.presets) {
      const option = this.presetSelect.querySelector(`option[data-preset="${CSS.escape(p.name)}"]`);
      if (option) option.textContent = this.presetText(p);
    }
  }

  private async importFile(file: File): Promise<void> {
    try {
      const scenario: Scenario = await api.importYaml(await file.text());
      this.form.load(scenario);
      this.actions.setStatus(null);
    } catch (err) {
      this.actions.setStatus("importFailed");
      if (err instanceof InvalidScenario) this.form.listIssues(err);
      else this.form.clearIssues();
    }
  }

  private async exportYaml(): Promise<void> {
    const built = this.form.built();
    try {
      const text = await api.exportYaml(built.scenario);
      const name = String((built.scenario as { name?: string }).name || "scenario").replace(/[^\w.-]+/g, "-");
      const url = URL.createObjectURL(new Blob([text], { type: "application/yaml" }));
      const a = h("a", { href: url, download: `${name}.yaml` });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    } catch (err) {
      this.actions.failed(err, built);
    }
  }
}
