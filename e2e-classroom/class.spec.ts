import AxeBuilder from '@axe-core/playwright';
import { expect, test } from '@playwright/test';
import { answer, students, teacherRoom } from './helpers.ts';
import { type ClassroomServer, freshDb, startClassroom } from './server.ts';

// Issue 24's "done": a teacher on a projector and 12 phones run the basics set end to end.

let server: ClassroomServer;
let store: ReturnType<typeof freshDb>;
test.beforeAll(async () => {
  store = freshDb();
  server = await startClassroom(store.db);
});
test.afterAll(async () => {
  await server?.stop();
  store?.done();
});

const PHONES = 12;

test('a teacher and 12 phones run the basics set: live counts, the cloud and bars, the reveal, the CSV', async ({
  browser,
}) => {
  test.setTimeout(240_000);
  const teacher = await teacherRoom(browser, server.base);
  const t = teacher.page;
  // The QR code holds the join address, large enough to scan from the back of a room.
  const qr = t.getByTestId('room-qr');
  await expect(qr).toHaveAttribute('data-text', teacher.join);
  expect((await qr.boundingBox())!.width).toBeGreaterThanOrEqual(220);
  expect(teacher.join).toBe(`${server.base}/index.html#room=${teacher.code}`);

  const phones = await students(browser, teacher.join, PHONES);
  // A nickname is the teacher's to see, as text: markup in it stays text.
  const nasty = '<img src=x onerror="__owned=1">Ann';
  await phones[0]!.page.getByTestId('room-nick').fill(nasty);
  await phones[0]!.page.getByTestId('room-nick-save').tap();
  await expect(t.getByTestId('room-joined')).toHaveAttribute('data-value', String(PHONES));
  await expect(t.getByTestId('room-nicks')).toContainText(nasty);
  expect(await t.locator('[data-testid="room-nicks"] img').count()).toBe(0);
  expect(
    await t.evaluate(() => (window as unknown as { __owned?: number }).__owned),
  ).toBeUndefined();

  await expect(t.getByTestId('room-set')).toHaveValue('basics');
  const kinds: string[] = [];
  for (let q = 0; q < 6; q++) {
    await t.getByTestId('room-next').click();
    await expect(t.getByTestId('room-phase')).toHaveAttribute('data-state', 'question');
    for (const p of phones)
      await expect(p.page.getByTestId('room-status')).toHaveAttribute('data-state', 'question');
    // Nobody sees the truth before the reveal.
    await expect(phones[1]!.page.getByTestId('exercise-verdict')).toHaveCount(0);
    let kind = '';
    for (const [j, p] of phones.entries()) kind = await answer(p.page, j);
    kinds.push(kind);
    await expect(t.getByTestId('room-answered')).toHaveAttribute('data-value', String(PHONES));
    // The projector and a phone with a question open and answered: no accessibility violation.
    if (q === 0)
      for (const page of [t, phones[2]!.page])
        expect((await new AxeBuilder({ page }).analyze()).violations).toEqual([]);
    if (kind === 'where')
      await expect(t.getByTestId('room-cloud')).toHaveAttribute('data-count', String(PHONES));
    else {
      const counts = await t
        .locator('[data-testid="room-bars"] li')
        .evaluateAll((rows) => rows.map((r) => Number(r.getAttribute('data-count'))));
      expect(counts.reduce((a, b) => a + b, 0)).toBe(PHONES);
    }
    // A second send replaces the first: still one answer per student.
    if (q === 1) {
      await phones[0]!.page.getByTestId('exercise-sign-minus').tap();
      await phones[0]!.page.getByTestId('room-send').tap();
      await expect(phones[0]!.page.getByTestId('room-sent')).toBeVisible();
      await expect(t.getByTestId('room-answered')).toHaveAttribute('data-value', String(PHONES));
    }
    await t.getByTestId('room-reveal').click();
    let right = 0;
    for (const p of phones) {
      await expect(p.page.getByTestId('room-status')).toHaveAttribute('data-state', 'revealed');
      const verdict = p.page.getByTestId('exercise-verdict');
      await expect(verdict).toBeVisible();
      if ((await verdict.getAttribute('data-correct')) === 'true') right++;
    }
    // The share correct on the projector is the phones' own verdicts, counted.
    await expect(t.getByTestId('room-correct')).toHaveAttribute('data-value', String(right));
    await expect(t.getByTestId('room-correct')).toHaveAttribute('data-total', String(PHONES));
    if (kind === 'where') await expect(t.getByTestId('room-truth')).toBeVisible();
    else await expect(t.locator('[data-testid="room-bars"] li[data-truth="true"]')).toHaveCount(1);
  }
  expect(kinds).toEqual(['where', 'sign', 'segment', 'distance', 'where', 'segment']);
  await t.getByTestId('room-next').click();
  await expect(t.getByTestId('room-phase')).toHaveAttribute('data-state', 'closed');
  for (const p of phones)
    await expect(p.page.getByTestId('room-status')).toHaveAttribute('data-state', 'closed');

  // The results: one row per student and question, with the teacher's secret only.
  const href = (await t.getByTestId('room-export').getAttribute('href'))!;
  const csv = await t.request.get(new URL(href, server.base).href);
  expect(csv.status()).toBe(200);
  const rows = (await csv.text()).trim().split('\r\n');
  expect(rows[0]).toBe('set,question,kind,student,answer,correct,time');
  expect(rows.length - 1).toBe(6 * PHONES);
  expect(new Set(rows.slice(1).map((r) => r.split(',')[3])).size).toBe(PHONES);
  const bare = await t.request.get(`${server.base}/api/rooms/${teacher.code}/results.csv`);
  expect(bare.status()).toBe(403);

  // A reload of the teacher's page goes on with the room (the secret is in its storage).
  await t.reload();
  await expect(t.getByTestId('room-code')).toHaveText(teacher.code);
  await expect(t.getByTestId('room-phase')).toHaveAttribute('data-state', 'closed');
  await expect(t.getByTestId('room-joined')).toHaveAttribute('data-value', String(PHONES));
});
