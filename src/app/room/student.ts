import {
  MAX_NICK,
  type RoomFrame,
  readRoomCode,
  type ServerMessage,
} from '../../formats/classroom.ts';
import {
  type Lang,
  langOf,
  PAGE_CATALOGUES,
  provideAllLangs,
  TEACH_CATALOGUES,
} from '../../i18n/all.ts';
import { enClassroom } from '../../i18n/classroom/en.ts';
import { jaClassroom } from '../../i18n/classroom/ja.ts';
import type { ExerciseResponse } from '../../model/exerciseGrade.ts';
import { EXERCISE_REMOTE } from '../../model/exerciseRemote.ts';
import { presetState } from '../../model/presets.ts';
import { adoptStyles } from '../../view/styles/index.ts';
// The room bar's look (a file of the chunk, linked when it loads: the page's policy allows it).
import '../../view/styles/classroom.css';
import { replaceUrl } from '../address.ts';
import { pickLang } from '../lang.ts';
import { type Mounted, mountApp } from '../mount.ts';
import { RoomRemote } from './remote.ts';
import { RoomSocket } from './socket.ts';
import { randomId, stored } from './storage.ts';

/** The student bar's states (room-status, data-state), as issue 24 names them. */
export type StudentState = 'joining' | 'waiting' | 'question' | 'sent' | 'revealed' | 'closed';

const CATALOGUES = { en: enClassroom, ja: jaClassroom };

/** The state a room frame puts a student in (`sent`: their answer to the open question is kept). */
export function studentState(frame: RoomFrame): StudentState {
  if (frame.phase === 'question') return frame.yours ? 'sent' : 'question';
  return frame.phase;
}

/**
 * The teaching page as a student's in a live classroom room (`index.html#room=CODE`, the QR code):
 * the room bar (its state, an optional nickname), and the widget with the figure and the exercise
 * part, which asks the room's questions (its own answer controls, Send) and shows the reveal. It
 * joins by itself, reconnects by itself, and sends an answer kept while offline once back.
 */
export function startStudent(doc: Document, hash: string): void {
  const win = doc.defaultView!;
  provideAllLangs();
  adoptStyles(doc);
  let lang: Lang = pickLang(langOf(new URLSearchParams(win.location.search).get('lang')), doc);
  const C = () => CATALOGUES[lang];
  const root = doc.getElementById('app')!;
  const given = decodeURIComponent(hash.replace(/^#room=/, '').split('&')[0] ?? '');
  const code = readRoomCode(given);

  // The room bar, above the widget.
  const bar = doc.createElement('section');
  bar.className = 'room-bar';
  bar.setAttribute('data-testid', 'room-bar');
  const status = doc.createElement('p');
  status.className = 'room-status';
  status.setAttribute('role', 'status');
  status.setAttribute('data-testid', 'room-status');
  const alert = doc.createElement('p');
  alert.className = 'room-alert';
  alert.setAttribute('role', 'alert');
  alert.setAttribute('data-testid', 'room-alert');
  const form = doc.createElement('form');
  form.className = 'room-nick';
  const label = doc.createElement('label');
  const nickInput = doc.createElement('input');
  nickInput.type = 'text';
  nickInput.maxLength = MAX_NICK;
  nickInput.autocomplete = 'off';
  nickInput.id = 'room-nick';
  nickInput.setAttribute('data-testid', 'room-nick');
  label.htmlFor = nickInput.id;
  const save = doc.createElement('button');
  save.type = 'submit';
  save.setAttribute('data-testid', 'room-nick-save');
  form.append(label, nickInput, save);
  bar.append(status, form, alert);
  root.before(bar);
  doc.querySelector<HTMLElement>('[data-testid="present"]')?.setAttribute('hidden', '');

  let state: StudentState = 'joining';
  let frame: RoomFrame | null = null;
  const setState = (s: StudentState) => {
    state = s;
    status.setAttribute('data-state', s);
    const S = C().status;
    const i = (frame?.index ?? 0) + 1;
    status.textContent =
      s === 'joining'
        ? S.joining(code ?? '')
        : s === 'waiting'
          ? S.waiting(code ?? '')
          : s === 'question'
            ? S.question(i, frame?.total ?? 0)
            : s === 'sent'
              ? S.sent(i)
              : s === 'revealed'
                ? S.revealed(i)
                : S.closed;
  };
  const words = () => {
    const c = C();
    doc.documentElement.lang = lang;
    doc.title = code ? c.roomLabel(code) : c.title;
    label.textContent = c.nickLabel;
    save.textContent = c.nickSave;
    bar.setAttribute('aria-label', code ? c.roomLabel(code) : c.title);
    const intro = doc.getElementById('page-intro');
    if (intro) intro.textContent = PAGE_CATALOGUES[lang].intro;
    const knot = doc.getElementById('page-knot');
    if (knot) knot.textContent = PAGE_CATALOGUES[lang].knot;
    const legend = doc.querySelector('.lang-switch legend');
    if (legend) legend.textContent = PAGE_CATALOGUES[lang].languages;
    for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]'))
      b.setAttribute('aria-pressed', String(b.dataset.lang === lang));
    setState(state);
  };
  words();
  if (!code) {
    form.hidden = true;
    setState('closed');
    alert.textContent = C().badRoom(given.slice(0, 30));
    return;
  }

  const storage = stored(win);
  const studentKey = `knotshift-room-student:${code}`;
  const student = storage.get(studentKey) ?? randomId(win);
  storage.set(studentKey, student);
  let nick = storage.get('knotshift-room-nick') ?? '';
  nickInput.value = nick;

  /** An answer not yet acknowledged (sent while offline, or on its way). */
  let pending: { index: number; answer: ExerciseResponse; scale: number } | null = null;
  let gone = false;
  const remote = new RoomRemote(
    'student',
    () => TEACH_CATALOGUES[lang].exercise.room,
    (index, answer, scale) => {
      pending = { index, answer, scale };
      alert.textContent = '';
      if (!socket.send({ type: 'answer', question: index, answer, scale }))
        alert.textContent = C().pendingSend;
    },
  );

  const onMessage = (m: ServerMessage) => {
    if (m.type === 'room') {
      frame = m;
      // An answer kept offline goes once the room is back on its question.
      if (pending && (m.phase !== 'question' || m.index !== pending.index)) pending = null;
      remote.update(m);
      setState(studentState(m));
      if (pending) {
        const p = pending;
        socket.send({ type: 'answer', question: p.index, answer: p.answer, scale: p.scale });
      }
    } else if (m.type === 'ack') {
      if (frame && m.question === frame.index && pending?.index === m.question) {
        frame = { ...frame, yours: pending.answer };
        pending = null;
        alert.textContent = '';
        remote.update(frame);
        setState(studentState(frame));
      }
    } else if (m.type === 'error') {
      alert.textContent = C().errors[m.code] ?? m.message;
      if (m.code === 'no-room') {
        gone = true;
        socket.close();
        setState('closed');
      }
    }
  };
  const socket = new RoomSocket(win, {
    open: () => {
      alert.textContent = '';
      socket.send({ type: 'join', room: code, role: 'student', student, nick });
    },
    message: onMessage,
    down: () => {
      if (gone) return;
      alert.textContent = C().offline;
      setState('joining');
    },
  });

  form.addEventListener('submit', (e) => {
    e.preventDefault();
    nick = nickInput.value.trim().slice(0, MAX_NICK);
    storage.set('knotshift-room-nick', nick);
    if (socket.send({ type: 'nick', nick })) alert.textContent = C().nickSaved;
  });

  // The widget: the figure and the exercise part, driven by the room.
  const keep = new Map<string, unknown>([[EXERCISE_REMOTE, remote]]);
  let app: Mounted | null = null;
  const mount = () => {
    const state = app?.controller.state ?? presetState('fig2')!;
    app?.destroy();
    root.replaceChildren();
    app = mountApp(root, state, {
      page: true,
      panels: new Set(['figure', 'exercise']),
      lang,
      keep,
      params: { step: null, exercise: null },
      copyLink: false,
      toolbar: 'minimal',
    });
  };
  mount();
  for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]'))
    b.addEventListener('click', () => {
      const next = langOf(b.dataset.lang ?? null);
      if (!next || next === lang) return;
      lang = next;
      const url = new URL(win.location.href);
      url.searchParams.set('lang', lang);
      replaceUrl(win, url);
      words();
      mount();
    });
}
