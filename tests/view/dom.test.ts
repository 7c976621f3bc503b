import { Window } from 'happy-dom';
import { describe, expect, it } from 'vitest';
import { el, windowOf } from '../../src/view/dom.ts';

describe('windowOf', () => {
  it('is the document’s own window, and refuses a document without one', () => {
    const win = new Window();
    const doc = win.document as unknown as Document;
    expect(windowOf(doc)).toBe(win);
    // A document with no browsing context (as DOMParser's are in a browser) has no defaultView.
    const bare = { defaultView: null } as Document;
    expect(() => windowOf(bare)).toThrow(/defaultView/);
    void win.happyDOM.close();
  });
});

describe('el', () => {
  it('builds a typed element of the given document, with a class or attributes and text', () => {
    const win = new Window();
    const doc = win.document as unknown as Document;
    const p = el(doc, 'p', 'ks-note', 'hello');
    expect(p.ownerDocument).toBe(doc);
    expect([p.tagName, p.className, p.textContent]).toEqual(['P', 'ks-note', 'hello']);
    const input = el(doc, 'input', { type: 'checkbox', 'data-testid': 'x' });
    expect(input.type).toBe('checkbox');
    expect(input.getAttribute('data-testid')).toBe('x');
    expect(el(doc, 'span').hasAttribute('class')).toBe(false);
    void win.happyDOM.close();
  });
});
