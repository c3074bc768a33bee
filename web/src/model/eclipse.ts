// The Earth's shadow along a run: the `eclipse` column (0 lit, 1 umbra, between: the penumbra's
// share of the Sun hidden, per row) as intervals of time, and the bands the time plots shade.
// Pure.

import { type Series, col } from "./timeseries";

/** a stretch of the run in the penumbra or the umbra, [start_s, end_s] */
export interface EclipseInterval {
  start_s: number;
  end_s: number;
  kind: "penumbra" | "umbra";
}

// the umbra is where the whole Sun is hidden: 1 up to round-off in the shadow function
const UMBRA = 1 - 1e-9;

const kindOf = (e: number | null): EclipseInterval["kind"] | null =>
  e === null || !Number.isFinite(e) || e <= 0 ? null : e >= UMBRA ? "umbra" : "penumbra";

/** the intervals of eclipse > 0, each the rows of one kind in a row; an edge is put half-way
 * between the last row of one kind and the first of the next (the samples say no more), and the
 * run's ends are the ends of its first and last intervals */
export function eclipseIntervals(t: number[], eclipse: (number | null)[]): EclipseInterval[] {
  const out: EclipseInterval[] = [];
  const n = Math.min(t.length, eclipse.length);
  const edge = (i: number) => (i <= 0 ? t[0] : i >= n ? t[n - 1] : (t[i - 1] + t[i]) / 2);
  let i = 0;
  while (i < n) {
    const kind = kindOf(eclipse[i]);
    let j = i + 1;
    while (j < n && kindOf(eclipse[j]) === kind) j++;
    if (kind) out.push({ start_s: edge(i), end_s: edge(j), kind });
    i = j;
  }
  return out;
}

export const ECLIPSE_FILL = { umbra: "rgba(190, 198, 214, 0.26)", penumbra: "rgba(190, 198, 214, 0.11)" } as const;

/** Plotly rectangles over each interval, the plot's full height, under the traces */
export function eclipseShapes(intervals: EclipseInterval[], xref = "x") {
  return intervals.map((iv) => ({
    type: "rect",
    xref,
    yref: "paper",
    x0: iv.start_s,
    x1: iv.end_s,
    y0: 0,
    y1: 1,
    fillcolor: ECLIPSE_FILL[iv.kind],
    line: { width: 0 },
    layer: "below",
    name: iv.kind,
  }));
}

/** the Earth's shadow on a run's time plots: a band per interval of its `eclipse` column, none
 * without one */
export function eclipseBands(s: Series): ReturnType<typeof eclipseShapes> {
  const e = s.data["eclipse"];
  return e ? eclipseShapes(eclipseIntervals(col(s, "t_s"), e)) : [];
}
