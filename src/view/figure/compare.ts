import { curveCatmullRom, curveCatmullRomClosed } from 'd3-shape';
import type { Model } from '../../model/model.ts';
import type { G } from './draw.ts';
import { controlPath } from './paths.ts';
import type { Scene } from './scene.ts';

/** The comparison curve drawn beside the B-spline: none, or the uniform Catmull–Rom spline. */
export type Compare = 'none' | 'catmull-rom';

/**
 * The uniform Catmull–Rom spline through the same knots, before and after the same move: d3-shape
 * draws it (`curveCatmullRom.alpha(0)`, closed `curveCatmullRomClosed.alpha(0)`), the curve the
 * math's `catmullRomBezier` is tested to equal. Hooks `cr-before` and `cr-after`; drawn only when
 * the comparison is on, and the after-curve only with a move, as the B-spline's.
 */
export class CatmullRomCurves {
  private key = '';
  private of: Float64Array | null = null;

  constructor(private readonly layer: G) {}

  /** Draws (or, with `compare` 'none', removes) both curves. */
  draw(model: Model, scene: Scene, compare: Compare): void {
    if (compare !== 'catmull-rom') {
      this.layer.selectAll('.ks-cr').remove();
      this.key = '';
      return;
    }
    const before = this.path('before');
    // The before-curve changes with the curve and the scales only.
    const key = `${scene.version} ${model.curve}`;
    if (this.of !== model.controlBefore || this.key !== key) {
      before.setAttribute('d', crPath(scene, model.knotsBefore, model));
      this.of = model.controlBefore;
      this.key = key;
    }
    this.follow(model, scene);
  }

  /** Redraws the after-curve (a drag frame: the knots after moved); nothing when it is not drawn. */
  follow(model: Model, scene: Scene): void {
    const after = this.layer.select<SVGPathElement>('.ks-cr-after').node() ?? null;
    if (!after) return;
    after.setAttribute('visibility', model.k === null ? 'hidden' : 'visible');
    after.setAttribute('d', crPath(scene, model.knotsAfter, model));
  }

  private path(which: 'before' | 'after'): SVGPathElement {
    const found = this.layer.select<SVGPathElement>(`.ks-cr-${which}`).node();
    if (found) return found;
    const made = this.layer
      .append('path')
      .attr('class', `ks-cr ks-cr-${which}`)
      .attr('data-testid', `cr-${which}`)
      .node()!;
    if (which === 'before') this.path('after');
    return made;
  }
}

/** The Catmull–Rom path (px) through a model's knots. */
function crPath(scene: Scene, knots: Float64Array, model: Model): string {
  const idx = Array.from({ length: knots.length / 2 }, (_, i) => i);
  const shape = model.curve === 'closed' ? curveCatmullRomClosed : curveCatmullRom;
  return controlPath(scene, knots, idx, shape.alpha(0));
}
