// The ground track on an equirectangular map: the sub-satellite points (geodetic latitude and
// longitude, from the time series) split where they cross the antimeridian, and the map's
// pixels. Pure.

import { locate } from "./timeseries";

export interface LatLon {
  lat: number;
  lon: number;
}

/** longitude to [-180, 180) */
export const wrapLon = (lon: number): number => ((((lon + 180) % 360) + 360) % 360) - 180;

/** a point of the map: x from the left edge (longitude −180°), y from the top (latitude 90°) */
export function toPixel(p: LatLon, width: number, height: number): [number, number] {
  // +180° is the right edge (a piece of track ends there), not the left one
  const lon = p.lon >= -180 && p.lon <= 180 ? p.lon : wrapLon(p.lon);
  return [((lon + 180) / 360) * width, ((90 - p.lat) / 180) * height];
}

/** the track as pieces that never cross the antimeridian: where two rows' longitudes lie more
 * than 180° apart the shorter way round is across ±180°, and the piece ends on the edge at the
 * latitude interpolated there, the next piece starting on the other edge */
export function splitTrack(lat: number[], lon: number[]): LatLon[][] {
  const n = Math.min(lat.length, lon.length);
  const pieces: LatLon[][] = [];
  let piece: LatLon[] = [];
  for (let i = 0; i < n; i++) {
    if (!Number.isFinite(lat[i]) || !Number.isFinite(lon[i])) {
      if (piece.length) pieces.push(piece);
      piece = [];
      continue;
    }
    const here = { lat: lat[i], lon: wrapLon(lon[i]) };
    const prev = piece[piece.length - 1];
    if (prev && Math.abs(here.lon - prev.lon) > 180) {
      // eastward over +180 (prev near +180, here near −180) or westward over −180
      const east = here.lon < prev.lon;
      const edge = east ? 180 : -180;
      const span = east ? 180 - prev.lon + (here.lon + 180) : prev.lon + 180 + (180 - here.lon);
      const f = span > 0 ? Math.abs(edge - prev.lon) / span : 0;
      const latEdge = prev.lat + f * (here.lat - prev.lat);
      piece.push({ lat: latEdge, lon: edge });
      pieces.push(piece);
      piece = [{ lat: latEdge, lon: -edge }];
    }
    piece.push(here);
  }
  if (piece.length) pieces.push(piece);
  return pieces;
}

/** the sub-satellite point at time t, interpolated between the rows about it (the shorter way
 * round in longitude) */
export function pointAt(times: number[], lat: number[], lon: number[], t: number): LatLon | null {
  const n = Math.min(times.length, lat.length, lon.length);
  if (n === 0) return null;
  const { i, f } = locate(times.length === n ? times : times.slice(0, n), t);
  const j = Math.min(i + 1, n - 1);
  return { lat: lat[i] + f * (lat[j] - lat[i]), lon: wrapLon(lon[i] + f * wrapLon(lon[j] - lon[i])) };
}

/** the runs of consecutive rows where a thruster fires, each to the row after it (a firing
 * holds from its row to the next) */
export function firingSpans(mask: number[]): [number, number][] {
  const out: [number, number][] = [];
  let i = 0;
  while (i < mask.length) {
    if (!mask[i]) {
      i++;
      continue;
    }
    let j = i;
    while (j + 1 < mask.length && mask[j + 1]) j++;
    out.push([i, Math.min(j + 1, mask.length - 1)]);
    i = j + 1;
  }
  return out;
}
