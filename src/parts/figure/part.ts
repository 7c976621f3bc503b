import { doubledEnds } from '../../model/doubledEnds.ts';
import { compareOf, isPaperCubic } from '../../model/state.ts';
import { chunk } from '../../view/figure/chunk.ts';
import { Figure } from '../../view/figure/figure.ts';
import { LABEL_ALL } from '../../view/figure/labelLayer.ts';
import { fitViewButton } from '../../view/figure/zoom.ts';
import { Legend } from '../../view/panels/legend.ts';
import type { PartFactory } from '../part.ts';
import type { BeyondLayer } from './beyond.ts';

/** The layer beyond the uniform cubic (issue 27): fetched the first time a state asks for it. */
const beyondChunk = chunk(() => import('./beyond.ts'));

/**
 * The figure of Figs. 2 and 3 and its legend: it takes the gestures (a drag of a knot, a double
 * click on the curve) to the controller and draws the model. A drag frame redraws the window of
 * control points the move changed (Figure.update), nothing else.
 */
export const createFigurePart: PartFactory = (host, slots) => {
  const box = slots.get('figure');
  if (!box) return { destroy() {} };
  const { controller: c, strings: D, layout: L } = host;
  const live = (k: number) =>
    c.model.mode === 'control' ? D.announce.controlMoving(k) : D.announce.moving(k);
  const figure = new Figure(
    box,
    {
      shifting: () => c.shifting,
      shiftStart: (k) => {
        host.alert('');
        c.beginShift(k);
        // The numbers come on release (render); until then the words say what is going on, in
        // the height the numbers had: a shorter line would pull the page up under the pointer
        // (everything below the figure, and the figure itself when the page is scrolled to its
        // end). Render lets go of the height when the move ends.
        L.live.style.minHeight = `${L.live.getBoundingClientRect().height}px`;
        L.live.textContent = live(k);
      },
      // The figure reports only the shifting knot's moves (it asks `shifting` first).
      shift: (_k, dx, dy) => c.shiftBy(dx, dy),
      shiftEnd: () => c.endShift(),
      focusKnot: (k) => {
        if (c.selected === k) return;
        c.selected = k;
        host.render();
        figure.focusKnot(k);
      },
      keydown: (k, event) => host.knotKey(k, event),
      insert: (segment, t) => c.insertOnSegment(segment, t),
    },
    D.figure,
  );
  host.figure = figure;
  const legend = L.legend ? new Legend(L.legend, D.legend) : null;
  // No toolbar (read-only): Fit view under the figure, since zoom and pan are not edits.
  const fit =
    host.toolbar === 'none'
      ? fitViewButton(box, D.controls.fitView, D.controls.fitViewHelp, () => figure.fitView())
      : null;
  let beyond: BeyondLayer | null = null;
  let alive = true;
  let first = true;
  /** Draws (or turns off) the beyond layer for the state shown; fetches its chunk first if need be. */
  const drawBeyond = () => {
    const s = c.state;
    const on = !isPaperCubic(s);
    if (!on) return void beyond?.render(null);
    const m = beyondChunk.here;
    if (!m) {
      beyondChunk.load().then(
        () => alive && drawBeyond(),
        () => alive && host.alert(D.app.partFailed('figure')),
      );
      return;
    }
    beyond ??= new m.BeyondLayer(box, figure, D.figure, L.legend);
    const problem = beyond.render(s);
    if (problem) host.alert(D.controller.invalid(problem));
  };
  return {
    render() {
      const compare = compareOf(c.state);
      const { layers, arrows } = host.display;
      legend?.setCompare(compare);
      legend?.setSame(doubledEnds(c.model));
      figure.render(
        c.model,
        c.selected,
        {
          compare,
          arrows,
          labels: layers.labels,
          qLabels: layers['q-labels'],
          polygons: layers.polygons,
          band: layers.band,
          before: layers.before,
          readonly: host.readonly,
        },
        // A long curve's first drawing: its labels in the task after it (issue 23).
        first && c.model.knotsAfter.length > 2 * LABEL_ALL,
      );
      first = false;
      drawBeyond();
    },
    frame: (from, count) => {
      figure.update(c.model, from, count);
      beyond?.frame(c.model);
    },
    // A zoom or a resize redraws the figure by itself: the beyond layer follows its scales.
    drawn: (_m, step) => {
      if (!step) beyond?.rescaled();
    },
    destroy() {
      alive = false;
      beyond?.destroy();
      fit?.remove();
      legend?.destroy();
      figure.destroy();
      host.figure = null;
    },
  };
};
