import type { Messages } from '../../i18n/index.ts';
import {
  BEYOND_FRAME_LIMIT,
  type BeyondModel,
  beyondFrame,
  beyondSamples,
  buildBeyond,
} from '../../model/beyond.ts';
import type { Model } from '../../model/model.ts';
import type { AppState } from '../../model/state.ts';
import { BeyondCurves } from '../../view/figure/beyondCurves.ts';
import type { Figure } from '../../view/figure/figure.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import css from './beyond.css?inline';

/**
 * The figure's layer beyond the uniform cubic (issue 27), in a chunk of its own: fetched the
 * first time the state's degree is not 3 or its spacing not uniform, so a page of the paper's
 * curve never loads the degree library. It derives the beyond model (model/beyond.ts) from the
 * state on every settled change and draws it (view/figure/beyondCurves.ts); the cubic's own
 * drawing is hidden while it is on (beyond.css).
 *
 * A drag frame re-solves the after-curve through the moved knots, O(count) (a banded solve and
 * sampling; a move with chord spacing changes every parameter, so no window is exact): up to
 * BEYOND_FRAME_LIMIT knots every frame (11 ms at 1,000), above it the after-curve is hidden
 * during the drag and drawn on release. The figure's layer is built without D and departure
 * (buildBeyond's measures), which it does not draw.
 */
export class BeyondLayer {
  private readonly curves: BeyondCurves;
  /** The model last drawn, or null (off, or the state could not be solved). */
  model: BeyondModel | null = null;
  /** The state the frames re-solve from (the last render's). */
  private state: AppState | null = null;
  /** The scales the last drawing used. */
  private version = -1;
  private frameOut: Float64Array | null = null;
  /** The state the model was built from (its knots array is never written: see AppState). */
  private key: AppState | null = null;

  /** One line under the figure: what it draws, and that the rest of the page is the cubic. */
  private readonly note: HTMLParagraphElement;

  /** `legend`: the legend's box under the figure, where the note goes first (else after the figure). */
  constructor(
    private readonly box: HTMLElement,
    private readonly figure: Figure,
    private readonly strings: Messages['figure'],
    legend: HTMLElement | null,
  ) {
    adoptPartStyles(box, css, 0);
    this.curves = new BeyondCurves(figure.addLayer('beyond-layer'));
    this.note = box.ownerDocument.createElement('p');
    this.note.className = 'ks-beyond-note';
    this.note.dataset.testid = 'beyond-note';
    // Not in the figure's box (sized to the figure) nor in the sticky part with it: first in
    // the legend, which scrolls on under it.
    if (legend) legend.prepend(this.note);
    else box.after(this.note);
  }

  /**
   * Draws `state` (null: the paper's cubic, the layer off). Returns the library's sentence when
   * the state cannot be solved at its degree and spacing (then only the knots are drawn), else null.
   */
  render(state: AppState | null): string | null {
    this.box.classList.toggle('ks-beyond-on', state !== null);
    this.state = state;
    this.note.hidden = state === null;
    if (!state) {
      this.model = this.key = null;
      return null;
    }
    // A settled change that left the state as it was (a selection, a layer) draws what it had.
    if (this.model && this.key && sameKey(this.key, state)) {
      this.redraw();
      return null;
    }
    this.key = { ...state, d: [state.d[0], state.d[1]] };
    try {
      this.model = buildBeyond(state, false);
    } catch (e) {
      this.model = null;
      this.curves.draw(EMPTY, this.figure.scene);
      return (e as Error).message;
    }
    const m = this.model;
    this.note.textContent = this.strings.beyondNote(
      m.degree,
      m.spacing,
      m.curve === 'open' ? m.end : null,
    );
    this.redraw();
    return null;
  }

  /** Draws the model again with the figure's scales (a zoom, a resize) when they changed. */
  rescaled(): void {
    if (this.model && this.version !== this.figure.scene.version) this.redraw();
  }

  /** A drag frame: the after-curve re-solved through the cubic model's moved knots (see the class). */
  frame(cubic: Model): void {
    const s = this.state;
    if (!s || !this.model || cubic.k === null) return;
    const count = cubic.knotsAfter.length / 2;
    if (count > BEYOND_FRAME_LIMIT) {
      this.curves.hideAfter();
      return;
    }
    try {
      const out = this.frameOut;
      const size = 2 * beyondSamples(s.curve, count);
      const { after, points } = beyondFrame(
        s,
        cubic.knotsAfter,
        out && out.length === size ? out : undefined,
      );
      this.frameOut = points;
      this.curves.follow(
        { curve: s.curve, pointsAfter: points, controlAfter: after.control },
        this.figure.scene,
      );
    } catch {
      // A knot dragged onto its neighbour (chord spacing cannot measure it): this frame keeps the last.
    }
  }

  private redraw(): void {
    const m = this.model!;
    this.version = this.figure.scene.version;
    this.curves.draw(
      {
        curve: m.curve,
        pointsBefore: m.pointsBefore,
        pointsAfter: m.pointsAfter,
        controlBefore: m.before.control,
        controlAfter: m.after.control,
        moved: m.k !== null && (m.d[0] !== 0 || m.d[1] !== 0),
      },
      this.figure.scene,
    );
  }

  /** Removes the layer (the figure part is destroyed). */
  destroy(): void {
    this.box.classList.remove('ks-beyond-on');
    this.note.remove();
    this.curves.destroy();
  }
}

/** Same figure: the same knots array (an edit makes a new one), move and choices. */
function sameKey(a: AppState, b: AppState): boolean {
  return (
    a.knots === b.knots &&
    a.curve === b.curve &&
    a.k === b.k &&
    a.d[0] === b.d[0] &&
    a.d[1] === b.d[1] &&
    a.degree === b.degree &&
    a.spacing === b.spacing &&
    a.end === b.end
  );
}

const NONE = new Float64Array(0);
const EMPTY = {
  curve: 'open' as const,
  pointsBefore: NONE,
  pointsAfter: NONE,
  controlBefore: NONE,
  controlAfter: NONE,
  moved: false,
};
