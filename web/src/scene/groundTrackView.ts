// The ground track: the sub-satellite point's path on an equirectangular map of the Earth (the
// orbit view's Blue Marble, shipped with the app), split at the antimeridian; the start (green),
// the end (red), the rows where thrusters fire (orange) and the instant on show (a white ring).
// A 2-D canvas sized by its host and drawn at the screen's pixel ratio (never wider than its
// column: the canvas's CSS size is its host's, its buffer that times the ratio).

import { type LatLon, firingSpans, pointAt, splitTrack, toPixel } from "../model/groundTrack";
import { type Series, col } from "../model/timeseries";
import { FrameScheduler, watchSize } from "./common";
import { loadEarthImage } from "./earthImage";

const TRACK = "rgba(255, 255, 255, 0.85)";
const FIRING = "#ff9f43";
const START = "#30a46c";
const END = "#e5484d";

export class GroundTrackView {
  private canvas = document.createElement("canvas");
  private image: HTMLImageElement | null = null;
  private pieces: LatLon[][] = [];
  private firing: LatLon[][] = [];
  private track: { t: number[]; lat: number[]; lon: number[] } | null = null;
  private time = 0;
  private size = { w: 0, h: 0, ratio: 1 };
  private draws = 0;
  private readonly frames = new FrameScheduler(() => this.draw());

  constructor(private host: HTMLElement) {
    this.canvas.setAttribute("role", "img");
    this.canvas.setAttribute("data-i18n-label", "groundTrackLabel");
    host.append(this.canvas);
    host.dataset.map = "loading";
    loadEarthImage().then(
      (image) => {
        this.image = image;
        host.dataset.map = "loaded";
        this.frames.request();
      },
      () => (host.dataset.map = "failed"), // the graticule on a dark sea stays
    );
    this.resize(host.clientWidth, host.clientHeight);
    watchSize(host, (w, h) => this.resize(w, h));
  }

  private resize(w: number, h: number): void {
    const ratio = Math.min(3, window.devicePixelRatio || 1);
    this.size = { w: Math.max(1, w), h: Math.max(1, h), ratio };
    this.canvas.width = Math.max(1, Math.round(this.size.w * ratio));
    this.canvas.height = Math.max(1, Math.round(this.size.h * ratio));
    this.frames.now();
  }

  /** the run on show (null: the map alone) */
  show(series: Series | null): void {
    const ok = !!series && series.rows > 0 && "lat_deg" in series.data && "lon_deg" in series.data;
    if (!ok) {
      this.track = null;
      this.pieces = [];
      this.firing = [];
    } else {
      const s = series!;
      const lat = col(s, "lat_deg");
      const lon = col(s, "lon_deg");
      this.track = { t: col(s, "t_s"), lat, lon };
      this.pieces = splitTrack(lat, lon);
      const mask = s.data["thrusters_on"] ? col(s, "thrusters_on") : [];
      this.firing = firingSpans(mask).flatMap(([i, j]) => splitTrack(lat.slice(i, j + 1), lon.slice(i, j + 1)));
    }
    this.host.dataset.trackPieces = String(this.pieces.length);
    this.host.dataset.trackPoints = String(this.pieces.reduce((n, p) => n + p.length, 0));
    this.host.dataset.firingPieces = String(this.firing.length);
    this.frames.request();
  }

  setTime(t_s: number): void {
    this.time = t_s;
    this.frames.request();
  }

  private path(ctx: CanvasRenderingContext2D, piece: LatLon[]): void {
    const { w, h } = this.size;
    ctx.beginPath();
    piece.forEach((p, k) => {
      const [x, y] = toPixel(p, w, h);
      if (k === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    });
  }

  private draw(): void {
    const ctx = this.canvas.getContext("2d");
    if (!ctx) return;
    const { w, h, ratio } = this.size;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.clearRect(0, 0, w, h);
    if (this.image) ctx.drawImage(this.image, 0, 0, w, h);
    else {
      ctx.fillStyle = "#0f1a33";
      ctx.fillRect(0, 0, w, h);
    }
    // the graticule every 30°
    ctx.strokeStyle = "rgba(156, 195, 255, 0.22)";
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let lon = -150; lon < 180; lon += 30) {
      const [x] = toPixel({ lat: 0, lon }, w, h);
      ctx.moveTo(x, 0);
      ctx.lineTo(x, h);
    }
    for (let lat = -60; lat <= 60; lat += 30) {
      const [, y] = toPixel({ lat, lon: 0 }, w, h);
      ctx.moveTo(0, y);
      ctx.lineTo(w, y);
    }
    ctx.stroke();
    ctx.lineJoin = "round";
    ctx.lineCap = "round";
    ctx.strokeStyle = TRACK;
    ctx.lineWidth = 1.6;
    for (const piece of this.pieces) {
      this.path(ctx, piece);
      ctx.stroke();
    }
    ctx.strokeStyle = FIRING;
    ctx.fillStyle = FIRING;
    ctx.lineWidth = 4;
    for (const piece of this.firing) {
      if (piece.length === 1) {
        const [x, y] = toPixel(piece[0], w, h);
        ctx.beginPath();
        ctx.arc(x, y, 2.5, 0, 2 * Math.PI);
        ctx.fill();
      } else {
        this.path(ctx, piece);
        ctx.stroke();
      }
    }
    const tr = this.track;
    if (tr && this.pieces.length) {
      const first = this.pieces[0][0];
      const lastPiece = this.pieces[this.pieces.length - 1];
      const last = lastPiece[lastPiece.length - 1];
      const [sx, sy] = toPixel(first, w, h);
      const [ex, ey] = toPixel(last, w, h);
      ctx.lineWidth = 1.5;
      ctx.strokeStyle = "#0b0e14";
      ctx.fillStyle = END;
      ctx.beginPath();
      ctx.rect(ex - 5, ey - 5, 10, 10);
      ctx.fill();
      ctx.stroke();
      ctx.fillStyle = START;
      ctx.beginPath();
      ctx.arc(sx, sy, 5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
      const now = pointAt(tr.t, tr.lat, tr.lon, this.time);
      if (now) {
        const [x, y] = toPixel(now, w, h);
        ctx.strokeStyle = "#ffffff";
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.arc(x, y, 8, 0, 2 * Math.PI);
        ctx.stroke();
        this.host.dataset.current = `${now.lat.toFixed(4)},${now.lon.toFixed(4)}`;
      }
      this.host.dataset.start = `${first.lat.toFixed(4)},${first.lon.toFixed(4)}`;
    } else {
      delete this.host.dataset.current;
      delete this.host.dataset.start;
    }
    this.host.dataset.draws = String(++this.draws);
  }
}
