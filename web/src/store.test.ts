import { describe, expect, it } from "vitest";
import { Store } from "./store";

describe("Store", () => {
  it("tells only the listeners of the keys that changed", async () => {
    const s = new Store({ a: 1, b: "x" });
    const seen: string[] = [];
    s.on(["a"], (st) => void seen.push(`a=${st.a}`));
    s.on(["b"], (st) => void seen.push(`b=${st.b}`));
    await s.set({ a: 2 });
    await s.set({ a: 2 }); // unchanged: nobody is told
    await s.set({ b: "y" });
    expect(seen).toEqual(["a=2", "b=y"]);
  });

  it("waits for listeners that return promises", async () => {
    const s = new Store({ n: 0 });
    let done = false;
    s.on(["n"], () => new Promise<void>((r) => setTimeout(() => ((done = true), r()), 5)));
    await s.set({ n: 1 });
    expect(done).toBe(true);
  });

  it("unsubscribes", async () => {
    const s = new Store({ n: 0 });
    let calls = 0;
    const off = s.on(["n"], () => void calls++);
    await s.set({ n: 1 });
    off();
    await s.set({ n: 2 });
    expect(calls).toBe(1);
  });
});
