import { describe, expect, it } from 'vitest';
import { parseLock } from '../../src/formats/lock.ts';
import { splitTeachLink } from '../../src/formats/teachLink.ts';
import { jaParts } from '../../src/i18n/all.ts';

describe('parseLock', () => {
  it('reads a comma list of the lockable choices; empty locks nothing', () => {
    expect(parseLock(' mode, curve ,edit')).toEqual({
      ok: true,
      panels: new Set(['mode', 'curve', 'edit']),
    });
    expect(parseLock('')).toEqual({ ok: true, panels: new Set() });
  });

  it('an unknown name is one sentence, in the reader’s language', () => {
    expect(parseLock('mode,colour')).toEqual({
      ok: false,
      error: 'lock takes a comma list of mode, curve, end, knots, edit, compare (got "colour").',
    });
    const ja = parseLock('x', jaParts.lock);
    expect(!ja.ok && ja.error).toContain('「x」');
  });

  it('comes out of the link with the teaching keys, as it is', () => {
    const r = splitTeachLink('preset=fig2&lock=mode%2Cend', { steps: 4, sets: ['basics'] });
    expect(r.rest).toBe('preset=fig2');
    expect(r.teach.lock).toBe('mode,end');
  });
});
