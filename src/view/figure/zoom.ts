import { select } from 'd3-selection';
import { type ZoomBehavior, type ZoomTransform, zoom } from 'd3-zoom';

/** How far the view zooms out and in from the fitted view: in far enough to part 100,000 knots. */
export const SCALE_EXTENT: [number, number] = [1 / 8, 5000];

/** What the zoom asks of the figure. */
export interface ZoomHooks {
  /**
   * Whether this event may start a zoom or pan: not while a knot is dragged, not a press on a knot
   * (the knots' drag takes those).
   */
  allow(event: MouseEvent | WheelEvent | TouchEvent): boolean;
  /** The person zoomed or panned to `t`: at most once per animation frame, the last transform. */
  zoomed(t: ZoomTransform): void;
  /** The figure's size in px (its viewBox): d3-zoom's own default reads a global SVGElement. */
  size(): [number, number];
}

/**
 * The person's zoom and pan of the figure, with d3-zoom on its svg: Ctrl/⌘ + wheel (or a
 * trackpad's pinch) zooms about the pointer, a drag on empty space pans, two fingers pan and pinch. One finger on empty space is
 * the page's (it scrolls), one on a knot the knots' drag; a double click inserts a knot (d3-zoom's
 * double-click zoom is off). The transform is view state only: no link, undo or change event.
 */
export class Zoom {
  private readonly behaviour: ZoomBehavior<SVGSVGElement, unknown>;
  private frame = 0;
  private pending: ZoomTransform | null = null;
  private readonly win: Window | null;

  constructor(
    private readonly svg: SVGSVGElement,
    hooks: ZoomHooks,
  ) {
    this.win = svg.ownerDocument.defaultView;
    this.behaviour = zoom<SVGSVGElement, unknown>()
      .scaleExtent(SCALE_EXTENT)
      .extent(() => [[0, 0], hooks.size()])
      .touchable(() => true)
      // d3-zoom's own step, ×10 for Ctrl (a pinch's small steps), at most ×√2 per event, so one
      // notch of a mouse wheel with Ctrl held zooms by √2, not 4×.
      .wheelDelta((e: WheelEvent) => {
        const d = -e.deltaY * (e.deltaMode === 1 ? 0.05 : e.deltaMode ? 1 : 0.002) * 10;
        return Math.max(-0.5, Math.min(0.5, d));
      })
      .filter((event: MouseEvent | WheelEvent | TouchEvent) => {
        if (event.type === 'touchstart')
          return (event as TouchEvent).touches.length >= 2 && hooks.allow(event);
        // Ctrl/⌘ + wheel zooms (a trackpad's pinch is a Ctrl + wheel too); the plain wheel
        // scrolls the page, so a student scrolling a course page past the figure is not caught.
        if (event.type === 'wheel') return (event.ctrlKey || event.metaKey) && hooks.allow(event);
        return !(event as MouseEvent).button && !event.ctrlKey && hooks.allow(event);
      })
      .on('zoom', (event: { transform: ZoomTransform }) => {
        this.pending = event.transform;
        if (!this.frame && this.win)
          this.frame = this.win.requestAnimationFrame(() => this.flush(hooks));
        else if (!this.win) this.flush(hooks);
      });
    select(svg).call(this.behaviour).on('dblclick.zoom', null);
    // d3-drag made the svg `touch-action: none`. One finger on empty space must scroll the page,
    // so the browser may pan; a press on a knot cancels its touchstart (the knots' drag), two
    // fingers cancel theirs here and d3-zoom their touchmoves. No pinch-zoom of the page here.
    svg.style.touchAction = 'pan-x pan-y';
    svg.addEventListener(
      'touchstart',
      (e) => {
        if (e.touches.length >= 2 && hooks.allow(e)) e.preventDefault();
      },
      { passive: false },
    );
  }

  /**
   * Sets the transform without a `zoomed` call or any zoom event (the figure set it: a fit, a
   * resize); drops a pending one. d3-zoom keeps it on the element, as `__zoom`.
   */
  set(t: ZoomTransform): void {
    this.cancel();
    select(this.svg).property('__zoom', t);
  }

  /** Drops a zoom not yet drawn (the figure is removed or refitted). */
  cancel(): void {
    if (this.frame) this.win?.cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.pending = null;
  }

  private flush(hooks: ZoomHooks): void {
    this.frame = 0;
    const t = this.pending;
    this.pending = null;
    if (t) hooks.zoomed(t);
  }
}

/**
 * A Fit view button under the figure (appended to its box), for a figure without a toolbar (read-only, or
 * `toolbar="none"`): zooming and panning need no edit rights, so neither does undoing them.
 */
export function fitViewButton(
  box: HTMLElement,
  text: string,
  help: string,
  onClick: () => void,
): HTMLButtonElement {
  const button = box.ownerDocument.createElement('button');
  button.type = 'button';
  button.className = 'ks-fit-view';
  button.dataset.testid = 'fit-view';
  button.title = help;
  button.textContent = text;
  button.addEventListener('click', onClick);
  box.append(button);
  return button;
}
