import { describe, expect, it } from "vitest";
import { binCount, histogram } from "./histogram";

describe("histogram", () => {
  it("counts every finite value once, the largest in the last bin", () => {
    const h = histogram([0, 1, 2, 3, 4, 5, 6, 7, 8, 10, NaN], 5);
    expect(h.width).toBe(2);
    expect(h.centers).toEqual([1, 3, 5, 7, 9]);
    expect(h.counts).toEqual([2, 2, 2, 2, 2]);
    expect(h.counts.reduce((a, b) => a + b)).toBe(10);
  });
  it("takes √n bins, 5 to 40", () => {
    expect(binCount(20)).toBe(5);
    expect(binCount(400)).toBe(20);
    expect(binCount(20000)).toBe(40);
  });
  it("puts equal values in one bin and nothing in none", () => {
    expect(histogram([2, 2, 2])).toEqual({ centers: [2], counts: [3], width: 0.002 });
    expect(histogram([])).toEqual({ centers: [], counts: [], width: 0 });
  });
  it("of normal draws, is near the normal density (mean 0, σ 1: 68 % within one σ)", () => {
    // a deterministic sample: the normal quantiles of (k + 0.5) / n
    const n = 2000;
    const xs = Array.from({ length: n }, (_, k) => probit((k + 0.5) / n));
    const h = histogram(xs, 40);
    const within = h.centers.reduce((s, c, k) => s + (Math.abs(c) < 1 - h.width / 2 ? h.counts[k] : 0), 0);
    // the bins wholly inside ±1 hold erf(1/√2) = 0.6827 of the mass, less the partial bins' share (< 2 widths)
    expect(within / n).toBeLessThan(0.6827);
    expect(within / n).toBeGreaterThan(0.6827 - 2 * h.width * 0.3989);
  });
});

/** the normal quantile (Acklam's rational approximation, |error| < 1.2e-9 in the middle) */
function probit(p: number): number {
  const a = [-39.69683028665376, 220.9460984245205, -275.9285104469687, 138.357751867269, -30.66479806614716, 2.506628277459239];
  const b = [-54.47609879822406, 161.5858368580409, -155.6989798598866, 66.80131188771972, -13.28068155288572];
  const c = [-0.007784894002430293, -0.3223964580411365, -2.400758277161838, -2.549732539343734, 4.374664141464968, 2.938163982698783];
  const d = [0.007784695709041462, 0.3224671290700398, 2.445134137142996, 3.754408661907416];
  const q = Math.min(p, 1 - p);
  let x: number;
  if (q > 0.02425) {
    const r = (p - 0.5) ** 2;
    const s = p - 0.5;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * s / (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const t = Math.sqrt(-2 * Math.log(q));
  x = (((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) / ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1);
  return p < 0.5 ? x : -x;
}
