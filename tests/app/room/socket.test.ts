import { describe, expect, it } from 'vitest';
import { backoff, FIRST_BACKOFF, MAX_BACKOFF } from '../../../src/app/room/socket.ts';
import { studentState } from '../../../src/app/room/student.ts';
import type { RoomFrame } from '../../../src/formats/classroom.ts';

describe('backoff', () => {
  it('doubles from the first wait up to the longest, with a jitter of ±50 %', () => {
    expect([0, 1, 2, 3, 4, 5, 10].map((n) => backoff(n, () => 0.5))).toEqual([
      FIRST_BACKOFF,
      2 * FIRST_BACKOFF,
      4 * FIRST_BACKOFF,
      8 * FIRST_BACKOFF,
      16 * FIRST_BACKOFF,
      MAX_BACKOFF,
      MAX_BACKOFF,
    ]);
    expect(backoff(0, () => 0)).toBe(FIRST_BACKOFF / 2);
    expect(backoff(20, () => 0.999)).toBeLessThan(1.5 * MAX_BACKOFF);
  });
});

describe('studentState', () => {
  const f = (phase: RoomFrame['phase'], yours: RoomFrame['yours'] = null): RoomFrame => ({
    type: 'room',
    room: 'ACDE',
    phase,
    set: 'basics',
    index: 0,
    total: 6,
    question: null,
    truth: null,
    yours,
  });
  it('names the student bar’s state from the room', () => {
    expect(studentState(f('waiting'))).toBe('waiting');
    expect(studentState(f('question'))).toBe('question');
    expect(studentState(f('question', { kind: 'sign', sign: 1 }))).toBe('sent');
    expect(studentState(f('revealed', { kind: 'sign', sign: 1 }))).toBe('revealed');
    expect(studentState(f('closed'))).toBe('closed');
  });
});
