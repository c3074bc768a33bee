// Numbers for people: fixed digits where the physics needs them (Δa of 20 m on 7378 km).

export function fmt(x: number | null | undefined, digits = 3): string {
  if (x === null || x === undefined || Number.isNaN(x)) return "—";
  if (!Number.isFinite(x)) return x > 0 ? "∞" : "−∞";
  return x.toFixed(digits).replace("-", "−");
}

/** small numbers (eccentricity) in scientific notation */
export function fmtSci(x: number | null | undefined, digits = 4): string {
  if (x === null || x === undefined || Number.isNaN(x)) return "—";
  if (!Number.isFinite(x)) return x > 0 ? "∞" : "−∞";
  if (x === 0) return "0";
  if (Math.abs(x) >= 1e-2 && Math.abs(x) < 1e4) return x.toPrecision(digits + 1).replace("-", "−");
  return x.toExponential(digits).replace("-", "−");
}

export function fmtDuration(seconds: number): string {
  if (!Number.isFinite(seconds)) return "—";
  if (seconds < 1) return `${Math.round(seconds * 1000)} ms`;
  if (seconds < 120) return `${seconds.toFixed(1)} s`;
  return `${Math.floor(seconds / 60)} min ${Math.round(seconds % 60)} s`;
}

/** the simulation time shown beside the slider */
export function fmtSimTime(t: number, total: number): string {
  const digits = total <= 100 ? 2 : total <= 10000 ? 1 : 0;
  return `${t.toFixed(digits)} s`;
}
