// The Control panel: the scenario's `control:` section (docs/control.md): on or off, the control
// rate, the loop's bandwidth and damping, and the modes by start time with each mode's fields.
// It talks only through the store: it shows the section of a scenario the form loads
// (`controlLoaded`), publishes its edits (`control`) and shows the server's issues about them
// (`controlIssues`).

import type { ValidationIssue } from "../../api/client";
import { type Key, lang, t } from "../../i18n";
import { bareLabel, messageText } from "../../i18n/messages";
import { type ControlDraft, type ModeDraft, MODE_KINDS, TOWARD, controlFromDraft, draftFromControl, newMode } from "../../model/controlDraft";
import { clear, h } from "../../ui/dom";
import type { RunStore } from "./state";

type ModeText = "at" | "yaw" | "pitch" | "roll" | "maxRate";
const AXES = ["x", "y", "z"];

/** the scenario's names of a mode's fields -> the panel's */
const MODE_FIELDS: Record<string, string> = {
  at_s: "at",
  mode: "mode",
  reference: "reference",
  yaw_deg: "yaw",
  pitch_deg: "pitch",
  roll_deg: "roll",
  max_rate_deg_s: "maxRate",
  axis_b: "axis-0",
  toward: "toward",
  direction_eci: "dir-0",
};

/** the control's id of a scenario path under `control`, null when none shows it */
export function controlInputId(path: string): string | null {
  const top: Record<string, string> = { "control.rate_hz": "ctl-rate", "control.gains.bandwidth_hz": "ctl-bandwidth", "control.gains.damping": "ctl-damping" };
  if (top[path]) return top[path];
  const m = /^control\.modes\[(\d+)\]\.(\w+)(?:\[(\d)\])?/.exec(path);
  if (!m || !MODE_FIELDS[m[2]]) return null;
  const field = m[3] !== undefined ? MODE_FIELDS[m[2]].replace("-0", `-${m[3]}`) : MODE_FIELDS[m[2]];
  return `ctl-m${m[1]}-${field}`;
}

export class ControlPanel {
  readonly el: HTMLElement;
  private draft: ControlDraft = draftFromControl(null);
  private body = h("div", { class: "control-body" });
  private general = h("ul", { class: "issues", "aria-live": "polite" });
  private toggle = h("input", { type: "checkbox", id: "ctl-on" });
  private labels = new Map<string, string>();

  constructor(private store: RunStore) {
    this.toggle.addEventListener("change", () => {
      this.draft.on = this.toggle.checked;
      this.render();
      this.publish();
    });
    this.el = h(
      "section",
      { class: "panel control", "aria-labelledby": "control-title" },
      h("h2", { id: "control-title", i18n: "controlTitle" }),
      h("div", { class: "field check" }, this.toggle, h("label", { for: "ctl-on", i18n: "controlOn" })),
      h("p", { class: "hint", i18n: "controlHint" }),
      this.body,
      this.general,
    );
    store.on(["controlLoaded"], (s) => {
      this.draft = draftFromControl(s.control);
      this.render();
    });
    store.on(["lang"], () => this.render());
    store.on(["controlIssues"], (s) => this.showIssues(s.controlIssues));
    this.render();
  }

  private publish(): void {
    void this.store.set({ control: controlFromDraft(this.draft) });
  }

  /** a labelled text input for a number the draft holds */
  private number(id: string, key: Key, args: Record<string, string | number>, get: () => string, set: (v: string) => void): HTMLElement {
    const input = h("input", { id, type: "text", class: "num", inputmode: "decimal", spellcheck: "false", autocomplete: "off", value: get(), "aria-describedby": `${id}-err` });
    input.addEventListener("change", () => {
      set(input.value);
      this.publish();
    });
    input.addEventListener("input", () => this.setError(id, null));
    this.labels.set(id, bareLabel(t(key, args)));
    return h("div", { class: "field" }, h("label", { for: id, i18n: key, args }), input, h("p", { class: "error", id: `${id}-err`, "aria-live": "polite" }));
  }

  private choice<T extends string>(id: string, key: Key, args: Record<string, string | number>, options: readonly T[], optionKey: (o: T) => Key, get: () => T, set: (v: T) => void): HTMLElement {
    const select = h("select", { id, "aria-describedby": `${id}-err` }, ...options.map((o) => h("option", { value: o, i18n: optionKey(o) })));
    select.value = get();
    select.addEventListener("change", () => {
      set(select.value as T);
      this.render();
      this.publish();
    });
    this.labels.set(id, bareLabel(t(key, args)));
    return h("div", { class: "field" }, h("label", { for: id, i18n: key, args }), select, h("p", { class: "error", id: `${id}-err`, "aria-live": "polite" }));
  }

  private modeRow(m: ModeDraft, j: number): HTMLElement {
    const k = j + 1;
    const p = `ctl-m${j}`;
    const text = (f: ModeText, key: Key) => this.number(`${p}-${f}`, key, { k }, () => m[f], (v) => (m[f] = v));
    const vector = (which: "axis" | "direction", key: Key) =>
      AXES.map((c, i) => this.number(`${p}-${which === "axis" ? "axis" : "dir"}-${i}`, key, { k, c }, () => m[which][i], (v) => (m[which][i] = v)));
    const parts: HTMLElement[] = [
      text("at", "controlModeAt"),
      this.choice(`${p}-mode`, "controlMode", { k }, MODE_KINDS, (o) => `mode_${o}` as Key, () => m.mode, (v) => (m.mode = v)),
    ];
    if (m.mode === "hold" || m.mode === "slew") {
      parts.push(
        this.choice(`${p}-reference`, "controlReference", { k }, ["lvlh", "eci"] as const, (o) => (o === "lvlh" ? "refLvlh" : "refEci"), () => m.reference, (v) => (m.reference = v)),
        text("yaw", "controlYaw"),
        text("pitch", "controlPitch"),
        text("roll", "controlRoll"),
      );
      if (m.mode === "slew") parts.push(text("maxRate", "controlMaxRate"));
    } else if (m.mode === "point") {
      parts.push(...vector("axis", "controlAxis"));
      parts.push(this.choice(`${p}-toward`, "controlToward", { k }, TOWARD, (o) => `toward_${o}` as Key, () => m.toward, (v) => (m.toward = v)));
      if (m.toward === "inertial") parts.push(...vector("direction", "controlDirection"));
    }
    const remove =
      this.draft.modes.length > 1
        ? h("button", {
            type: "button",
            class: "link",
            "data-i18n": "controlRemove",
            args: { k },
            onclick: () => {
              this.draft.modes.splice(j, 1);
              this.render();
              this.publish();
            },
          })
        : null;
    return h("fieldset", { class: "control-mode" }, h("legend", { i18n: "controlMode", args: { k } }), ...parts, remove);
  }

  private render(): void {
    clear(this.body);
    this.labels.clear();
    this.toggle.checked = this.draft.on;
    this.body.hidden = !this.draft.on;
    if (!this.draft.on) return;
    const d = this.draft;
    this.body.append(
      h(
        "div",
        { class: "fields" },
        this.number("ctl-rate", "controlRate", {}, () => d.rate, (v) => (d.rate = v)),
        this.number("ctl-bandwidth", "controlBandwidth", {}, () => d.bandwidth, (v) => (d.bandwidth = v)),
        this.number("ctl-damping", "controlDamping", {}, () => d.damping, (v) => (d.damping = v)),
      ),
      h("h3", { i18n: "controlModes" }),
      ...d.modes.map((m, j) => this.modeRow(m, j)),
      h("button", {
        type: "button",
        class: "secondary",
        i18n: "controlAdd",
        onclick: () => {
          const last = d.modes[d.modes.length - 1];
          d.modes.push(newMode(last ? last.at : "0", "hold"));
          this.render();
          this.publish();
        },
      }),
    );
    this.showIssues(this.store.get().controlIssues);
  }

  private setError(id: string, msg: string | null): void {
    const input = document.getElementById(id);
    const err = document.getElementById(`${id}-err`);
    if (!input || !err) return;
    err.textContent = msg ?? "";
    if (msg) input.setAttribute("aria-invalid", "true");
    else input.removeAttribute("aria-invalid");
  }

  private showIssues(issues: ValidationIssue[]): void {
    for (const id of this.labels.keys()) this.setError(id, null);
    clear(this.general);
    const label = (path: string) => {
      const id = controlInputId(path);
      return id ? (this.labels.get(id) ?? null) : null;
    };
    for (const issue of issues) {
      const msg = messageText(issue, label, lang());
      const id = controlInputId(issue.field);
      if (id && this.labels.has(id)) this.setError(id, msg);
      else this.general.append(h("li", {}, `${label(issue.field) ?? issue.field}: ${msg}`));
    }
  }
}
