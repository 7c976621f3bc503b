// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import type { ShareChoices } from '../../../src/formats/snippets.ts';
import type { TeachLink } from '../../../src/formats/teachLink.ts';
import { SHARE_CATALOGUES } from '../../../src/i18n/all.ts';
import { DEFAULT_PANELS, PANEL_IDS } from '../../../src/parts/registry.ts';
import { createShareDialog } from '../../../src/view/share/shareDialog.ts';

const S = SHARE_CATALOGUES.en;

/** A dialog whose texts just say which choices they were made for. */
function dialog(params: TeachLink = { step: null, exercise: null }) {
  const seen: ShareChoices[] = [];
  const ui = createShareDialog(document, S, {
    all: PANEL_IDS,
    defaults: DEFAULT_PANELS,
    params: () => params,
  });
  ui.open((c) => {
    seen.push(c);
    const said = `${[...c.panels].join(',')}|${c.toolbar}|${c.readonly}|${c.lang}|${c.title}`;
    return {
      link: `link ${said}`,
      element: `element ${said}`,
      iframe: { none: 'too long' },
      preview: null,
    };
  }, 'ja');
  const q = <T extends Element>(id: string) =>
    ui.element.querySelector<T>(`[data-testid="${id}"]`)!;
  const change = (input: HTMLInputElement, checked: boolean) => {
    input.checked = checked;
    input.dispatchEvent(new Event('input', { bubbles: true }));
  };
  return { ui, seen, q, change };
}

describe('the share dialog', () => {
  it('opens with the figure and Table 1, the minimal toolbar and the page’s language, and labels itself', () => {
    const { ui, seen, q } = dialog();
    expect(ui.element.localName).toBe('dialog');
    const heading = ui.element.querySelector(`#${ui.element.getAttribute('aria-labelledby')}`);
    expect(heading?.textContent).toBe(S.title);
    expect(seen.at(-1)!.lang).toBe('ja');
    // What a course page's column holds (issue 22): not the element's seven default parts.
    expect([...seen.at(-1)!.panels]).toEqual(['figure', 'table1']);
    expect(q<HTMLTextAreaElement>('share-link').value).toBe(
      `link figure,table1|minimal|false|ja|${S.defaultFrameTitle}`,
    );
    // A text it cannot give says why, and its Copy is off.
    expect(q<HTMLTextAreaElement>('share-iframe').value).toBe('too long');
    expect(q<HTMLButtonElement>('share-copy-iframe').disabled).toBe(true);
    expect(q<HTMLButtonElement>('share-copy-link').disabled).toBe(false);
    ui.destroy();
  });

  it('opened on a why step or an exercise set, starts with that part too', () => {
    const why = dialog({ step: 3, exercise: null });
    expect([...why.seen.at(-1)!.panels].sort()).toEqual(['figure', 'table1', 'why']);
    why.ui.destroy();
    const set = dialog({ step: null, exercise: 'basics' });
    expect([...set.seen.at(-1)!.panels].sort()).toEqual(['exercise', 'figure', 'table1']);
    set.ui.destroy();
  });

  it('follows the choices; keeps one part; read-only turns the toolbar choice off', () => {
    const { ui, seen, q, change } = dialog();
    for (const p of ['table1', 'table2', 'decay', 'differences', 'findings', 'errata'])
      change(q(`share-panel-${p}`), false);
    expect([...seen.at(-1)!.panels]).toEqual(['figure']);
    change(q('share-panel-figure'), false);
    expect(q<HTMLInputElement>('share-panel-figure').checked).toBe(true);
    expect([...seen.at(-1)!.panels]).toEqual(['figure']);
    expect(ui.element.textContent).toContain(S.onePanel);
    change(q('share-toolbar-none'), true);
    expect(seen.at(-1)!.toolbar).toBe('none');
    change(q('share-readonly'), true);
    expect(seen.at(-1)!.readonly).toBe(true);
    expect(q<HTMLInputElement>('share-toolbar-full').disabled).toBe(true);
    change(q('share-lang-en'), true);
    expect(seen.at(-1)!.lang).toBe('en');
    const title = q<HTMLInputElement>('share-title');
    title.value = 'Lesson 3';
    title.dispatchEvent(new Event('input', { bubbles: true }));
    expect(q<HTMLTextAreaElement>('share-element').value).toBe(
      'element figure|none|true|en|Lesson 3',
    );
    ui.destroy();
    expect(document.querySelector('dialog')).toBeNull();
  });
});
