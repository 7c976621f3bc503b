import { curveBasisClosed, curveBasisOpen, line } from 'd3-shape';
import type { Curve } from '../spline/index.ts';

/** Path data of the B-spline with control points `Q_0 … Q_n`: d3-shape's basis curves are exactly it. */
export function splinePath(control: ArrayLike<number>, curve: Curve): string {
  const pts: [number, number][] = [];
  for (let i = 0; i + 1 < control.length; i += 2) pts.push([control[i]!, control[i + 1]!]);
  return line().curve(curve === 'open' ? curveBasisOpen : curveBasisClosed)(pts) ?? '';
}
