// What the panels of the Plots tab share: a hidden tab is drawn when it is opened, and drawn
// again when the run, the language or Plotly's arrival changes while it shows.

import type { RunState, RunStore } from "./state";

export function drawWhilePlotsShow(store: RunStore, draw: (s: Readonly<RunState>) => Promise<void>): void {
  let dirty = true;
  const go = async (): Promise<void> => {
    const s = store.get();
    if (!dirty || s.tab !== "plots" || !s.plotlyReady) return;
    dirty = false;
    await draw(s);
  };
  store.on(["loaded", "lang", "plotlyReady"], () => {
    dirty = true;
    return go();
  });
  store.on(["tab"], () => go());
}
