// A Figure in happy-dom, with a stand-in for layout: for the figure's tests.
import { Figure, type FigureHandlers } from '../../../src/view/figure/figure.ts';
import { NO_HANDLERS } from '../handlers.ts';

/** A Figure `width` px wide in `doc` (the global one unless given); client px are its own px. */
export function mountFigure(
  handlers: FigureHandlers = NO_HANDLERS,
  width = 720,
  doc: Document = document,
): { box: HTMLDivElement; figure: Figure } {
  const box = doc.createElement('div');
  doc.body.append(box);
  const figure = new Figure(box, handlers);
  figure.resize(width);
  // happy-dom has no layout: client px are the figure's own px, and d3.pointer reads them as is.
  Object.assign(figure.element, {
    createSVGPoint: () => ({
      x: 0,
      y: 0,
      matrixTransform(this: { x: number; y: number }) {
        return { x: this.x, y: this.y };
      },
    }),
    getScreenCTM: () => ({ inverse: () => ({}) }),
    getBoundingClientRect: () => ({
      left: 0,
      top: 0,
      width: Number(figure.element.getAttribute('width')),
      height: Number(figure.element.getAttribute('height')),
    }),
  });
  return { box, figure };
}
