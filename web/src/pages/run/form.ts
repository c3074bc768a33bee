// The form of the run page: the parameters and thrusters panels, the scenario they edit (a
// preset, an imported file, a past run), and their messages: the page's own checks first (not a
// number, a pulse ending before it starts), the server's once those pass.

import { InvalidScenario, type Scenario, type ScenarioWarning, type ValidationIssue, api } from "../../api/client";
import { type Key, lang, t } from "../../i18n";
import { type CodedMessage, bareLabel, messageText, timeText } from "../../i18n/messages";
import { localIssues, type LocalIssue } from "../../model/checks";
import { readNumber } from "../../model/numberText";
import { faultLines } from "../../model/thrusterFaults";
import { applyEnvironment, environmentDraft } from "../../model/environmentDraft";
import { environmentInputId, isEnvironmentPath, pruneBranches } from "../../model/environmentIssues";
import { type Built, type ControlRef, type FieldId, type FormState, controlForField, formFromScenario, scenarioFromForm } from "../../model/form";
import { SHORT, defaultRunName } from "../../model/runName";
import { LayoutSketch } from "../../scene/layoutSketch";
import { clear, h } from "../../ui/dom";
import { ParamsPanel } from "../../ui/params";
import { ThrustersPanel } from "../../ui/thrusters";
import { EnvironmentPanel } from "./environmentPanel";
import type { RunState, RunStore } from "./state";

/** the control an issue belongs to: its field's, but a rule about the whole schedule (`firings`)
 * has none (it goes in the list) unless it is the propellant's, which Isp answers */
function issueControl(issue: ValidationIssue, built: Built, orbitKind: string): ControlRef | null {
  if (issue.field === "firings") return issue.code === "propellant" ? { kind: "field", id: "isp" } : null;
  return controlForField(issue.field, built, orbitKind);
}

export class RunForm {
  readonly params: ParamsPanel;
  readonly thrusters: ThrustersPanel;
  /** the real environment's fields, in the parameters' Advanced part */
  readonly environment: EnvironmentPanel;
  /** messages that belong to no field */
  readonly issues = h("ul", { class: "issues", "aria-live": "polite" });
  private base: Scenario = {} as Scenario;
  private defaults: Scenario = {} as Scenario;
  /** the form as loaded, before the user's changes: an unchanged name field is a default name */
  private loadedForm: FormState | null = null;
  /** what a run's default name tells its changes against: the preset, or the defaults */
  private presetForm: FormState | null = null;
  private presetName = "";
  private sketch: LayoutSketch;
  private validateTimer = 0;
  /** a scenario is being loaded: the control section it brings is no edit */
  private loading = false;
  /** controls the user has changed: live validation speaks only about those */
  private touched = new Set<string>();
  /** the server's messages on screen, worded again when the language changes */
  /** the server's last "valid" answer about the form (its scenario as JSON, and the warnings):
   * Simulate on an unchanged form does not ask again */
  private lastValid: { key: string; warnings: ScenarioWarning[] } | null = null;
  private shown: { issues: ValidationIssue[]; built: Built; only?: Set<string>; warnings: ScenarioWarning[] } | null = null;

  constructor(private store: RunStore) {
    this.params = new ParamsPanel(
      () => this.changed(),
      () => this.restoreDefaults(),
    );
    this.thrusters = new ThrustersPanel(() => this.changed());
    this.environment = new EnvironmentPanel((id) => {
      if (id) this.touched.add(id);
      this.changed();
    });
    this.params.more.append(this.environment.el);
    this.sketch = new LayoutSketch(this.thrusters.sketchHost);
    for (const el of [this.params.el, this.thrusters.el]) {
      el.addEventListener("change", (e) => {
        const id = (e.target as HTMLElement | null)?.id;
        if (id) this.touched.add(id);
      });
    }
    store.on(["firing"], (s) => this.thrusters.showFiring(s.firing));
    // the Control panel's edits are the form's: validated as the rest is
    store.on(["control"], () => {
      if (!this.loading) this.changed();
    });
    store.on(["lang"], () => {
      this.thrusters.set(this.thrusters.get());
      this.thrusters.showFaults(faultLines((this.base as { thrusters?: Parameters<typeof faultLines>[0] }).thrusters, lang()));
      this.environment.relabel();
      this.reshow();
    });
  }

  setDefaults(scenario: Scenario): void {
    this.defaults = scenario;
  }

  /** load a scenario; `preset` when it is one ("" for the thesis app's defaults), absent for a
   * file, a past run or a link, whose changes are then told against the defaults */
  load(scenario: Scenario, preset?: string): void {
    this.base = structuredClone(scenario);
    void this.store.set({ preset: preset ?? "" });
    const form = formFromScenario(this.base);
    this.loadedForm = structuredClone(form);
    if (preset !== undefined) {
      this.presetForm = structuredClone(form);
      this.presetName = preset || form.values.name;
    } else {
      this.presetForm = formFromScenario(this.defaults);
      // a past run's default name starts with its preset: keep that, not the whole name
      this.presetName = form.values.name.split(" · ")[0] || "untitled";
    }
    this.touched.clear();
    this.loading = true;
    void this.store.set({ control: (this.base.control as RunState["control"]) ?? null, controlLoaded: this.store.get().controlLoaded + 1 });
    this.loading = false;
    this.params.setValues(form.values);
    this.thrusters.set(form.thrusters);
    this.thrusters.showFaults(faultLines((this.base as { thrusters?: Parameters<typeof faultLines>[0] }).thrusters, lang()));
    this.environment.set(environmentDraft(this.base));
    this.clearIssues();
    this.changed(false);
  }

  restoreDefaults(): void {
    this.load(this.defaults, "");
  }

  state(): FormState {
    return { values: this.params.values(), thrusters: this.thrusters.get() };
  }

  duration(): number {
    const d = readNumber(this.params.values().duration);
    return Number.isFinite(d) && d > 0 ? d : 10;
  }

  /** the scenario to send; a run the user did not name is named after its preset, changes and time */
  built(forRun = false): Built {
    const form = this.state();
    const built = scenarioFromForm(form, this.base);
    (built.scenario as { control?: unknown }).control = this.store.get().control; // the Control panel's
    applyEnvironment(this.environment.draft, built.scenario);
    const loadedName = this.loadedForm?.values.name ?? "";
    if (forRun && this.loadedForm && this.presetForm && form.values.name.trim() === loadedName.trim()) {
      (built.scenario as { name?: string }).name = defaultRunName(form, this.presetForm, {
        preset: this.presetName || "untitled",
        short: SHORT,
        at: new Date(),
        locale: lang() === "es" ? "es-ES" : "en-GB",
      });
    }
    return built;
  }

  private changed(validate = true): void {
    const v = this.params.values();
    this.sketch.update([readNumber(v.lx), readNumber(v.ly), readNumber(v.lz)], this.thrusters.enabledIds());
    void this.store.set({ formRev: this.store.get().formRev + 1 });
    this.params.el.dataset.formRev = String(this.store.get().formRev);
    if (validate) {
      clearTimeout(this.validateTimer);
      this.validateTimer = window.setTimeout(() => void this.validate(), 250);
    }
  }

  /** the page's own checks; shows those of `only` (every one when absent); true when there are none */
  checkLocally(only?: Set<string>): boolean {
    const found = localIssues(this.state());
    for (const issue of found) {
      if (only && !only.has(issue.control)) continue;
      this.showLocal(issue);
    }
    return found.length === 0;
  }

  /** before a run: true when the page finds nothing; otherwise every message, the page's own
   * and the server's for the other fields, is shown */
  async checkAll(): Promise<boolean> {
    this.clearIssues();
    if (localIssues(this.state()).length === 0) return true;
    const built = this.built();
    try {
      await api.validate(built.scenario);
    } catch (err) {
      if (err instanceof InvalidScenario) this.showIssues(err, built);
    }
    this.checkLocally();
    return false;
  }

  /** before a run: the page's checks, then the server's on the scenario to be sent (a 200
   * either way, so a refusal logs no 422 in the console); true when both pass, otherwise every
   * message is on screen: at its field, or in the list under Simulate */
  async checkForRun(built: Built): Promise<{ ok: boolean; atFields: number }> {
    if (!(await this.checkAll())) return { ok: false, atFields: 1 };
    // the run's name may be made for it (defaultRunName, always valid): the rest is what was asked
    const key = JSON.stringify({ ...built.scenario, name: this.built().scenario.name });
    if (this.lastValid?.key === key) {
      this.showWarnings(this.lastValid.warnings);
      return { ok: true, atFields: 0 };
    }
    try {
      const warnings = await api.validate(built.scenario);
      this.lastValid = { key, warnings };
      this.showWarnings(warnings);
      return { ok: true, atFields: 0 };
    } catch (err) {
      if (!(err instanceof InvalidScenario)) throw err;
      return { ok: false, atFields: this.showIssues(err, built) };
    }
  }

  private showLocal(issue: LocalIssue): void {
    const msg = t(issue.kind === "notNumber" ? "notNumber" : "endAfterStart");
    const p = /^th(\d)-p(\d+)-(start|end)$/.exec(issue.control);
    if (p) this.thrusters.setPulseError(Number(p[1]), Number(p[2]), p[3] as "start" | "end", msg);
    else this.params.setError(issue.control.slice(2) as FieldId, msg);
  }

  private async validate(): Promise<void> {
    this.clearIssues();
    // a request that can only fail would log a 422: ask the server once the page's checks pass
    if (!this.checkLocally(this.touched)) return;
    const rev = this.store.get().formRev;
    const built = this.built();
    try {
      const warnings = await api.validate(built.scenario);
      this.lastValid = { key: JSON.stringify(built.scenario), warnings };
      this.clearIssues();
      this.showWarnings(warnings);
    } catch (err) {
      if (err instanceof InvalidScenario) this.showIssues(err, built, this.touched);
    }
    // for tests: the server's answer about the form as it was at this edit is on screen
    this.params.el.dataset.validated = String(rev);
  }

  /** valid, but worth a word (an orbit the atmosphere would end): listed, the run still allowed */
  showWarnings(warnings: ScenarioWarning[]): void {
    const built = this.built();
    this.shown = { issues: [], built, warnings };
    for (const w of warnings) {
      this.issues.append(h("li", { class: "warning", role: "note" }, `${t("warning")}: ${this.named(w, built)}`));
    }
  }

  clearIssues(): void {
    this.params.clearErrors();
    this.thrusters.clearErrors();
    this.environment.showIssues([]);
    clear(this.issues);
    this.shown = null;
    void this.store.set({ controlIssues: [] });
  }

  /** the server's issues, each at its control, those of no control (the whole schedule's, as the
   * thrust bound on `firings`) in the list under Simulate; `only`: as the user types, the field
   * issues of the controls touched (and every list issue). Returns how many went to a field. */
  showIssues(err: InvalidScenario, built: Built, only?: Set<string>): number {
    let atFields = 0;
    this.clearIssues();
    this.shown = { issues: err.issues, built, only, warnings: [] };
    const orbitKind = this.params.values().orbitKind;
    // the control section's issues are the Control panel's to show, as the user edits it
    const isControl = (i: ValidationIssue) => i.field === "control" || i.field.startsWith("control.");
    void this.store.set({ controlIssues: err.issues.filter(isControl) });
    // the environment's, the Environment part's (of a union's branches, the one sent)
    const environment = pruneBranches(err.issues.filter((i) => isEnvironmentPath(i.field)));
    this.environment.showIssues(only ? environment.filter((i) => only.has(environmentInputId(i.field) ?? "")) : environment);
    for (const issue of err.issues.filter((i) => !isControl(i) && !isEnvironmentPath(i.field))) {
      const ref = issueControl(issue, built, orbitKind);
      if (only && ref) {
        const control =
          ref?.kind === "field" ? `f-${ref.id}` : ref?.kind === "pulse" ? `th${ref.thruster}-p${ref.pulse}-${ref.end}` : null;
        // the output-row limit is as much the duration's as the step's
        const alsoDuration = issue.code === "output_rows" && only.has("f-duration");
        if (!alsoDuration && (!control || !only.has(control))) continue;
      }
      const msg = this.wording(issue, built);
      if (ref) atFields++;
      if (ref?.kind === "field") this.params.setError(ref.id, msg, this.fixFor(issue));
      else if (ref?.kind === "pulse") this.thrusters.setPulseError(ref.thruster, ref.pulse, ref.end, msg);
      else if (ref?.kind === "thruster") this.thrusters.setThrusterError(ref.thruster, msg);
      else this.issues.append(h("li", { class: "issue" }, this.named(issue, built)));
    }
    return atFields + err.issues.filter(isControl).length + environment.length;
  }

  /** a message list for an import that failed */
  listIssues(err: InvalidScenario): void {
    this.clearIssues();
    for (const i of err.issues) this.issues.append(h("li", {}, this.named(i, null)));
  }

  private reshow(): void {
    const shown = this.shown;
    if (!shown) return;
    if (shown.issues.length) this.showIssues(new InvalidScenario(shown.issues), shown.built, shown.only);
    else {
      clear(this.issues);
      this.showWarnings(shown.warnings);
    }
  }

  /** the form's label of a scenario path, without its unit; null when no control shows it */
  private label(path: string, built: Built | null): string | null {
    if (isEnvironmentPath(path)) return this.environment.label(path);
    if (path === "firings") return t("firingsWord");
    const ref = controlForField(path, built, this.params.values().orbitKind);
    if (ref?.kind === "field") return bareLabel(t(ref.id as Key));
    if (ref?.kind === "pulse") {
      const key = ref.pulse === 0 ? ref.end : ref.end === "start" ? "startPulse" : "endPulse";
      return bareLabel(t(key, { n: ref.thruster, p: ref.pulse + 1 }));
    }
    return null;
  }

  private wording(m: CodedMessage, built: Built | null): string {
    return messageText(m, (path) => this.label(path, built), lang());
  }

  /** "Label: message" for a message listed apart from its field */
  private named(m: CodedMessage, built: Built | null): string {
    const where = m.field ? (this.label(m.field, built) ?? m.field) : "";
    const msg = this.wording(m, built);
    return where ? `${where}: ${msg}` : msg;
  }

  /** the one-click fix an issue offers: the output step that fits the row limit */
  private fixFor(issue: ValidationIssue): { label: string; apply: () => void } | undefined {
    const fit = Number(issue.params?.fit_step_s);
    if (issue.code !== "output_rows" || !(fit > 0)) return undefined;
    return {
      label: t("useFitStep", { fit: timeText(fit, lang()) }),
      apply: () => {
        this.params.setValue("outputStep", String(fit));
        this.touched.add("f-outputStep");
        this.changed();
      },
    };
  }
}
