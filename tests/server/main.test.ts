import { describe, expect, it } from 'vitest';
import { readArgs } from '../../src/server/main.ts';

describe('npm run classroom’s options', () => {
  it('default to 127.0.0.1:8787 and classroom.db', () => {
    expect(readArgs([])).toEqual({ port: 8787, host: '127.0.0.1', db: 'classroom.db' });
  });
  it('read --port, --host and --db, spaced or with =', () => {
    expect(readArgs(['--port', '0', '--host=0.0.0.0', '--db', '/tmp/x.db'])).toEqual({
      port: 0,
      host: '0.0.0.0',
      db: '/tmp/x.db',
    });
  });
  it('say what is wrong', () => {
    expect(readArgs(['--port', '99999'])).toEqual({ error: '--port 99999: not a port (0–65535)' });
    expect(readArgs(['--port'])).toMatchObject({
      error: expect.stringMatching(/^--port needs a value/),
    });
    expect(readArgs(['--colour', 'red'])).toMatchObject({
      error: expect.stringMatching(/^unknown option --colour/),
    });
  });
});
