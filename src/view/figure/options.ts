import type { Compare } from './compare.ts';

/** Display options the person can toggle. */
export interface FigureOptions {
  arrows: boolean;
  /** The knots' labels Pₖ. */
  labels: boolean;
  /** The control points' labels Qᵢ (default on). */
  qLabels?: boolean;
  /** The control polygons (default on). */
  polygons?: boolean;
  /** The bands of the segments that moved (default on). */
  band?: boolean;
  /** The curve before the move (default on). */
  before?: boolean;
  /** No dragging, no keyboard focus, no double-click insert: the state is only shown. */
  readonly?: boolean;
  /** A comparison curve through the same knots, before and after the move (default none). */
  compare?: Compare;
}
