import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { noticesFor } from '../../scripts/licences.ts';
import { packageDir } from '../../scripts/vite-licences.ts';

describe('the bundles\u2019 licence notices (issue 28, item 7)', () => {
  it('name the package of a module id, scoped or not, and none for our own sources', () => {
    expect(packageDir('/w/node_modules/d3-shape/src/curve/basis.js')).toBe(
      '/w/node_modules/d3-shape',
    );
    expect(packageDir('/w/node_modules/@scope/pkg/lib/x.js')).toBe('/w/node_modules/@scope/pkg');
    expect(packageDir('/w/node_modules/a/node_modules/b/i.js')).toBe(
      '/w/node_modules/a/node_modules/b',
    );
    expect(packageDir('/w/src/embed/index.ts')).toBeNull();
  });

  it('carry each package\u2019s own licence text, its version and the bundles it is in', () => {
    const dir = resolve('node_modules/d3-shape');
    const text = noticesFor(
      new Map([
        ['embed', [dir]],
        ['cli', [dir]],
      ]),
    );
    const pkg = JSON.parse(readFileSync(`${dir}/package.json`, 'utf8')) as { version: string };
    expect(text).toContain(`d3-shape ${pkg.version} (ISC)`);
    expect(text).toContain('in: knotshift-embed.js and chunks/ (the element); cli/knotshift.js');
    expect(text).toContain(readFileSync(`${dir}/LICENSE`, 'utf8').trim());
    expect(() => noticesFor(new Map([['embed', [resolve('src')]]]))).toThrow();
  });
});
