// What differs between two scenarios, field by field ("spacecraft.mass_kg: 5 → 6"), for the
// comparison of two runs. Pure.

type Json = unknown;

/** every leaf of a JSON value by its path (a.b[0].c); arrays of numbers stay one leaf */
export function flatten(value: Json, path = "", out = new Map<string, string>()): Map<string, string> {
  if (Array.isArray(value) && value.every((v) => typeof v === "number")) {
    out.set(path, `[${value.join(", ")}]`);
  } else if (Array.isArray(value)) {
    value.forEach((v, k) => flatten(v, `${path}[${k}]`, out));
    if (value.length === 0) out.set(path, "[]");
  } else if (value !== null && typeof value === "object") {
    for (const [k, v] of Object.entries(value as Record<string, Json>)) flatten(v, path ? `${path}.${k}` : k, out);
  } else {
    out.set(path, value === null || value === undefined ? "—" : String(value));
  }
  return out;
}

export interface FieldDiff {
  path: string;
  a: string;
  b: string;
}

/** the fields that differ, in a's order then b's new ones; the run names are left out */
export function scenarioDiff(a: Json, b: Json, ignore: string[] = ["name"]): FieldDiff[] {
  const fa = flatten(a);
  const fb = flatten(b);
  const out: FieldDiff[] = [];
  for (const path of new Set([...fa.keys(), ...fb.keys()])) {
    if (ignore.includes(path)) continue;
    const va = fa.get(path) ?? "—";
    const vb = fb.get(path) ?? "—";
    if (va !== vb) out.push({ path, a: va, b: vb });
  }
  return out;
}
