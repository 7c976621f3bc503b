import type { Curve } from '../../spline/index.ts';

/**
 * How a drag splits the after-curve for drawing. A drag of knot k changes only the control points
 * of moveKnot's window (`from`, `count`, cyclic on a closed curve); so only the segments and
 * polygon edges that touch the window change. They are drawn, every frame, as the `local` pieces;
 * the rest (`restCurve`, `restPolygon`) is drawn once when the drag starts.
 *
 * Each piece is a list of control-point indices: a curve piece is drawn with d3's curveBasisOpen
 * (a segment for every four consecutive indices), a polygon piece with curveLinear; `'closed'`
 * means the whole closed curve (or polygon), when the window leaves nothing else.
 */
export interface Pieces {
  localCurve: number[] | 'closed';
  localPolygon: number[] | 'closed';
  restCurve: number[][];
  restPolygon: number[][];
}

/** Indices lo…hi, taken modulo `total` (a cyclic run), or clamped to 0…total−1 when open. */
function run(lo: number, hi: number, total: number, cyclic: boolean): number[] {
  const out: number[] = [];
  for (let i = lo; i <= hi; i++) out.push(cyclic ? ((i % total) + total) % total : i);
  return out;
}

/**
 * The pieces for control points 0…total−1 and a changed window `from…from+count−1`. A curve
 * segment uses 4 consecutive control points, a polygon edge 2: `reach` is 3 or 1.
 */
function split(
  total: number,
  closed: boolean,
  from: number,
  count: number,
  reach: number,
  withRest: boolean,
): { local: number[] | 'closed'; rest: number[][] } {
  const to = from + count - 1;
  if (closed) {
    // Segments s…s+reach (cyclic) touching the window: s from from−reach to `to`.
    const touching = count + reach;
    if (touching >= total) return { local: 'closed', rest: [] };
    return {
      local: run(from - reach, to + reach, total, true),
      rest: withRest ? [run(to + 1, from - 1 + total, total, true)] : [],
    };
  }
  const last = total - 1 - reach; // the last segment's first index
  const lo = Math.max(0, from - reach);
  const hi = Math.min(last, to);
  if (lo > hi)
    return { local: [], rest: last >= 0 && withRest ? [run(0, total - 1, total, false)] : [] };
  const rest: number[][] = [];
  if (withRest && lo > 0) rest.push(run(0, lo - 1 + reach, total, false));
  if (withRest && hi < last) rest.push(run(hi + 1, total - 1, total, false));
  return { local: run(lo, hi + reach, total, false), rest };
}

/**
 * The local and static pieces of the after-curve and its control polygon for a drag window. With
 * `withRest` false only the local pieces, O(window): the rest are O(n) lists of indices.
 */
export function dragPieces(
  total: number,
  curve: Curve,
  from: number,
  count: number,
  withRest = true,
): Pieces {
  const closed = curve === 'closed';
  const c = split(total, closed, from, count, 3, withRest);
  const p = split(total, closed, from, count, 1, withRest);
  return { localCurve: c.local, localPolygon: p.local, restCurve: c.rest, restPolygon: p.rest };
}

/**
 * Segments (or polygon edges) per piece of a dense figure's curves: see `chunks`. A trade of the
 * figure's DOM (four curves of n / CHUNK pieces) against a drag's first frame (it draws the rest
 * of the pieces the window reaches, O(CHUNK)). 2,048 until issue 23's bound on the DOM's growth
 * (+100 elements from 10,000 to 100,000 knots; it was +176).
 */
export const CHUNK = 4096;

/**
 * A dense figure's curve (`reach` 3) or polygon (`reach` 1) through control points 0…total−1 in
 * pieces of CHUNK segments: each piece a list of control-point indices, drawn as its own path, so
 * the browser rasters and invalidates a piece, not the whole curve (a move redraws the pieces
 * around it). Together they draw every segment exactly once, in order.
 */
export function chunks(total: number, curve: Curve, reach: number): number[][] {
  const closed = curve === 'closed';
  // The first index of each segment: 0…total−1 when closed, 0…total−1−reach when open.
  const segments = closed ? total : total - reach;
  const out: number[][] = [];
  for (let s = 0; s < segments; s += CHUNK) {
    const last = Math.min(segments, s + CHUNK) - 1;
    out.push(run(s, last + reach, total, closed));
  }
  return out;
}

/**
 * A dense figure's drag window against its chunks (see `chunks`): the chunks that hold a segment
 * the window changes (`touched`, at most a few), and those chunks' other segments as runs of
 * control-point indices (`rest`). A drag hides the touched chunks and draws their rest once, so
 * lifting a window costs O(CHUNK), not O(n); every other chunk stays as drawn.
 */
export function chunkRest(
  total: number,
  curve: Curve,
  reach: number,
  from: number,
  count: number,
): { touched: number[]; rest: number[][] } {
  const closed = curve === 'closed';
  const segments = closed ? total : total - reach;
  // Segment s uses control points s…s+reach: it changes when one of them is in the window.
  const local = new Set<number>();
  for (let s = from - reach; s <= from + count - 1; s++) {
    const w = closed ? ((s % total) + total) % total : s;
    if (w >= 0 && w < segments) local.add(w);
  }
  const touched = [...new Set([...local].map((s) => Math.floor(s / CHUNK)))].sort((a, b) => a - b);
  const rest: number[][] = [];
  for (const c of touched) {
    const hi = Math.min(segments, (c + 1) * CHUNK) - 1;
    let start = -1;
    for (let s = c * CHUNK; s <= hi + 1; s++) {
      const inRest = s <= hi && !local.has(s);
      if (inRest && start < 0) start = s;
      if (!inRest && start >= 0) {
        rest.push(run(start, s - 1 + reach, total, closed));
        start = -1;
      }
    }
  }
  return { touched, rest };
}
