// A histogram of a figure over a campaign's samples, as bars (Plotly's basic bundle has no
// histogram trace): equal bins from the smallest value to the largest, √n of them (5 to 40).

export interface Histogram {
  /** each bin's centre, its count, and the common width */
  centers: number[];
  counts: number[];
  width: number;
}

export function binCount(n: number): number {
  return Math.max(5, Math.min(40, Math.ceil(Math.sqrt(n))));
}

export function histogram(values: number[], bins = binCount(values.length)): Histogram {
  const xs = values.filter(Number.isFinite);
  if (!xs.length) return { centers: [], counts: [], width: 0 };
  let lo = Infinity;
  let hi = -Infinity;
  for (const x of xs) {
    lo = Math.min(lo, x);
    hi = Math.max(hi, x);
  }
  if (hi === lo) return { centers: [lo], counts: [xs.length], width: Math.abs(lo) * 1e-3 || 1e-3 };
  const width = (hi - lo) / bins;
  const counts = new Array<number>(bins).fill(0);
  // the largest value closes the last bin (bins are [a, b), the last [a, b])
  for (const x of xs) counts[Math.min(bins - 1, Math.floor((x - lo) / width))]++;
  return { centers: counts.map((_, k) => lo + (k + 0.5) * width), counts, width };
}
