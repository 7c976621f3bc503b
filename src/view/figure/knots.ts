import { drag } from 'd3-drag';
import { select } from 'd3-selection';
import type { Messages } from '../../i18n/index.ts';
import type { Model } from '../../model/model.ts';
import { DENSE, isDense } from './dense.ts';
import { type G, HalfPixels } from './draw.ts';
import type { FigureHandlers } from './handlers.ts';
import type { FigureOptions } from './options.ts';
import { PathWriter } from './pathWriter.ts';
import type { Scene } from './scene.ts';
import { TOUCH_RADIUS } from './touch.ts';

/** A dense figure's knot dot (as `.ks-knot-dot`, r = 5.5), relative to the M at its left edge. */
const DOT = 'a5.5,5.5 0 1,0 11,0a5.5,5.5 0 1,0 -11,0';

/** A dense figure's dot at (x, y) px, as path data for a `.ks-knot-dots` path. */
export const dotAt = (x: number, y: number): string => `M${x - 5.5},${y}${DOT}`;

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
  const last = model.knotsAfter.length / 2 - 1;
  return nearestPoint(model.knotsAfter, 0, last, scene, px, py, -1, model.first);
}

/**
 * The point j (lo…hi) of `a` nearest to (px), within the touch radius, as j + offset. A tie goes
 * to `prefer` (a point drawn on top), or with none (−1) to the later point, as the knots are drawn.
 */
function nearestPoint(
  a: Float64Array,
  lo: number,
  hi: number,
  scene: Scene,
  px: number,
  py: number,
  prefer: number,
  offset = 0,
): number | null {
  let best: number | null = null;
  let bestD = TOUCH_RADIUS * TOUCH_RADIUS;
  const { sx, sy } = scene;
  for (let j = lo; j <= hi; j++) {
    const dx = sx(a[2 * j]!) - px;
    const dy = sy(a[2 * j + 1]!) - py;
    const d = dx * dx + dy * dy;
    if (d < bestD || (d === bestD && (prefer < 0 || j === prefer))) {
      bestD = d;
      best = j + offset;
    }
  }
  return best;
}

/**
 * Control mode's handles: the control point (paper index) nearest to the point (px) among the
 * handles (open Q_1…Q_{n−1}, closed Q_0…Q_n), if one is within the touch radius; the moved one
 * wins a tie, as it is drawn on top.
 */
export function nearestControl(model: Model, scene: Scene, px: number, py: number): number | null {
  const [lo, hi] = model.curve === 'open' ? [1, model.n - 1] : [0, model.n];
  return nearestPoint(model.controlAfter, lo, hi, scene, px, py, model.k ?? -1);
}

/**
 * A knot's drag: the knot (paper index), its place in px when pressed, and the pointer's move
 * held back while it is within the slop (null once the knot follows the pointer).
 */
interface Grab {
  k: number;
  x: number;
  y: number;
  held: [number, number] | null;
}

/**
 * How far (px) a pointer may wander from its press before the press becomes a move: a click or
 * a tap selects a knot and changes nothing (a finger's tap wanders more than a mouse's click).
 */
export const MOUSE_SLOP = 3;
export const TOUCH_SLOP = 6;

/** Within this many px of the moved (or selected) knot's centre, a drag takes that knot: its dot. */
const DOT_PICK = 6;

/**
 * The knot a drag at (px) takes: the moved knot, else the selected one, when the pointer is on its
 * dot (drawn on top of the others); else the nearest knot within the touch radius. On a dense
 * curve knots lie hundredths of a pixel apart, and the one a person grabs is the one drawn.
 */
export function pickKnot(
  model: Model,
  scene: Scene,
  px: number,
  py: number,
  selected: number | null,
): number | null {
  if (model.mode === 'control') return nearestControl(model, scene, px, py);
  const count = model.knotsAfter.length / 2;
  for (const k of [model.k, selected]) {
    const j = k === null ? -1 : k - model.first;
    if (j < 0 || j >= count) continue;
    const dx = scene.sx(model.knotsAfter[2 * j]!) - px;
    const dy = scene.sy(model.knotsAfter[2 * j + 1]!) - py;
    if (dx * dx + dy * dy <= DOT_PICK * DOT_PICK) return k;
  }
  return nearestKnot(model, scene, px, py);
}

/**
 * The knots. Up to DENSE knots each has a focusable handle, `<g class="ks-knot">` with its hooks;
 * above it the knots are one path of dots, and handles exist only for the knots that matter now
 * (`handled`): the moved one, the selected and focused ones with their neighbours (so Tab and
 * Shift+Tab reach the next and previous knot), and the one a gesture took. The DOM stays the same
 * size whatever n is.
 *
 * One drag behaviour on the whole figure takes the knot nearest to the pointer (d3's pattern for
 * crowded points): it needs no handle under the pointer, and creates the knot's handle at the
 * gesture's start. The controller owns the gesture (`handlers.shifting()`); the knots only report.
 */
export class Knots {
  /** The model last drawn (the drag reads it when a gesture starts). */
  private model: Model | null = null;
  /** Whether the knots take drags (not read-only), as last drawn. */
  private interactive = false;
  private selected: number | null = null;
  private options: FigureOptions = { arrows: false, labels: true };
  /** The handles drawn, by paper index. */
  private readonly handles = new Map<number, SVGGElement>();
  /** Knots given a handle on demand (a gesture's, a focus call's) until the next draw without them. */
  private readonly pinned = new Set<number>();
  /** Control mode's handle of Q_i (its + mark), set by the figure: a drag focuses it. */
  controlNode: (i: number) => SVGElement | undefined = () => undefined;
  /** The knot with the keyboard focus, if any. */
  private focused: number | null = null;
  /** The dense figure's dots, and what they were last drawn from. */
  private readonly dots: SVGPathElement;
  private dotsKey = '';
  private dotsOf: Float64Array | null = null;

  /** `layer` holds the dots and handles, `svg` is the figure (the drag's target), `helpId` the help text. */
  constructor(
    private readonly layer: G,
    private readonly svg: SVGSVGElement,
    private readonly scene: Scene,
    private readonly handlers: FigureHandlers,
    private readonly strings: Messages['figure'],
    private readonly helpId: string,
  ) {
    this.dots = layer.append('path').attr('class', 'ks-knot-dots').node()!;
    const near = (event: MouseEvent | Touch) => this.under(event);
    const root = svg as unknown as EventTarget;
    // A drag focuses the knot it takes (the nearest); the browser's own focus on mousedown would
    // then move to the topmost knot under the pointer, a neighbour on a dense curve. Captured,
    // since d3-drag stops the event.
    root.addEventListener(
      'mousedown',
      (e) => {
        if (near(e as MouseEvent) !== null) e.preventDefault();
      },
      true,
    );
    // A touch near a knot is the drag's from its start: the page must not scroll, and Chromium
    // holds back the touchmoves within its slop (about 15 px) of a touchstart nobody cancelled,
    // so the knot would stay behind the finger until then. Elsewhere one finger scrolls the page.
    root.addEventListener(
      'touchstart',
      (e) => {
        const t = (e as TouchEvent).touches[0];
        if (t && near(t) !== null) e.preventDefault();
      },
      { capture: true, passive: false },
    );
    // d3-drag follows mouse and touch events on the window; capturing the pointer as well keeps
    // pen and mouse events on the figure and makes the browser's pointercancel arrive here.
    root.addEventListener('pointerdown', (e) => {
      const p = e as PointerEvent;
      if (near(p) !== null) svg.setPointerCapture?.(p.pointerId);
    });
    select(svg).call(this.dragBehaviour());
  }

  /**
   * The one drag behaviour, on the figure and made once. d3-drag keeps a touch gesture in its
   * behaviour and hears its touchmoves on the element it is on; on a handle replaced mid-gesture
   * (the drag's start redraws the figure) the first touch drag lost them, the browser scrolled
   * the page and cancelled the pointer. The figure's svg is never replaced.
   */
  private dragBehaviour() {
    const h = this.handlers;
    const { scene } = this;
    const model = () => this.model!;
    const place = (k: number): Grab => ({
      k,
      x: scene.sx(model().knotsAfter[2 * (k - model().first)]!),
      y: scene.sy(model().knotsAfter[2 * (k - model().first) + 1]!),
      held: [0, 0],
    });
    return (
      drag<SVGSVGElement, unknown, Grab | null>()
        .container(this.svg)
        .touchable(() => true)
        // One gesture at a time, and the controller says whether one is in progress.
        .filter(
          (event: MouseEvent) =>
            this.interactive && h.shifting() === null && !event.button && !event.ctrlKey,
        )
        // The knot under the pointer (pickKnot), within the touch radius; none (no drag) elsewhere.
        .subject((event) => {
          if (!this.model) return null;
          const k = pickKnot(model(), scene, event.x, event.y, this.selected);
          return k === null ? null : place(k);
        })
        .on('start', (event) => {
          const k = event.subject!.k;
          // The knot gets its handle (a dense figure's may have none), and the focus follows the
          // finger or mouse, so the arrow keys continue the same move.
          if (model().mode === 'control') this.controlNode(k)?.focus({ preventScroll: true });
          else {
            this.pin(k);
            this.handles.get(k)?.focus({ preventScroll: true });
          }
          h.shiftStart(k);
        })
        // After the controller ended the gesture (pointercancel, blur), d3-drag's late events are
        // not this gesture's: ignored.
        .on('drag', (event) => {
          const grab = event.subject!;
          if (h.shifting() !== grab.k) return;
          // A press is a selection until the pointer leaves its slop; then the knot jumps to
          // under it (the steps held back at once) and follows every step.
          let [dx, dy] = [event.dx as number, event.dy as number];
          if (grab.held) {
            grab.held = [grab.held[0] + dx, grab.held[1] + dy];
            const slop = event.identifier === 'mouse' ? MOUSE_SLOP : TOUCH_SLOP;
            if (Math.hypot(...grab.held) < slop) return;
            [dx, dy] = grab.held;
            grab.held = null;
          }
          const s = scene.sx(1) - scene.sx(0);
          h.shift(grab.k, dx / s, -dy / s);
        })
        .on('end', (event) => {
          const k = event.subject!.k;
          if (h.shifting() !== k) return;
          h.shiftEnd(k);
        })
    );
  }

  /**
   * The knot a press at this pointer or touch would drag (within the touch radius), or null: none
   * when the knots take no drags (read-only) or a gesture is in progress.
   */
  under(event: { clientX: number; clientY: number }): number | null {
    const { scene, svg } = this;
    if (!this.interactive || !this.model || this.handlers.shifting() !== null) return null;
    const rect = svg.getBoundingClientRect();
    const px = ((event.clientX - rect.left) * scene.width) / (rect.width || 1);
    const py = ((event.clientY - rect.top) * scene.height) / (rect.height || 1);
    if (this.model.mode === 'control') return nearestControl(this.model, scene, px, py);
    return nearestKnot(this.model, scene, px, py);
  }

  /** Knot k's handle (paper index), if it has one now. */
  node(k: number): SVGGElement | undefined {
    return this.handles.get(k);
  }

  /** Gives knot k a handle now (until a draw without it), e.g. to focus it; returns it. */
  pin(k: number): SVGGElement | undefined {
    const model = this.model;
    if (!model || this.handles.has(k)) return this.handles.get(k);
    const j = k - model.first;
    if (j < 0 || j >= model.knotsAfter.length / 2) return undefined;
    this.pinned.add(k);
    this.draw(model, this.selected, this.options);
    return this.handles.get(k);
  }

  /**
   * The knots with a handle: all up to DENSE; above it the moved knot, the selected and focused
   * ones and their neighbours, the pinned ones, and during a gesture every handle already drawn
   * (a touch's target must stay in the document until the gesture ends). Sorted, so Tab walks
   * them in the knots' order.
   */
  handled(model: Model, selected: number | null): number[] {
    const count = model.knotsAfter.length / 2;
    if (count <= DENSE) return Array.from({ length: count }, (_, j) => j + model.first);
    const set = new Set<number>(this.pinned);
    for (const k of [model.k, selected, this.focused])
      if (k !== null) for (const d of [-1, 0, 1]) set.add(k + d);
    if (this.handlers.shifting() !== null) for (const k of this.handles.keys()) set.add(k);
    const lo = model.first;
    const hi = model.first + count - 1;
    return [...set].filter((k) => k >= lo && k <= hi).sort((a, b) => a - b);
  }

  /**
   * Draws the handles (one per handled knot) and, on a dense figure, the other knots' dots;
   * returns the handled knots.
   */
  draw(model: Model, selected: number | null, options: FigureOptions): number[] {
    this.model = model;
    this.selected = selected;
    this.options = options;
    const count = model.knotsAfter.length / 2;
    const ids = this.handled(model, selected);
    const h = this.handlers;
    // A pinned knot keeps its handle for this draw; by the next one it is focused, selected or
    // moved (or no longer needed). A gesture keeps every handle until it ends.
    if (h.shifting() === null) this.pinned.clear();
    this.interactive = !options.readonly;
    // In control mode the + marks are the handles: the knots only show where they are.
    const interactive = this.interactive && model.mode !== 'control';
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
      .order()
      .attr('data-testid', (k) => `knot-${k}`)
      .attr('tabindex', interactive ? 0 : null)
      .attr('role', interactive ? 'button' : 'img')
      .attr('aria-roledescription', interactive ? this.strings.knotRole : null)
      .attr('aria-describedby', interactive ? this.helpId : null)
      .classed('ks-moved', (k) => k === model.k)
      .classed('ks-selected', (k) => k === selected)
      .on('focus', (_, k) => {
        this.focused = k;
        h.focusKnot(k);
      })
      .on('blur', (_, k) => {
        if (this.focused === k) this.focused = null;
      })
      .on('keydown', (event: KeyboardEvent, k) => interactive && h.keydown(k, event));
    this.handles.clear();
    knots.each((k, i, nodes) => this.handles.set(k, nodes[i]!));
    knots.select('text').text((k) => (options.labels && count <= 40 ? `P${k}` : ''));
    for (const k of ids) this.place(model, k);
    this.drawDots(model);
    return ids;
  }

  /**
   * A dense figure's knots as one path of dots (one within half a pixel of the previous dot drawn
   * once), all but the moved one: a handle draws its own dot on the same place. They are the
   * knots before the move (every knot but the moved one is where it was), so the path is
   * rewritten only when the curve, the scales or k change, not on a move or a focus change.
   */
  private drawDots(model: Model): void {
    const key = isDense(model) ? `${this.scene.version} ${model.k}` : '';
    if (key === this.dotsKey && this.dotsOf === model.knotsBefore) return;
    this.dotsKey = key;
    this.dotsOf = model.knotsBefore;
    if (!key) {
      this.dots.removeAttribute('d');
      return;
    }
    const a = model.knotsBefore;
    const moved = model.k === null ? -1 : model.k - model.first;
    const { sx, sy } = this.scene;
    const w = new PathWriter(48 * (a.length / 2));
    const seen = new HalfPixels();
    for (let j = 0; j < a.length / 2; j++) {
      if (j === moved) continue;
      const [x, y] = [sx(a[2 * j]!), sy(a[2 * j + 1]!)];
      if (seen.again(x, y)) continue;
      w.command(77, x - 5.5, y);
      w.raw(DOT);
    }
    this.dots.setAttribute('d', w.toString());
  }

  /** Positions knot k and refreshes its test hooks and label. */
  place(model: Model, k: number): void {
    const j = k - model.first;
    const x = model.knotsAfter[2 * j]!;
    const y = model.knotsAfter[2 * j + 1]!;
    const g = this.handles.get(k);
    if (!g) return;
    placeAt(g, this.scene.sx(x), this.scene.sy(y));
    g.setAttribute('data-x', String(x));
    g.setAttribute('data-y', String(y));
    g.setAttribute('aria-label', this.strings.knot(k, fmt(x), fmt(y)));
  }
}
