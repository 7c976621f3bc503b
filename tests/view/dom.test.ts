import { Window } from 'happy-dom';
import { describe, expect, it } from 'vitest';
import { windowOf } from '../../src/view/dom.ts';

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
