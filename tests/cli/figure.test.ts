import { spawnSync } from 'node:child_process';
import { Window } from 'happy-dom';
import { describe, expect, it } from 'vitest';
import { tablesCsv } from '../../src/formats/csv.ts';
import { formatLink, parseLink } from '../../src/formats/link.ts';
import { parseStateJson } from '../../src/formats/stateFile.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { isCross, isPlus } from '../marks.ts';
import { cli } from './run.ts';

/** The SVG text parsed by happy-dom's DOMParser (the test runs in Node). */
function parse(text: string) {
  const win = new Window();
  const doc = new win.DOMParser().parseFromString(text, 'image/svg+xml');
  return {
    doc,
    root: doc.documentElement,
    count: (shape: (d: string | null) => boolean) =>
      [...doc.querySelectorAll('path')].filter((p) => shape(p.getAttribute('d'))).length,
  };
}

describe('knotshift figure', () => {
  for (const [id, knots, n] of [
    ['fig2', 11, 12],
    ['fig3', 12, 11],
  ] as const) {
    it(`--preset ${id} prints a standalone SVG of the preset`, () => {
      const r = cli('figure', '--preset', id, '--format', 'svg');
      expect([r.status, r.stderr]).toEqual([0, '']);
      const { doc, root, count } = parse(r.stdout);
      expect(doc.querySelector('parsererror')).toBeNull();
      expect(root.getAttribute('xmlns')).toBe('http://www.w3.org/2000/svg');
      expect(root.getAttribute('width')).toBe('720');
      expect(root.getAttribute('viewBox')).toBe(`0 0 720 ${root.getAttribute('height')}`);
      expect(doc.querySelectorAll('circle')).toHaveLength(knots + 1); // dots and the ghost
      expect([count(isCross), count(isPlus)]).toEqual([n + 1, n + 1]);
      expect(doc.querySelectorAll('path[stroke-dasharray="7 5"]')).toHaveLength(1);
      expect(r.stdout).not.toMatch(/class=|data-|var\(/);
      const desc = doc.querySelector('desc')!.textContent!;
      const back = parseLink(desc.slice(desc.indexOf('#') + 1));
      expect(back.ok && formatLink(back.state)).toBe(formatLink(presetState(id)!));
    });
  }

  it('draws the same file from --preset, --link and --curve/--knots/--k/--d', () => {
    const s = presetState('fig2')!;
    const link = formatLink(s);
    const p = new URLSearchParams(link);
    const byPreset = cli('figure', '--preset', 'fig2').stdout;
    expect(cli('figure', '--link', link).stdout).toBe(byPreset);
    expect(cli('figure', '--link', `#${link}`).stdout).toBe(byPreset);
    const flags = ['--curve', 'open', '--knots', p.get('knots')!, '--k', '6', '--d', '0,14'];
    expect(cli('figure', ...flags).stdout).toBe(byPreset);
    expect(cli('figure', '--preset', 'fig2', '--k', '3').stdout).not.toBe(byPreset);
  });

  it('takes --width, and writes the tables (csv) or the state file (json)', () => {
    expect(
      parse(cli('figure', '--preset', 'fig3', '--width', '400').stdout).root.getAttribute('width'),
    ).toBe('400');
    const s = presetState('fig3')!;
    expect(cli('figure', '--preset', 'fig3', '--format', 'csv').stdout).toBe(
      tablesCsv(buildModel(s)),
    );
    const json = parseStateJson(cli('figure', '--preset', 'fig3', '--format=json').stdout);
    expect(json.ok && formatLink(json.state)).toBe(formatLink(s));
  });

  it('leaves no global document behind (it draws in its own happy-dom window)', () => {
    cli('figure', '--preset', 'fig2');
    expect((globalThis as { document?: unknown }).document).toBeUndefined();
  });

  it('never reads or sets a global document or window while it draws (node environment)', () => {
    const g = globalThis as { document?: unknown; window?: unknown };
    expect([g.document, g.window]).toEqual([undefined, undefined]);
    const touched: string[] = [];
    for (const name of ['document', 'window'] as const)
      Object.defineProperty(globalThis, name, {
        configurable: true,
        get: () => {
          touched.push(`get ${name}`);
          return undefined;
        },
        set: () => {
          touched.push(`set ${name}`);
        },
      });
    try {
      const r = cli('figure', '--preset', 'fig3', '--k', '4');
      expect([r.status, r.stderr]).toEqual([0, '']);
      expect(parse(r.stdout).doc.querySelectorAll('circle').length).toBeGreaterThan(0);
    } finally {
      for (const name of ['document', 'window'] as const) delete g[name];
    }
    expect(touched).toEqual([]);
    expect([g.document, g.window]).toEqual([undefined, undefined]);
  });

  const bad: [string[], RegExp][] = [
    [['figure'], /figure needs --preset NAME, --link LINK or --curve and --knots/],
    [['figure', '--preset', 'fig9'], /Unknown preset "fig9" \(known: fig2, fig3/],
    [
      ['figure', '--preset', 'fig2', '--knots', '0,0;1,1'],
      /either --preset or --curve and --knots/,
    ],
    [['figure', '--link', 'preset=fig2', '--k', '3'], /--link already holds the state; drop --k/],
    [['figure', '--link', 'curve=open&knots=0,0'], /An open curve needs at least 2 knots/],
    [['figure', '--curve', 'open', '--knots', '0,0;1,x'], /Knot 2 must be two finite numbers/],
    [['figure', '--curve', 'spiral', '--knots', '0,0;1,1'], /curve must be "open" or "closed"/],
    [['figure', '--curve', 'open'], /figure needs --preset/],
    [['figure', '--preset', 'fig2', '--k', '99'], /k must be a whole number from 1 to 11/],
    [['figure', '--knots', '0,0;1,1;2,2', '--d', '1,1'], /d \(the move\) needs k/],
    [
      ['figure', '--preset', 'fig2', '--format', 'png'],
      /--format must be svg, csv or json .*PNG needs a browser/,
    ],
    [
      ['figure', '--preset', 'fig2', '--width', '100'],
      /--width must be from 240 to 4000 px \(got 100\)/,
    ],
    [['figure', '--preset', 'fig2', '--width', 'wide'], /--width must be an integer/],
    [['figure', '--preset', 'fig2', '--colour', 'red'], /unknown option --colour/],
    [['figure', '--preset'], /--preset needs a value/],
    [['figure', 'fig2'], /unexpected argument "fig2"/],
  ];
  for (const [argv, message] of bad) {
    it(`rejects ${argv.join(' ')} with one line on stderr and status 2`, () => {
      const r = cli(...argv);
      expect(r.status).toBe(2);
      expect(r.stdout).toBe('');
      expect(r.stderr).toMatch(/^knotshift: /);
      expect(r.stderr).toMatch(message);
      expect(r.stderr.trim().split('\n')).toHaveLength(1);
    });
  }

  it('runs as `npm run --silent knotshift -- figure --preset fig2 --format svg > fig2.svg`', () => {
    const ok = spawnSync(
      'npm',
      ['run', '--silent', 'knotshift', '--', 'figure', '--preset', 'fig2', '--format', 'svg'],
      { encoding: 'utf8' },
    );
    expect(ok.status).toBe(0);
    expect(ok.stdout).toBe(cli('figure', '--preset', 'fig2').stdout);
    const bad = spawnSync('npm', ['run', '--silent', 'knotshift', '--', 'figure', '--k', '2'], {
      encoding: 'utf8',
    });
    expect(bad.status).toBe(2);
    expect(bad.stderr.trim()).toMatch(/^knotshift: figure needs/);
  }, 30_000);
});

describe('knotshift figure --legend --caption', () => {
  it('adds the key and the caption under the figure; without them the file is as before', () => {
    const plain = cli('figure', '--preset', 'fig2');
    const keyed = cli('figure', '--preset', 'fig2', '--legend', '--caption', 'A & <B>');
    expect([keyed.status, keyed.stderr]).toEqual([0, '']);
    const a = parse(plain.stdout);
    const b = parse(keyed.stdout);
    expect(a.root.querySelector('#ks-export-legend')).toBeNull();
    expect(b.root.querySelector('#ks-export-legend')).not.toBeNull();
    expect(b.root.querySelector('#ks-export-caption text')!.textContent).toBe('A & <B>');
    expect(Number(b.root.getAttribute('height'))).toBeGreaterThan(
      Number(a.root.getAttribute('height')),
    );
    // Everything before the key is the plain file's.
    const cut = keyed.stdout.indexOf('<g id="ks-export-legend"');
    expect(plain.stdout.replace(/height="\d+"|0 0 720 \d+/g, '')).toContain(
      keyed.stdout
        .slice(keyed.stdout.indexOf('</desc>'), cut)
        .replace(/height="\d+"|0 0 720 \d+/g, ''),
    );
  });
  it('refuses a caption without the key, and a value for --legend', () => {
    const r = cli('figure', '--preset', 'fig2', '--caption', 'x');
    expect([r.status, r.stderr]).toEqual([
      2,
      'knotshift: --caption goes under the key: add --legend\n',
    ]);
    expect(cli('figure', '--preset', 'fig2', '--legend=yes').status).toBe(2);
  });
  it('refuses a caption with a control character XML forbids, writing nothing', () => {
    // Issue 25, item 22: it exited 0 with an SVG that does not open.
    for (const [ch, code] of [
      ['\u0001', 'U+0001'],
      ['\u001b', 'U+001B'],
      ['\ufffe', 'U+FFFE'],
      ['\ud800', 'U+D800'],
    ]) {
      const r = cli('figure', '--preset', 'fig2', '--legend', '--caption', `Fig.${ch} 1`);
      expect([r.status, r.stdout, r.stderr]).toEqual([
        2,
        '',
        `knotshift: --caption cannot hold the character ${code}: XML forbids it, so the SVG would not open\n`,
      ]);
    }
    // Tab, newline and a character beyond U+FFFF are XML's: kept.
    const ok = cli('figure', '--preset', 'fig2', '--legend', '--caption', 'a\tb\n😀');
    expect(ok.status).toBe(0);
    expect(
      [...parse(ok.stdout).root.querySelectorAll('#ks-export-caption text')].map(
        (t) => t.textContent,
      ),
    ).toEqual(['a b', '😀']);
  });
});
