import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import runtime from 'virtual:knotshift-scorm-runtime';
import { strFromU8, strToU8, unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import { buildScorm } from '../../scripts/scorm.ts';
import { runtimeScript } from '../../scripts/vite-scorm.ts';
import { scormPackage } from '../../src/formats/scormPackage.ts';

// The SCORM package as the authoring view builds it in the browser (src/formats/scormPackage.ts,
// the runtime from virtual:knotshift-scorm-runtime) is the build's (scripts/scorm.ts), byte for byte.

const embed = '<!doctype html><title>embed</title><script>/* inline */</script>';
const dist = mkdtempSync(join(tmpdir(), 'knotshift-scorm-pkg-'));
writeFileSync(join(dist, 'embed.html'), embed);
const knots = [
  [10, 40],
  [20, 62],
  [32, 48],
  [44, 70],
  [56, 44],
  [68, 66],
  [80, 42],
];
const set = JSON.stringify({
  format: 'knotshift-exercises',
  version: 1,
  title: 'Made in the browser',
  mastery: 60,
  questions: [
    { kind: 'where', figure: { curve: 'open', knots }, k: 3, d: [0, 9] },
    { kind: 'distance', figure: { curve: 'open', knots }, k: 4, d: [3, 0] },
  ],
});

describe('scormPackage', () => {
  it('the virtual module’s runtime is the build’s launch page script', () => {
    expect(runtime).toBe(runtimeScript());
    expect(runtime).toContain('startScorm(window');
    expect(runtime).not.toMatch(/^\s*(import|export) /m);
  });

  it('gives the same zip as the build for the same embed.html and set', () => {
    const options = { set: { text: set }, mastery: null, lang: 'en' as const };
    const browser = scormPackage(strToU8(embed), options, runtime);
    expect(browser.zip).toEqual(buildScorm(dist, options).zip);
    const files = unzipSync(browser.zip);
    expect(Object.keys(files).sort()).toEqual(['embed.html', 'imsmanifest.xml', 'index.html']);
    expect(strFromU8(files['embed.html']!)).toBe(embed);
    const manifest = strFromU8(files['imsmanifest.xml']!);
    expect(manifest).toContain('<adlcp:masteryscore>60</adlcp:masteryscore>');
    expect(manifest).toContain('<title>knotshift exercises: Made in the browser</title>');
    const page = strFromU8(files['index.html']!);
    expect(page).toMatch(
      /embed\.html\?panels=figure,exercise&amp;lang=en&amp;exercise-set=[\w-]+"/,
    );
    expect(page).toContain(runtime);
  });

  it('a bad set throws its one sentence and makes no package', () => {
    const bad = set.replace('"k":4', '"k":40');
    expect(() =>
      scormPackage(strToU8(embed), { set: { text: bad }, mastery: null, lang: 'en' }, runtime),
    ).toThrow('question 2: k must be a knot of the curve, 1…7 (got 40).');
  });
});
