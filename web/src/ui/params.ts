// The parameters panel: the thesis app's eleven fields, then an Advanced part.

import type { Key } from "../i18n";
import { ADVANCED_FIELDS, BASIC_FIELDS, type FieldId, type FormValues } from "../model/form";
import { h } from "./dom";

interface Choice {
  value: string;
  key: Key;
  args?: Record<string, string | number>;
}

const CHOICES: Partial<Record<FieldId, Choice[]>> = {
  orbitKind: [
    { value: "circular", key: "orbitCircular" },
    { value: "keplerian", key: "orbitKeplerian" },
    { value: "state", key: "orbitState" },
    { value: "tle", key: "orbitTle" },
  ],
  reference: [
    { value: "lvlh", key: "refLvlh" },
    { value: "eci", key: "refEci" },
  ],
  gravity: [
    { value: "point_mass", key: "gravityPoint" },
    ...[2, 3, 4, 5, 6].map((n) => ({ value: String(n), key: "gravityZonal" as Key, args: { n } })),
    { value: "egm2008", key: "gravityEgm" },
  ],
  model: [
    { value: "nonlinear", key: "modelNonlinear" },
    { value: "thesis_linear", key: "modelThesis" },
    { value: "none", key: "modelNone" },
  ],
  method: [
    { value: "dop853", key: "method" as Key },
    { value: "dopri5", key: "method" as Key },
    { value: "rk4", key: "method" as Key },
  ],
};

const HINTS: Partial<Record<FieldId, Key>> = { isp: "ispHint", step: "stepHint", gravityOrder: "gravityOrderHint" };
const FIELD_ONLY: FieldId[] = ["gravityDegree", "gravityOrder"];
const TEXT_FIELDS: FieldId[] = ["name", "tle1", "tle2"];
const KEPLER_ONLY: FieldId[] = ["aKm", "ecc", "argp", "nu"];
const TLE_ONLY: FieldId[] = ["tle1", "tle2"];
const STATE_ONLY: FieldId[] = ["rx", "ry", "rz", "vx", "vy", "vz"];
const CIRCULAR_ONLY: FieldId[] = ["altitude", "position"];
// A TLE or a state vector carries its own plane.
const WITH_ELEMENTS: FieldId[] = ["inclination", "raan"];

export class ParamsPanel {
  readonly el: HTMLElement;
  private inputs = new Map<FieldId, HTMLInputElement | HTMLSelectElement>();
  private errors = new Map<FieldId, HTMLElement>();
  private rows = new Map<FieldId, HTMLElement>();
  /** where the Advanced part's other sections go (the environment's) */
  readonly more = h("div", { class: "advanced-more" });

  constructor(onChange: () => void, onRestore: () => void) {
    const basic = h("div", { class: "fields" }, ...BASIC_FIELDS.map((f) => this.field(f, onChange)));
    const advanced = h(
      "details",
      { class: "advanced" },
      h("summary", { i18n: "advanced" }),
      h("div", { class: "fields" }, ...ADVANCED_FIELDS.map((f) => this.field(f, onChange))),
      this.more,
      h("button", { type: "button", class: "secondary", i18n: "restoreDefaults", onclick: onRestore }),
    );
    this.el = h(
      "section",
      { class: "panel params", "aria-labelledby": "params-title" },
      h("h2", { id: "params-title", i18n: "paramsTitle" }),
      h("form", { novalidate: true, onsubmit: (e: Event) => e.preventDefault() }, basic, advanced),
    );
    this.inputs.get("orbitKind")!.addEventListener("change", () => this.syncOrbitKind());
    this.inputs.get("gravity")!.addEventListener("change", () => this.syncGravity());
  }

  private field(id: FieldId, onChange: () => void): HTMLElement {
    const inputId = `f-${id}`;
    const errId = `${inputId}-err`;
    const hintId = `${inputId}-hint`;
    let input: HTMLInputElement | HTMLSelectElement;
    const choices = CHOICES[id];
    if (id === "gravityGradient") {
      input = h("input", { id: inputId, type: "checkbox", "aria-describedby": errId });
    } else if (choices) {
      input = h(
        "select",
        { id: inputId, "aria-describedby": errId },
        ...choices.map((c) =>
          id === "method"
            ? h("option", { value: c.value }, c.value)
            : h("option", { value: c.value, i18n: c.key, args: c.args }),
        ),
      );
    } else {
      const text = TEXT_FIELDS.includes(id);
      // numbers in a text input: a number input would drop "abc" and turn "1x5" into 15
      input = h("input", {
        id: inputId,
        type: "text",
        class: text ? undefined : "num",
        inputmode: text ? undefined : "decimal",
        spellcheck: text ? undefined : "false",
        autocomplete: "off",
        "aria-describedby": HINTS[id] ? `${errId} ${hintId}` : errId,
      });
    }
    input.addEventListener("change", onChange);
    input.addEventListener("input", () => this.setError(id, null));
    this.inputs.set(id, input);
    const error = h("p", { id: errId, class: "error", "aria-live": "polite" });
    this.errors.set(id, error);
    const hint = HINTS[id] ? h("p", { id: hintId, class: "hint", i18n: HINTS[id] }) : null;
    const row =
      id === "gravityGradient"
        ? h("div", { class: "field check" }, input, h("label", { for: inputId, i18n: id as Key }), error)
        : h("div", { class: TLE_ONLY.includes(id) ? "field tle" : "field" }, h("label", { for: inputId, i18n: id as Key }), input, hint, error);
    this.rows.set(id, row);
    return row;
  }

  setValues(values: FormValues): void {
    for (const [id, input] of this.inputs) {
      if (input instanceof HTMLInputElement && input.type === "checkbox") input.checked = values[id] !== "false";
      else input.value = values[id] ?? "";
    }
    this.syncOrbitKind();
    this.syncGravity();
    this.clearErrors();
  }

  values(): FormValues {
    const out = {} as FormValues;
    for (const [id, input] of this.inputs) {
      out[id] = input instanceof HTMLInputElement && input.type === "checkbox" ? String(input.checked) : input.value;
    }
    return out;
  }

  private syncOrbitKind(): void {
    const kind = this.inputs.get("orbitKind")!.value;
    for (const id of KEPLER_ONLY) this.rows.get(id)!.hidden = kind !== "keplerian";
    for (const id of TLE_ONLY) this.rows.get(id)!.hidden = kind !== "tle";
    for (const id of STATE_ONLY) this.rows.get(id)!.hidden = kind !== "state";
    for (const id of WITH_ELEMENTS) this.rows.get(id)!.hidden = kind === "tle" || kind === "state";
    for (const id of CIRCULAR_ONLY) (this.inputs.get(id) as HTMLInputElement).disabled = kind !== "circular";
  }

  private syncGravity(): void {
    const field = this.inputs.get("gravity")!.value === "egm2008";
    for (const id of FIELD_ONLY) this.rows.get(id)!.hidden = !field;
  }

  /** the message under a field; `fix` adds a button beside it that puts the field right */
  setError(id: FieldId, msg: string | null, fix?: { label: string; apply: () => void }): void {
    const input = this.inputs.get(id);
    const err = this.errors.get(id);
    if (!input || !err) return;
    err.textContent = msg ?? "";
    if (msg && fix) {
      err.append(" ", h("button", { type: "button", class: "secondary fix", onclick: fix.apply }, fix.label));
    }
    if (msg) input.setAttribute("aria-invalid", "true");
    else input.removeAttribute("aria-invalid");
    if (msg && ADVANCED_FIELDS.includes(id as never)) (this.el.querySelector("details") as HTMLDetailsElement).open = true;
  }

  setValue(id: FieldId, value: string): void {
    const input = this.inputs.get(id);
    if (input) input.value = value;
  }

  clearErrors(): void {
    for (const id of this.inputs.keys()) this.setError(id, null);
  }

  focus(id: FieldId): void {
    this.inputs.get(id)?.focus();
  }
}
