import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, type FrameLocator, test } from '@playwright/test';
import { strFromU8, unzipSync } from 'fflate';
import { answerOne } from './exerciseRun.ts';
import { calls, cmi, lms } from './scormHost.ts';

// Issue 26 §2: dist/knotshift-scorm.zip (npm run build) under a real SCORM 1.2 runtime, the
// scorm-again package's Scorm12API in a host page standing in for the LMS: the SCO finds the API,
// initializes, reports each question (raw = the part's score in per cent, min 0, max 100), commits
// after each, sets lesson_status at the end and finishes when left. Without an API it still runs.

/** Answers every question of the set in the SCO's frame; returns the part's own final score. */
async function runAll(widget: FrameLocator, of: number) {
  for (let q = 1; q <= of; q++) {
    await answerOne(widget, q);
    await widget.getByTestId('exercise-next').click();
  }
  await expect(widget.getByTestId('exercise-again')).toBeVisible();
  const score = widget.getByTestId('exercise-score');
  return {
    correct: Number(await score.getAttribute('data-correct')),
    total: Number(await score.getAttribute('data-total')),
  };
}

test('the package: imsmanifest.xml at the root, one SCO, every file it names inside', () => {
  const files = unzipSync(readFileSync('dist/knotshift-scorm.zip'));
  expect(Object.keys(files).sort()).toEqual(['embed.html', 'imsmanifest.xml', 'index.html']);
  const m = strFromU8(files['imsmanifest.xml']!);
  expect(m.match(/adlcp:scormtype="sco"/g)).toHaveLength(1);
  expect(m).toContain('href="index.html"');
  expect(m).toContain('<schemaversion>1.2</schemaversion>');
  for (const [, f] of m.matchAll(/<file href="([^"]+)"/g)) expect(files[f!]).toBeDefined();
  // Self-contained: no URL of any other origin in the launch page.
  expect(strFromU8(files['index.html']!)).not.toMatch(/(src|href)="(https?:)?\/\//);
});

test('under scorm-again’s Scorm12API: score, status and a commit after each question, equal to the page’s score; LMSFinish on leaving', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await lms(page, readFileSync('dist/knotshift-scorm.zip'));
  const sco = page.frameLocator('#sco');
  await expect(sco.getByTestId('scorm-status')).toHaveText(
    'Your score is recorded in your course after each question.',
  );
  const widget = sco.frameLocator('#knotshift-frame');
  await expect(widget.getByTestId('exercise-reveal')).toBeVisible();
  expect((await calls(page)).filter(([n]) => n === 'LMSInitialize')).toHaveLength(1);
  const of = 6; // basics
  const score = await runAll(widget, of);
  expect(score.total).toBe(of);
  const all = await calls(page);
  // One commit at the start and one after each question (the set's end is the last question's).
  expect(all.filter(([n]) => n === 'LMSCommit').length).toBe(1 + of + 1);
  const raws = all.filter(([n, k]) => n === 'LMSSetValue' && k === 'cmi.core.score.raw');
  expect(raws).toHaveLength(of + 1);
  const raw = Math.round((10000 * score.correct) / of) / 100;
  expect(Number(await cmi(page, 'cmi.core.score.raw'))).toBe(raw);
  expect(await cmi(page, 'cmi.core.score.min')).toBe('0');
  expect(await cmi(page, 'cmi.core.score.max')).toBe('100');
  // No mastery score: completed.
  expect(await cmi(page, 'cmi.core.lesson_status')).toBe('completed');
  // Leaving the SCO (the LMS closes its frame) finishes the session.
  await page.evaluate(() => {
    (document.getElementById('sco') as HTMLIFrameElement).src = 'about:blank';
  });
  await expect.poll(async () => (await calls(page)).some(([n]) => n === 'LMSFinish')).toBe(true);
  // session_time is write-only in SCORM 1.2: what the SCO set, before it finished.
  const end = await calls(page);
  const time = end.find(([n, k]) => n === 'LMSSetValue' && k === 'cmi.core.session_time');
  expect(time?.[2]).toMatch(/^\d{4}:\d{2}:\d{2}\.\d{2}$/);
  expect(end.at(-1)?.[0]).toBe('LMSFinish');
});

test('npm run scorm -- --set FILE: a teacher’s three questions on their own figure, passed or failed against the mastery score', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const dir = mkdtempSync(join(tmpdir(), 'knotshift-scorm-'));
  const knots = [
    [10, 40],
    [20, 62],
    [32, 48],
    [44, 70],
    [56, 44],
    [68, 66],
    [80, 42],
    [92, 58],
    [104, 45],
  ];
  const set = {
    version: 1,
    id: 'lesson-3',
    title: 'Nine knots of my own',
    mastery: 100,
    questions: [
      { kind: 'where', figure: { curve: 'open', knots }, k: 4, d: [0, 12] },
      { kind: 'sign', figure: { curve: 'open', knots, end: 'natural' }, k: 6, d: [-6, 6] },
      { kind: 'segment', figure: { curve: 'open', knots }, k: 2, d: [8, 0] },
    ],
  };
  writeFileSync(join(dir, 'set.json'), JSON.stringify(set));
  const out = join(dir, 'lesson.zip');
  execFileSync('npx', ['tsx', 'scripts/scorm.ts', '--set', join(dir, 'set.json'), '--out', out]);
  const zip = readFileSync(out);
  const manifest = strFromU8(unzipSync(zip)['imsmanifest.xml']!);
  expect(manifest).toContain('<adlcp:masteryscore>100</adlcp:masteryscore>');
  expect(manifest).toContain('<title>knotshift exercises: Nine knots of my own</title>');
  // The LMS gives its own mastery score (50), which wins over the file's 100.
  await lms(page, zip, true, 50);
  const widget = page.frameLocator('#sco').frameLocator('#knotshift-frame');
  await expect(widget.getByTestId('exercise')).toContainText(
    'Nine knots of my own: question 1 of 3',
  );
  const score = await runAll(widget, 3);
  const raw = Math.round((10000 * score.correct) / 3) / 100;
  expect(Number(await cmi(page, 'cmi.core.score.raw'))).toBe(raw);
  expect(await cmi(page, 'cmi.core.lesson_status')).toBe(raw >= 50 ? 'passed' : 'failed');
});

test('without an LMS the launch page runs the set and says the score is not being recorded', async ({
  page,
}) => {
  await lms(page, readFileSync('dist/knotshift-scorm.zip'), false);
  const sco = page.frameLocator('#sco');
  await expect(sco.getByTestId('scorm-status')).toHaveText(
    'No learning management system was found: the exercises work, but your score is not being recorded.',
  );
  const widget = sco.frameLocator('#knotshift-frame');
  await answerOne(widget, 1);
  await expect(widget.getByTestId('exercise-score')).toHaveAttribute('data-total', '1');
});
