// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import type { ClassFrame } from '../../../src/formats/classroom.ts';
import { enClassroom } from '../../../src/i18n/classroom/en.ts';
import { BINS, classBars, drawBars } from '../../../src/view/classroom/chart.ts';
import { QUIET, qrModules, qrSvg } from '../../../src/view/classroom/qr.ts';

const C = enClassroom.chart;
const frame = (p: Partial<ClassFrame>): ClassFrame => ({
  type: 'class',
  joined: 0,
  answered: 0,
  index: 0,
  kind: null,
  points: [],
  signs: [0, 0],
  segments: {},
  values: [],
  choices: {},
  correct: null,
  nicks: [],
  ...p,
});

describe('classBars', () => {
  it('counts the signs, marking the true one at the reveal', () => {
    const f = frame({ kind: 'sign', signs: [7, 5] });
    expect(classBars(f, null, C).map((b) => [b.key, b.count, b.truth])).toEqual([
      ['+', 7, false],
      ['-', 5, false],
    ]);
    expect(classBars(f, { kind: 'sign', sign: -1 }, C).map((b) => b.truth)).toEqual([false, true]);
  });

  it('lists the segments answered in order, and the true one even when nobody gave it', () => {
    const f = frame({ kind: 'segment', segments: { 4: 2, 3: 6 } });
    expect(
      classBars(f, { kind: 'segment', segment: 5 }, C).map((b) => [b.key, b.count, b.truth]),
    ).toEqual([
      ['3', 6, false],
      ['4', 2, false],
      ['5', 0, true],
    ]);
  });

  it('bins the numbers into BINS equal bins over their range and the truth’s', () => {
    const values = [1, 1.1, 1.2, 1.25, 2];
    const bars = classBars(
      frame({ kind: 'distance', values }),
      { kind: 'distance', value: 1.268 },
      C,
    );
    expect(bars).toHaveLength(BINS);
    expect(bars.reduce((s, b) => s + b.count, 0)).toBe(values.length);
    expect(bars[0]!.count).toBe(1);
    expect(bars[BINS - 1]!.count).toBe(1);
    expect(bars.filter((b) => b.truth)).toHaveLength(1);
    // The range is 1…2, ten bins of 0.1: 1.268 falls in the third.
    expect(bars[2]!.truth).toBe(true);
  });

  it('has no bars for a point question (its guesses are a cloud on the figure)', () => {
    expect(classBars(frame({ kind: 'where', points: [[1, 2]] }), null, C)).toEqual([]);
  });

  it('draws each bar with its count as text', () => {
    const box = document.createElement('ol');
    drawBars(
      box,
      classBars(frame({ kind: 'sign', signs: [3, 1] }), { kind: 'sign', sign: 1 }, C),
      C,
    );
    expect([...box.children].map((li) => li.textContent)).toEqual(['+ (the answer)3', '−1']);
    expect((box.querySelector('.room-bar-fill') as HTMLElement).style.width).toBe('100%');
  });
});

describe('the join QR code', () => {
  it('is a real QR code of the address: its finder patterns, and a size for the text', () => {
    const url = 'http://192.168.1.20:8787/index.html#room=K7MQ3C';
    const m = qrModules(url);
    expect(m.length).toBe(33); // version 4 at level M holds these 46 bytes
    // The three finder patterns: 7×7 dark rings at three corners.
    for (const [r, c] of [
      [0, 0],
      [0, m.length - 7],
      [m.length - 7, 0],
    ] as const) {
      expect(m[r]!.slice(c, c + 7).every(Boolean)).toBe(true);
      expect(m[r + 1]![c + 1]).toBe(false);
      expect(m[r + 3]![c + 3]).toBe(true);
    }
    const svg = qrSvg(document, url, 'join');
    expect(svg.getAttribute('viewBox')).toBe(`0 0 ${m.length + 2 * QUIET} ${m.length + 2 * QUIET}`);
    expect(svg.dataset.text).toBe(url);
    const dark = m.flat().filter(Boolean).length;
    expect(svg.querySelector('path')!.getAttribute('d')!.split('M').length - 1).toBe(dark);
  });
});

describe('classBars: a choice question', () => {
  it('draws every choice in the server’s order, the true one marked at the reveal', () => {
    const f = frame({ kind: 'degree', choices: { '2': 4, '3': 0, '5': 9 } });
    expect(classBars(f, null, C).map((b) => [b.key, b.label, b.count, b.truth])).toEqual([
      ['2', 'degree 2', 4, false],
      ['3', 'degree 3', 0, false],
      ['5', 'degree 5', 9, false],
    ]);
    const s = frame({ kind: 'spacing', choices: { stays: 3, varies: 5 } });
    const bars = classBars(s, { kind: 'spacing', choice: 'varies' }, C);
    expect(bars.map((b) => [b.label, b.truth])).toEqual([
      ['stays −0.268', false],
      ['varies', true],
    ]);
  });
});
