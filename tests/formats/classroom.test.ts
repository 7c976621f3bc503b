import { describe, expect, it } from 'vitest';
import {
  cleanNick,
  formatResultsCsv,
  MAX_MESSAGE,
  MAX_NICK,
  makeRoomCode,
  ROOM_ALPHABET,
  readClientMessage,
  readRoomCode,
} from '../../src/formats/classroom.ts';

/** A seeded generator (an LCG): the same codes on every run. */
function seeded(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return s / 2 ** 32;
  };
}

const HEX = 'a'.repeat(32);

describe('room codes', () => {
  it('are 6 letters of an alphabet without look-alikes', () => {
    for (const c of '0O1IL2Z5S6G8B') expect(ROOM_ALPHABET).not.toContain(c);
    const random = seeded(7);
    const codes = Array.from({ length: 500 }, () => makeRoomCode(random));
    for (const c of codes) expect(readRoomCode(c)).toBe(c);
    expect(new Set(codes).size).toBeGreaterThan(495);
  });

  it('read 4 to 8 of them, forgiving case, spaces and dashes; nothing else', () => {
    expect(readRoomCode(' k7mq-3c ')).toBe('K7MQ3C');
    expect(readRoomCode('ACDE')).toBe('ACDE');
    expect(readRoomCode('ACDEFHJK')).toBe('ACDEFHJK');
    for (const bad of ['ACD', 'ACDEFHJKM', 'AC0E', 'SOLO', '', 'ACDE<'])
      expect(readRoomCode(bad)).toBeNull();
  });
});

describe('readClientMessage', () => {
  const ok = (m: unknown) => {
    const r = readClientMessage(JSON.stringify(m));
    if (!r.ok) throw new Error(r.error);
    return r.message;
  };
  const error = (m: unknown) => {
    const r = readClientMessage(typeof m === 'string' ? m : JSON.stringify(m));
    expect(r.ok).toBe(false);
    return r.ok ? '' : r.error;
  };

  it('reads every kind of frame', () => {
    expect(
      ok({ type: 'join', room: 'acde', role: 'student', student: HEX, nick: ' Ann ' }),
    ).toEqual({
      type: 'join',
      room: 'ACDE',
      role: 'student',
      student: HEX,
      nick: 'Ann',
    });
    expect(ok({ type: 'join', room: 'ACDE', role: 'teacher', secret: HEX }).type).toBe('join');
    expect(ok({ type: 'answer', question: 2, answer: { kind: 'where', x: 1.5, y: -2 } })).toEqual({
      type: 'answer',
      question: 2,
      answer: { kind: 'where', x: 1.5, y: -2 },
      scale: 0,
    });
    expect(
      ok({ type: 'answer', question: 0, answer: { kind: 'sign', sign: -1 }, scale: 4 }),
    ).toMatchObject({ scale: 4 });
    expect(
      ok({ type: 'answer', question: 0, answer: { kind: 'segment', segment: 5 } }),
    ).toBeTruthy();
    expect(
      ok({ type: 'answer', question: 0, answer: { kind: 'distance', value: 1.27 } }),
    ).toBeTruthy();
    expect(ok({ type: 'set', set: 'basics', secret: HEX })).toEqual({
      type: 'set',
      set: 'basics',
      secret: HEX,
    });
    expect(ok({ type: 'next', secret: HEX }).type).toBe('next');
    expect(ok({ type: 'reveal', secret: HEX }).type).toBe('reveal');
    expect(ok({ type: 'ping' })).toEqual({ type: 'ping' });
  });

  it('says which field is wrong', () => {
    expect(error('{')).toMatch(/not JSON/);
    expect(error('"join"')).toMatch(/not an object/);
    expect(error({ type: 42 })).toMatch(/message\.type/);
    expect(error({ type: 'join', room: 'ACDE', role: 'admin' })).toMatch(/join\.role/);
    expect(error({ type: 'join', room: 'ACDE', role: 'teacher', secret: 'XYZ' })).toMatch(
      /join\.secret: not 32 hex/,
    );
    expect(error({ type: 'join', room: 'ACDE', role: 'student', student: HEX, nick: 5 })).toMatch(
      /join\.nick: not a string/,
    );
    expect(error({ type: 'answer', question: 1.5, answer: { kind: 'sign', sign: 1 } })).toMatch(
      /answer\.question: not a whole/,
    );
    expect(error({ type: 'answer', question: 0, answer: { kind: 'where', x: 1e9, y: 0 } })).toMatch(
      /answer\.x: outside/,
    );
    expect(
      error({ type: 'answer', question: 0, answer: { kind: 'where', x: 1, y: 0, z: 1 } }),
    ).toMatch(/unknown field "z"/);
    expect(error({ type: 'answer', question: 0, answer: { kind: 'guess' } })).toMatch(
      /answer\.kind/,
    );
    expect(
      error({ type: 'answer', question: 0, answer: { kind: 'sign', sign: 1 }, scale: -1 }),
    ).toMatch(/answer\.scale/);
    expect(error({ type: 'set', set: '../etc', secret: HEX })).toMatch(/set\.set/);
    expect(error({ type: 'next' })).toMatch(/next\.secret: not a string/);
  });

  it('reads a choice answer (degree, spacing) only with one of its kind’s choices', () => {
    for (const choice of ['2', '3', '5'])
      expect(ok({ type: 'answer', question: 0, answer: { kind: 'degree', choice } })).toEqual({
        type: 'answer',
        question: 0,
        answer: { kind: 'degree', choice },
        scale: 0,
      });
    for (const choice of ['stays', 'varies'])
      expect(
        ok({ type: 'answer', question: 3, answer: { kind: 'spacing', choice } }),
      ).toMatchObject({
        answer: { kind: 'spacing', choice },
      });
    // Another kind's choice, a number for a degree, none, an unknown one, a field too many.
    const answer = (a: unknown) => error({ type: 'answer', question: 0, answer: a });
    expect(answer({ kind: 'degree', choice: 'stays' })).toBe('answer.choice: not 2, 3, 5');
    expect(answer({ kind: 'spacing', choice: '3' })).toBe('answer.choice: not stays, varies');
    expect(answer({ kind: 'degree', choice: 5 })).toBe('answer.choice: not a string');
    expect(answer({ kind: 'degree' })).toBe('answer.choice: not a string');
    expect(answer({ kind: 'degree', choice: '4' })).toBe('answer.choice: not 2, 3, 5');
    expect(answer({ kind: 'spacing', choice: 'stays', why: 'x' })).toBe(
      'answer: unknown field "why"',
    );
    expect(answer({ kind: 'degree', choice: 'x'.repeat(100) })).toBe(
      'answer.choice: longer than 16 characters',
    );
    expect(answer({ kind: 'choice', choice: '2' })).toBe(
      'answer.kind: not where, sign, segment, distance, degree or spacing',
    );
  });

  it('refuses a frame over MAX_MESSAGE bytes, counting UTF-8 bytes', () => {
    const nick = 'あ'.repeat(Math.ceil(MAX_MESSAGE / 3));
    expect(error({ type: 'nick', nick })).toMatch(/longer than 4096 bytes/);
    expect(ok({ type: 'nick', nick: 'あ'.repeat(60) })).toMatchObject({ type: 'nick' });
  });
});

describe('cleanNick', () => {
  it('keeps text as typed (markup too: pages draw it as text), without control characters, at most MAX_NICK', () => {
    expect(cleanNick('  <b>Ann</b>\u0000\n  Lee ')).toBe('<b>Ann</b> Lee');
    expect([...cleanNick('😀'.repeat(100))]).toHaveLength(MAX_NICK);
  });
});

describe('formatResultsCsv', () => {
  it('writes one row per answer, quoting what needs it', () => {
    const csv = formatResultsCsv([
      {
        set: 'basics',
        question: 1,
        kind: 'where',
        student: 's1',
        answer: { kind: 'where', x: 1.5, y: 2 },
        correct: true,
        at: 0,
      },
      {
        set: 'a,"b"',
        question: 2,
        kind: 'sign',
        student: 's2',
        answer: { kind: 'sign', sign: -1 },
        correct: false,
        at: 1000,
      },
      {
        set: 'beyond',
        question: 2,
        kind: 'spacing',
        student: 's1',
        answer: { kind: 'spacing', choice: 'varies' },
        correct: true,
        at: 2000,
      },
    ]);
    expect(csv.split('\r\n')).toEqual([
      'set,question,kind,student,answer,correct,time',
      'basics,1,where,s1,1.5 2,1,1970-01-01T00:00:00.000Z',
      '"a,""b""",2,sign,s2,-,0,1970-01-01T00:00:01.000Z',
      'beyond,2,spacing,s1,varies,1,1970-01-01T00:00:02.000Z',
      '',
    ]);
  });
});
