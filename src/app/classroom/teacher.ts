import {
  type ClassFrame,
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
import { type ClassroomMessages, enClassroom } from '../../i18n/classroom/en.ts';
import { jaClassroom } from '../../i18n/classroom/ja.ts';
import { EXERCISE_REMOTE } from '../../model/exerciseRemote.ts';
import { EXERCISE_SET_FILES } from '../../model/exercises.ts';
import { presetState } from '../../model/presets.ts';
import { classBars, drawBars } from '../../view/classroom/chart.ts';
import { qrSvg } from '../../view/classroom/qr.ts';
import { el } from '../../view/dom.ts';
import { fixed } from '../../view/format.ts';
import { adoptStyles } from '../../view/styles/index.ts';
import { replaceUrl } from '../address.ts';
import { pickLang } from '../lang.ts';
import { type Mounted, mountApp } from '../mount.ts';
import { RoomRemote } from '../room/remote.ts';
import { RoomSocket } from '../room/socket.ts';
import { stored } from '../room/storage.ts';

const CATALOGUES: Record<Lang, ClassroomMessages> = { en: enClassroom, ja: jaClassroom };
/** Where the teacher's browser keeps a room's secret, and the last room. */
export const secretKey = (code: string) => `knotshift-classroom-secret:${code}`;
export const LAST_ROOM = 'knotshift-classroom-last';

/**
 * The teacher's page (classroom.html): start a room (its code, join address and QR code), pick a
 * set, open each question and reveal it, and watch the class's answers come in: a cloud on the
 * projector's figure for "where", bars for the sign and the segment, a histogram for the number;
 * the results as CSV. The room's secret stays in this browser (localStorage, by room), so a
 * reload or a second tab goes on with the room.
 */
export function startTeacher(doc: Document): void {
  const win = doc.defaultView!;
  provideAllLangs();
  adoptStyles(doc);
  let lang: Lang = pickLang(langOf(new URLSearchParams(win.location.search).get('lang')), doc);
  const C = () => CATALOGUES[lang];
  const storage = stored(win);
  const main = doc.getElementById('classroom')!;

  const button = (testid: string, fn: () => void) => {
    const b = el(doc, 'button', 'room-button');
    b.type = 'button';
    b.setAttribute('data-testid', testid);
    b.addEventListener('click', fn);
    return b;
  };
  const hook = <K extends keyof HTMLElementTagNameMap>(tag: K, cls: string, testid: string) => {
    const e = el(doc, tag, cls);
    e.setAttribute('data-testid', testid);
    return e;
  };

  // The controls column.
  const panel = el(doc, 'section', 'room-panel');
  const intro = el(doc, 'p', 'room-intro');
  const phase = hook('p', 'room-phase', 'room-phase');
  phase.setAttribute('role', 'status');
  const start = button('room-start', () => void startRoom());
  const alert = hook('p', 'room-alert', 'room-alert');
  alert.setAttribute('role', 'alert');
  const roomBox = el(doc, 'div', 'room-room');
  roomBox.hidden = true;
  const codeLabel = el(doc, 'span', 'room-code-label');
  const codeEl = hook('strong', 'room-code', 'room-code');
  const joinLabel = el(doc, 'span', 'room-join-label');
  const joinLink = hook('a', 'room-url', 'room-url');
  const qrBox = el(doc, 'div', 'room-qr-box');
  const setLabel = el(doc, 'label', 'room-set-label');
  const setSelect = hook('select', 'room-set', 'room-set');
  setSelect.id = 'room-set';
  setLabel.htmlFor = setSelect.id;
  const next = button('room-next', () => {
    if (!frame?.set || frame.phase === 'closed' || frame.set !== setSelect.value)
      teacherSend({ type: 'set', set: setSelect.value });
    teacherSend({ type: 'next' });
  });
  const reveal = button('room-reveal', () => teacherSend({ type: 'reveal' }));
  const exportLink = hook('a', 'room-export', 'room-export');
  exportLink.setAttribute('download', '');
  const fresh = button('room-new', () => void startRoom());
  const joined = hook('p', 'room-count', 'room-joined');
  const answered = hook('p', 'room-count', 'room-answered');
  const correct = hook('p', 'room-count', 'room-correct');
  const nicksTitle = el(doc, 'h3', 'room-nicks-title');
  const nicks = hook('ul', 'room-nicks', 'room-nicks');
  const codeRow = el(doc, 'p', 'room-code-row');
  codeRow.append(codeLabel, ' ', codeEl);
  const joinRow = el(doc, 'p', 'room-join-row');
  joinRow.append(joinLabel, ' ', joinLink);
  const setRow = el(doc, 'p', 'room-row');
  setRow.append(setLabel, setSelect);
  const actRow = el(doc, 'p', 'room-row');
  actRow.append(next, reveal);
  const outRow = el(doc, 'p', 'room-row');
  outRow.append(exportLink, fresh);
  roomBox.append(codeRow, joinRow, qrBox, setRow, actRow, joined, answered, correct, outRow);
  panel.append(intro, phase, start, alert, roomBox);

  // The projector: the widget with the question, and the class's answers beside it.
  const stage = el(doc, 'section', 'room-stage');
  const figureRoot = hook('div', 'room-figure', 'room-figure');
  const chartBox = el(doc, 'section', 'room-chart');
  chartBox.setAttribute('data-testid', 'room-chart');
  const chartTitle = el(doc, 'h2', 'room-chart-title');
  const chartNote = el(doc, 'p', 'room-chart-note');
  const bars = hook('ol', 'room-bars', 'room-bars');
  chartBox.append(chartTitle, chartNote, bars, nicksTitle, nicks);
  stage.append(figureRoot, chartBox);
  main.replaceChildren(panel, stage);

  let code: string | null = null;
  let secret: string | null = null;
  let socket: RoomSocket | null = null;
  let frame: RoomFrame | null = null;
  let klass: ClassFrame | null = null;
  const remote = new RoomRemote(
    'teacher',
    () => TEACH_CATALOGUES[lang].exercise.room,
    () => undefined,
  );

  const teacherSend = (m: { type: 'set'; set: string } | { type: 'next' } | { type: 'reveal' }) => {
    if (!secret || !socket?.send({ ...m, secret })) alert.textContent = C().connecting;
  };

  const showPhase = () => {
    const P = C().phase;
    const f = frame;
    const i = (f?.index ?? 0) + 1;
    phase.setAttribute('data-state', f?.phase ?? 'none');
    phase.textContent = !f
      ? P.none
      : f.phase === 'waiting'
        ? P.waiting
        : f.phase === 'question'
          ? P.question(i, f.total)
          : f.phase === 'revealed'
            ? P.revealed(i, f.total)
            : P.closed;
    next.textContent = !f || f.index < 0 || f.phase === 'closed' ? C().first : C().next;
    next.disabled = !f || !socket;
    reveal.disabled = f?.phase !== 'question';
  };

  const showClass = () => {
    const k = klass;
    const c = C();
    const n = k?.answered ?? 0;
    joined.setAttribute('data-value', String(k?.joined ?? 0));
    joined.textContent = c.joined(k?.joined ?? 0);
    answered.setAttribute('data-value', String(n));
    answered.textContent = c.answered(n);
    correct.hidden = k?.correct == null;
    if (k && k.correct !== null) {
      correct.setAttribute('data-value', String(k.correct));
      correct.setAttribute('data-total', String(n));
      correct.textContent = c.correct(k.correct, n, n ? fixed((100 * k.correct) / n, 0) : '0');
    }
    const truth = frame?.phase === 'revealed' ? frame.truth : null;
    chartNote.textContent =
      !k || k.kind === null ? '' : n === 0 ? c.nobody : k.kind === 'where' ? c.chart.where(n) : '';
    drawBars(bars, k ? classBars(k, truth, c.chart) : [], c.chart);
    // Nicknames as text, never markup.
    nicks.replaceChildren(...(k?.nicks ?? []).map((s) => el(doc, 'li', 'room-nick', s)));
    nicksTitle.hidden = (k?.nicks.length ?? 0) === 0;
  };

  const words = () => {
    const c = C();
    doc.documentElement.lang = lang;
    doc.title = c.title;
    const h1 = doc.querySelector('.page-title h1');
    if (h1) h1.textContent = c.heading;
    const legend = doc.querySelector('.lang-switch legend');
    if (legend) legend.textContent = PAGE_CATALOGUES[lang].languages;
    for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]'))
      b.setAttribute('aria-pressed', String(b.dataset.lang === lang));
    intro.textContent = c.intro;
    start.textContent = c.start;
    codeLabel.textContent = c.codeLabel;
    joinLabel.textContent = c.joinAt;
    setLabel.textContent = c.setLabel;
    reveal.textContent = c.reveal;
    exportLink.textContent = c.export;
    fresh.textContent = c.newRoom;
    chartTitle.textContent = c.chart.label;
    nicksTitle.textContent = c.nicks;
    const chosen = setSelect.value || frame?.set || EXERCISE_SET_FILES[0]!.id!;
    setSelect.replaceChildren(
      ...EXERCISE_SET_FILES.map((f) => {
        const o = el(doc, 'option', '', TEACH_CATALOGUES[lang].exercise.sets[f.id!] ?? f.id!);
        o.value = f.id!;
        o.selected = f.id === chosen;
        return o;
      }),
    );
    if (code) qrBox.replaceChildren(qrSvg(doc, joinLink.href, c.qrLabel(joinLink.href)));
    showPhase();
    showClass();
  };
  setSelect.addEventListener('change', () => {
    if (frame) teacherSend({ type: 'set', set: setSelect.value });
  });

  let app: Mounted | null = null;
  const keep = new Map<string, unknown>([[EXERCISE_REMOTE, remote]]);
  const mount = () => {
    const state = app?.controller.state ?? presetState('fig2')!;
    app?.destroy();
    figureRoot.replaceChildren();
    app = mountApp(figureRoot, state, {
      panels: new Set(['figure', 'exercise']),
      lang,
      keep,
      params: { step: null, exercise: null },
      copyLink: false,
      toolbar: 'none',
    });
  };

  const onMessage = (m: ServerMessage) => {
    if (m.type === 'room') {
      frame = m;
      remote.update(m);
      if (m.set && setSelect.value !== m.set) setSelect.value = m.set;
      showPhase();
      showClass();
    } else if (m.type === 'class') {
      klass = m;
      remote.cloud(m.kind === 'where' ? m.points : []);
      showClass();
    } else if (m.type === 'joined') {
      alert.textContent = '';
    } else if (m.type === 'error') {
      if ((m.code === 'no-room' || m.code === 'forbidden') && !frame && code) {
        // The room is not this server's any more (expired, another --db): start afresh.
        alert.textContent = C().gone(code);
        storage.remove(secretKey(code));
        storage.remove(LAST_ROOM);
        leave();
      } else alert.textContent = C().errors[m.code] ?? m.message;
    }
  };

  const leave = () => {
    socket?.close();
    socket = null;
    code = secret = null;
    frame = klass = null;
    roomBox.hidden = true;
    start.hidden = false;
    showPhase();
    showClass();
  };

  const enter = (room: string, key: string) => {
    socket?.close();
    code = room;
    secret = key;
    frame = klass = null;
    storage.set(LAST_ROOM, room);
    const url = new URL(win.location.href);
    url.hash = `room=${room}`;
    replaceUrl(win, url);
    const join = new URL('index.html', win.location.href);
    join.search = '';
    join.hash = `room=${room}`;
    codeEl.textContent = room;
    joinLink.href = join.href;
    joinLink.textContent = join.href;
    exportLink.href = `/api/rooms/${room}/results.csv?token=${key}`;
    roomBox.hidden = false;
    start.hidden = true;
    alert.textContent = C().connecting;
    socket = new RoomSocket(win, {
      open: () => socket?.send({ type: 'join', room, role: 'teacher', secret: key }),
      message: onMessage,
      down: () => {
        alert.textContent = C().connecting;
      },
    });
    words();
  };

  async function startRoom(): Promise<void> {
    alert.textContent = C().starting;
    try {
      const res = await win.fetch('/api/rooms', { method: 'POST', credentials: 'same-origin' });
      const body = (await res.json().catch(() => ({}))) as {
        room?: string;
        secret?: string;
        error?: string;
      };
      if (!res.ok || !body.room || !body.secret)
        throw new Error(body.error ?? `HTTP ${res.status}`);
      storage.set(secretKey(body.room), body.secret);
      enter(body.room, body.secret);
    } catch (e) {
      alert.textContent = C().startFailed((e as Error).message);
    }
  }

  for (const b of doc.querySelectorAll<HTMLButtonElement>('.lang-switch [data-lang]'))
    b.addEventListener('click', () => {
      const l = langOf(b.dataset.lang ?? null);
      if (!l || l === lang) return;
      lang = l;
      const url = new URL(win.location.href);
      url.searchParams.set('lang', lang);
      replaceUrl(win, url);
      words();
      mount();
    });

  words();
  mount();
  // A reload, or a second tab: the room in the address (or the last one), with its secret here.
  const fromHash = /^#room=/.test(win.location.hash)
    ? readRoomCode(win.location.hash.slice(6))
    : null;
  const room = fromHash ?? readRoomCode(storage.get(LAST_ROOM) ?? '');
  const key = room ? storage.get(secretKey(room)) : null;
  if (room && key) enter(room, key);
}
