import {
  type CurveFactory,
  curveBasisClosed,
  curveBasisOpen,
  curveLinear,
  curveLinearClosed,
  line,
} from 'd3-shape';
import type { Curve } from '../../spline/index.ts';
import { PathWriter } from './pathWriter.ts';
import type { Scene } from './scene.ts';

/**
 * The path (px) through control points `idx` (indices into the interleaved q) with a d3-shape
 * curve: d3-shape's own path data, written by PathWriter (the same characters, faster).
 */
export function controlPath(
  scene: Scene,
  q: Float64Array,
  idx: number[],
  shape: CurveFactory,
): string {
  const { sx, sy } = scene;
  const writer = new PathWriter(64 * idx.length + 64);
  line<number>()
    .x((i) => sx(q[2 * i]!))
    .y((i) => sy(q[2 * i + 1]!))
    .curve(shape)
    .context(writer.context())(idx);
  return writer.toString();
}

/**
 * The whole curve (`spline`) or control polygon through Q_0…Q_n: d3-shape draws the B-spline
 * itself, since basis curves on Q_0…Q_n are exactly the paper's curve (closed: curveBasisClosed).
 */
export function wholePath(scene: Scene, q: Float64Array, curve: Curve, spline: boolean): string {
  const idx = Array.from({ length: q.length / 2 }, (_, i) => i);
  const closed = curve === 'closed';
  const shape = spline
    ? closed
      ? curveBasisClosed
      : curveBasisOpen
    : closed
      ? curveLinearClosed
      : curveLinear;
  return controlPath(scene, q, idx, shape);
}
