import { curveLinear, curveLinearClosed } from 'd3-shape';
import type { Curve } from '../../spline/index.ts';
import type { G } from './draw.ts';
import { controlPath } from './paths.ts';
import { PathWriter } from './pathWriter.ts';
import type { Scene } from './scene.ts';

/** What the figure draws beyond the uniform cubic: sampled curves and control points, before and after. */
export interface BeyondDrawing {
  curve: Curve;
  /** Points along the curves (interleaved, model units). */
  pointsBefore: Float64Array;
  pointsAfter: Float64Array;
  /** Control points (interleaved, model units). */
  controlBefore: Float64Array;
  controlAfter: Float64Array;
  /** Whether there is a move (the after-curve and its control points are shown only then). */
  moved: boolean;
}

const WHAT = ['before', 'after'] as const;

/** Half the size of a control point's + mark, px. */
const ARM = 3.5;

/**
 * The curves of another degree or spacing (issue 27), in a layer of their own: d3-shape draws
 * the sampled points (curveLinear; the samples are sampleSpline's, the B-spline itself is not a
 * d3 curve at degrees other than 3), the control polygons and one path of + marks per set of
 * control points (one element at any n). Hooks `beyond-before`, `beyond-after`,
 * `beyond-q-before`, `beyond-q-after`. The figure hides the cubic's curves, polygons and marks
 * while this layer is on (the part toggles `ks-beyond-on` on its box).
 */
export class BeyondCurves {
  private readonly paths: Record<
    'curveBefore' | 'curveAfter' | 'polyBefore' | 'polyAfter' | 'qBefore' | 'qAfter',
    SVGPathElement
  >;

  constructor(private readonly layer: G) {
    const path = (cls: string, testid: string) =>
      layer.append('path').attr('class', cls).attr('data-testid', testid).node()!;
    const [b, a] = WHAT;
    this.paths = {
      polyBefore: path(`ks-beyond-polygon ks-beyond-polygon-${b}`, `beyond-polygon-${b}`),
      polyAfter: path(`ks-beyond-polygon ks-beyond-polygon-${a}`, `beyond-polygon-${a}`),
      curveBefore: path(`ks-beyond-curve ks-beyond-${b}`, `beyond-${b}`),
      curveAfter: path(`ks-beyond-curve ks-beyond-${a}`, `beyond-${a}`),
      qBefore: path(`ks-beyond-q ks-beyond-q-${b}`, `beyond-q-${b}`),
      qAfter: path(`ks-beyond-q ks-beyond-q-${a}`, `beyond-q-${a}`),
    };
    for (const el of Object.values(this.paths)) el.setAttribute('aria-hidden', 'true');
  }

  /** Draws both curves, polygons and control points. */
  draw(d: BeyondDrawing, scene: Scene): void {
    const p = this.paths;
    p.curveBefore.setAttribute('d', pointsPath(scene, d.pointsBefore, false));
    p.polyBefore.setAttribute('d', pointsPath(scene, d.controlBefore, d.curve === 'closed'));
    p.qBefore.setAttribute('d', plusPath(scene, d.controlBefore));
    for (const el of [p.curveAfter, p.polyAfter, p.qAfter])
      el.setAttribute('visibility', d.moved ? 'visible' : 'hidden');
    this.follow(d, scene);
  }

  /** Redraws the after-curve, its polygon and its control points (a drag frame). */
  follow(d: Pick<BeyondDrawing, 'curve' | 'pointsAfter' | 'controlAfter'>, scene: Scene): void {
    const p = this.paths;
    for (const el of [p.curveAfter, p.polyAfter, p.qAfter])
      el.setAttribute('visibility', 'visible');
    p.curveAfter.setAttribute('d', pointsPath(scene, d.pointsAfter, false));
    p.polyAfter.setAttribute('d', pointsPath(scene, d.controlAfter, d.curve === 'closed'));
    p.qAfter.setAttribute('d', plusPath(scene, d.controlAfter));
  }

  /** Hides the after-curve, its polygon and its control points (a drag too big to re-solve per frame). */
  hideAfter(): void {
    const p = this.paths;
    for (const el of [p.curveAfter, p.polyAfter, p.qAfter]) el.setAttribute('visibility', 'hidden');
  }

  /** Removes the layer's paths. */
  destroy(): void {
    this.layer.remove();
  }
}

/** A polyline (px) through interleaved points, closed when asked (a closed control polygon). */
function pointsPath(scene: Scene, pts: Float64Array, closed: boolean): string {
  const idx = Array.from({ length: pts.length / 2 }, (_, i) => i);
  return controlPath(scene, pts, idx, closed ? curveLinearClosed : curveLinear);
}

/** One + mark (px) at each interleaved point, as one path. */
function plusPath(scene: Scene, pts: Float64Array): string {
  const { sx, sy } = scene;
  const w = new PathWriter(48 * (pts.length / 2) + 16);
  for (let i = 0; i < pts.length; i += 2) {
    const x = sx(pts[i]!);
    const y = sy(pts[i + 1]!);
    w.moveTo(x - ARM, y);
    w.lineTo(x + ARM, y);
    w.moveTo(x, y - ARM);
    w.lineTo(x, y + ARM);
  }
  return w.toString();
}
