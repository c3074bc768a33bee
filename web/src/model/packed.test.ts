import { describe, expect, it } from "vitest";
import { pack, unpack } from "./packed";

describe("a scenario in a URL", () => {
  it("round-trips and stays URL-safe", async () => {
    const sc = { name: "thesis · m=6", duration_s: 10, firings: [{ thruster: 1, start_s: 5, end_s: 5.05 }] };
    const text = await pack(sc);
    expect(text).toMatch(/^[A-Za-z0-9_-]+$/);
    expect(await unpack(text)).toEqual(sc);
  });
});
