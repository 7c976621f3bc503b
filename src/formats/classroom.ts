import { type ChoiceKind, EXERCISE_CHOICES } from '../model/exerciseChoice.ts';
import type { ExerciseAnswer, ExerciseResponse } from '../model/exerciseGrade.ts';
import type { ExerciseKind, ExerciseQuestion } from '../model/exercises.ts';

// The live classroom's wire format (docs/classroom.md): the frames a page and the server
// (src/server/) send each other over one WebSocket, as JSON text, and the checks every frame a
// client sends must pass before the server acts on it. Pure: the pages and the server share it.

/** The most bytes one frame may have (a bigger one is refused with an error frame). */
export const MAX_MESSAGE = 4096;
/** The letters a room code is made of: capitals and digits without look-alikes (0 O, 1 I L, 2 Z, 5 S, 6 G, 8 B). */
export const ROOM_ALPHABET = 'ACDEFHJKMNPQRTUVWXY3479';
/** A room code's length as made; 4–8 are read. */
export const ROOM_CODE_LENGTH = 6;
/** The longest nickname kept (characters). */
export const MAX_NICK = 40;

const CODE = new RegExp(`^[${ROOM_ALPHABET}]{4,8}$`);
const HEX32 = /^[0-9a-f]{32}$/;

/** The code as typed (spaces and case forgiven), or null when it is no room code. */
export function readRoomCode(text: string): string | null {
  const code = text.replace(/[\s-]/g, '').toUpperCase();
  return CODE.test(code) ? code : null;
}

/** A new room code from `random` (values in [0, 1)): ROOM_CODE_LENGTH letters of ROOM_ALPHABET. */
export function makeRoomCode(random: () => number): string {
  let s = '';
  for (let i = 0; i < ROOM_CODE_LENGTH; i++)
    s += ROOM_ALPHABET[Math.floor(random() * ROOM_ALPHABET.length) % ROOM_ALPHABET.length];
  return s;
}

/** Where a room stands, as every page sees it. */
export type RoomPhase = 'waiting' | 'question' | 'revealed' | 'closed';

/** What a page sends. A teacher's actions carry the secret (32 hex digits, 128 bits). */
export type ClientMessage =
  | { type: 'join'; room: string; role: 'student'; student: string; nick: string }
  | { type: 'join'; room: string; role: 'teacher'; secret: string }
  | { type: 'nick'; nick: string }
  | { type: 'answer'; question: number; answer: ExerciseResponse; scale: number }
  | { type: 'set'; set: string; secret: string }
  | { type: 'next'; secret: string }
  | { type: 'reveal'; secret: string }
  | { type: 'ping' };

/** The truth a reveal sends, in the wire's terms (from exerciseAnswer on the server). */
export type RoomTruth =
  | { kind: 'where'; point: [number, number] }
  | { kind: 'sign'; sign: 1 | -1 }
  | { kind: 'segment'; segment: number }
  | { kind: 'distance'; value: number }
  | { kind: ChoiceKind; choice: string };

/** The room as a page sees it: its phase and the open question (never its answer before the reveal). */
export interface RoomFrame {
  type: 'room';
  room: string;
  phase: RoomPhase;
  set: string | null;
  /** The open (or revealed) question's index in the set, from 0; −1 before the first. */
  index: number;
  total: number;
  question: ExerciseQuestion | null;
  /** After the reveal only. */
  truth: RoomTruth | null;
  /** A student's own answer to this question (a reconnect shows it again), else null. */
  yours: ExerciseResponse | null;
}

/** The class's answers to the open question, to the teacher only. */
export interface ClassFrame {
  type: 'class';
  joined: number;
  answered: number;
  /** The question's index these count (−1: none open). */
  index: number;
  kind: ExerciseKind | null;
  /** where: every guess [x, y] (model units). */
  points: [number, number][];
  /** sign: [+ count, − count]; segment: count by segment number; distance: the values. */
  signs: [number, number];
  segments: Record<string, number>;
  values: number[];
  /** degree, spacing: count by choice (EXERCISE_CHOICES), every choice present, 0 when none. */
  choices: Record<string, number>;
  /** After the reveal: how many answers were right. */
  correct: number | null;
  /** The students' nicknames, as they typed them (the teacher's page shows them as text). */
  nicks: string[];
}

/** Every frame the server sends. */
export type ServerMessage =
  | RoomFrame
  | ClassFrame
  | { type: 'joined'; role: 'student' | 'teacher' }
  | { type: 'ack'; question: number; answered: number }
  | { type: 'error'; code: ErrorCode; message: string }
  | { type: 'pong' };

/** Why a frame was refused (the message says the details in English; the pages say the code in their language). */
export type ErrorCode =
  | 'bad-message'
  | 'too-big'
  | 'too-fast'
  | 'forbidden'
  | 'no-room'
  | 'room-full'
  | 'not-joined'
  | 'not-open'
  | 'wrong-kind';

/** A frame read: the message, or what is wrong with it. */
export type ReadResult = { ok: true; message: ClientMessage } | { ok: false; error: string };

type Obj = Record<string, unknown>;

/** Thrown inside the reader: the field and what is wrong with it. */
class Bad extends Error {}

const isObj = (v: unknown): v is Obj => typeof v === 'object' && v !== null && !Array.isArray(v);

function only(o: Obj, keys: readonly string[], where: string): void {
  for (const k of Object.keys(o))
    if (!keys.includes(k)) throw new Bad(`${where}: unknown field "${k.slice(0, 20)}"`);
}
function str(o: Obj, key: string, max: number, where: string): string {
  const v = o[key];
  if (typeof v !== 'string') throw new Bad(`${where}.${key}: not a string`);
  if (v.length > max) throw new Bad(`${where}.${key}: longer than ${max} characters`);
  return v;
}
function num(o: Obj, key: string, where: string, min: number, max: number): number {
  const v = o[key];
  if (typeof v !== 'number' || !Number.isFinite(v))
    throw new Bad(`${where}.${key}: not a finite number`);
  if (v < min || v > max) throw new Bad(`${where}.${key}: outside ${min}…${max}`);
  return v;
}
function int(o: Obj, key: string, where: string, min: number, max: number): number {
  const v = num(o, key, where, min, max);
  if (!Number.isInteger(v)) throw new Bad(`${where}.${key}: not a whole number`);
  return v;
}
function secret(o: Obj, where: string): string {
  const s = str(o, 'secret', 64, where);
  if (!HEX32.test(s)) throw new Bad(`${where}.secret: not 32 hex digits`);
  return s;
}
function room(o: Obj, where: string): string {
  const r = readRoomCode(str(o, 'room', 16, where));
  if (!r) throw new Bad(`${where}.room: not a room code (4–8 of ${ROOM_ALPHABET})`);
  return r;
}
/** A nickname as kept: control characters out, spaces folded, at most MAX_NICK characters. */
export function cleanNick(text: string): string {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: control characters are what it removes
  return [...text.replace(/[\u0000-\u001f\u007f-\u009f\u2028\u2029]/g, ' ').replace(/\s+/g, ' ')]
    .slice(0, MAX_NICK)
    .join('')
    .trim();
}

/** Model units a point answer may lie within (far beyond any figure: the figure is 0…100). */
const FAR = 1e6;

function response(v: unknown): ExerciseResponse {
  const w = 'answer';
  if (!isObj(v)) throw new Bad(`${w}: not an object`);
  const kind = v.kind;
  if (kind === 'where') {
    only(v, ['kind', 'x', 'y'], w);
    return { kind, x: num(v, 'x', w, -FAR, FAR), y: num(v, 'y', w, -FAR, FAR) };
  }
  if (kind === 'sign') {
    only(v, ['kind', 'sign'], w);
    const sign = v.sign;
    if (sign !== 1 && sign !== -1) throw new Bad(`${w}.sign: not 1 or -1`);
    return { kind, sign };
  }
  if (kind === 'segment') {
    only(v, ['kind', 'segment'], w);
    return { kind, segment: int(v, 'segment', w, 0, 10_000) };
  }
  if (kind === 'distance') {
    only(v, ['kind', 'value'], w);
    return { kind, value: num(v, 'value', w, -FAR, FAR) };
  }
  if (kind === 'degree' || kind === 'spacing') {
    only(v, ['kind', 'choice'], w);
    const choice = str(v, 'choice', 16, w);
    if (!EXERCISE_CHOICES[kind].includes(choice))
      throw new Bad(`${w}.choice: not ${EXERCISE_CHOICES[kind].join(', ')}`);
    return { kind, choice };
  }
  throw new Bad(`${w}.kind: not where, sign, segment, distance, degree or spacing`);
}

/**
 * Reads one frame a page sent: JSON of one of ClientMessage's shapes, every field of the right type
 * and size and no other field, at most MAX_MESSAGE bytes. Otherwise says which field is wrong.
 */
export function readClientMessage(text: string): ReadResult {
  // Each UTF-16 unit is at most 3 bytes of UTF-8: most frames are judged without encoding them.
  if (text.length * 3 > MAX_MESSAGE && new TextEncoder().encode(text).length > MAX_MESSAGE)
    return { ok: false, error: `the message is longer than ${MAX_MESSAGE} bytes` };
  let v: unknown;
  try {
    v = JSON.parse(text);
  } catch {
    return { ok: false, error: 'the message is not JSON' };
  }
  try {
    return { ok: true, message: read(v) };
  } catch (e) {
    if (e instanceof Bad) return { ok: false, error: e.message };
    throw e;
  }
}

function read(v: unknown): ClientMessage {
  if (!isObj(v)) throw new Bad('message: not an object');
  const type = v.type;
  const w = typeof type === 'string' ? type.slice(0, 20) : 'message';
  switch (type) {
    case 'join': {
      if (v.role === 'teacher') {
        only(v, ['type', 'room', 'role', 'secret'], w);
        return { type, role: 'teacher', room: room(v, w), secret: secret(v, w) };
      }
      if (v.role !== 'student') throw new Bad('join.role: not student or teacher');
      only(v, ['type', 'room', 'role', 'student', 'nick'], w);
      const student = str(v, 'student', 64, w);
      if (!HEX32.test(student)) throw new Bad('join.student: not 32 hex digits');
      const nick = v.nick === undefined ? '' : cleanNick(str(v, 'nick', 200, w));
      return { type, role: 'student', room: room(v, w), student, nick };
    }
    case 'nick':
      only(v, ['type', 'nick'], w);
      return { type, nick: cleanNick(str(v, 'nick', 200, w)) };
    case 'answer': {
      only(v, ['type', 'question', 'answer', 'scale'], w);
      const scale = v.scale === undefined ? 0 : num(v, 'scale', w, 0, 1000);
      return {
        type,
        question: int(v, 'question', w, 0, 1000),
        answer: response(v.answer),
        scale,
      };
    }
    case 'set': {
      only(v, ['type', 'set', 'secret'], w);
      const set = str(v, 'set', 64, w);
      if (!/^[\w-]{1,64}$/.test(set)) throw new Bad('set.set: not a set id');
      return { type, set, secret: secret(v, w) };
    }
    case 'next':
    case 'reveal':
      only(v, ['type', 'secret'], w);
      return { type, secret: secret(v, w) };
    case 'ping':
      only(v, ['type'], w);
      return { type };
    default:
      throw new Bad(
        `message.type: ${typeof type === 'string' ? `"${type.slice(0, 20)}" is` : 'is'} not join, nick, answer, set, next, reveal or ping`,
      );
  }
}

/** The wire's truth of an answer computed from the model. */
export function truthOf(a: ExerciseAnswer): RoomTruth {
  if (a.kind === 'where') return { kind: 'where', point: [a.after[0], a.after[1]] };
  if (a.kind === 'sign') return { kind: 'sign', sign: a.sign };
  if (a.kind === 'segment') return { kind: 'segment', segment: a.segment };
  if (a.kind === 'distance') return { kind: 'distance', value: a.ratio };
  return { kind: a.kind, choice: a.choice };
}

/** One row of a room's results. */
export interface ResultRow {
  set: string;
  /** The question's number in its set, from 1. */
  question: number;
  kind: ExerciseKind;
  /** The anonymous student: s1, s2, … in the order they joined. */
  student: string;
  answer: ExerciseResponse;
  correct: boolean;
  /** When it was (last) sent, ms since 1970. */
  at: number;
}

/** An answer as one CSV cell: x y for a point, + or − for a sign, the choice, else the number. */
function answerCell(r: ExerciseResponse): string {
  if (r.kind === 'where') return `${r.x} ${r.y}`;
  if (r.kind === 'sign') return r.sign > 0 ? '+' : '-';
  if ('choice' in r) return r.choice;
  return String(r.kind === 'segment' ? r.segment : r.value);
}

/** A room's results as CSV (RFC 4180): one row per answer, a header first. */
export function formatResultsCsv(rows: readonly ResultRow[]): string {
  const cell = (s: string) => (/[",\r\n]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s);
  const lines = ['set,question,kind,student,answer,correct,time'];
  for (const r of rows)
    lines.push(
      [
        r.set,
        String(r.question),
        r.kind,
        r.student,
        answerCell(r.answer),
        r.correct ? '1' : '0',
        new Date(r.at).toISOString(),
      ]
        .map(cell)
        .join(','),
    );
  return `${lines.join('\r\n')}\r\n`;
}
