// The live classroom's words (docs/classroom.md): the teacher's page (classroom.html) and the
// student's bar above the figure (index.html#room=CODE). Both pages carry both languages; the
// element never loads these.

/** What the student's room bar says in each state (room-status, data-state). */
const status = {
  joining: (code: string) => `Joining room ${code}…`,
  waiting: (code: string) => `Room ${code}: waiting for your teacher.`,
  question: (i: number, total: number) =>
    `Question ${i} of ${total}: answer on the figure, then Send.`,
  sent: (i: number) => `Question ${i}: your answer is in. You can send another until the reveal.`,
  revealed: (i: number) => `Question ${i} revealed.`,
  closed: 'The set is over.',
};

/** A refusal from the server, by its code (the server's own detail is English, kept for the log). */
const errors = {
  'bad-message': 'The server could not read what this page sent.',
  'too-big': 'That was too long to send.',
  'too-fast': 'Too many messages at once: wait a moment.',
  forbidden: 'Only the room’s teacher can do that.',
  'no-room': 'There is no such room (it may have expired): check the code with your teacher.',
  'room-full': 'The room is full.',
  'not-joined': 'Not in the room yet: wait a moment.',
  'not-open': 'That question is not open any more.',
  'wrong-kind': 'That answer does not fit the open question.',
};

export const enClassroom = {
  status,
  errors,
  /** The student's bar. */
  roomLabel: (code: string) => `Live classroom, room ${code}`,
  nickLabel: 'Your name for the teacher (optional)',
  nickSave: 'Save name',
  nickSaved: 'Name saved: only your teacher sees it.',
  badRoom: (text: string) =>
    `“${text}” is not a room code: a room code is 4 to 8 capital letters and digits, like K7MQ3C.`,
  offline: 'The connection dropped: reconnecting…',
  pendingSend: 'Not connected: your answer goes as soon as the room is back.',
  /** The teacher's page. */
  title: 'knotshift — live classroom',
  heading: 'Live classroom',
  intro:
    'Start a room, let the class join from their phones, open the questions one by one and reveal each when the answers are in. Answers are kept on this server only.',
  start: 'Start a room',
  starting: 'Starting a room…',
  startFailed: (why: string) => `The room could not be started: ${why}`,
  codeLabel: 'Room code',
  joinAt: 'Join at',
  qrLabel: (url: string) => `QR code of the join address ${url}`,
  setLabel: 'Exercise set',
  useSet: 'Use this set',
  next: 'Open the next question',
  first: 'Open the first question',
  reveal: 'Reveal',
  export: 'Results (CSV)',
  newRoom: 'New room',
  joined: (n: number) => (n === 1 ? '1 student joined' : `${n} students joined`),
  answered: (n: number) => (n === 1 ? '1 answer' : `${n} answers`),
  correct: (c: number, n: number, percent: string) => `${c} of ${n} right (${percent} %)`,
  nobody: 'No answers yet.',
  nicks: 'Names given',
  phase: {
    none: 'No room yet.',
    waiting: 'Pick a set, then open the first question.',
    question: (i: number, total: number) => `Question ${i} of ${total} is open.`,
    revealed: (i: number, total: number) => `Question ${i} of ${total} is revealed.`,
    closed: 'The set is over: pick a set to go on, or export the results.',
  },
  gone: (code: string) => `Room ${code} is not on this server any more: start a new one.`,
  connecting: 'Connecting…',
  /** The class's answers, drawn beside the projector's figure. */
  chart: {
    where: (n: number) => `${n} guesses, drawn on the figure as a cloud.`,
    plus: '+',
    minus: '−',
    segment: (i: number) => `segment ${i}`,
    bin: (from: string, to: string) => `${from} to ${to}`,
    /** A choice question's bars (issue 27): a degree, or whether the ratio stays. */
    degree: (d: string) => `degree ${d}`,
    spacing: (c: string): string => (c === 'stays' ? 'stays −0.268' : 'varies'),
    truth: 'the answer',
    label: 'The class’s answers',
  },
};

export type ClassroomMessages = typeof enClassroom;
