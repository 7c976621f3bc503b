import { scaleLinear } from 'd3-scale';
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
 * The figure's pixel size and its equal-unit scales from model units (y up) to px: every part of
 * the figure reads `sx` and `sy` from here at draw time, since a fit replaces them.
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
  /** Counts the fits: what was drawn with other scales (a different version) must be redrawn. */
  version = 0;
  private fittedWidth = 0;

  /** Sets the width in px (from the container's width); the next render refits. */
  resize(width: number): void {
    this.width = Math.max(240, Math.round(width));
  }

  /** Makes the next render fit the content, whether or not it still fits (a preset, a link). */
  invalidate(): void {
    this.fittedWidth = 0;
  }

  /**
   * Keeps the scales while the content still fits well, so the figure does not jump after each
   * move; refits when something left the frame, the content fills too little of it, or the size changed.
   */
  needsFit(model: Model): boolean {
    if (this.fittedWidth !== this.width) return true;
    const [x0, x1, y0, y1] = bounds(model);
    const px = [this.sx(x0), this.sx(x1)];
    const py = [this.sy(y1), this.sy(y0)];
    const inside =
      px[0]! >= 4 && px[1]! <= this.width - 4 && py[0]! >= 4 && py[1]! <= this.height - 4;
    const fills =
      px[1]! - px[0]! > 0.6 * (this.width - 56) || py[1]! - py[0]! > 0.6 * (this.height - 56);
    return !(inside && fills);
  }

  /** Equal-unit scales that fit every knot and control point, y up. */
  fit(model: Model): void {
    this.fittedWidth = this.width;
    this.version += 1;
    const [x0, x1, y0, y1] = bounds(model);
    const pad = 28;
    const w = Math.max(x1 - x0, 1e-9);
    const h = Math.max(y1 - y0, 1e-9);
    const aspect = Math.min(1.1, Math.max(0.5, h / w));
    this.height = Math.round(
      Math.min(640, Math.max(240, (this.width - 2 * pad) * aspect + 2 * pad)),
    );
    const s = Math.min((this.width - 2 * pad) / w, (this.height - 2 * pad) / h);
    const cx = (this.width - s * w) / 2;
    const cy = (this.height - s * h) / 2;
    this.sx = scaleLinear()
      .domain([x0, x1])
      .range([cx, cx + s * w]);
    this.sy = scaleLinear()
      .domain([y0, y1])
      .range([this.height - cy, this.height - cy - s * h]);
  }
}
