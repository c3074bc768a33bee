import { describe, expect, it } from "vitest";
import { firingSpans, pointAt, splitTrack, toPixel, wrapLon } from "./groundTrack";

describe("lat/lon to the map's pixels", () => {
  it.each([
    [{ lat: 90, lon: -180 }, [0, 0]],
    [{ lat: -90, lon: 180 }, [2048, 1024]],
    [{ lat: 0, lon: 0 }, [1024, 512]],
    [{ lat: 45, lon: 90 }, [1536, 256]],
    [{ lat: -30, lon: -120 }, [2048 / 6, (120 / 180) * 1024]],
    [{ lat: 0, lon: 270 }, [512, 512]], // -90°
  ])("%o", (p, xy) => {
    const [x, y] = toPixel(p, 2048, 1024);
    expect(x).toBeCloseTo(xy[0], 9);
    expect(y).toBeCloseTo(xy[1], 9);
  });
  it("wraps longitudes", () => {
    expect(wrapLon(190)).toBe(-170);
    expect(wrapLon(-190)).toBe(170);
    expect(wrapLon(540)).toBe(-180);
  });
});

describe("antimeridian split", () => {
  it("keeps a track that does not cross in one piece", () => {
    expect(splitTrack([0, 1, 2], [10, 20, 30])).toEqual([[{ lat: 0, lon: 10 }, { lat: 1, lon: 20 }, { lat: 2, lon: 30 }]]);
  });
  it("ends an eastward crossing on +180 and resumes on −180 at the interpolated latitude", () => {
    const pieces = splitTrack([0, 10, 20], [170, -170, -160]);
    expect(pieces).toHaveLength(2);
    // 170 -> 190 (-170): the edge is half-way, latitude 5
    expect(pieces[0]).toEqual([{ lat: 0, lon: 170 }, { lat: 5, lon: 180 }]);
    expect(pieces[1]).toEqual([{ lat: 5, lon: -180 }, { lat: 10, lon: -170 }, { lat: 20, lon: -160 }]);
  });
  it("handles a westward crossing, and longitudes given in 0..360", () => {
    const pieces = splitTrack([0, 4], [-175, 175]);
    expect(pieces[0][1]).toEqual({ lat: 2, lon: -180 }); // 5° of the 10°: half-way
    expect(pieces[1][0]).toEqual({ lat: 2, lon: 180 });
    // 350° is −10°: to 10° crosses Greenwich, not ±180°
    expect(splitTrack([0, 0], [350, 10])).toEqual([[{ lat: 0, lon: -10 }, { lat: 0, lon: 10 }]]);
  });
  it("no piece has a step of more than 180° (no line across the map)", () => {
    const lat: number[] = [];
    const lon: number[] = [];
    for (let k = 0; k < 2000; k++) {
      lon.push(((k * 4.1) % 360) - 180);
      lat.push(51.6 * Math.sin(k / 90));
    }
    const pieces = splitTrack(lat, lon);
    expect(pieces.length).toBeGreaterThan(10);
    for (const p of pieces) for (let i = 1; i < p.length; i++) expect(Math.abs(p[i].lon - p[i - 1].lon)).toBeLessThan(180);
  });
  it("breaks at a missing row", () => {
    expect(splitTrack([0, NaN, 1], [0, 0, 1])).toEqual([[{ lat: 0, lon: 0 }], [{ lat: 1, lon: 1 }]]);
  });
});

describe("the point at a time", () => {
  it("interpolates the shorter way round", () => {
    expect(pointAt([0, 10], [0, 10], [170, -170], 5)).toEqual({ lat: 5, lon: -180 });
    expect(pointAt([0, 10], [0, 10], [10, 20], 2.5)).toEqual({ lat: 2.5, lon: 12.5 });
    expect(pointAt([0, 10], [0, 10], [10, 20], 99)).toEqual({ lat: 10, lon: 20 });
    expect(pointAt([], [], [], 0)).toBeNull();
  });
});

describe("the rows where thrusters fire", () => {
  it("are runs of non-zero masks, each to the row after it", () => {
    expect(firingSpans([0, 0, 1, 1, 0, 0, 4, 0])).toEqual([[2, 4], [6, 7]]);
    expect(firingSpans([1, 0, 0, 2])).toEqual([[0, 1], [3, 3]]);
    expect(firingSpans([0, 0])).toEqual([]);
  });
});
