import { describe, expect, it } from 'vitest';
import { formatTeachLink, splitTeachLink } from '../../src/formats/teachLink.ts';
import { ja } from '../../src/i18n/all.ts';

const choices = { steps: 4, sets: ['basics', 'closed'] };

describe('splitTeachLink', () => {
  it('takes step and exercise out and leaves the figure’s keys in their order', () => {
    const r = splitTeachLink('#preset=fig2&step=3&k=4&exercise=basics', choices);
    expect(r).toEqual({
      rest: 'preset=fig2&k=4',
      teach: { step: 3, exercise: 'basics' },
      error: null,
    });
  });

  it('reads a link of teaching keys only (a teacher’s link to step 3)', () => {
    expect(splitTeachLink('step=3', choices)).toEqual({
      rest: '',
      teach: { step: 3, exercise: null },
      error: null,
    });
  });

  it('refuses a step out of range or not whole, an unknown set, a key twice — in the reader’s language', () => {
    for (const bad of ['0', '5', '2.5', '-1', 'x', '', '1e1', '0003x'])
      expect(splitTeachLink(`step=${bad}`, choices).error).toContain('1 to 4');
    expect(splitTeachLink('exercise=nope', choices).error).toContain('basics, closed');
    expect(splitTeachLink('step=1&step=2', choices).error).toBe('The link gives “step” twice.');
    expect(splitTeachLink('step=9', choices, ja.partParams).error).toContain('1から4まで');
    // A bad teaching key keeps the good ones and the figure's keys.
    const r = splitTeachLink('k=4&step=9&exercise=closed', choices);
    expect(r.rest).toBe('k=4');
    expect(r.teach.exercise).toBe('closed');
  });

  it('refuses a bad escape as a bad value, and clips a long one', () => {
    expect(splitTeachLink('exercise=%E0%A4%A', choices).error).toContain(
      'There is no exercise set',
    );
    expect(splitTeachLink(`exercise=${'a'.repeat(200)}`, choices).error).toContain('…');
  });

  it('round-trips through formatTeachLink', () => {
    for (const t of [
      { step: null, exercise: null },
      { step: 2, exercise: null },
      { step: null, exercise: 'closed' },
      { step: 4, exercise: 'basics' },
    ]) {
      const text = `preset=fig2${formatTeachLink(t)}`;
      expect(splitTeachLink(text, choices)).toEqual({ rest: 'preset=fig2', teach: t, error: null });
    }
    expect(formatTeachLink({ step: null, exercise: null })).toBe('');
  });
});

describe('exercise-set=', () => {
  it('is taken out as it is (the exercise part reads it) and written back after the other keys', () => {
    const r = splitTeachLink('#preset=fig2&exercise-set=eyJ2ZXJzaW9uIjoxfQ&k=4', choices);
    expect(r.rest).toBe('preset=fig2&k=4');
    expect(r.teach.set).toBe('eyJ2ZXJzaW9uIjoxfQ');
    expect(formatTeachLink(r.teach)).toBe('&exercise-set=eyJ2ZXJzaW9uIjoxfQ');
    expect(splitTeachLink('exercise-set=a&exercise-set=b', choices).error).toBe(
      'The link gives “exercise-set” twice.',
    );
  });
});
