import type { Scene } from '../../view/figure/scene.ts';
import { fixed } from '../../view/format.ts';

const SVG = 'http://www.w3.org/2000/svg';

/** The guess marker's words: its accessible name (with the point) and the true point's. */
export interface GuessMarkerStrings {
  /** The marker's name and help: which point it guesses, where it stands, the keys. */
  marker: (label: string, x: string, y: string) => string;
  /** The true point's name, once revealed. */
  truth: (label: string, x: string, y: string) => string;
}

/** What the marker tells its owner: Enter (or Space) asked to reveal; the guess is read by value(). */
export interface GuessMarkerHandlers {
  submit(): void;
}

/** Model units one arrow key moves the guess by (Shift: ×10). */
export const GUESS_STEP = 0.25;
/**
 * Screen pixels a touch drag holds the ring above the finger, so the finger does not hide what it
 * places (the ring's 9 px radius and the finger's pad under it).
 */
export const TOUCH_LIFT = 44;

/**
 * The student's guess of a control point, a ring of its own on top of the figure's `<svg>`:
 * dragged by mouse, pen or touch (the page does not scroll under the finger) or moved by the
 * arrow keys (Shift ×10, Enter reveals). Positions are model units, drawn with the figure's
 * scales at each `draw()` (the figure calls its owner after every render and drag step, and a
 * zoom replaces the scales). After `reveal` it also shows the true point and a line to it.
 */
export class GuessMarker {
  private readonly layer: SVGGElement;
  private readonly handle: SVGGElement;
  private readonly ring: SVGCircleElement;
  private readonly hit: SVGCircleElement;
  private readonly line: SVGLineElement;
  private readonly truth: SVGCircleElement;
  private point: [number, number] | null = null;
  private truePoint: [number, number] | null = null;
  private label = '';
  /** A drag in progress: its pointer and how far above it (screen px) the ring is held. */
  private drag: { id: number; lift: number } | null = null;
  /** The guess was moved since `show` (a drag or a key): a reveal is graded only then. */
  private touched = false;
  private readonly off: (() => void)[] = [];

  constructor(
    private readonly svg: SVGSVGElement,
    private readonly scene: Scene,
    private readonly strings: GuessMarkerStrings,
    private readonly handlers: GuessMarkerHandlers,
  ) {
    const doc = svg.ownerDocument;
    const el = <K extends keyof SVGElementTagNameMap>(tag: K, cls: string) => {
      const e = doc.createElementNS(SVG, tag) as SVGElementTagNameMap[K];
      e.setAttribute('class', cls);
      return e;
    };
    this.layer = el('g', 'ks-guess-layer');
    this.line = el('line', 'ks-guess-line');
    this.truth = el('circle', 'ks-guess-true');
    this.truth.setAttribute('r', '7');
    this.truth.setAttribute('data-testid', 'exercise-true');
    this.truth.setAttribute('role', 'img');
    this.handle = el('g', 'ks-guess');
    this.handle.setAttribute('tabindex', '0');
    this.handle.setAttribute('role', 'button');
    this.handle.setAttribute('data-testid', 'exercise-answer');
    // ks-knot-hit too: the touch target's mark, which Save SVG leaves out (src/view/export/svg.ts).
    this.hit = el('circle', 'ks-guess-hit ks-knot-hit');
    this.hit.setAttribute('r', '22');
    this.ring = el('circle', 'ks-guess-ring');
    this.ring.setAttribute('r', '9');
    // A cross at the centre: where the guess is, exactly.
    const cross = el('path', 'ks-guess-cross');
    cross.setAttribute('d', 'M-4,0H4M0,-4V4');
    this.handle.append(this.hit, this.ring, cross);
    // The true point over the guess: a close guess must not hide it.
    this.layer.append(this.line, this.handle, this.truth);
    this.listen();
  }

  /**
   * Shows the marker at a model point, guessing the point named `label` (e.g. "Q₇′"); `moved` when
   * the point is a guess already made (a classroom answer shown again after a reconnect).
   */
  show(point: [number, number], label: string, moved = false): void {
    this.point = [point[0], point[1]];
    this.truePoint = null;
    this.label = label;
    this.touched = moved;
    this.draw();
  }

  /** Shows the true point beside the guess, with a line between them; the guess stays put. */
  reveal(truePoint: [number, number]): void {
    this.truePoint = [truePoint[0], truePoint[1]];
    this.draw();
  }

  /** Removes the marker from sight (another kind of question, or no exercise). */
  hide(): void {
    this.point = this.truePoint = null;
    this.drag = null;
    // Out of the figure altogether: its hooks (exercise-answer) are not the question's then.
    this.layer.remove();
  }

  /** The guess in model units, or null when hidden. */
  value(): [number, number] | null {
    return this.point && [this.point[0], this.point[1]];
  }

  /** Whether the student moved the guess since it was shown (by drag or keys). */
  get moved(): boolean {
    return this.touched;
  }

  /** Screen (CSS) pixels per model unit at the figure's current scale and drawn size. */
  pxPerUnit(): number {
    const rect = this.svg.getBoundingClientRect();
    const drawn = (rect.width || this.scene.width) / (this.scene.width || 1);
    return Math.abs(this.scene.sx(1) - this.scene.sx(0)) * drawn;
  }

  /** The marker's handle (to focus it). */
  get element(): SVGGElement {
    return this.handle;
  }

  /** Places everything with the figure's current scales; keeps the layer on top of the figure. */
  draw(): void {
    if (!this.point) return;
    if (this.svg.lastElementChild !== this.layer) this.svg.append(this.layer);
    const { sx, sy } = this.scene;
    const [x, y] = this.point;
    const px = sx(x);
    const py = sy(y);
    this.handle.setAttribute('transform', `translate(${px},${py})`);
    this.handle.setAttribute('data-x', String(x));
    this.handle.setAttribute('data-y', String(y));
    this.handle.setAttribute(
      'aria-label',
      this.strings.marker(this.label, fixed(x, 2), fixed(y, 2)),
    );
    const t = this.truePoint;
    this.line.style.display = this.truth.style.display = t ? '' : 'none';
    this.handle.classList.toggle('ks-guess-revealed', t !== null);
    if (!t) return;
    const tx = sx(t[0]);
    const ty = sy(t[1]);
    this.truth.setAttribute('cx', String(tx));
    this.truth.setAttribute('cy', String(ty));
    this.truth.setAttribute('data-x', String(t[0]));
    this.truth.setAttribute('data-y', String(t[1]));
    this.truth.setAttribute(
      'aria-label',
      this.strings.truth(this.label, fixed(t[0], 2), fixed(t[1], 2)),
    );
    this.line.setAttribute('x1', String(px));
    this.line.setAttribute('y1', String(py));
    this.line.setAttribute('x2', String(tx));
    this.line.setAttribute('y2', String(ty));
  }

  /** Moves the guess to a model point (the owner reads it with value() on the reveal). */
  private moveTo(x: number, y: number): void {
    if (!this.point || this.truePoint) return; // revealed: the guess is kept as it was
    this.point = [x, y];
    this.touched = true;
    this.draw();
  }

  /** The model point under a pointer (the svg may be drawn at another size than its viewBox). */
  private modelAt(clientX: number, clientY: number): [number, number] {
    const rect = this.svg.getBoundingClientRect();
    const px = ((clientX - rect.left) * this.scene.width) / (rect.width || 1);
    const py = ((clientY - rect.top) * this.scene.height) / (rect.height || 1);
    return [this.scene.sx.invert(px), this.scene.sy.invert(py)];
  }

  private listen(): void {
    const h = this.handle;
    const on = <E extends Event>(
      target: EventTarget,
      type: string,
      fn: (e: E) => void,
      opts?: AddEventListenerOptions,
    ) => {
      target.addEventListener(type, fn as EventListener, opts);
      this.off.push(() => target.removeEventListener(type, fn as EventListener, opts));
    };
    // The figure's knot drag and zoom listen on the svg: a press on the marker is the marker's.
    const mine = (e: Event) => e.stopPropagation();
    on(h, 'mousedown', mine);
    on(
      h,
      'touchstart',
      (e: TouchEvent) => {
        e.stopPropagation();
        e.preventDefault(); // no page scroll and no mouse events after it: the pointer events drag
      },
      { passive: false },
    );
    on(h, 'pointerdown', (e: PointerEvent) => {
      e.stopPropagation();
      if (e.button || this.truePoint) return;
      // A finger covers the ring: on touch the ring goes above it at once and stays there.
      const lift = e.pointerType === 'touch' ? TOUCH_LIFT : 0;
      this.drag = { id: e.pointerId, lift };
      h.setPointerCapture?.(e.pointerId);
      h.focus({ preventScroll: true });
      h.classList.add('ks-guess-dragging');
      if (lift) this.moveTo(...this.modelAt(e.clientX, e.clientY - lift));
    });
    on(h, 'pointermove', (e: PointerEvent) => {
      if (!this.drag || this.drag.id !== e.pointerId) return;
      const [x, y] = this.modelAt(e.clientX, e.clientY - this.drag.lift);
      this.moveTo(x, y);
    });
    const end = (e: PointerEvent) => {
      if (!this.drag || this.drag.id !== e.pointerId) return;
      this.drag = null;
      h.classList.remove('ks-guess-dragging');
    };
    on(h, 'pointerup', end);
    on(h, 'pointercancel', end);
    on(h, 'keydown', (e: KeyboardEvent) => {
      if (!this.point) return;
      const step = GUESS_STEP * (e.shiftKey ? 10 : 1);
      const moves: Record<string, [number, number]> = {
        ArrowLeft: [-step, 0],
        ArrowRight: [step, 0],
        ArrowUp: [0, step], // model y is up
        ArrowDown: [0, -step],
      };
      const m = moves[e.key];
      if (m) this.moveTo(this.point[0] + m[0], this.point[1] + m[1]);
      else if (e.key === 'Enter' || e.key === ' ') this.handlers.submit();
      else return;
      // The page's own shortcuts (arrow keys move the selected knot) must not see it.
      e.preventDefault();
      e.stopPropagation();
    });
  }

  /** Removes the layer and its listeners. */
  destroy(): void {
    for (const f of this.off) f();
    this.off.length = 0;
    this.layer.remove();
  }
}
