// @vitest-environment happy-dom
import { beforeAll, describe, expect, it } from 'vitest';
import { mountApp } from '../../../src/app/mount.ts';
import { RoomRemote } from '../../../src/app/room/remote.ts';
import type { RoomFrame } from '../../../src/formats/classroom.ts';
import { enTeach, provideAllLangs } from '../../../src/i18n/all.ts';
import type { ExerciseResponse } from '../../../src/model/exerciseGrade.ts';
import { EXERCISE_REMOTE } from '../../../src/model/exerciseRemote.ts';
import { exerciseSet } from '../../../src/model/exercises.ts';
import { presetState } from '../../../src/model/presets.ts';
import { preloadParts } from '../../../src/parts/registry.ts';

beforeAll(async () => {
  provideAllLangs();
  await preloadParts('en');
});

// The exercise part driven by a room (the live classroom): the room's question with the page's
// own answer controls and Send, no Reveal, no Next; the reveal when the room says.

const basics = exerciseSet('basics')!;
const frame = (
  index: number,
  phase: RoomFrame['phase'],
  yours: ExerciseResponse | null = null,
): RoomFrame => ({
  type: 'room',
  room: 'ACDE',
  phase,
  set: 'basics',
  index,
  total: basics.questions.length,
  question: phase === 'waiting' || phase === 'closed' ? null : basics.questions[index]!,
  truth: null,
  yours,
});

async function mount(role: 'student' | 'teacher') {
  const sent: [number, ExerciseResponse, number][] = [];
  const remote = new RoomRemote(
    role,
    () => enTeach.exercise.room,
    (i, a, s) => void sent.push([i, a, s]),
  );
  const root = document.createElement('div');
  document.body.append(root);
  const app = mountApp(root, presetState('fig2')!, {
    lang: 'en',
    panels: new Set(['figure', 'exercise']),
    params: { step: null, exercise: null },
    keep: new Map([[EXERCISE_REMOTE, remote]]),
  });
  const get = (id: string) => root.querySelector<HTMLElement>(`[data-testid="${id}"]`);
  // The part takes the room after the mount (a microtask).
  await new Promise((r) => setTimeout(r, 0));
  return { remote, root, app, get, sent };
}

describe('the exercise part in a room', () => {
  it('waits, asks with Send (no Reveal, no Leave, no score), sends, and shows the reveal graded', async () => {
    const { remote, get, sent, app } = await mount('student');
    expect(get('room-waiting')?.textContent).toBe(enTeach.exercise.room.waiting);
    expect(get('exercise-start')).toBeNull();
    remote.update(frame(1, 'question'));
    expect(get('room-send')).not.toBeNull();
    expect(get('exercise-reveal')).toBeNull();
    expect(get('exercise-leave')).toBeNull();
    expect(get('exercise-score')?.hidden).toBe(true);
    // Send without a choice says what is missing, and sends nothing.
    get('room-send')!.click();
    expect(get('exercise-alert')?.textContent).toBe(enTeach.exercise.pickSign);
    expect(sent).toEqual([]);
    get('exercise-sign-plus')!.click();
    get('room-send')!.click();
    expect(sent.map(([i, a]) => [i, a])).toEqual([[1, { kind: 'sign', sign: 1 }]]);
    // The room kept it (its ack): the same question stays as it is, with a note.
    remote.update(frame(1, 'question', { kind: 'sign', sign: 1 }));
    expect(get('room-sent')?.textContent).toBe(enTeach.exercise.room.sent);
    expect(get('exercise-sign-plus')?.getAttribute('aria-pressed')).toBe('true');
    remote.update(frame(1, 'revealed', { kind: 'sign', sign: 1 }));
    expect(get('exercise-verdict')?.dataset.correct).toBe('true');
    expect(get('exercise-next')).toBeNull();
    remote.update({ ...frame(1, 'closed'), index: 6 });
    expect(get('room-waiting')?.textContent).toBe(enTeach.exercise.room.over);
    app.destroy();
  });

  it('shows an answer kept before a reload again, and the truth alone to a student who sent none', async () => {
    const { remote, get, app } = await mount('student');
    remote.update(frame(0, 'question', { kind: 'where', x: 40, y: 50 }));
    const ring = get('exercise-answer')!;
    expect([ring.dataset.x, ring.dataset.y]).toEqual(['40', '50']);
    remote.update(frame(2, 'revealed'));
    expect(get('exercise-verdict')).toBeNull();
    expect(get('exercise-error')?.textContent).toMatch(/^Segment 5 is the first below 4 %/);
    app.destroy();
  });

  it('on the projector: the question without answer controls, the class’s cloud, the truth over it', async () => {
    const { remote, get, root, app } = await mount('teacher');
    remote.update(frame(0, 'question'));
    expect(get('room-send')).toBeNull();
    expect(get('exercise-answer')).toBeNull();
    remote.cloud([
      [50, 50],
      [50.01, 50.01],
      [60, 40],
    ]);
    const cloud = get('room-cloud')!;
    expect(cloud.dataset.count).toBe('3');
    // Two guesses a hair apart are one dot of the cloud.
    expect(cloud.dataset.cells).toBe('2');
    expect(root.querySelectorAll('.ks-cloud-dot')).toHaveLength(2);
    remote.update(frame(0, 'revealed'));
    expect(get('room-truth')?.style.display).toBe('');
    expect(get('room-truth')?.dataset.x).toBeTruthy();
    app.destroy();
  });

  it('a language switch mounts the part again in the room’s open question, the answer kept', async () => {
    const keep = new Map<string, unknown>();
    const remote = new RoomRemote(
      'student',
      () => enTeach.exercise.room,
      () => undefined,
    );
    keep.set(EXERCISE_REMOTE, remote);
    remote.update(frame(1, 'question', { kind: 'sign', sign: -1 }));
    for (const lang of ['en', 'ja'] as const) {
      const root = document.createElement('div');
      document.body.append(root);
      const app = mountApp(root, presetState('fig2')!, {
        lang,
        panels: new Set(['figure', 'exercise']),
        params: { step: null, exercise: null },
        keep,
      });
      await new Promise((r) => setTimeout(r, 0));
      const minus = root.querySelector('[data-testid="exercise-sign-minus"]');
      expect(minus?.getAttribute('aria-pressed'), lang).toBe('true');
      expect(root.querySelector('[data-testid="room-sent"]'), lang).not.toBeNull();
      app.destroy();
      root.remove();
    }
  });
});

describe('the exercise part in a room asking the set beyond', () => {
  const beyond = exerciseSet('beyond')!;
  const beyondFrame = (
    index: number,
    phase: RoomFrame['phase'],
    yours: ExerciseResponse | null = null,
  ): RoomFrame => ({
    ...frame(index, phase, yours),
    set: 'beyond',
    total: beyond.questions.length,
    question: beyond.questions[index]!,
  });
  const radio = (root: HTMLElement, choice: string) =>
    root.querySelector<HTMLInputElement>(`[data-testid="exercise-choice-${choice}"]`)!;

  it('a student picks a choice and sends it; a reload shows it again; the reveal grades it and marks the true one', async () => {
    const { remote, get, root, sent, app } = await mount('student');
    remote.update(beyondFrame(0, 'question'));
    expect(root.querySelectorAll('[data-testid^="exercise-choice-"]')).toHaveLength(3);
    get('room-send')!.click();
    expect(get('exercise-alert')?.textContent).toBe(enTeach.exercise.pickChoice);
    expect(sent).toEqual([]);
    radio(root, '3').checked = true;
    radio(root, '3').dispatchEvent(new Event('change'));
    get('room-send')!.click();
    expect(sent.map(([i, a]) => [i, a])).toEqual([[0, { kind: 'degree', choice: '3' }]]);
    // Nothing of the answer in the part before the reveal.
    expect(root.querySelector('[data-testid="exercise-choice-true"]')).toBeNull();
    expect(get('exercise')!.textContent).not.toMatch(/Degree 5 is the least local|degree 5: 10/);
    remote.update(beyondFrame(0, 'revealed', { kind: 'degree', choice: '3' }));
    expect(get('exercise-verdict')?.dataset.correct).toBe('false');
    expect(radio(root, '3').checked).toBe(true);
    expect(get('exercise-choice-true')?.textContent).toBe('Degree 5✓ the answer');
    app.destroy();
  });

  it('shows a kept choice after a reload, and the truth with its mark to a student who sent none', async () => {
    const { remote, root, get, app } = await mount('student');
    remote.update(beyondFrame(1, 'question', { kind: 'spacing', choice: 'stays' }));
    expect(radio(root, 'stays').checked).toBe(true);
    expect(radio(root, 'varies').checked).toBe(false);
    remote.update(beyondFrame(3, 'revealed'));
    expect(get('exercise-verdict')).toBeNull();
    expect(get('exercise-error')?.textContent).toMatch(/within ±0\.02: it stays\.$/);
    expect(get('exercise-choice-true')?.textContent).toMatch(/^It stays about −0\.268/);
    app.destroy();
  });
});
