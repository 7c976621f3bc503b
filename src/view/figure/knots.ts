import { drag } from 'd3-drag';
import type { Messages } from '../../i18n/index.ts';
import type { Model } from '../../model/model.ts';
import type { G } from './draw.ts';
import type { FigureHandlers, FigureOptions } from './figure.ts';
import type { Scene } from './scene.ts';

/** The pick radius around a knot or the curve, in px: a 44 px touch target. */
export const TOUCH_RADIUS = 22;

const fmt = (v: number) => v.toFixed(2);

/**
 * Puts a knot's circles and label at (x, y) px. Absolute coordinates, no transform: a transform
 * per knot gives the browser a paint chunk and a property node per knot to re-layerize each frame.
 */
export function placeAt(g: Element, x: number, y: number): void {
  const [px, py] = [String(x), String(y)];
  for (const c of g.children) {
    c.setAttribute(c.localName === 'text' ? 'x' : 'cx', px);
    c.setAttribute(c.localName === 'text' ? 'y' : 'cy', py);
  }
}

/** The knot (paper index) nearest to the point (px), if one is within the touch radius. */
export function nearestKnot(model: Model, scene: Scene, px: number, py: number): number | null {
  let best: number | null = null;
  let bestD = TOUCH_RADIUS * TOUCH_RADIUS;
  const a = model.knotsAfter;
  for (let j = 0; j < a.length / 2; j++) {
    const dx = scene.sx(a[2 * j]!) - px;
    const dy = scene.sy(a[2 * j + 1]!) - py;
    const d = dx * dx + dy * dy;
    if (d <= bestD) {
      bestD = d;
      best = j + model.first;
    }
  }
  return best;
}

/**
 * The knot handles: one focusable `<g class="ks-knot">` per knot, dragged with d3-drag. The
 * controller owns the gesture (`handlers.shifting()`); the handles only report what they saw.
 */
export class Knots {
  private readonly behaviour: ReturnType<Knots['dragBehaviour']>;
  /** The model last drawn (the drag reads it when a gesture starts). */
  private model: Model | null = null;
  /** Whether the knots take drags (not read-only), as last drawn. */
  private interactive = false;

  /** `layer` holds the handles, `container` is the svg d3-drag measures in, `helpId` their help text. */
  constructor(
    private readonly layer: G,
    private readonly container: SVGSVGElement,
    private readonly scene: Scene,
    private readonly handlers: FigureHandlers,
    private readonly strings: Messages['figure'],
    private readonly helpId: string,
  ) {
    // A drag focuses the knot it takes (the nearest); the browser's own focus on mousedown would
    // then move to the topmost knot under the pointer, a neighbour on a dense curve. Captured,
    // since d3-drag stops the event at the knot.
    layer.on('mousedown.focus', (event: MouseEvent) => event.preventDefault(), true);
    // A touch on a knot is the drag's from its start: Chromium holds back the touchmoves within
    // its slop (about 15 px) of a touchstart nobody cancelled, so the knot would stay behind the
    // finger until then. Captured, like the focus rule above; read-only knots let the page scroll.
    layer.on(
      'touchstart.slop',
      (event: TouchEvent) => {
        if (this.interactive && this.handlers.shifting() === null) event.preventDefault();
      },
      { capture: true, passive: false },
    );
    this.behaviour = this.dragBehaviour();
  }

  /**
   * The one drag behaviour of every handle, made once. d3-drag keeps a touch gesture in its
   * behaviour and listens for its touchmove on the knot itself; a behaviour made per draw replaced
   * that listener when the drag's start redrew the figure (a new selection, a new moved knot), so
   * the first touch drag of a knot lost its touchmoves, the browser scrolled the page instead and
   * cancelled the pointer (issue 10).
   */
  private dragBehaviour() {
    const h = this.handlers;
    const { scene } = this;
    const model = () => this.model!;
    const place = (k: number) => ({
      k,
      x: scene.sx(model().knotsAfter[2 * (k - model().first)]!),
      y: scene.sy(model().knotsAfter[2 * (k - model().first) + 1]!),
    });
    return (
      drag<SVGGElement, number, { k: number; x: number; y: number }>()
        .container(this.container)
        .touchable(() => true)
        // One gesture at a time, and the controller says whether one is in progress.
        .filter((event: MouseEvent) => h.shifting() === null && !event.button && !event.ctrlKey)
        // On a dense curve the 44 px targets overlap and the topmost is not the one meant: the drag
        // takes the knot nearest to the pointer, as d3's own examples do for crowded points.
        .subject((event, k) => place(nearestKnot(model(), scene, event.x, event.y) ?? k))
        .on('start', (event) => {
          const k = event.subject.k;
          // Focus follows the finger or mouse, so the arrow keys continue the same move.
          this.node(model(), k)?.focus({ preventScroll: true });
          h.shiftStart(k);
        })
        // After the controller ended the gesture (pointercancel, blur), d3-drag's late events are
        // not this gesture's: ignored.
        .on('drag', (event) => {
          const k = event.subject.k;
          if (h.shifting() !== k) return;
          const s = scene.sx(1) - scene.sx(0);
          h.shift(k, event.dx / s, -event.dy / s);
        })
        .on('end', (event) => {
          const k = event.subject.k;
          if (h.shifting() !== k) return;
          h.shiftEnd(k);
        })
    );
  }

  /** Knot k's handle (paper index), if the model has it. */
  node(model: Model, k: number): SVGGElement | undefined {
    return this.layer.node()!.children[k - model.first] as SVGGElement | undefined;
  }

  /** Joins one handle per knot, wires the drag (unless read-only) and places them all. */
  draw(model: Model, selected: number | null, options: FigureOptions): void {
    this.model = model;
    const count = model.knotsAfter.length / 2;
    const ids = Array.from({ length: count }, (_, j) => j + model.first);
    const behaviour = this.behaviour;
    const h = this.handlers;
    const interactive = !options.readonly;
    this.interactive = interactive;
    const knots = this.layer
      .selectAll<SVGGElement, number>('g.ks-knot')
      .data(ids, (k) => k)
      .join((enter) => {
        const g = enter.append('g').attr('class', 'ks-knot');
        g.append('circle').attr('class', 'ks-knot-hit').attr('r', TOUCH_RADIUS);
        g.append('circle').attr('class', 'ks-knot-ring').attr('r', 11);
        g.append('circle').attr('class', 'ks-knot-dot').attr('r', 5.5);
        g.append('text')
          .attr('class', 'ks-knot-label')
          .attr('dy', -12)
          .attr('text-anchor', 'middle');
        return g;
      })
      .attr('data-testid', (k) => `knot-${k}`)
      .attr('tabindex', interactive ? 0 : null)
      .attr('role', interactive ? 'button' : 'img')
      .attr('aria-roledescription', interactive ? this.strings.knotRole : null)
      .attr('aria-describedby', interactive ? this.helpId : null)
      .classed('ks-moved', (k) => k === model.k)
      .classed('ks-selected', (k) => k === selected)
      .on('focus', (_, k) => h.focusKnot(k))
      .on('keydown', (event: KeyboardEvent, k) => interactive && h.keydown(k, event));
    if (interactive) {
      knots.call(behaviour);
      // d3-drag follows mouse and touch events on the window; capturing the pointer as well keeps
      // pen and mouse events on the knot and makes the browser's pointercancel arrive here.
      knots.on('pointerdown.capture', (event: PointerEvent) => {
        (event.currentTarget as Element).setPointerCapture?.(event.pointerId);
      });
    } else knots.on('.drag', null).on('pointerdown.capture', null);
    knots.select('text').text((k) => (options.labels && count <= 40 ? `P${k}` : ''));
    for (const k of ids) this.place(model, k);
  }

  /** Positions knot k and refreshes its test hooks and label. */
  place(model: Model, k: number): void {
    const j = k - model.first;
    const x = model.knotsAfter[2 * j]!;
    const y = model.knotsAfter[2 * j + 1]!;
    const g = this.node(model, k);
    if (!g) return;
    placeAt(g, this.scene.sx(x), this.scene.sy(y));
    g.setAttribute('data-x', String(x));
    g.setAttribute('data-y', String(y));
    g.setAttribute('aria-label', this.strings.knot(k, fmt(x), fmt(y)));
  }
}
