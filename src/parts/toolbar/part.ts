import { loadParts } from '../../i18n/index.ts';
import { MAX_KNOTS } from '../../model/limits.ts';
import { hasMove } from '../../model/model.ts';
import { type PresetId, presets } from '../../model/presets.ts';
import { endsFor, solvedEnd } from '../../model/state.ts';
import type { ExportMenu } from '../../view/export/menu.ts';
import { type ControlHandlers, Controls } from '../../view/toolbar/controls.ts';
import { andThen, lazy } from '../lazy.ts';
import type { PartFactory } from '../part.ts';

/** The export menu's chunk: fetched by the first full toolbar, at once for the next ones. */
export const loadExportMenu = lazy(() => import('./exportMenu.ts'));

/**
 * The figure's toolbar (all of it, or Reset, Undo, Redo and the ΔQ arrows when `minimal`) and,
 * with all of it, its export menu. It shows the controller's state after every render, and after a refused
 * choice (which changed nothing, so no render follows).
 */
export const createToolbarPart: PartFactory = (host, slots) => {
  const box = slots.get('toolbar');
  const figure = host.figure;
  if (!box || !figure) return { destroy() {} };
  const { controller: c, strings: D } = host;
  const labelled = presets.map((p) => ({
    id: p.id,
    label: D.presets[p.id as PresetId] ?? p.label,
    stress: p.stress ?? false,
  }));
  const layers = host.display.layers;
  const handlers: ControlHandlers = {
    preset: (id) => {
      figure.fitView(false); // a new figure is fitted, whatever the last one's scales
      if (c.loadPreset(id)) host.preset = id;
      host.render();
    },
    curve: (curve) => c.setCurve(curve) || update(),
    end: (e) => c.setEnd(e) || update(),
    compare: (compare) => c.setCompare(compare),
    degree: (d) => c.setDegree(d) || update(),
    spacing: (sp) => c.setSpacing(sp) || update(),
    knotCount: (n) => c.setKnotCount(n),
    addKnot: (where) => c.addKnot(where),
    removeKnot: () => c.removeSelected(),
    commit: () => c.commit(),
    reset: () => c.reset(),
    undo: () => {
      c.undo();
      figure.fitIfAway();
    },
    redo: () => {
      c.redo();
      figure.fitIfAway();
    },
    copyLink: () => host.copyLink(),
    arrows: (on) => {
      host.display.arrows = on;
      host.render();
    },
    fitView: () => figure.fitView(),
    mode: (m) => c.setMode(m),
    layer: (name, on) => {
      if (name === 'arrows') host.display.arrows = on;
      else layers[name] = on;
      host.render();
    },
  };
  const controls = new Controls(
    box,
    handlers,
    D.controls,
    host.toolbar === 'minimal',
    host.layout.figureBar,
    host.layout.chosen.has('magnify'),
  );
  // `lock=` (a lesson about one choice): its code and words come in a chunk of their own.
  let locked = false;
  const lock = (text: string | null | undefined) => {
    if (!text && !locked) return;
    locked = true;
    import('./lock.ts').then(
      (m) =>
        andThen(loadParts(host.lang), (P) => {
          if (alive) m.applyLock(box, text ?? '', P.lock, host.alert);
        }),
      () => alive && host.alert(D.app.partFailed('lock')),
    );
  };
  // The full toolbar's examples, menus and layers, and its export group, come in a chunk of
  // their own: a figure with the minimal toolbar fetches neither. The row's height is held from
  // the start (toolbar.css), so the figure does not move under a first touch when they arrive.
  let menu: ExportMenu | null = null;
  let alive = true;
  if (host.toolbar === 'full') {
    // Its code and its words (in the widget's language) come together.
    const got = andThen(loadExportMenu(), (m) =>
      andThen(loadParts(host.lang), (P) => {
        if (!alive) return;
        const slot = m.addFullControls(controls.root, labelled, handlers, {
          ...D.controls,
          ...P.fullControls,
        });
        if (!host.canCopyLink) controls.hide('copy-link');
        menu = m.addExportMenu(host, slot, P);
        // Their state (and a held state's turning off) at once, and lock= (its controls are these).
        update();
        lock(host.params.lock);
      }),
    );
    if (got instanceof Promise) got.catch(() => alive && host.alert(D.app.partFailed('export')));
  }

  /** The toolbar shows the current state (also after a refused choice, which changed nothing). */
  function update(): void {
    const m = c.model;
    controls.update(
      {
        curve: m.curve,
        knotCount: m.knotsBefore.length / 2,
        minKnots: c.fewest,
        end: solvedEnd(c.state),
        ends: endsFor(c.state),
        compare: c.state.compare,
        degree: c.state.degree,
        spacing: c.state.spacing,
        mode: m.mode,
        maxKnots: MAX_KNOTS,
        hasMove: hasMove(m),
        canUndo: c.canUndo,
        canRedo: c.canRedo,
        selected: c.selected,
        moved: m.k,
        layers: { ...layers, arrows: host.display.arrows },
        locked: c.held,
      },
      host.preset,
    );
  }
  return {
    render: update,
    follow: (p) => lock(p.lock),
    destroy() {
      alive = false;
      menu?.destroy();
      controls.destroy();
    },
  };
};
