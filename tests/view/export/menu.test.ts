// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { enParts } from '../../../src/i18n/parts/en.ts';
import { jaParts } from '../../../src/i18n/parts/ja.ts';
import {
  createExportMenu,
  type ExportHandlers,
  READ_CHUNK,
  readText,
} from '../../../src/view/export/menu.ts';

/** The menu with handlers that record what they were asked to say. */
function menu(strings = enParts.exportMenu) {
  const said: string[] = [];
  const handlers: ExportHandlers = {
    svg: () => '<svg xmlns="http://www.w3.org/2000/svg"/>',
    png: async () => new Blob(),
    csv: () => '',
    json: () => '',
    load: () => true,
    error: (m) => said.push(m),
  };
  const box = document.createElement('div');
  document.body.append(box);
  const m = createExportMenu(box, async () => handlers, strings);
  /** Types `text` into the caption field as a paste would: the value, the caret, one input event. */
  const type = (text: string) => {
    const c = m.caption;
    const at = c.selectionStart ?? c.value.length;
    c.value = c.value.slice(0, at) + text + c.value.slice(c.selectionEnd ?? at);
    c.setSelectionRange(at + text.length, at + text.length);
    c.dispatchEvent(new Event('input', { bubbles: true }));
  };
  return { m, said, type };
}

const flush = () => new Promise((r) => setTimeout(r, 0));

// Issue 25, item 22: a caption with U+0001 wrote an SVG that does not open.
describe('the caption field', () => {
  it('refuses a code point XML forbids where it is typed, in one sentence, keeping the rest', async () => {
    const { m, said, type } = menu();
    type('Figure 1');
    m.caption.setSelectionRange(6, 6);
    type('\u0001\u001b');
    await flush();
    expect(m.caption.value).toBe('Figure 1');
    // The caret stays where the refused characters would have gone.
    expect(m.caption.selectionStart).toBe(6);
    expect(said).toEqual([
      'A caption cannot hold the character U+0001 (XML forbids it, so an SVG file with it would not open); it was left out.',
    ]);
    type('\ufffe');
    await flush();
    expect(said.at(-1)).toMatch(/U\+FFFE/);
  });

  it('says nothing of the characters XML allows, and says it in Japanese', async () => {
    const { m, said, type } = menu();
    type('a\tb\n図１、😀');
    await flush();
    expect([m.caption.value, said]).toEqual(['a\tb\n図１、😀', []]);
    const ja = menu(jaParts.exportMenu);
    ja.type('図\u0007');
    await flush();
    expect(ja.m.caption.value).toBe('図');
    expect(ja.said).toEqual([
      'キャプションには文字 U+0007 を入れられません（XML で使えない文字で、入っていると SVG ファイルが開けません）。取り除きました。',
    ]);
  });
});

// Issue 25, item 21: a 9.6 MB state file read at once was one task of up to 210 ms of CPU.
describe('reading a chosen file', () => {
  it('reads it a piece at a time, the text as Blob.text() gives it, a character cut between pieces whole', async () => {
    // "節" is three bytes in UTF-8; the first piece ends inside the one that straddles its end.
    const text = `${'a'.repeat(READ_CHUNK - 1)}節点${'b'.repeat(2 * READ_CHUNK)}\u{1F600}`;
    const file = new Blob([text]);
    const pieces: number[] = [];
    const counted = {
      size: file.size,
      slice: (a: number, b: number) => {
        pieces.push(b - a);
        return file.slice(a, b);
      },
    } as unknown as Blob;
    expect(await readText(counted, Number.POSITIVE_INFINITY)).toBe(await file.text());
    expect(pieces).toEqual([READ_CHUNK, READ_CHUNK, READ_CHUNK, file.size - 3 * READ_CHUNK]);
    // Only the first `max` bytes, as before.
    expect(await readText(file, 10)).toBe('a'.repeat(10));
  });
});
