import { expect, test } from '@playwright/test';
import { enClassroom } from '../src/i18n/classroom/en.ts';
import { answer, students, teacherRoom } from './helpers.ts';
import { type ClassroomServer, freshDb, startClassroom } from './server.ts';

// kill -9 of the server mid-question, and a restart on the same --db: every acknowledged answer
// is there, and the teacher's and the students' pages resume by themselves; an answer sent while
// the server was down goes once it is back.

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

test('kill -9 mid-question loses no acknowledged answer; every page comes back by itself', async ({
  browser,
}) => {
  const teacher = await teacherRoom(browser, server.base);
  const t = teacher.page;
  const phones = await students(browser, teacher.join, 4);
  await expect(t.getByTestId('room-joined')).toHaveAttribute('data-value', '4');
  await t.getByTestId('room-next').click();
  // Three answer (each acknowledged: data-state "sent" comes with the server's ack), one not yet.
  const sent: [string, string][] = [];
  for (const [j, p] of phones.slice(0, 3).entries()) {
    await expect(p.page.getByTestId('room-status')).toHaveAttribute('data-state', 'question');
    await answer(p.page, j);
    const ring = p.page.getByTestId('exercise-answer');
    sent.push([(await ring.getAttribute('data-x'))!, (await ring.getAttribute('data-y'))!]);
  }
  await expect(t.getByTestId('room-answered')).toHaveAttribute('data-value', '3');

  await server.kill9();
  for (const p of phones)
    await expect(p.page.getByTestId('room-status')).toHaveAttribute('data-state', 'joining');
  await expect(t.getByTestId('room-alert')).not.toHaveText('');
  // The fourth answers while the server is down: kept, and sent once the room is back.
  const late = phones[3]!.page;
  await late.getByTestId('exercise-focus-guess').tap();
  for (let i = 0; i < 3; i++) await late.getByTestId('exercise-answer').press('ArrowUp');
  await late.getByTestId('room-send').tap();
  await expect(late.getByTestId('room-alert')).toHaveText(enClassroom.pendingSend);
  await expect(late.getByTestId('room-status')).toHaveAttribute('data-state', 'joining');

  server = await startClassroom(store.db, server.port);
  // Back by themselves, where the room was: the three answers counted and shown again.
  await expect(t.getByTestId('room-answered')).toHaveAttribute('data-value', '4', {
    timeout: 30_000,
  });
  await expect(t.getByTestId('room-phase')).toHaveAttribute('data-state', 'question');
  for (const [j, p] of phones.entries()) {
    await expect(p.page.getByTestId('room-status')).toHaveAttribute('data-state', 'sent', {
      timeout: 30_000,
    });
    if (j < 3) {
      const ring = p.page.getByTestId('exercise-answer');
      await expect(ring).toHaveAttribute('data-x', sent[j]![0]);
      await expect(ring).toHaveAttribute('data-y', sent[j]![1]);
    }
  }
  await t.getByTestId('room-reveal').click();
  for (const p of phones) await expect(p.page.getByTestId('exercise-verdict')).toBeVisible();
  await expect(t.getByTestId('room-correct')).toHaveAttribute('data-total', '4');
});
