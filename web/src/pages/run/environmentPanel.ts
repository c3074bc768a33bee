// The Environment part of the Advanced parameters (docs/environment.md): the Sun and the Moon,
// drag with its atmosphere, space weather and shape, solar radiation pressure with its shape and
// shadow, the magnetic field and the residual dipole, the box's surface, the deployed panels,
// the update step and the force columns. The form owns it (as it owns the parameters): it loads
// a scenario's draft, reads the draft back when it builds the scenario, and hands it the
// server's messages about these fields.

import type { ValidationIssue } from "../../api/client";
import { type Key, lang, t } from "../../i18n";
import { bareLabel, messageText } from "../../i18n/messages";
import { ATMOSPHERES, DEFAULT_ENVIRONMENT, type EnvironmentDraft, type PanelDraft, SHADOWS, type Vec3Text, newPanel } from "../../model/environmentDraft";
import { environmentInputId } from "../../model/environmentIssues";
import { clear, h } from "../../ui/dom";

const AXES = ["x", "y", "z"];
type Text<T> = { [K in keyof T]: T[K] extends string ? K : never }[keyof T];

export class EnvironmentPanel {
  readonly el: HTMLElement;
  private d: EnvironmentDraft = structuredClone(DEFAULT_ENVIRONMENT);
  private body = h("div", { class: "env-body" });
  private general = h("ul", { class: "issues", "aria-live": "polite" });
  /** each control's label without its unit, for messages that name it */
  private labels = new Map<string, string>();
  private shown: ValidationIssue[] = [];

  constructor(private onChange: (id?: string) => void) {
    this.el = h(
      "fieldset",
      { class: "environment", "aria-labelledby": "env-title" },
      h("legend", { id: "env-title", i18n: "envTitle" }),
      h("p", { class: "hint", i18n: "envHint" }),
      this.body,
      this.general,
    );
    this.render();
  }

  get draft(): EnvironmentDraft {
    return this.d;
  }

  set(draft: EnvironmentDraft): void {
    this.d = structuredClone(draft);
    this.shown = [];
    this.render();
  }

  /** the label of the control that shows a path, null when none does */
  label(path: string): string | null {
    const id = environmentInputId(path);
    return id ? (this.labels.get(id) ?? null) : null;
  }

  /** the controls' ids on show */
  has(id: string): boolean {
    return this.labels.has(id);
  }

  relabel(): void {
    this.render();
  }

  /** `id`: a button's, which fires no change event: the form counts it as edited */
  private edited(rerender: boolean, id?: string): void {
    if (rerender) {
      // the controls are made again: keep the keyboard where it was
      const focused = (document.activeElement as HTMLElement | null)?.id;
      this.render();
      if (focused) this.el.querySelector<HTMLElement>(`#${focused}`)?.focus();
    }
    this.onChange(id);
  }

  private errorOf(id: string) {
    return h("p", { class: "error", id: `${id}-err`, "aria-live": "polite" });
  }

  private text(id: string, key: Key, args: Record<string, string | number>, get: () => string, set: (v: string) => void): HTMLElement {
    const input = h("input", { id, type: "text", class: "num", inputmode: "decimal", spellcheck: "false", autocomplete: "off", value: get(), "aria-describedby": `${id}-err` });
    input.addEventListener("change", () => {
      set(input.value);
      this.edited(false);
    });
    input.addEventListener("input", () => this.setError(id, null));
    this.labels.set(id, bareLabel(t(key, args)));
    return h("div", { class: "field" }, h("label", { for: id, i18n: key, args }), input, this.errorOf(id));
  }

  private field<K extends Text<EnvironmentDraft>>(id: string, key: Key, name: K): HTMLElement {
    return this.text(id, key, {}, () => this.d[name] as string, (v) => ((this.d[name] as string) = v));
  }

  private vector(prefix: string, key: Key, args: Record<string, string | number>, v: Vec3Text): HTMLElement[] {
    return AXES.map((c, i) => this.text(`${prefix}-${i}`, key, { ...args, c }, () => v[i], (x) => (v[i] = x)));
  }

  private check(id: string, key: Key, get: () => boolean, set: (v: boolean) => void, rerender = false): HTMLElement {
    const input = h("input", { id, type: "checkbox", "aria-describedby": `${id}-err` });
    input.checked = get();
    input.addEventListener("change", () => {
      set(input.checked);
      this.edited(rerender);
    });
    this.labels.set(id, bareLabel(t(key)));
    return h("div", { class: "field check" }, input, h("label", { for: id, i18n: key }), this.errorOf(id));
  }

  private choice<T extends string>(id: string, key: Key, options: readonly T[], optionKey: (o: T) => Key, get: () => T, set: (v: T) => void): HTMLElement {
    const select = h("select", { id, "aria-describedby": `${id}-err` }, ...options.map((o) => h("option", { value: o, i18n: optionKey(o) })));
    select.value = get();
    select.addEventListener("change", () => {
      set(select.value as T);
      this.edited(true);
    });
    this.labels.set(id, bareLabel(t(key)));
    return h("div", { class: "field" }, h("label", { for: id, i18n: key }), select, this.errorOf(id));
  }

  private panelRow(p: PanelDraft, j: number): HTMLElement {
    const k = j + 1;
    const pre = `env-p${j}`;
    const one = (f: "area" | "cd" | "specular" | "diffuse", key: Key) => this.text(`${pre}-${f}`, key, { k }, () => p[f], (v) => (p[f] = v));
    return h(
      "fieldset",
      { class: "env-panel" },
      h("legend", { i18n: "envPanel", args: { k } }),
      h(
        "div",
        { class: "fields" },
        one("area", "envPanelArea"),
        ...this.vector(`${pre}-normal`, "envPanelNormal", { k }, p.normal),
        ...this.vector(`${pre}-centre`, "envPanelCentre", { k }, p.centre),
        one("cd", "envPanelCd"),
        one("specular", "envPanelSpecular"),
        one("diffuse", "envPanelDiffuse"),
      ),
      h("button", {
        type: "button",
        class: "link",
        id: `${pre}-remove`,
        i18n: "envPanelRemove",
        args: { k },
        onclick: () => {
          this.d.panels.splice(j, 1);
          this.edited(true, "env-panel-add");
        },
      }),
    );
  }

  private render(): void {
    clear(this.body);
    this.labels.clear();
    const d = this.d;
    const fields = (...els: (HTMLElement | null)[]) => h("div", { class: "fields" }, ...els);
    const drag: HTMLElement[] = [this.choice("env-drag", "envDrag", ["off", ...ATMOSPHERES] as const, (o) => (o === "off" ? "envOff" : (`atm_${o}` as Key)), () => d.drag, (v) => (d.drag = v))];
    if (d.drag === "nrlmsise00") {
      if (d.weatherFile !== null) drag.push(h("p", { class: "hint", i18n: "envWeatherFile", args: { file: d.weatherFile } }));
      else drag.push(this.field("env-f107", "envF107", "f107"), this.field("env-f107a", "envF107a", "f107a"), this.field("env-ap", "envAp", "ap"));
    }
    if (d.drag !== "off") {
      drag.push(this.choice("env-drag-shape", "envDragShape", ["facets", "cannonball"] as const, (o) => `shape_${o}` as Key, () => d.dragShape, (v) => (d.dragShape = v)));
      if (d.dragShape === "cannonball") drag.push(this.field("env-drag-area", "envDragArea", "dragArea"), this.field("env-drag-cd", "envDragCd", "dragCd"));
    }
    const srp: HTMLElement[] = [
      this.choice("env-srp", "envSrp", ["off", "facets", "cannonball"] as const, (o) => (o === "off" ? "envOff" : (`shape_${o}` as Key)), () => d.srp, (v) => (d.srp = v)),
    ];
    if (d.srp === "cannonball") srp.push(this.field("env-srp-area", "envSrpArea", "srpArea"), this.field("env-srp-cr", "envSrpCr", "srpCr"));
    if (d.srp !== "off") srp.push(this.choice("env-shadow", "envShadow", SHADOWS, (o) => `shadow_${o}` as Key, () => d.shadow, (v) => (d.shadow = v)));
    const magnetic: HTMLElement[] = [
      this.choice("env-magnetic", "envMagnetic", ["off", "igrf"] as const, (o) => (o === "off" ? "envOff" : "envIgrf"), () => (d.magnetic ? "igrf" : "off"), (v) => (d.magnetic = v === "igrf")),
    ];
    if (d.magnetic) magnetic.push(...this.vector("env-dipole", "envDipole", {}, d.dipole));
    this.body.append(
      fields(
        this.check("env-sun", "envSun", () => d.sun, (v) => (d.sun = v)),
        this.check("env-moon", "envMoon", () => d.moon, (v) => (d.moon = v)),
      ),
      fields(...drag),
      fields(...srp),
      fields(...magnetic),
      h("h3", { i18n: "envSurface" }),
      fields(this.field("env-surf-cd", "envSurfCd", "surfaceCd"), this.field("env-surf-specular", "envSurfSpecular", "surfaceSpecular"), this.field("env-surf-diffuse", "envSurfDiffuse", "surfaceDiffuse")),
      h("h3", { i18n: "envPanels" }),
      ...d.panels.map((p, j) => this.panelRow(p, j)),
      h(
        "div",
        { class: "field" },
        h("button", {
          type: "button",
          class: "secondary",
          id: "env-panel-add",
          i18n: "envPanelAdd",
          "aria-describedby": "env-panel-add-err",
          onclick: () => {
            d.panels.push(newPanel());
            this.edited(true, "env-panel-add");
          },
        }),
        this.errorOf("env-panel-add"),
      ),
      fields(this.field("env-update", "envUpdate", "update"), this.check("env-forces", "envForces", () => d.forces, (v) => (d.forces = v))),
    );
    this.labels.set("env-panel-add", bareLabel(t("envPanels")));
    this.showIssues(this.shown);
  }

  private setError(id: string, msg: string | null): void {
    const input = this.el.querySelector<HTMLElement>(`#${id}`);
    const err = this.el.querySelector<HTMLElement>(`#${id}-err`);
    if (!input || !err) return;
    err.textContent = msg ?? "";
    if (msg) input.setAttribute("aria-invalid", "true");
    else input.removeAttribute("aria-invalid");
  }

  /** the server's messages about these fields: under their controls, or listed below them */
  showIssues(issues: ValidationIssue[]): void {
    this.shown = issues;
    for (const id of this.labels.keys()) this.setError(id, null);
    clear(this.general);
    const label = (path: string) => this.label(path);
    for (const issue of issues) {
      const msg = messageText(issue, label, lang());
      const id = environmentInputId(issue.field);
      if (id && this.labels.has(id)) this.setError(id, msg);
      else this.general.append(h("li", {}, `${label(issue.field) ?? issue.field}: ${msg}`));
    }
    if (issues.length) {
      const details = this.el.closest("details");
      if (details) details.open = true;
    }
  }
}
