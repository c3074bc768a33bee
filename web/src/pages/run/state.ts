// What the run page's panels share (kept in a Store): the run on show, whether a run is going,
// the instant on show, the open tab. Each panel keeps the rest of its state to itself.

import type { Summary, ValidationIssue } from "../../api/client";
import type { Control } from "../../model/controlDraft";
import type { Lang } from "../../i18n";
import type { Series } from "../../model/timeseries";
import { Store } from "../../store";

export interface Loaded {
  id: string;
  series: Series;
  summary: Summary;
  /** the UTC epoch of the run's t = 0 (the scenario's orbit.epoch, ISO 8601) */
  epoch: string | null;
}

export type TabId = "plots" | "orbit" | "compare" | "history";

export interface RunState {
  /** the finished run on show, or none (before a run, after Reset) */
  loaded: Loaded | null;
  /** a run or a comparison is going: Simulate and Compare wait */
  busy: boolean;
  /** the simulated instant on show (s) */
  time: number;
  /** the thrusters firing at that instant */
  firing: number[];
  tab: TabId;
  /** the preset the form was loaded from ("" for the thesis app's defaults or a file) */
  preset: string;
  plotlyReady: boolean;
  lang: Lang;
  /** bumps on every change of the form (the sketch and the pre-run view follow it) */
  formRev: number;
  /** bumps when the run history may have changed */
  historyRev: number;
  /** the scenario's control section as the Control panel has it (null: no control) */
  control: Control | null;
  /** bumps when a scenario is loaded into the form: the Control panel shows its section */
  controlLoaded: number;
  /** the server's issues about the control section, for the Control panel to show */
  controlIssues: ValidationIssue[];
}

export type RunStore = Store<RunState>;

export function runStore(lang: Lang): RunStore {
  return new Store<RunState>({
    loaded: null,
    busy: false,
    time: 0,
    firing: [],
    tab: "plots",
    preset: "",
    plotlyReady: false,
    lang,
    formRev: 0,
    historyRev: 0,
    control: null,
    controlLoaded: 0,
    controlIssues: [],
  });
}
