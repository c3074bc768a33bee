// Fetching a finished run's results into the store; what every panel then shows follows from it.

import { api } from "../../api/client";
import type { RunStore } from "./state";

export interface Timing {
  run: string;
  post_ms: number;
  progress_ms: number;
  fetch_ms: number;
  numbers_ms: number;
  /** from Simulate to the first plot drawn (the others follow it) */
  first_plot_ms: number | null;
  total_ms: number;
}

/** fetch a run's summary and time series and show them; resolves once every panel has drawn */
export async function loadRun(store: RunStore, id: string, t0: number): Promise<Omit<Timing, "post_ms" | "progress_ms">> {
  const tf = performance.now();
  const [summary, series, run] = await Promise.all([api.summary(id), api.timeseries(id), api.run(id)]);
  const epoch = (run.scenario as { orbit?: { epoch?: string } }).orbit?.epoch ?? null;
  const tFetched = performance.now();
  let tNumbers = tFetched;
  // the results and the 3D view draw synchronously, the plots resolve when Plotly has drawn
  const unsub = store.on(["loaded"], () => void (tNumbers = performance.now()));
  const drawn = store.set({ loaded: { id, series, summary, epoch } });
  unsub();
  await drawn;
  await new Promise((r) => requestAnimationFrame(() => r(null)));
  document.body.dataset.results = id;
  const first = performance.getEntriesByName("impulso:first-plot").find((m) => m.startTime >= tFetched);
  performance.clearMarks("impulso:first-plot");
  return {
    run: id,
    fetch_ms: tFetched - tf,
    numbers_ms: tNumbers - tFetched,
    first_plot_ms: first ? first.startTime - t0 : null,
    total_ms: performance.now() - t0,
  };
}
