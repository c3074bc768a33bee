// The 3D orientation and its playback: the slider, Play, the instant shown. Before a run it
// shows the form's box at its initial angles; after one, the run at the chosen instant.

import { type Quat, eulerToQuat } from "../../model/attitude";
import { lang, t } from "../../i18n";
import { fmtSimTime, localeOf } from "../../model/format";
import { readNumber } from "../../model/numberText";
import { firingIds } from "../../model/layout";
import { bodyInLvlh, col, maskAt } from "../../model/timeseries";
import { AttitudeView } from "../../scene/attitudeView";
import { h } from "../../ui/dom";
import type { RunForm } from "./form";
import type { RunStore } from "./state";

const PLAY_SECONDS = 6; // a whole run plays in about this long

export class ViewCard {
  readonly el: HTMLElement;
  readonly view: AttitudeView;
  private playing = 0;
  private playBtn = h("button", { type: "button", class: "secondary", i18n: "play", id: "play", "aria-pressed": "false", disabled: true });
  private slider = h("input", { type: "range", min: 0, max: 10, step: "any", value: 0, "data-i18n-label": "simTime", id: "sim-time", disabled: true });
  private timeOut = h("output", { id: "sim-time-value", for: "sim-time" }, "0.00 s");

  constructor(
    private store: RunStore,
    private form: RunForm,
  ) {
    const host = h("div", { class: "view3d", id: "view3d" });
    this.playBtn.addEventListener("click", () => this.togglePlay());
    this.slider.addEventListener("input", () => {
      this.stopPlay();
      this.setTime(Number(this.slider.value));
    });
    this.el = h(
      "section",
      { class: "viewcard", "aria-labelledby": "view-title" },
      h("h2", { id: "view-title", i18n: "viewTitle" }),
      host,
      h(
        "div",
        { class: "playback" },
        this.playBtn,
        h("label", { class: "slider" }, h("span", { class: "visually-hidden", i18n: "simTime" }), this.slider),
        h("span", { class: "simtime" }, h("span", { i18n: "simTimeShown" }), " ", this.timeOut),
      ),
      h("p", { class: "hint", i18n: "viewHint" }),
    );
    this.view = new AttitudeView(host);
    store.on(["loaded"], (s) => this.show(s.loaded !== null));
    store.on(["lang"], (s) => this.showTime(s.loaded ? s.time : 0));
    store.on(["formRev"], (s) => {
      if (!s.loaded) this.showForm();
    });
  }

  private show(loaded: boolean): void {
    this.stopPlay();
    const run = this.store.get().loaded;
    if (!loaded || !run) {
      this.slider.value = "0";
      this.slider.max = "10";
      this.slider.disabled = true;
      this.playBtn.disabled = true;
      this.showTime(0);
      this.showForm();
      return;
    }
    const size = (run.summary.scenario?.spacecraft?.size_m ?? [0.1, 0.1, 0.1]) as [number, number, number];
    this.view.setBox(size);
    const times = col(run.series, "t_s");
    const end = times[times.length - 1];
    this.slider.max = String(end);
    this.slider.step = String(times.length > 1 ? (times[1] - times[0]) / 2 : "any");
    this.slider.disabled = false;
    this.playBtn.disabled = false;
    this.setTime(end);
    this.view.renderNow();
  }

  /** the instant beside the slider, and as the slider's spoken value ("5.00 s of 10.00 s") */
  private showTime(time: number): void {
    const end = Number(this.slider.max);
    const locale = localeOf(lang());
    this.timeOut.textContent = fmtSimTime(time, end, locale);
    this.slider.setAttribute("aria-valuetext", t("simTimeValue", { t: fmtSimTime(time, end, locale), end: fmtSimTime(end, end, locale) }));
  }

  private showForm(): void {
    const v = this.form.params.values();
    this.view.setBox([readNumber(v.lx), readNumber(v.ly), readNumber(v.lz)]);
    const q: Quat = v.reference === "eci" ? [1, 0, 0, 0] : eulerToQuat(readNumber(v.yaw) || 0, readNumber(v.pitch) || 0, readNumber(v.roll) || 0);
    this.view.setOrientation(q);
    this.view.setFiring([]);
  }

  private setTime(time: number): void {
    const run = this.store.get().loaded;
    if (!run) return;
    this.slider.value = String(time);
    this.showTime(time);
    this.view.setOrientation(bodyInLvlh(run.series, time));
    const firing = firingIds(maskAt(run.series, time));
    this.view.setFiring(firing);
    void this.store.set({ time, firing });
  }

  private togglePlay(): void {
    if (this.playing) {
      this.stopPlay();
      return;
    }
    if (!this.store.get().loaded) return;
    const end = Number(this.slider.max);
    if (this.store.get().time >= end - 1e-9) this.setTime(0);
    const rate = end / PLAY_SECONDS;
    let last = performance.now();
    this.playBtn.setAttribute("aria-pressed", "true");
    this.playBtn.classList.add("playing");
    const step = (now: number) => {
      const next = Math.min(end, this.store.get().time + ((now - last) / 1000) * rate);
      last = now;
      this.setTime(next);
      if (next >= end) this.stopPlay();
      else this.playing = requestAnimationFrame(step);
    };
    this.playing = requestAnimationFrame(step);
  }

  private stopPlay(): void {
    if (this.playing) cancelAnimationFrame(this.playing);
    this.playing = 0;
    this.playBtn.setAttribute("aria-pressed", "false");
    this.playBtn.classList.remove("playing");
  }
}
