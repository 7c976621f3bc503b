import { curveCardinal, curveCardinalClosed } from 'd3-shape';
import type { Model } from '../../model/model.ts';
import type { G } from './draw.ts';
import { controlPath } from './paths.ts';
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

  constructor(private readonly layer: G) {}

  /** Draws (or, with `compare` 'none', removes) both curves. */
  draw(model: Model, scene: Scene, compare: Compare): void {
    if (compare !== 'catmull-rom') {
      this.layer.selectAll('.ks-cr').remove();
      this.key = [null, -1];
      return;
    }
    const paths = this.layer
      .selectAll<SVGPathElement, string>('.ks-cr')
      .data(['before', 'after'])
      .join('path')
      .attr('class', (w) => `ks-cr ks-cr-${w}`)
      .attr('data-testid', (w) => `cr-${w}`);
    // The before-curve changes with the knots (a new model) and the scales only.
    if (this.key[0] !== model.controlBefore || this.key[1] !== scene.version) {
      paths.filter((w) => w === 'before').attr('d', crPath(scene, model.knotsBefore, model));
      this.key = [model.controlBefore, scene.version];
    }
    this.follow(model, scene);
  }

  /** Redraws the after-curve (a drag frame: the knots after moved); nothing when it is not drawn. */
  follow(model: Model, scene: Scene): void {
    this.layer
      .select('.ks-cr-after')
      .attr('visibility', model.k === null ? 'hidden' : 'visible')
      .attr('d', () => crPath(scene, model.knotsAfter, model));
  }
}

/** The Catmull–Rom path (px) through a model's knots. */
function crPath(scene: Scene, knots: Float64Array, model: Model): string {
  const idx = Array.from({ length: knots.length / 2 }, (_, i) => i);
  const shape = model.curve === 'closed' ? curveCardinalClosed : curveCardinal;
  return controlPath(scene, knots, idx, shape.tension(0));
}
