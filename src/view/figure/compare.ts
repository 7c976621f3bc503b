import { curveCardinal, curveCardinalClosed, line } from 'd3-shape';
import type { Model } from '../../model/model.ts';
import type { G } from './draw.ts';
import { controlPath } from './paths.ts';
import { PathWriter } from './pathWriter.ts';
import type { Scene } from './scene.ts';

/** The comparison curve drawn beside the B-spline: none, or the uniform Catmull–Rom spline. */
export type Compare = 'none' | 'catmull-rom';

/**
 * The uniform Catmull–Rom spline through the same knots, before and after the same move: d3-shape
 * draws it, `curveCatmullRom.alpha(0)` (closed `curveCatmullRomClosed.alpha(0)`), the curve the
 * math's `catmullRomBezier` is tested to equal. With alpha 0 d3 hands it to its cardinal curve of
 * tension 0, which we name directly: the same path, character for character (tested), without
 * d3's centripetal Catmull–Rom code in the bundle. Hooks `cr-before` and `cr-after`; drawn only when
 * the comparison is on, and the after-curve only with a move, as the B-spline's.
 */
export class CatmullRomCurves {
  /** What the before-curve was last drawn from: the solve (a new model) and the scales. */
  private key: [Float64Array | null, number] = [null, -1];
  /**
   * A drag's segments of the after-curve, while lifted: the drawn curve is hidden, the segments the
   * moved knot does not reach are drawn once (`rest`), and each frame redraws the four it reaches
   * (`local`), so a frame is O(1) at any n.
   */
  private lifted: { k: number; first: number; last: number } | null = null;
  private rest: SVGPathElement | null = null;
  private local: SVGPathElement | null = null;

  constructor(private readonly layer: G) {}

  /** Draws (or, with `compare` 'none', removes) both curves. */
  draw(model: Model, scene: Scene, compare: Compare): void {
    this.lower();
    if (compare !== 'catmull-rom') {
      this.layer.selectAll('.ks-cr').remove();
      this.rest = this.local = null;
      this.key = [null, -1];
      return;
    }
    const paths = this.layer
      .selectAll<SVGPathElement, string>('.ks-cr:not(.ks-rest)')
      .data(['before', 'after'])
      .join('path')
      .attr('class', (w) => `ks-cr ks-cr-${w}`)
      .attr('data-testid', (w) => `cr-${w}`);
    // The before-curve changes with the knots (a new model) and the scales only.
    if (this.key[0] !== model.controlBefore || this.key[1] !== scene.version) {
      paths.filter((w) => w === 'before').attr('d', crPath(scene, model.knotsBefore, model));
      this.key = [model.controlBefore, scene.version];
    }
    const after = paths.filter((w) => w === 'after');
    after
      .attr('visibility', model.k === null ? 'hidden' : 'visible')
      .attr('d', crPath(scene, model.knotsAfter, model));
  }

  /** Redraws the after-curve on a drag frame: only the segments the moved knot reaches. */
  follow(model: Model, scene: Scene): void {
    const after = this.layer.select<SVGPathElement>('.ks-cr-after').node();
    if (!after || model.k === null) return;
    const m = model.knotsAfter.length / 2;
    const j = model.k - model.first;
    const closed = model.curve === 'closed';
    const segments = closed ? m : m - 1;
    // Segment s runs from knot slot s to s + 1 and uses knots s − 1 … s + 2: knot j reaches j − 2 … j + 1.
    if (segments < 6) {
      after.setAttribute('d', crPath(scene, model.knotsAfter, model));
      return;
    }
    const [first, last] = closed
      ? [j - 2, j + 1]
      : [Math.max(0, j - 2), Math.min(segments - 1, j + 1)];
    if (!this.lifted || this.lifted.k !== model.k) {
      this.lower();
      this.rest ??= this.extra('ks-cr ks-cr-after ks-rest');
      this.local ??= this.extra('ks-cr ks-cr-after ks-rest');
      const runs: [number, number][] = closed
        ? [[last + 1, first - 1 + segments]]
        : [
            [0, first - 1],
            [last + 1, segments - 1],
          ];
      this.rest.setAttribute(
        'd',
        runs.map(([a, b]) => crSegments(scene, model.knotsAfter, closed, a, b)).join(''),
      );
      after.setAttribute('visibility', 'hidden');
      for (const el of [this.rest, this.local]) el.setAttribute('visibility', 'visible');
      this.lifted = { k: model.k, first, last };
    }
    this.local!.setAttribute('d', crSegments(scene, model.knotsAfter, closed, first, last));
  }

  /** Ends a lift: the drawn after-curve shows again (draw rewrites it). */
  private lower(): void {
    if (!this.lifted) return;
    this.lifted = null;
    for (const el of [this.rest, this.local]) el?.setAttribute('visibility', 'hidden');
    this.layer.select('.ks-cr-after:not(.ks-rest)').attr('visibility', null);
  }

  /** A path of the drag's own, styled as the after-curve, without its hook. */
  private extra(cls: string): SVGPathElement {
    return this.layer.append('path').attr('class', cls).attr('aria-hidden', 'true').node()!;
  }
}

/** The Catmull–Rom path (px) through a model's knots. */
function crPath(scene: Scene, knots: Float64Array, model: Model): string {
  const idx = Array.from({ length: knots.length / 2 }, (_, i) => i);
  const shape = model.curve === 'closed' ? curveCardinalClosed : curveCardinal;
  return controlPath(scene, knots, idx, shape.tension(0));
}

/**
 * Segments `a…b` (knot slot of each one's start; cyclic when closed, a > b draws none) of the
 * Catmull–Rom curve through `knots`, exactly as the whole curve draws them: d3's cardinal curve
 * runs over knots a − 1 … b + 2, and the two segments it draws beyond a…b (whose outer tangent
 * it cannot know) are left out. On an open curve's ends the run stops at the end knot, as the whole
 * curve's does, and nothing is left out there.
 */
function crSegments(
  scene: Scene,
  knots: Float64Array,
  closed: boolean,
  a: number,
  b: number,
): string {
  if (b < a) return '';
  const m = knots.length / 2;
  const lo = closed ? a - 1 : Math.max(0, a - 1);
  const hi = closed ? b + 2 : Math.min(m - 1, b + 2);
  const idx: number[] = [];
  for (let i = lo; i <= hi; i++) idx.push(((i % m) + m) % m);
  const writer = new PathWriter(64 * idx.length + 64);
  const skip = new SkipEnds(writer, lo < a, hi > b + 1);
  const { sx, sy } = scene;
  line<number>()
    .x((i) => sx(knots[2 * i]!))
    .y((i) => sy(knots[2 * i + 1]!))
    .curve(curveCardinal.tension(0))
    .context(skip as unknown as CanvasRenderingContext2D)(idx);
  return writer.toString();
}

/**
 * A path context that passes d3's drawing on to `writer` without its first segment (then it
 * starts at that segment's end) and without its last, as `crSegments` needs.
 */
class SkipEnds {
  private started = false;
  private held: number[] | null = null;

  constructor(
    private readonly writer: PathWriter,
    private readonly first: boolean,
    private readonly last: boolean,
  ) {}

  moveTo(x: number, y: number): void {
    if (!this.first) this.writer.moveTo(x, y);
  }

  lineTo(x: number, y: number): void {
    this.writer.lineTo(x, y);
  }

  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void {
    if (this.first && !this.started) {
      this.started = true;
      this.writer.moveTo(x, y);
      return;
    }
    if (!this.last) {
      this.writer.bezierCurveTo(x1, y1, x2, y2, x, y);
      return;
    }
    const h = this.held;
    if (h) this.writer.bezierCurveTo(h[0]!, h[1]!, h[2]!, h[3]!, h[4]!, h[5]!);
    this.held = [x1, y1, x2, y2, x, y];
  }

  closePath(): void {}
}
