import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import Database from 'better-sqlite3';
import { afterEach, describe, expect, it } from 'vitest';
import { openSqliteStore } from '../../src/server/sqlite.ts';
import type { AnswerRow, RoomRow } from '../../src/server/store.ts';

const room = (code: string, touched = 1000): RoomRow => ({
  code,
  secretHash: 'h',
  set: null,
  index: -1,
  phase: 'waiting',
  created: touched,
  touched,
});
const answer = (student: string, index: number, x: number): AnswerRow => ({
  set: 'basics',
  index,
  student,
  kind: 'where',
  answer: { kind: 'where', x, y: 0 },
  correct: x > 0,
  at: 2000 + x,
});

const dirs: string[] = [];
afterEach(() => {
  for (const d of dirs.splice(0)) rmSync(d, { recursive: true, force: true });
});
const file = () => {
  const d = mkdtempSync(path.join(tmpdir(), 'ks-store-'));
  dirs.push(d);
  return path.join(d, 'c.db');
};

describe('the SQLite store', () => {
  it('keeps rooms, students (numbered in joining order) and one answer per student and question', async () => {
    const s = openSqliteStore(':memory:');
    expect(await s.createRoom(room('ACDE'))).toBe(true);
    expect(await s.createRoom(room('ACDE'))).toBe(false);
    expect(await s.roomCount()).toBe(1);
    expect((await s.joinStudent('ACDE', 'x', null, 1)).n).toBe(1);
    expect((await s.joinStudent('ACDE', 'y', 'Yo', 1)).n).toBe(2);
    expect(await s.joinStudent('ACDE', 'x', 'Ex', 2)).toEqual({ id: 'x', n: 1, nick: 'Ex' });
    expect(await s.students('ACDE')).toEqual([
      { id: 'x', n: 1, nick: 'Ex' },
      { id: 'y', n: 2, nick: 'Yo' },
    ]);
    await s.putAnswer('ACDE', answer('x', 0, 1));
    await s.putAnswer('ACDE', answer('x', 0, 2)); // replaces the first
    await s.putAnswer('ACDE', answer('y', 0, -1));
    await s.putAnswer('ACDE', answer('x', 1, 3));
    const q0 = await s.answers('ACDE', { set: 'basics', index: 0 });
    expect(q0.map((a) => [a.student, a.answer])).toEqual([
      ['y', { kind: 'where', x: -1, y: 0 }],
      ['x', { kind: 'where', x: 2, y: 0 }],
    ]);
    expect(await s.answers('ACDE')).toHaveLength(3);
    await s.updateRoom('ACDE', { set: 'basics', index: 1, phase: 'revealed' }, 5000);
    expect(await s.room('ACDE')).toMatchObject({
      set: 'basics',
      index: 1,
      phase: 'revealed',
      touched: 5000,
    });
    await s.close();
  });

  it('commits the answers of one turn together, and each promise resolves only once committed', async () => {
    const f = file();
    const s = openSqliteStore(f);
    await s.createRoom(room('ACDE'));
    const puts = Array.from({ length: 200 }, (_, i) => s.putAnswer('ACDE', answer(`s${i}`, 0, i)));
    // Nothing is committed before the promises resolve: another connection sees none yet.
    const other = new Database(f, { readonly: true });
    expect(other.prepare('SELECT count(*) AS c FROM answers').get()).toEqual({ c: 0 });
    await Promise.all(puts);
    expect(other.prepare('SELECT count(*) AS c FROM answers').get()).toEqual({ c: 200 });
    expect(other.pragma('journal_mode', { simple: true })).toBe('wal');
    other.close();
    await s.close();
  });

  it('rejects the answers of a transaction that failed', async () => {
    const s = openSqliteStore(':memory:');
    // No such room: the foreign key refuses the row, and the promise says so.
    await expect(s.putAnswer('NOPE', answer('x', 0, 1))).rejects.toThrow(/FOREIGN KEY/);
    await s.close();
  });

  it('survives a reopen (the same file) and removes idle rooms with their rows', async () => {
    const f = file();
    const a = openSqliteStore(f);
    await a.createRoom(room('OLDR', 1000));
    await a.createRoom(room('NEWR', 9000));
    await a.joinStudent('OLDR', 'x', null, 1000);
    await a.putAnswer('OLDR', answer('x', 0, 1));
    await a.putAnswer('NEWR', answer('x', 0, 1));
    await a.close();
    const b = openSqliteStore(f);
    expect(await b.answers('NEWR')).toHaveLength(1);
    // putAnswer touched both rooms (at 2001); one more touch keeps NEWR.
    await b.updateRoom('NEWR', { set: null, index: -1, phase: 'waiting' }, 9000);
    expect(await b.expire(5000)).toBe(1);
    expect(await b.room('OLDR')).toBeNull();
    expect(await b.students('OLDR')).toEqual([]);
    expect(await b.answers('OLDR')).toEqual([]);
    expect(await b.room('NEWR')).not.toBeNull();
    await b.close();
  });
});

describe('a group commit with one bad row', () => {
  it('keeps the others', async () => {
    const s = openSqliteStore(':memory:');
    await s.createRoom(room('ACDE'));
    const good = s.putAnswer('ACDE', answer('x', 0, 1));
    const bad = s.putAnswer('GONE', answer('y', 0, 1));
    await expect(good).resolves.toBeUndefined();
    await expect(bad).rejects.toThrow(/FOREIGN KEY/);
    expect(await s.answers('ACDE')).toHaveLength(1);
    await s.close();
  });
});
