import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { strFromU8, unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { buildScorm } from '../../scripts/scorm.ts';

// The package builder (npm run scorm): its files, its manifest, a teacher's set checked first.
const dist = mkdtempSync(join(tmpdir(), 'knotshift-scorm-test-'));
writeFileSync(join(dist, 'embed.html'), '<!doctype html><title>embed</title>');
const set = {
  version: 1,
  title: 'Fig. 2 & <friends>',
  mastery: 75,
  questions: [{ kind: 'where', figure: { preset: 'fig2' } }],
};

describe('buildScorm', () => {
  it('one SCO: the manifest names index.html and every file; the same inputs give the same bytes', () => {
    const a = buildScorm(dist, { set: { id: 'closed' }, mastery: null, lang: 'en' });
    const files = unzipSync(a.zip);
    expect(Object.keys(files).sort()).toEqual(['embed.html', 'imsmanifest.xml', 'index.html']);
    const m = strFromU8(files['imsmanifest.xml']!);
    expect(m).toContain('adlcp:scormtype="sco" href="index.html"');
    expect(m).not.toContain('masteryscore');
    expect(strFromU8(files['index.html']!)).toContain(
      'embed.html?panels=figure,exercise&amp;lang=en&amp;exercise=closed',
    );
    expect(buildScorm(dist, { set: { id: 'closed' }, mastery: null, lang: 'en' }).zip).toEqual(
      a.zip,
    );
  });

  it('a teacher’s set: its title (escaped), its mastery in the manifest, the set in the frame’s link', () => {
    const r = buildScorm(dist, { set: { text: JSON.stringify(set) }, mastery: null, lang: 'ja' });
    const files = unzipSync(r.zip);
    const m = strFromU8(files['imsmanifest.xml']!);
    expect(m).toContain('<adlcp:masteryscore>75</adlcp:masteryscore>');
    expect(m).toContain('<title>knotshift 演習：Fig. 2 &amp; &lt;friends&gt;</title>');
    const page = strFromU8(files['index.html']!);
    expect(page).toContain('<html lang="ja">');
    expect(page).toMatch(/exercise-set=[\w-]+"/);
    // --mastery wins over the file's.
    const m2 = buildScorm(dist, { set: { text: JSON.stringify(set) }, mastery: 50, lang: 'en' });
    expect(strFromU8(unzipSync(m2.zip)['imsmanifest.xml']!)).toContain('<adlcp:masteryscore>50<');
  });

  it('a bad set is its one sentence, and no package', () => {
    const bad = { ...set, questions: [{ kind: 'where', figure: { preset: 'fig2' }, k: 40 }] };
    expect(() =>
      buildScorm(dist, { set: { text: JSON.stringify(bad) }, mastery: null, lang: 'en' }),
    ).toThrow('question 1: k must be a knot of the curve, 1…11 (got 40).');
    expect(() => buildScorm(dist, { set: { id: 'nope' }, mastery: null, lang: 'en' })).toThrow(
      /no exercise set "nope"/,
    );
  });
});
