import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { check } from '../../scripts/layers.ts';

const src = fileURLToPath(new URL('../../src', import.meta.url));
const planted = mkdtempSync(path.join(tmpdir(), 'knotshift-layers-'));
afterAll(() => rmSync(planted, { recursive: true, force: true }));

/** Writes a file of the planted tree under src/. */
function plant(file: string, text: string): void {
  const p = path.join(planted, 'src', file);
  mkdirSync(path.dirname(p), { recursive: true });
  writeFileSync(p, text);
}

describe('the layer order (scripts/layers.ts, run by npm run lint)', () => {
  it('holds for every file under src/', () => {
    expect(check(src)).toEqual([]);
  });

  it('refuses each kind of wrong-way import in a planted tree, and lets the right ways pass', () => {
    plant('spline/a.ts', 'export const a = 1;\n');
    plant('spline/bad.ts', "import { select } from 'd3-selection';\nexport { select };\n");
    plant(
      'model/m.ts',
      "import { a } from '../spline/a.ts';\nimport '../view/v.ts';\nexport const m = a;\n",
    );
    plant(
      'formats/f.ts',
      "import { select } from 'd3-selection';\nimport { m } from '../model/m.ts';\nexport const f = [select, m];\n",
    );
    plant(
      'view/figure/v.ts',
      "import { m } from '../../model/m.ts';\nexport const v = import('../../app/x.ts').then(() => m);\n",
    );
    plant('app/x.ts', "import { v } from '../view/figure/v.ts';\nexport const x = v;\n");
    plant(
      'cli/c.ts',
      "import { x } from '../app/x.ts';\nimport { Window } from 'happy-dom';\nexport const c = [x, Window];\n",
    );
    plant('i18n/en.ts', "export { m } from '../model/m.ts';\n");
    const problems = check(path.join(planted, 'src'));
    const wrong = (file: string, spec: string) =>
      problems.some((p) => p.startsWith(`src/${file}: imports '${spec}'`));
    expect(wrong('spline/bad.ts', 'd3-selection')).toBe(true);
    expect(wrong('model/m.ts', '../view/v.ts')).toBe(true);
    expect(wrong('formats/f.ts', 'd3-selection')).toBe(true);
    expect(wrong('view/figure/v.ts', '../../app/x.ts')).toBe(true); // a dynamic import too
    expect(wrong('cli/c.ts', '../app/x.ts')).toBe(true);
    expect(wrong('i18n/en.ts', '../model/m.ts')).toBe(true); // a re-export too
    expect(problems).toHaveLength(6);
  });
});
