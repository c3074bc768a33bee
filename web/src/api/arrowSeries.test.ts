import { Float64, Table, makeVector, tableToIPC } from "apache-arrow";
import { describe, expect, it } from "vitest";
import { seriesFromArrow } from "./arrowSeries";

function stream(cols: Record<string, number[]>, chunk: number): Uint8Array {
  // several record batches, as the server writes them (SLICE_ROWS rows each)
  const names = Object.keys(cols);
  const n = cols[names[0]].length;
  const parts: Table[] = [];
  for (let s = 0; s < n; s += chunk) {
    const vectors = Object.fromEntries(names.map((k) => [k, makeVector({ type: new Float64(), data: Float64Array.from(cols[k].slice(s, s + chunk)) })]));
    parts.push(new Table(vectors));
  }
  return tableToIPC(parts.reduce((a, b) => a.concat(b)), "stream");
}

describe("seriesFromArrow", () => {
  it("reads every batch of every column in order, NaN as null", () => {
    const t = Array.from({ length: 10 }, (_, i) => i * 0.01);
    const x = t.map((v, i) => (i === 4 ? NaN : v * 7e6));
    const s = seriesFromArrow(stream({ t_s: t, x_m: x }, 3));
    expect(s.columns).toEqual(["t_s", "x_m"]);
    expect(s.rows).toBe(10);
    expect(s.data.t_s).toEqual(t);
    expect(s.data.x_m[4]).toBeNull();
    expect(s.data.x_m.filter((_, i) => i !== 4)).toEqual(x.filter((_, i) => i !== 4));
  });
  it("an empty stream is an empty series", () => {
    const s = seriesFromArrow(tableToIPC(new Table({ t_s: makeVector(new Float64Array(0)) }), "stream"));
    expect(s).toEqual({ columns: ["t_s"], rows: 0, data: { t_s: [] } });
  });
});
