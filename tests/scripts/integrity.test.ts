import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { integrityIn, sri, withIntegrity } from '../../scripts/integrity.ts';

const PAGE = '<!doctype html><html><head><title>x</title></head><body></body></html>';

describe('integrity (the element snippet\u2019s SRI hash, issue 28 item 2)', () => {
  it('is sha384 of the bytes, base64, as openssl dgst -sha384 -binary | base64 prints it', () => {
    const bytes = new TextEncoder().encode('export const a = 1;\n');
    expect(sri(bytes)).toBe(`sha384-${createHash('sha384').update(bytes).digest('base64')}`);
    // An independent oracle where there is one.
    let openssl: string | null = null;
    try {
      openssl = execFileSync(
        'sh',
        ['-c', 'printf "export const a = 1;\\n" | openssl dgst -sha384 -binary | base64'],
        {
          encoding: 'utf8',
        },
      ).trim();
    } catch {}
    if (openssl) expect(sri(bytes)).toBe(`sha384-${openssl}`);
  });

  it('writes one meta into the page, and rewriting replaces it', () => {
    const once = withIntegrity(PAGE, 'sha384-one');
    expect(once).toContain('<meta name="knotshift-embed-integrity" content="sha384-one" />');
    const twice = withIntegrity(once, 'sha384-two');
    expect(twice.match(/knotshift-embed-integrity/g)).toHaveLength(1);
    expect(twice).toContain('content="sha384-two"');
    expect(() => withIntegrity('<p>no head</p>', 'sha384-x')).toThrow(/no <\/head>/);
  });

  it('hashes the file in the folder and says clearly when it is missing', () => {
    const dir = mkdtempSync(join(tmpdir(), 'knotshift-sri-'));
    try {
      writeFileSync(join(dir, 'index.html'), PAGE);
      expect(() => integrityIn(dir)).toThrow(/knotshift-embed\.js is missing/);
      writeFileSync(join(dir, 'knotshift-embed.js'), 'customElements.define("x-y", class {});\n');
      const value = integrityIn(dir);
      expect(value).toBe(sri(readFileSync(join(dir, 'knotshift-embed.js'))));
      expect(readFileSync(join(dir, 'index.html'), 'utf8')).toContain(`content="${value}"`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
