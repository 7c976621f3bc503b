import { scaleLinear } from 'd3-scale';
import { type ZoomTransform, zoomIdentity } from 'd3-zoom';
import type { Model } from '../../model/model.ts';

/** Bounds [x0, x1, y0, y1] of every knot and control point, before and after, in model units. */
export function bounds(model: Model): [number, number, number, number] {
  let x0 = Number.POSITIVE_INFINITY;
  let x1 = Number.NEGATIVE_INFINITY;
  let y0 = x0;
  let y1 = x1;
  for (const a of [model.knotsBefore, model.knotsAfter, model.controlBefore, model.controlAfter]) {
    for (let i = 0; i < a.length; i += 2) {
      x0 = Math.min(x0, a[i]!);
      x1 = Math.max(x1, a[i]!);
      y0 = Math.min(y0, a[i + 1]!);
      y1 = Math.max(y1, a[i + 1]!);
    }
  }
  return [x0, x1, y0, y1];
}

/**
 * A typical move of a knot, in model units: the mean distance between neighbouring knots (a
 * person drags a knot about as far as to its neighbour). O(n), at a fit only.
 */
export function typicalMove(model: Pick<Model, 'knotsBefore'>): number {
  const a = model.knotsBefore;
  const count = a.length / 2;
  if (count < 2) return 0;
  let sum = 0;
  for (let j = 1; j < count; j++)
    sum += Math.hypot(a[2 * j]! - a[2 * j - 2]!, a[2 * j + 1]! - a[2 * j - 1]!);
  return sum / (count - 1);
}

/**
 * The room of a fit is at most this share of the content's larger side: a few knots far apart
 * (2 knots: √3 × their distance) must not squash the curve into a band of the figure.
 */
export const ROOM_SHARE = 0.15;

/**
 * What a fit frames, [x0, x1, y0, y1] in model units: every knot and control point before and
 * after the move (`bounds`), with room above and below for the control points of a further move:
 * √3 (the moved knot's own multiplier, m_k ≈ √3) times a typical move, at most ROOM_SHARE of the
 * content's larger side. Above and below only, and at the content's own scale: the figure's
 * width is its container's, its height follows the content (up to 640 px), so the room costs
 * height, never scale (room at the sides would shrink and crowd every figure). A move never
 * refits the view: a control point that leaves it anyway gets an edge marker (edgeMarkers.ts).
 */
export function fitExtent(model: Model): [number, number, number, number] {
  const [x0, x1, y0, y1] = bounds(model);
  const room = fitRoom(model);
  return [x0, x1, y0 - room, y1 + room];
}

/** The room (model units) a fit leaves above and below the content (see fitExtent). */
export function fitRoom(model: Model): number {
  const [x0, x1, y0, y1] = bounds(model);
  const side = Math.max(x1 - x0, y1 - y0);
  return Math.min(Math.sqrt(3) * typicalMove(model), ROOM_SHARE * side);
}

/** The tallest a figure is drawn, and the least, px. */
export const MAX_HEIGHT = 640;
const MIN_HEIGHT = 240;

/** The padding of a fitted view, px: the knots' rings and labels stay inside the frame. */
export const FIT_PAD = 28;

/** What a view is made of (Scene.snapshot): restoring it draws the same pixels. */
export interface View {
  width: number;
  height: number;
  fitted: [number, number, number, number] | null;
  room: number;
  stale: boolean;
  transform: ZoomTransform;
}

/**
 * The figure's pixel size and its equal-unit scales from model units (y up) to px: every part of
 * the figure reads `sx` and `sy` from here at draw time, since a fit or a zoom replaces them.
 *
 * The view changes only when the person asks (zoom, pan, Fit view), a preset, link or file loads
 * (`invalidate`), or the figure is resized: never after a move, so the dragged
 * knot stays under the pointer. `sx`/`sy` are the fitted scales with the zoom `transform` on top
 * (`transform.rescaleX`): a zoom redraws at the new scales, marks and labels keep their px size.
 */
export class Scene {
  /** Model x to px. */
  sx = scaleLinear();
  /** Model y to px (y up). */
  sy = scaleLinear();
  /** The figure's width in px. */
  width = 600;
  /** The figure's height in px (set by fit, from the content's aspect). */
  height = 420;
  /** The tallest the figure may be, px: 640, or what a projector's first screen has room for. */
  maxHeight = MAX_HEIGHT;
  /** Counts the scale changes: what was drawn with other scales (a different version) must be redrawn. */
  version = 0;
  /** The zoom and pan on top of the fitted view, in px (identity: the fitted view). */
  transform: ZoomTransform = zoomIdentity;
  /** The fitted scales (no zoom). */
  private fx = scaleLinear();
  private fy = scaleLinear();
  /** The content bounds the view was last fitted to (a resize fits them again), or none yet. */
  private fitted: [number, number, number, number] | null = null;
  /** The room above and below the fitted content (fitRoom), model units. */
  private room = 0;
  /** Whether the next render fits the content (nothing fitted yet, a load, Fit view). */
  private stale = true;

  /**
   * Sets the width in px (from the container's width). A fitted view is fitted again to the same
   * content bounds at the new width, keeping the model point at its centre and the zoom relative
   * to the fit: a narrower phone or window still shows what it showed, only smaller (px per unit
   * kept instead would crop a fitted curve on every narrowing). Returns whether anything changed
   * (the same size again, as a ResizeObserver's first call, changes nothing).
   */
  resize(width: number, maxHeight = this.maxHeight): boolean {
    const w = Math.max(240, Math.round(width));
    const tallest = Math.max(MIN_HEIGHT, Math.min(MAX_HEIGHT, Math.round(maxHeight)));
    if (w === this.width && tallest === this.maxHeight) return false;
    this.maxHeight = tallest;
    const centre = [this.sx.invert(this.width / 2), this.sy.invert(this.height / 2)] as const;
    this.width = w;
    if (!this.fitted || this.stale) return true;
    const { k } = this.transform;
    this.frame(this.fitted);
    const [bx, by] = [this.fx(centre[0]), this.fy(centre[1])];
    this.transform = zoomIdentity.translate(w / 2 - k * bx, this.height / 2 - k * by).scale(k);
    this.rescale();
    return true;
  }

  /** Makes the next render fit the content (a preset, a link, a file, Fit view). */
  invalidate(): void {
    this.stale = true;
  }

  /** Whether the next render must fit: only after `invalidate` or before the first fit, never after a move. */
  /**
   * Whether the content lies wholly outside the view (nothing of it shows): undo or redo brought
   * back a loaded figure the present view was not fitted to.
   */
  isAway(model: Model): boolean {
    const [x0, x1, y0, y1] = bounds(model);
    const [a, b] = [this.sx(x0), this.sx(x1)].sort((p, q) => p - q) as [number, number];
    const [c, d] = [this.sy(y0), this.sy(y1)].sort((p, q) => p - q) as [number, number];
    return b < 0 || a > this.width || d < 0 || c > this.height;
  }

  needsFit(): boolean {
    return this.stale;
  }

  /**
   * Equal-unit scales that fit every knot and control point, before and after the move, with
   * room above and below for a further move (fitExtent), y up; no zoom.
   */
  fit(model: Model): void {
    this.fitted = bounds(model);
    this.room = fitRoom(model);
    this.stale = false;
    this.frame(this.fitted);
    this.transform = zoomIdentity;
    this.rescale();
  }

  /** Zooms and pans the fitted view by `t` (px): the scales a zoom gesture asks for. */
  zoomTo(t: ZoomTransform): void {
    this.transform = t;
    this.rescale();
  }

  /** The view as it is, to restore later (an export draws the fitted view, then the person's again). */
  snapshot(): View {
    const { width, height, fitted, room, stale, transform } = this;
    return { width, height, fitted, room, stale, transform };
  }

  /** Restores a snapshot. */
  restore(v: View): void {
    this.width = v.width;
    this.fitted = v.fitted;
    this.room = v.room;
    this.stale = v.stale;
    if (v.fitted) this.frame(v.fitted);
    this.height = v.height;
    this.transform = v.transform;
    this.rescale();
  }

  /**
   * The fitted scales and height for content bounds at the current width: the scale the content
   * alone gets, and a height that adds the room above and below at that scale, as far as the
   * 640 px a figure may be tall allows (the room costs height, never scale).
   */
  private frame([x0, x1, y0, y1]: [number, number, number, number]): void {
    const pad = FIT_PAD;
    const w = Math.max(x1 - x0, 1e-9);
    const h = Math.max(y1 - y0, 1e-9);
    const aspect = Math.min(1.1, Math.max(0.5, h / w));
    const most = this.maxHeight;
    const height = Math.round(
      Math.min(most, Math.max(MIN_HEIGHT, (this.width - 2 * pad) * aspect + 2 * pad)),
    );
    const s = Math.min((this.width - 2 * pad) / w, (height - 2 * pad) / h);
    this.height = Math.round(Math.min(most, Math.max(height, s * (h + 2 * this.room) + 2 * pad)));
    const cx = (this.width - s * w) / 2;
    const cy = (this.height - s * h) / 2;
    this.fx = scaleLinear()
      .domain([x0, x1])
      .range([cx, cx + s * w]);
    this.fy = scaleLinear()
      .domain([y0, y1])
      .range([this.height - cy, this.height - cy - s * h]);
  }

  private rescale(): void {
    this.sx = this.transform.rescaleX(this.fx);
    this.sy = this.transform.rescaleY(this.fy);
    this.version += 1;
  }
}
