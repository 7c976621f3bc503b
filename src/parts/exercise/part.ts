import { readExerciseSet, setText } from '../../formats/exerciseSet.ts';
import type { TeachMessages } from '../../i18n/index.ts';
import type { KnotShiftExerciseDetail } from '../../model/exerciseEvent.ts';
import {
  type ExerciseAnswer,
  type ExerciseGrade,
  type ExerciseResponse,
  exerciseAnswer,
  gradeExercise,
  SEGMENT_LIMIT,
} from '../../model/exerciseGrade.ts';
import {
  EXERCISE_REMOTE,
  type ExerciseRemote,
  type ExerciseRemoteView,
  type RemoteQuestion,
} from '../../model/exerciseRemote.ts';
import {
  EXERCISE_SET_FILES,
  type ExerciseQuestion,
  type ExerciseSet,
  questionState,
} from '../../model/exercises.ts';
import { buildModel, type Model, unsolvable } from '../../model/model.ts';
import { presetState } from '../../model/presets.ts';
import { type AppState, sameState } from '../../model/state.ts';
import { segmentCount } from '../../spline/index.ts';
import { fixed } from '../../view/format.ts';
import type { Part, PartHost } from '../part.ts';
import { ClassCloud } from './classCloud.ts';
import { ExercisePanel } from './exercisePanel.ts';
import { GuessMarker } from './guessMarker.ts';
import { bringIntoView } from './intoView.ts';
import { revealLines } from './revealText.ts';
import { SegmentNumbers } from './segmentNumbers.ts';

/** The class on the widget's root while a question is open: exercise.css hides the answer's traces. */
export const EXERCISE_OPEN = 'ks-exercise-open';

/** The class on the widget's root while a set runs: its section stands beside the figure. */
export const EXERCISE_RUN = 'ks-exercise-run';

/**
 * Where a set stands, in host.keep, so a remount (a language switch) goes on where it was. `result`
 * is question `index`'s once revealed (counted in the score), so a new mounting shows it revealed
 * instead of asking, and counting, it again; `index` = the set's length: the set is done.
 */
interface Progress {
  set: ExerciseSet;
  index: number;
  correct: number;
  total: number;
  result: { response: ExerciseResponse; grade: ExerciseGrade } | null;
}
/** Where host.keep holds the set's progress. */
const KEPT = 'exercise';

/** An open question: its state, model and answer (computed from the model, never stored). */
interface Open {
  question: ExerciseQuestion;
  state: AppState;
  model: Model;
  answer: ExerciseAnswer;
  sign: 1 | -1 | null;
  /** A choice question's choice picked so far (EXERCISE_CHOICES), kept until the reveal. */
  choice: string | null;
  revealed: boolean;
}

/** A question's state and answer, or null when it does not fit (a bad setup, no such point). */
function prepare(question: ExerciseQuestion): Omit<Open, 'sign' | 'choice' | 'revealed'> | null {
  const state = questionState(question);
  if (!state || unsolvable(state) !== null) return null;
  const model = buildModel(state);
  const answer = exerciseAnswer(question.kind, model, question.limit, question.local);
  return answer && { question, state, model, answer };
}

/** The response that is the answer itself (to read the reveal's lines for the truth alone). */
function truthResponse(a: ExerciseAnswer): ExerciseResponse {
  if (a.kind === 'where') return { kind: 'where', x: a.after[0], y: a.after[1] };
  if (a.kind === 'sign') return { kind: 'sign', sign: a.sign };
  if (a.kind === 'segment') return { kind: 'segment', segment: a.segment };
  if (a.kind === 'distance') return { kind: 'distance', value: a.ratio };
  return { kind: a.kind, choice: a.choice };
}

/** The student's answer and the model's, as `knotshift-exercise` carries them. */
function values(
  a: ExerciseAnswer,
  r: ExerciseResponse,
): Pick<KnotShiftExerciseDetail, 'answer' | 'truth'> {
  if (a.kind === 'where' && r.kind === 'where') return { answer: [r.x, r.y], truth: [...a.after] };
  if (a.kind === 'sign' && r.kind === 'sign') return { answer: r.sign, truth: a.sign };
  if (a.kind === 'segment' && r.kind === 'segment') return { answer: r.segment, truth: a.segment };
  if (a.kind === 'distance' && r.kind === 'distance') return { answer: r.value, truth: a.ratio };
  // A degree as the number it is (2, 3, 5); the spacing's "stays" or "varies" as text.
  if (a.kind === 'degree' && r.kind === 'degree')
    return { answer: Number(r.choice), truth: Number(a.choice) };
  if (a.kind === 'spacing' && r.kind === 'spacing') return { answer: r.choice, truth: a.choice };
  return { answer: null, truth: null };
}

/**
 * Predict, then reveal: the `exercise` part. A set (`exercise=ID`) runs its questions in turn:
 * each loads its move into the widget with the answer hidden, takes the student's answer (the
 * guess marker on the figure, ± buttons or a number), and reveals the answer on the figure with
 * the error in numbers and a why. The score stays in this widget (host.keep survives a remount);
 * each reveal and the set's end go to host.exercised (the element's `knotshift-exercise`).
 */
export const createExercisePart = (
  host: PartHost,
  slots: ReadonlyMap<string, HTMLElement>,
  strings: TeachMessages['exercise'],
): Part => {
  const root = slots.get('exercise')!;
  const current = host.params;
  // A teacher's set is given by exercise-set / exercise-src, not by exercise=: only a built-in
  // set's id goes into the link or the attribute.
  const change = (id: string | null) =>
    host.setParams({ exercise: id !== null && id === teacher?.id ? null : id });
  const keep = {
    get: () => (host.keep.get(KEPT) as Progress | undefined) ?? null,
    set: (p: Progress | null) => host.keep.set(KEPT, p),
  };
  const widget = host.layout.lower.closest<HTMLElement>('.ks-app') ?? host.layout.lower;
  /** A teacher's set (exercise-set, exercise-src) once read, offered first and started at once. */
  let teacher: ExerciseSet | null = null;
  const builtIn = EXERCISE_SET_FILES.map((f) => ({
    id: f.id!,
    name: strings.sets[f.id!] ?? f.id!,
  }));
  const names = () =>
    (teacher ? [{ id: teacher.id, name: teacher.title ?? teacher.id }] : []).concat(builtIn);
  const nameOf = (set: ExerciseSet) => set.title ?? strings.sets[set.id] ?? set.id;
  /** The set of this id: the teacher's, else a built-in one read through the same reader. */
  const exerciseSet = (id: string): ExerciseSet | null => {
    if (teacher?.id === id) return teacher;
    const file = EXERCISE_SET_FILES.find((f) => f.id === id);
    const r = file && readExerciseSet(file, strings.file);
    if (!r?.ok) return null;
    // A built-in set is named in the reader's language (strings.sets), not by its file's title.
    const { title: _, ...set } = r.set;
    return set;
  };
  let progress: Progress | null = null;
  let open: Open | null = null;
  // A room of the live classroom (docs/classroom.md) asks its questions here instead of a set.
  const remote = (host.keep.get(EXERCISE_REMOTE) as ExerciseRemote | undefined) ?? null;
  /** The room's question now shown. */
  let remoteAt: RemoteQuestion | null = null;
  const submit = () => (remote ? send() : reveal());
  const marker = host.figure
    ? new GuessMarker(
        host.figure.element,
        host.figure.scene,
        { marker: strings.marker, truth: strings.truth },
        { submit },
      )
    : null;
  const cloud =
    host.figure && remote ? new ClassCloud(host.figure.element, host.figure.scene) : null;
  // The segment question's numbers on the figure; a tap on one puts it in the answer field.
  const numbers = host.figure
    ? new SegmentNumbers(host.figure.element, host.figure.scene, {
        pick: (segment) => panel.pick(segment),
      })
    : null;
  const panel = new ExercisePanel(root, strings, {
    start: (id) => {
      change(id);
      begin(id);
      // The section moved beside the figure, which takes the focus from the Start button.
      panel.focusAnswer();
      intoView();
    },
    leave: () => {
      stop();
      change(null);
    },
    reveal: submit,
    next: () => next(),
    sign: (s) => {
      if (open) open.sign = s;
    },
    choose: (c) => {
      if (open) open.choice = c;
    },
    focusGuess: () => marker?.element.focus(),
  });
  // While a question is open the state is held: every control that would change the hidden move
  // or start from the moved curve (Keep this move, the curve, the drag mode, the knot count, the
  // edits, Undo / Redo, a preset, the exports that carry the move out) is off, and a key or a
  // gesture that tries one is refused with this sentence (Controller.hold, the toolbar's lock).
  // The reveal, leaving and the end of the set give them back (Next holds them again).
  const hide = (on: boolean) => {
    widget.classList.toggle(EXERCISE_OPEN, on);
    const reason = on ? strings.locked : null;
    if (host.controller.held === reason) return;
    host.controller.hold(reason);
    if (building) host.win.queueMicrotask(() => alive && host.render());
    else host.render();
  };
  /** The figure and the question in view together (Start, Next), as far as the window allows. */
  const intoView = () => {
    const box = host.layout.figure;
    if (box && open) bringIntoView(host.win, box, panel.question);
  };
  // While a set runs the section leaves its slot for the figure's side (the tables' column, or
  // right under the figure in one column), so the question, the figure it is answered on and the
  // result are in one screen; a comment keeps its place in the slots for when the set is left.
  const home = root.ownerDocument.createComment('exercise');
  root.after(home);
  const run = (on: boolean) => {
    widget.classList.toggle(EXERCISE_RUN, on);
    const box = host.layout.figure;
    const figurePanel = box?.closest<HTMLElement>('.ks-figure-panel');
    const main = figurePanel?.parentElement;
    if (!on) {
      if (home.previousSibling !== root) home.before(root);
    } else if (box && figurePanel && main) {
      // One column (the figure as wide as its row): right under the figure itself, above its
      // legend; two: the column beside the figure, where the tables were.
      // (The widget's body is the figure's row from 980 px: main is then display: contents.)
      // Measured on the figure's box: on a phone its panel is display: contents (app.css).
      const row = figurePanel.closest('.ks-body')?.clientWidth || widget.clientWidth;
      const single = box.offsetWidth >= row - 40;
      const after = single ? box : figurePanel;
      if (after.nextElementSibling !== root) after.after(root);
    }
  };
  const score = () => ({ correct: progress?.correct ?? 0, total: progress?.total ?? 0 });
  const label = strings.point;

  /** Loads a question's move; the Example menu names its preset when it is the preset itself. */
  const show = (o: Pick<Open, 'question' | 'state'>) => {
    const id = o.question.setup.preset ?? null;
    const preset = id && presetState(id);
    host.load(o.state, preset && sameState(preset, o.state) ? id : null);
  };

  /** A question as the panel shows it: question `i` (from 0) of `total` in the set `setName`. */
  function questionView(
    ready: Omit<Open, 'sign' | 'choice' | 'revealed'>,
    setName: string,
    i: number,
    total: number,
  ) {
    const a = ready.answer;
    const m = ready.model;
    const first = m.first;
    return {
      setName,
      index: i + 1,
      total,
      kind: a.kind,
      curve: m.curve,
      end: m.end,
      n: m.n,
      k: m.k!,
      d: m.d,
      i: a.kind === 'where' || a.kind === 'sign' ? a.i : m.k!,
      segments: [first, first + segmentCount(m.n, m.curve) - 1] as [number, number],
      limit: a.kind === 'segment' ? a.limit : SEGMENT_LIMIT,
      local: a.kind === 'degree' ? a.local : ('most' as const),
      words: ready.question.words,
    };
  }

  /** Opens question `index` of the set (skipping those that do not fit); `load` false on a re-mount. */
  function ask(index: number, load = true): void {
    const p = progress!;
    let skipped: string | null = null;
    for (let i = index; i < p.set.questions.length; i++) {
      const ready = prepare(p.set.questions[i]!);
      if (!ready) {
        skipped ??= strings.noQuestion(nameOf(p.set), i + 1);
        continue;
      }
      if (p.index !== i) p.result = null;
      p.index = i;
      open = { ...ready, sign: null, choice: null, revealed: false };
      if (load || !sameState(host.controller.state, ready.state)) show(ready);
      run(true);
      hide(true);
      const a = ready.answer;
      const m = ready.model;
      panel.showQuestion(questionView(ready, nameOf(p.set), i, p.set.questions.length), score());
      if (skipped) panel.say(skipped);
      if (a.kind === 'where') marker?.show(a.before, label(a.i));
      else marker?.hide();
      if (a.kind === 'segment') numbers?.show(m);
      else numbers?.hide();
      // Revealed before this mounting (a language switch): shown as it was, not asked again.
      if (p.result) showRevealed(open, p.result.response, p.result.grade);
      return;
    }
    done();
  }

  function begin(id: string): void {
    const set = exerciseSet(id);
    if (!set) return;
    progress = { set, index: 0, correct: 0, total: 0, result: null };
    keep.set(progress);
    ask(0);
  }

  function stop(): void {
    progress = null;
    keep.set(null);
    open = null;
    hide(false);
    run(false);
    marker?.hide();
    numbers?.hide();
    panel.showIdle(names(), names()[0]?.id ?? '');
  }

  /** The set ended (after its last question; not again on a remount that resumes into it). */
  function done(tell = true): void {
    open = null;
    run(true);
    hide(false);
    marker?.hide();
    numbers?.hide();
    const p = progress!;
    p.index = p.set.questions.length;
    panel.showDone(score(), () => begin(p.set.id));
    const of = p.set.questions.length;
    if (tell) {
      const none = { kind: null, answer: null, truth: null, correct: null };
      host.exercised({ set: p.set.id, question: of, of, ...none, score: score(), done: true });
    }
  }

  /** The student's answer, or null after saying what is missing or wrong (the field keeps it). */
  function response(o: Open): ExerciseResponse | null {
    const a = o.answer;
    if (a.kind === 'where') {
      const v = marker?.value();
      // The ring starts on Q_{k+1} itself: revealing from there would grade no prediction.
      if (v && !marker!.moved) panel.say(strings.moveFirst);
      return v && marker!.moved ? { kind: 'where', x: v[0], y: v[1] } : null;
    }
    if (a.kind === 'sign') {
      if (o.sign === null) panel.say(strings.pickSign);
      return o.sign === null ? null : { kind: 'sign', sign: o.sign };
    }
    if (a.kind === 'degree' || a.kind === 'spacing') {
      if (o.choice === null) panel.say(strings.pickChoice);
      return o.choice === null ? null : { kind: a.kind, choice: o.choice };
    }
    // A Japanese IME types full-width digits and points (１．２７): NFKC makes them ASCII.
    const text = (panel.inputText() ?? '').normalize('NFKC').trim();
    if (a.kind === 'segment') {
      const first = o.model.first;
      const last = first + segmentCount(o.model.n, o.model.curve) - 1;
      const v = /^\d{1,6}$/.test(text) ? Number(text) : Number.NaN;
      if (v >= first && v <= last) return { kind: 'segment', segment: v };
      panel.say(strings.badSegment(text.slice(0, 30), first, last));
      return null;
    }
    // A decimal comma reads as a point (a Japanese or European keyboard's habit).
    const v = /^[+-]?(\d+([.,]\d*)?|[.,]\d+)$/.test(text)
      ? Number(text.replace(',', '.'))
      : Number.NaN;
    if (Number.isFinite(v)) return { kind: 'distance', value: v };
    panel.say(strings.badNumber(text.slice(0, 30)));
    return null;
  }

  function reveal(): void {
    const o = open;
    const p = progress;
    if (!o || !p || o.revealed) return;
    const r = response(o);
    if (!r) return;
    // The floor in screen pixels is the figure's scale as the guess was placed (before a reload).
    const scale = marker?.pxPerUnit() ?? 0;
    // The answer is the question's move: a state changed meanwhile (the comparison) is put back.
    if (!sameState(host.controller.state, o.state)) show(o);
    const grade = gradeExercise(o.answer, r, scale);
    p.total++;
    if (grade.correct) p.correct++;
    p.result = { response: r, grade };
    showRevealed(o, r, grade);
    host.exercised({
      set: p.set.id,
      question: p.index + 1,
      of: p.set.questions.length,
      kind: o.answer.kind,
      ...values(o.answer, r),
      correct: grade.correct,
      score: score(),
      done: false,
    });
  }

  /** The question revealed: its answer on the figure and the result (already in the score). */
  function showRevealed(o: Open, r: ExerciseResponse, grade: ExerciseGrade): void {
    const p = progress!;
    o.revealed = true;
    hide(false);
    numbers?.hide();
    if (o.answer.kind === 'where' && r.kind === 'where') {
      marker?.show([r.x, r.y], label(o.answer.i));
      marker?.reveal(o.answer.after);
    }
    panel.showAnswer(r);
    const last = p.index + 1 >= p.set.questions.length;
    const i = o.answer.kind === 'where' || o.answer.kind === 'sign' ? o.answer.i : 0;
    panel.showResult(grade, label(i), last, score());
  }

  function next(): void {
    if (!progress) return;
    ask(progress.index + 1);
    panel.focusAnswer();
    intoView();
  }

  // ---- The live classroom: a room's questions, paced by its teacher -----------------------------

  const R = strings.room;
  /** A room's set is a built-in one, named in the reader's language. */
  const roomSetName = (id: string) => strings.sets[id] ?? id;
  const sameQuestion = (a: RemoteQuestion | null, b: RemoteQuestion) =>
    a !== null && a.set === b.set && a.index === b.index;

  /** The room's question `q` open on the figure; `sent`, the student's answer kept already. */
  function askRemote(q: RemoteQuestion, sent: ExerciseResponse | null): void {
    const ready = prepare(q.question);
    remoteAt = q;
    if (!ready) {
      open = null;
      idleRemote(strings.noQuestion(roomSetName(q.set), q.index + 1));
      return;
    }
    open = {
      ...ready,
      sign: sent?.kind === 'sign' ? sent.sign : null,
      choice: sent && 'choice' in sent ? sent.choice : null,
      revealed: false,
    };
    if (!sameState(host.controller.state, ready.state)) show(ready);
    run(true);
    hide(true);
    const a = ready.answer;
    const role = remote!.role;
    panel.showQuestion(questionView(ready, roomSetName(q.set), q.index, q.total), score(), role);
    if (a.kind === 'where' && role === 'student')
      marker?.show(
        sent?.kind === 'where' ? [sent.x, sent.y] : a.before,
        label(a.i),
        sent?.kind === 'where',
      );
    else marker?.hide();
    if (a.kind === 'segment' && role === 'student') numbers?.show(ready.model);
    else numbers?.hide();
    cloud?.reveal(null);
    if (role === 'teacher' && a.kind !== 'where') cloud?.hide();
    if (sent) {
      panel.showAnswer(sent);
      panel.note(R.sent);
    }
  }

  /** No question open: the figure as it is, and why. */
  function idleRemote(text: string): void {
    open = null;
    hide(false);
    marker?.hide();
    numbers?.hide();
    cloud?.hide();
    panel.showWaiting(text);
  }

  /** The student's answer to the room (Send; a second send replaces the first until the reveal). */
  function send(): void {
    const o = open;
    if (!o || o.revealed || !remoteAt || remote?.role !== 'student') return;
    const r = response(o);
    if (!r) return;
    remote.send(remoteAt.index, r, marker?.pxPerUnit() ?? 0);
  }

  /** The room revealed question `q`: the truth on the figure, and the student's result. */
  function revealRemote(q: RemoteQuestion, sent: ExerciseResponse | null): void {
    if (!open || !sameQuestion(remoteAt, q) || open.revealed) askRemote(q, sent);
    const o = open;
    if (!o) return;
    o.revealed = true;
    hide(false);
    numbers?.hide();
    const a = o.answer;
    const i = a.kind === 'where' || a.kind === 'sign' ? a.i : 0;
    if (sent && sent.kind === a.kind && remote!.role === 'student') {
      const grade = gradeExercise(a, sent, marker?.pxPerUnit() ?? 0);
      if (a.kind === 'where' && sent.kind === 'where') {
        marker?.show([sent.x, sent.y], label(a.i), true);
        marker?.reveal(a.after);
      }
      panel.showAnswer(sent);
      panel.showResult(grade, label(i), true, score(), false);
      return;
    }
    // No answer of this student's (or the teacher's projector): the truth and its why.
    marker?.hide();
    if (a.kind === 'where') cloud?.reveal(a.after);
    const lines = revealLines(gradeExercise(a, truthResponse(a), 0), label(i), strings);
    const truth =
      a.kind === 'where'
        ? strings.truth(label(a.i), fixed(a.after[0], 2), fixed(a.after[1], 2))
        : a.kind === 'distance'
          ? R.distanceTruth(a.k, fixed(a.ratio, 4))
          : lines[1];
    panel.showTruth(remote!.role === 'student' ? R.unanswered : null, truth, lines[2]);
    if ('choice' in a) panel.markChoice(a.choice);
  }

  const remoteView: ExerciseRemoteView = {
    idle: (text) => {
      remoteAt = null;
      idleRemote(text);
    },
    ask: (q, sent) => {
      // The same question again (a reconnect): the answer being given stays as it is.
      if (open && !open.revealed && sameQuestion(remoteAt, q)) {
        if (sent) panel.note(R.sent);
        return;
      }
      askRemote(q, sent);
    },
    reveal: revealRemote,
    cloud: (points) => {
      if (open?.answer.kind === 'where') cloud?.show(points);
    },
  };

  // A set from the link (or the same set again after a language switch: where it stood).
  // A finished set resumes into its score, a revealed question into its result.
  let alive = true;
  let building = true;
  const kept = keep.get();
  /** Starts set `id` after the mount (its load is the widget's next render), keeping what the
   * link's reading said (a key given twice), which the load would clear. */
  const startSoon = (id: string) =>
    host.win.queueMicrotask(() => {
      if (!alive) return;
      const said = host.layout.alert.textContent ?? '';
      begin(id);
      if (said && !host.layout.alert.textContent) host.alert(said);
    });
  /**
   * A teacher's set, read and checked: started (or resumed, after a language switch), or its one
   * sentence in the section's alert line with the figure as it was. Warnings (a move asked twice)
   * go to the console, for the teacher: the set still runs.
   */
  const useTeacher = (text: string, resumeFrom: Progress | null) => {
    const r = readExerciseSet(setText(text), strings.file);
    if (!r.ok) {
      teacher = null;
      if (!progress) panel.showIdle(names(), names()[0]?.id ?? '');
      panel.say(r.error);
      return;
    }
    for (const w of r.warnings) console.warn(`knotshift: ${w}`);
    teacher = r.set;
    if (resumeFrom?.set.id === teacher.id) {
      progress = resumeFrom;
      if (resumeFrom.index < resumeFrom.set.questions.length) ask(resumeFrom.index, false);
      else done(false);
    } else {
      panel.showIdle(names(), teacher.id);
      startSoon(teacher.id);
    }
  };
  /** exercise-set, else exercise-src (fetched: the page's own origin only), else nothing. */
  const loadTeacher = (params: typeof current, resumeFrom: Progress | null): boolean => {
    if (params.set) {
      useTeacher(params.set, resumeFrom);
      return true;
    }
    if (!params.src) return false;
    const say = (text: string) => {
      if (!progress) panel.showIdle(names(), names()[0]?.id ?? '');
      panel.say(text);
    };
    const doc = root.ownerDocument;
    let url: URL;
    try {
      url = new URL(params.src, doc.baseURI);
    } catch {
      url = new URL('invalid:');
    }
    const shown = params.src.length > 60 ? `${params.src.slice(0, 60)}…` : params.src;
    if (url.origin !== host.win.location.origin) {
      say(strings.file.otherOrigin(shown));
      return true;
    }
    panel.showIdle(names(), names()[0]?.id ?? '');
    host.win
      .fetch(url, { credentials: 'same-origin' })
      .then(async (res) => {
        if (!res.ok) throw new Error(`HTTP ${res.status}`);
        return res.text();
      })
      .then(
        (text) => alive && useTeacher(text, resumeFrom),
        (e: unknown) => alive && say(strings.file.fetchFailed(shown, (e as Error).message)),
      );
    return true;
  };
  // The teacher's set as given at first (host.params is the host's, changed before follow()).
  let given = { set: current.set ?? null, src: current.src ?? null };
  const resume = current.exercise && kept?.set.id === current.exercise ? kept : null;
  if (remote) {
    panel.showWaiting(R.waiting);
    // After the mount, as a set from the link starts: the room's question is the next load.
    host.win.queueMicrotask(() => alive && remote.attach(remoteView));
  } else if (resume) {
    progress = resume;
    if (resume.index < resume.set.questions.length) ask(resume.index, false);
    else done(false);
  } else if (loadTeacher(current, kept)) {
    // started, resumed or refused in loadTeacher
  } else if (current.exercise) {
    panel.showIdle(names(), current.exercise);
    startSoon(current.exercise);
  } else panel.showIdle(names(), names()[0]?.id ?? '');
  building = false;

  const draw = () => {
    marker?.draw();
    numbers?.draw();
    cloud?.draw();
  };
  return {
    render: draw,
    drawn: draw,
    follow(link) {
      if (remote) return;
      if ((link.set ?? null) !== given.set || (link.src ?? null) !== given.src) {
        given = { set: link.set ?? null, src: link.src ?? null };
        teacher = null;
        if (progress && !link.exercise) stop();
        if (loadTeacher(link, null)) return;
      }
      if (link.exercise === (progress?.set.id ?? null)) return;
      if (link.exercise) begin(link.exercise);
      else if (!teacher || progress?.set.id !== teacher.id) stop();
    },
    destroy: () => {
      alive = false;
      remote?.detach(remoteView);
      cloud?.destroy();
      widget.classList.remove(EXERCISE_OPEN);
      host.controller.hold(null);
      run(false);
      home.remove();
      marker?.destroy();
      numbers?.destroy();
      panel.destroy();
    },
  };
};
