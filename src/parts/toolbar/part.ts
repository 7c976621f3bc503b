import { loadParts } from '../../i18n/index.ts';
import { MAX_KNOTS } from '../../model/limits.ts';
import { hasMove } from '../../model/model.ts';
import { type PresetId, presets } from '../../model/presets.ts';
import type { ExportMenu } from '../../view/export/menu.ts';
import { Controls } from '../../view/toolbar/controls.ts';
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
  const controls = new Controls(
    box,
    labelled,
    {
      preset: (id) => {
        figure.fitView(false); // a new figure is fitted, whatever the last one's scales
        if (c.loadPreset(id)) host.preset = id;
        host.render();
      },
      curve: (curve) => c.setCurve(curve) || update(),
      end: (e) => c.setEnd(e) || update(),
      compare: (compare) => c.setCompare(compare),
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
    },
    D.controls,
    host.toolbar === 'minimal',
  );
  if (!host.canCopyLink) controls.hide('copy-link');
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
  lock(host.params.lock);
  // The export menu comes in a chunk of its own (the full toolbar only).
  let menu: ExportMenu | null = null;
  let alive = true;
  if (host.toolbar === 'full') {
    // Its place is held from the start (toolbar.css): the menu arrives after the figure is drawn,
    // and a row appearing above the figure then would move a knot from under a first touch.
    const bar = box.querySelector<HTMLElement>('.ks-toolbar') ?? box;
    const slot = bar.ownerDocument.createElement('div');
    slot.className = 'ks-export-slot';
    bar.append(slot);
    // Its code and its words (in the widget's language) come together.
    const got = andThen(loadExportMenu(), (m) =>
      andThen(loadParts(host.lang), (P) => {
        if (!alive) return;
        menu = m.addExportMenu(host, slot, P);
        // Its buttons come after the toolbar's first update: a held state turns them off too.
        if (c.held !== null) update();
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
        end: c.state.end,
        compare: c.state.compare,
        mode: m.mode,
        maxKnots: MAX_KNOTS,
        hasMove: hasMove(m),
        canUndo: c.canUndo,
        canRedo: c.canRedo,
        selected: c.selected,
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
