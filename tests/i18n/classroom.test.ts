import { describe, expect, it } from 'vitest';
import { enClassroom } from '../../src/i18n/classroom/en.ts';
import { jaClassroom } from '../../src/i18n/classroom/ja.ts';

const JAPANESE = /[\u3000-\u30ff\u3400-\u9fff\uff01-\uff5e]/;
/** The same in both languages: signs. */
const NEUTRAL = new Set(['chart.plus', 'chart.minus']);
/** Sample arguments for every function entry, by type of its parameters. */
const sample = (f: (...a: never[]) => unknown) =>
  (f as (...a: unknown[]) => unknown)(
    ...Array.from({ length: f.length }, (_, i) => (i === 0 ? 'K7MQ3C' : 3)),
  );

function walk(en: unknown, ja: unknown, path: string, out: string[]): void {
  if (typeof en === 'function') {
    if (typeof ja !== 'function') out.push(`${path}: not a function in Japanese`);
    else walk(sample(en as never), sample(ja as never), path, out);
    return;
  }
  if (typeof en === 'string') {
    if (typeof ja !== 'string' || ja === '') {
      out.push(`${path}: empty or missing in Japanese`);
      return;
    }
    if (!NEUTRAL.has(path) && !JAPANESE.test(ja)) out.push(`${path}: no Japanese in "${ja}"`);
    if (JAPANESE.test(en)) out.push(`${path}: Japanese in the English "${en}"`);
    if (/[，．]/.test(ja)) out.push(`${path}: full-width comma or stop in "${ja}"`);
    return;
  }
  const a = en as Record<string, unknown>;
  const b = ja as Record<string, unknown>;
  for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
    const sub = path ? `${path}.${k}` : k;
    if (!(k in b)) out.push(`${sub}: only in English`);
    else if (!(k in a)) out.push(`${sub}: only in Japanese`);
    else walk(a[k], b[k], sub, out);
  }
}

describe('the live classroom’s strings', () => {
  it('have the same keys in Japanese, each in Japanese', () => {
    const problems: string[] = [];
    walk(enClassroom, jaClassroom, '', problems);
    expect(problems).toEqual([]);
  });
});
