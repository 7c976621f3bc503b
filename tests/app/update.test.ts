// @vitest-environment happy-dom
import { describe, expect, it, vi } from 'vitest';
import { offerUpdate } from '../../src/app/update.ts';
import { enPage } from '../../src/i18n/en.ts';
import { jaPage } from '../../src/i18n/ja.ts';

describe('the update prompt (a new build waits, issue 28 item 3)', () => {
  it('sits under the header in the page language, follows <html lang>, and reloads only when asked', async () => {
    document.documentElement.lang = 'en';
    document.body.innerHTML = '<header class="page-header"></header><main id="app"></main>';
    const reload = vi.fn();
    const bar = offerUpdate(document, reload);
    expect(bar.previousElementSibling?.className).toBe('page-header');
    expect(bar.getAttribute('role')).toBe('status');
    expect(bar.textContent).toBe(`${enPage.updateReady} ${enPage.updateReload}`);
    document.documentElement.lang = 'ja';
    await new Promise((r) => setTimeout(r, 0)); // the MutationObserver's callback
    expect(bar.textContent).toBe(`${jaPage.updateReady} ${jaPage.updateReload}`);
    expect(reload).not.toHaveBeenCalled();
    // A second waiting worker does not add a second bar.
    expect(offerUpdate(document, reload)).toBe(bar);
    bar.querySelector('button')!.click();
    expect(reload).toHaveBeenCalledTimes(1);
  });
});
