import { describe, expect, it } from "vitest";
import { ECLIPSE_FILL, eclipseBands, eclipseIntervals, eclipseShapes } from "./eclipse";

describe("eclipse intervals", () => {
  const t = [0, 10, 20, 30, 40, 50, 60, 70];
  it("are the rows in shadow, edges half-way between rows, penumbra apart from umbra", () => {
    const e = [0, 0, 0.4, 1, 1, 0.6, 0, 0];
    expect(eclipseIntervals(t, e)).toEqual([
      { start_s: 15, end_s: 25, kind: "penumbra" },
      { start_s: 25, end_s: 45, kind: "umbra" },
      { start_s: 45, end_s: 55, kind: "penumbra" },
    ]);
  });
  it("reach the run's ends when it starts or ends in shadow", () => {
    expect(eclipseIntervals(t, [1, 1, 0, 0, 0, 0, 0.2, 0.3])).toEqual([
      { start_s: 0, end_s: 15, kind: "umbra" },
      { start_s: 55, end_s: 70, kind: "penumbra" },
    ]);
  });
  it("are none in sunlight, and missing values count as lit", () => {
    expect(eclipseIntervals(t, [0, 0, 0, 0, 0, 0, 0, 0])).toEqual([]);
    expect(eclipseIntervals(t, [0, null, 0, 0, 0, 0, 0, 0])).toEqual([]);
    expect(eclipseIntervals([], [])).toEqual([]);
  });
  it("a single shadowed row is an interval of one step", () => {
    expect(eclipseIntervals(t, [0, 0, 0, 1, 0, 0, 0, 0])).toEqual([{ start_s: 25, end_s: 35, kind: "umbra" }]);
  });
});

describe("eclipse shapes", () => {
  it("one full-height rectangle per interval, under the traces, umbra darker", () => {
    const shapes = eclipseShapes([
      { start_s: 15, end_s: 25, kind: "penumbra" },
      { start_s: 25, end_s: 45, kind: "umbra" },
    ]);
    expect(shapes).toHaveLength(2);
    expect(shapes[1]).toMatchObject({ type: "rect", xref: "x", yref: "paper", x0: 25, x1: 45, y0: 0, y1: 1, layer: "below", fillcolor: ECLIPSE_FILL.umbra });
    const alpha = (c: string) => Number(/([\d.]+)\)$/.exec(c)![1]);
    expect(alpha(ECLIPSE_FILL.umbra)).toBeGreaterThan(alpha(ECLIPSE_FILL.penumbra));
  });
});

describe("a run's bands", () => {
  it("come from its eclipse column, and are none without one", () => {
    const data = { t_s: [0, 1, 2, 3], eclipse: [0, 1, 1, 0] };
    expect(eclipseBands({ columns: ["t_s", "eclipse"], rows: 4, data })).toMatchObject([{ x0: 0.5, x1: 2.5, fillcolor: ECLIPSE_FILL.umbra }]);
    expect(eclipseBands({ columns: ["t_s"], rows: 4, data: { t_s: data.t_s } })).toEqual([]);
  });
});
