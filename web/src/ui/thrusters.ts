// The thrusters panel: eight cards (1-4 left, 5-8 right, as in the thesis app), each with its
// on/off switch, a red/green state lamp and the start/end times of one or more pulses.

import { t } from "../i18n";
import { THRUSTER_IDS } from "../model/layout";
import type { ThrusterForm } from "../model/form";
import { readNumber } from "../model/numberText";
import { clear, h } from "./dom";

interface Card {
  root: HTMLElement;
  toggle: HTMLButtonElement;
  lamp: HTMLElement;
  pulses: HTMLElement;
  error: HTMLElement;
  /** how this real thruster differs from the table (a campaign sample's draw), read-only */
  faults: HTMLElement;
}

export class ThrustersPanel {
  readonly el: HTMLElement;
  readonly sketchHost: HTMLElement;
  private state: ThrusterForm[] = [];
  private cards: Card[] = [];

  constructor(private onChange: () => void) {
    const grid = h("div", { class: "thruster-grid" });
    for (const n of THRUSTER_IDS) {
      const card = this.card(n);
      this.cards.push(card);
    }
    // thesis layout: column 1 holds 1-4, column 2 holds 5-8; the DOM (and so the tab order)
    // goes 1..8 down each column, the grid flows by columns (style.css)
    for (const card of this.cards) grid.append(card.root);
    this.sketchHost = h("div", { class: "sketch", role: "img", "data-i18n-label": "layoutHint" });
    this.el = h(
      "section",
      { class: "panel thrusters", "aria-labelledby": "thrusters-title" },
      h("h2", { id: "thrusters-title", i18n: "thrustersTitle" }),
      grid,
      h("figure", { class: "layout-fig" }, this.sketchHost, h("figcaption", {}, h("strong", { i18n: "layoutTitle" }), " · ", h("span", { i18n: "layoutHint" }))),
    );
  }

  private card(n: number): Card {
    const toggle = h(
      "button",
      {
        type: "button",
        role: "switch",
        class: "switch",
        "aria-checked": "false",
        "data-i18n-label": "thruster",
        "data-i18n-args": JSON.stringify({ n }),
        id: `th${n}-switch`,
        onclick: () => this.toggle(n),
      },
      h("span", { class: "off", i18n: "off", "aria-hidden": "true" }),
      h("span", { class: "knob", "aria-hidden": "true" }),
      h("span", { class: "on", i18n: "on", "aria-hidden": "true" }),
    );
    const lamp = h("span", { class: "lamp", role: "img", id: `th${n}-lamp` });
    const pulses = h("div", { class: "pulses" });
    const error = h("p", { class: "error", id: `th${n}-err`, "aria-live": "polite" });
    const faults = h("ul", { class: "faults", id: `th${n}-faults`, hidden: true, "data-i18n-title": "faultsHint" });
    const root = h(
      "div",
      { class: "thruster", id: `th${n}`, "data-thruster": n },
      h("div", { class: "thruster-head" }, h("span", { class: "th-name", i18n: "thruster", args: { n } }), lamp, toggle),
      faults,
      pulses,
      h("button", { type: "button", class: "link add-pulse", "data-i18n": "addPulse", args: { n }, onclick: () => this.addPulse(n) }),
      error,
    );
    root.querySelector(".add-pulse")!.setAttribute("data-i18n-args", JSON.stringify({ n }));
    return { root, toggle, lamp, pulses, error, faults };
  }

  set(state: ThrusterForm[]): void {
    this.state = state.map((s) => ({ on: s.on, pulses: s.pulses.map((p) => ({ ...p })) }));
    THRUSTER_IDS.forEach((n) => this.render(n));
  }

  get(): ThrusterForm[] {
    this.readInputs();
    return this.state.map((s) => ({ on: s.on, pulses: s.pulses.map((p) => ({ ...p })) }));
  }

  enabledIds(): number[] {
    return THRUSTER_IDS.filter((n) => this.state[n - 1]?.on);
  }

  private readInputs(): void {
    for (const n of THRUSTER_IDS) {
      const card = this.cards[n - 1];
      card.pulses.querySelectorAll<HTMLInputElement>("input[data-pulse]").forEach((input) => {
        const p = Number(input.dataset.pulse);
        const which = input.dataset.which as "start" | "end";
        if (this.state[n - 1]?.pulses[p]) this.state[n - 1].pulses[p][which] = input.value;
      });
    }
  }

  private toggle(n: number): void {
    this.readInputs();
    this.state[n - 1].on = !this.state[n - 1].on;
    this.render(n);
    this.setThrusterError(n, null);
    this.onChange();
  }

  private addPulse(n: number): void {
    this.readInputs();
    const pulses = this.state[n - 1].pulses;
    const last = pulses[pulses.length - 1];
    const start = last ? readNumber(last.end) || 0 : 0;
    pulses.push({ start: String(start), end: String(start) });
    this.render(n);
    (this.cards[n - 1].pulses.querySelector(`input[data-pulse="${pulses.length - 1}"][data-which="start"]`) as HTMLInputElement)?.focus();
    this.onChange();
  }

  private removePulse(n: number, p: number): void {
    this.readInputs();
    this.state[n - 1].pulses.splice(p, 1);
    this.render(n);
    this.onChange();
  }

  private render(n: number): void {
    const card = this.cards[n - 1];
    const s = this.state[n - 1];
    card.toggle.setAttribute("aria-checked", String(s.on));
    card.root.classList.toggle("enabled", s.on);
    card.lamp.classList.toggle("green", s.on);
    card.lamp.setAttribute("data-i18n-label", s.on ? "lampOn" : "lampOff");
    card.lamp.setAttribute("data-i18n-args", JSON.stringify({ n }));
    card.lamp.setAttribute("aria-label", t(s.on ? "lampOn" : "lampOff", { n }));
    clear(card.pulses);
    s.pulses.forEach((pulse, p) => {
      const row = h("div", { class: "pulse" });
      for (const which of ["start", "end"] as const) {
        const id = `th${n}-p${p}-${which}`;
        const key = p === 0 ? which : which === "start" ? "startPulse" : "endPulse";
        const args = { n, p: p + 1 };
        const input = h("input", {
          id,
          type: "text",
          class: "num",
          inputmode: "decimal",
          spellcheck: "false",
          autocomplete: "off",
          value: pulse[which],
          "data-pulse": p,
          "data-which": which,
          "aria-describedby": `${id}-err`,
        });
        input.addEventListener("change", () => {
          this.readInputs();
          this.onChange();
        });
        input.addEventListener("input", () => this.setPulseError(n, p, which, null));
        row.append(
          h(
            "div",
            // a time longer than the box (a campaign's 5.000325622037492) gets the card's width
            { class: pulse[which].trim().length > 7 ? "field wide" : "field" },
            h("label", { for: id, "data-i18n": key, "data-i18n-args": JSON.stringify(args) }, t(key, args)),
            input,
            h("p", { class: "error", id: `${id}-err`, "aria-live": "polite" }),
          ),
        );
      }
      if (s.pulses.length > 1) {
        const args = { n, p: p + 1 };
        row.append(
          h(
            "button",
            {
              type: "button",
              class: "icon remove-pulse",
              "data-i18n-label": "removePulse",
              "data-i18n-args": JSON.stringify(args),
              "aria-label": t("removePulse", args),
              onclick: () => this.removePulse(n, p),
            },
            "×",
          ),
        );
      }
      card.pulses.append(row);
    });
  }

  /** each thruster's faults as the scenario has them (model/thrusterFaults.ts) */
  showFaults(lines: Map<number, string[]>): void {
    for (const n of THRUSTER_IDS) {
      const card = this.cards[n - 1];
      const mine = lines.get(n) ?? [];
      card.faults.replaceChildren(...mine.map((text) => h("li", {}, text)));
      card.faults.hidden = mine.length === 0;
    }
  }

  /** show the plume state during playback: which thrusters fire at the shown instant */
  showFiring(ids: number[]): void {
    for (const n of THRUSTER_IDS) this.cards[n - 1].root.classList.toggle("firing", ids.includes(n));
  }

  setPulseError(n: number, p: number, which: "start" | "end", msg: string | null): void {
    const input = document.getElementById(`th${n}-p${p}-${which}`) as HTMLInputElement | null;
    const err = document.getElementById(`th${n}-p${p}-${which}-err`);
    if (!input || !err) return;
    err.textContent = msg ?? "";
    if (msg) input.setAttribute("aria-invalid", "true");
    else input.removeAttribute("aria-invalid");
  }

  setThrusterError(n: number, msg: string | null): void {
    this.cards[n - 1].error.textContent = msg ?? "";
  }

  clearErrors(): void {
    for (const n of THRUSTER_IDS) {
      this.setThrusterError(n, null);
      this.cards[n - 1].root.querySelectorAll("input[aria-invalid]").forEach((el) => el.removeAttribute("aria-invalid"));
      this.cards[n - 1].root.querySelectorAll(".pulses .error").forEach((el) => (el.textContent = ""));
    }
  }
}
