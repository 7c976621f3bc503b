import type { TeachMessages } from '../../i18n/index.ts';
import { EXERCISE_CHOICES, type LocalAsk } from '../../model/exerciseChoice.ts';
import type { ExerciseGrade, ExerciseResponse } from '../../model/exerciseGrade.ts';
import type { ExerciseKind } from '../../model/exercises.ts';
import type { End } from '../../spline/index.ts';
import { el } from '../../view/dom.ts';
import { fixed, short } from '../../view/format.ts';
import { revealLines } from './revealText.ts';

type S = TeachMessages['exercise'];

/** What the panel asks of its owner: the student's choices. */
export interface ExercisePanelHandlers {
  start(id: string): void;
  leave(): void;
  reveal(): void;
  next(): void;
  /** The sign buttons: the student's choice, kept until the reveal. */
  sign(sign: 1 | -1): void;
  /** A choice question's radio buttons: the choice picked (EXERCISE_CHOICES), kept until the reveal. */
  choose(choice: string): void;
  /** Focus the guess marker on the figure. */
  focusGuess(): void;
}

/** A question as the panel shows it (texts from the owner's model, numbers already chosen). */
export interface QuestionView {
  setName: string;
  index: number;
  total: number;
  kind: ExerciseKind;
  curve: 'open' | 'closed';
  /** The open curve's end condition ('paper' for a closed one). */
  end: End;
  n: number;
  k: number;
  d: [number, number];
  /** The control point (where, sign) asked about. */
  i: number;
  /** The segments' paper numbers, first and last (segment questions). */
  segments: [number, number];
  /** The share of D_max a segment question asks below (0.04: "4 %"). */
  limit: number;
  /** A degree question asks for the most local degree or the least. */
  local: LocalAsk;
  /** The teacher's own words for this question, if any. */
  words?: string | undefined;
}

/**
 * The exercises' section: the set picker and Start button, then one question at a time with its
 * answer field (the guess marker lives on the figure), Reveal, the result with a short why, Next,
 * and the score. It draws into the document it is given and keeps no state but its fields.
 */
export class ExercisePanel {
  private readonly doc: Document;
  private readonly body: HTMLElement;
  private readonly scoreEl: HTMLElement;
  private readonly result: HTMLElement;
  private readonly alert: HTMLElement;
  private input: HTMLInputElement | null = null;
  private signButtons: HTMLButtonElement[] = [];
  private radios: HTMLInputElement[] = [];
  private guessButton: HTMLButtonElement | null = null;
  private revealButton: HTMLButtonElement | null = null;
  private nextButton: HTMLButtonElement | null = null;

  constructor(
    private readonly root: HTMLElement,
    private readonly strings: S,
    private readonly handlers: ExercisePanelHandlers,
  ) {
    this.doc = root.ownerDocument;
    root.setAttribute('data-testid', 'exercise');
    root.setAttribute('aria-labelledby', `${this.id('title')}`);
    const h = el(this.doc, 'h2', 'ks-exercise-title', strings.title);
    h.id = this.id('title');
    this.body = el(this.doc, 'div', 'ks-exercise-body');
    this.alert = el(this.doc, 'p', 'ks-exercise-alert');
    this.alert.setAttribute('role', 'alert');
    this.alert.setAttribute('data-testid', 'exercise-alert');
    this.result = el(this.doc, 'div', 'ks-exercise-result');
    this.result.setAttribute('aria-live', 'polite');
    this.result.setAttribute('data-testid', 'exercise-result');
    this.scoreEl = el(this.doc, 'p', 'ks-exercise-score');
    this.scoreEl.setAttribute('data-testid', 'exercise-score');
    this.scoreEl.setAttribute('aria-live', 'polite');
    root.append(h, this.body, this.alert, this.result, this.scoreEl);
  }

  private id(name: string): string {
    return `ks-exercise-${name}`;
  }

  private button(text: string, testid: string, fn: () => void): HTMLButtonElement {
    const b = el(this.doc, 'button', 'ks-exercise-button', text);
    b.type = 'button';
    b.setAttribute('data-testid', testid);
    b.addEventListener('click', fn);
    return b;
  }

  private reset(): void {
    this.body.replaceChildren();
    this.result.replaceChildren();
    this.alert.textContent = '';
    this.input = null;
    this.signButtons = [];
    this.radios = [];
    this.guessButton = null;
    this.revealButton = this.nextButton = null;
  }

  /** No exercise running: the intro, the set picker and Start. */
  showIdle(sets: readonly { id: string; name: string }[], chosen: string): void {
    this.reset();
    this.scoreEl.hidden = true;
    const S = this.strings;
    const label = el(this.doc, 'label', 'ks-exercise-label', S.setLabel);
    const select = el(this.doc, 'select', 'ks-exercise-set');
    select.id = this.id('set');
    select.setAttribute('data-testid', 'exercise-set');
    label.htmlFor = select.id;
    for (const s of sets) {
      const o = el(this.doc, 'option', '', s.name);
      o.value = s.id;
      o.selected = s.id === chosen;
      select.append(o);
    }
    const start = this.button(S.start, 'exercise-start', () => this.handlers.start(select.value));
    const row = el(this.doc, 'p', 'ks-exercise-row');
    row.append(label, select, start);
    this.body.append(el(this.doc, 'p', 'ks-exercise-intro', S.intro), row);
  }

  /**
   * One question, unrevealed: what moves, what is asked, the answer field and Reveal. In a room
   * of the live classroom (`room`), a student's Send in place of Reveal and Leave, and on the
   * teacher's projector the question alone; no score in either.
   */
  showQuestion(
    q: QuestionView,
    score: { correct: number; total: number },
    room: 'student' | 'teacher' | null = null,
  ): void {
    this.reset();
    const S = this.strings;
    const head = el(this.doc, 'p', 'ks-exercise-progress', S.progress(q.setName, q.index, q.total));
    const move = el(
      this.doc,
      'p',
      'ks-exercise-move',
      S.move(q.curve, q.n, q.k, short(q.d[0]), short(q.d[1]), q.end),
    );
    const ask = el(this.doc, 'p', 'ks-exercise-ask');
    ask.id = this.id('ask');
    ask.textContent =
      q.kind === 'where'
        ? S.ask.where(q.i)
        : q.kind === 'sign'
          ? S.ask.sign(q.i)
          : q.kind === 'segment'
            ? S.ask.segment(
                q.k,
                q.curve === 'closed' && q.k === q.n ? 0 : q.k + 1,
                fixed(100 * q.limit, 0),
              )
            : q.kind === 'distance'
              ? S.ask.distance(q.k)
              : q.kind === 'degree'
                ? S.ask.degree(q.local)
                : S.ask.spacing(q.k);
    const answer = el(this.doc, 'div', 'ks-exercise-answer');
    if (q.kind === 'where') {
      this.guessButton = this.button(S.focusGuess, 'exercise-focus-guess', () =>
        this.handlers.focusGuess(),
      );
      answer.append(this.guessButton);
    } else if (q.kind === 'sign') {
      const group = el(this.doc, 'div', 'ks-exercise-signs');
      group.setAttribute('role', 'group');
      group.setAttribute('aria-label', S.signLabel);
      group.setAttribute('data-testid', 'exercise-answer');
      for (const [sign, text, id] of [
        [1, S.plus, 'exercise-sign-plus'],
        [-1, S.minus, 'exercise-sign-minus'],
      ] as const) {
        const b = this.button(text, id, () => {
          for (const o of this.signButtons) o.setAttribute('aria-pressed', String(o === b));
          this.alert.textContent = '';
          this.handlers.sign(sign);
        });
        b.setAttribute('aria-pressed', 'false');
        this.signButtons.push(b);
        group.append(b);
      }
      answer.append(group);
    } else if (q.kind === 'degree' || q.kind === 'spacing') {
      answer.append(this.choiceGroup(q.kind, ask.id));
    } else {
      const input = el(this.doc, 'input', 'ks-exercise-input');
      input.id = this.id('input');
      input.type = 'text';
      input.inputMode = q.kind === 'segment' ? 'numeric' : 'decimal';
      input.autocomplete = 'off';
      input.setAttribute('data-testid', 'exercise-answer');
      input.setAttribute('aria-describedby', ask.id);
      const label = el(
        this.doc,
        'label',
        'ks-exercise-label',
        q.kind === 'segment' ? S.segmentLabel(q.segments[0], q.segments[1]) : S.distanceLabel,
      );
      label.htmlFor = input.id;
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') {
          e.preventDefault();
          this.handlers.reveal();
        }
      });
      this.input = input;
      answer.append(label, input);
    }
    this.revealButton = room
      ? this.button(S.room.send, 'room-send', () => this.handlers.reveal())
      : this.button(S.reveal, 'exercise-reveal', () => this.handlers.reveal());
    const buttons = el(this.doc, 'p', 'ks-exercise-row');
    buttons.append(this.revealButton);
    if (!room) buttons.append(this.button(S.leave, 'exercise-leave', () => this.handlers.leave()));
    this.body.append(head);
    // The teacher's own words (text, never markup), between the heading and the move.
    if (q.words) {
      const words = el(this.doc, 'p', 'ks-exercise-words', q.words);
      words.setAttribute('data-testid', 'exercise-words');
      this.body.append(words);
    }
    if (room === 'teacher') this.body.append(move, ask);
    else this.body.append(move, ask, answer, buttons);
    if (room) this.scoreEl.hidden = true;
    else this.setScore(score);
  }

  /**
   * A choice question's radio group (a fieldset: its legend names it, arrow keys move between the
   * choices, Enter reveals). Every choice is drawn alike and none is checked: nothing in the
   * document says which is the answer, which the part computes and keeps to itself.
   */
  private choiceGroup(kind: 'degree' | 'spacing', askId: string): HTMLElement {
    const S = this.strings;
    const group = el(this.doc, 'fieldset', 'ks-exercise-choices');
    group.setAttribute('data-testid', 'exercise-answer');
    group.setAttribute('aria-describedby', askId);
    group.append(el(this.doc, 'legend', 'ks-exercise-label', S.choiceLabel[kind]));
    for (const choice of EXERCISE_CHOICES[kind]) {
      const label = el(this.doc, 'label', 'ks-exercise-choice');
      const input = el(this.doc, 'input', '');
      input.type = 'radio';
      input.name = this.id(`choice-${kind}`);
      input.value = choice;
      input.setAttribute('data-testid', `exercise-choice-${choice}`);
      input.addEventListener('change', () => {
        if (!input.checked) return;
        this.alert.textContent = '';
        this.handlers.choose(choice);
      });
      input.addEventListener('keydown', (e) => {
        if (e.key === 'Enter') {
          e.preventDefault();
          this.handlers.reveal();
        }
      });
      label.append(input, el(this.doc, 'span', '', S.choices[kind](choice)));
      this.radios.push(input);
      group.append(label);
    }
    return group;
  }

  /** After the reveal: the true choice's row marked (hook exercise-choice-true), beside the one picked. */
  markChoice(choice: string): void {
    for (const input of this.radios) {
      if (input.value !== choice) continue;
      const row = input.closest('label')!;
      row.classList.add('ks-exercise-choice-true');
      row.setAttribute('data-testid', 'exercise-choice-true');
      row.append(el(this.doc, 'span', 'ks-exercise-choice-mark', this.strings.theAnswer));
    }
  }

  /** No question open in the room: `text` says what the room waits for. */
  showWaiting(text: string): void {
    this.reset();
    this.scoreEl.hidden = true;
    const p = el(this.doc, 'p', 'ks-exercise-intro', text);
    p.setAttribute('data-testid', 'room-waiting');
    this.body.append(p);
  }

  /** A quiet line under the answer (the room kept the answer sent). */
  note(text: string): void {
    this.alert.textContent = '';
    const p = el(this.doc, 'p', 'ks-exercise-detail', text);
    p.setAttribute('data-testid', 'room-sent');
    this.result.replaceChildren(p);
  }

  /** The room's reveal without an answer to grade: `verdict` (none on the projector), the truth, the why. */
  showTruth(verdict: string | null, truth: string, why: string): void {
    this.alert.textContent = '';
    const lines = [verdict, truth, why]
      .filter((t): t is string => t !== null)
      .map((t, j) =>
        el(this.doc, 'p', j === 0 && verdict ? 'ks-exercise-wrong' : 'ks-exercise-detail', t),
      );
    lines[verdict ? 1 : 0]?.setAttribute('data-testid', 'exercise-error');
    this.result.replaceChildren(...lines);
    if (this.input) this.input.readOnly = true;
    for (const b of this.signButtons) b.disabled = true;
    for (const r of this.radios) r.disabled = true;
    if (this.revealButton) this.revealButton.disabled = true;
  }

  /** The text in the number field (segment and distance questions), or null. */
  inputText(): string | null {
    return this.input ? this.input.value : null;
  }

  /** Shows an answer given before (a question revealed before a re-mount) in its field or button. */
  showAnswer(r: ExerciseResponse): void {
    if ('choice' in r) for (const input of this.radios) input.checked = input.value === r.choice;
    else if (r.kind === 'sign')
      for (const [j, b] of this.signButtons.entries())
        b.setAttribute('aria-pressed', String((j === 0 ? 1 : -1) === r.sign));
    else if (this.input && this.input.value.trim() === '')
      this.input.value = String(
        r.kind === 'segment' ? r.segment : r.kind === 'distance' ? r.value : '',
      );
  }

  /** Says what is wrong with the answer given (it stays in its field). */
  say(text: string): void {
    this.alert.textContent = text;
  }

  /** The answer revealed: right or wrong, the error in numbers, the why; Next (or the score). */
  showResult(
    grade: ExerciseGrade,
    label: string,
    last: boolean,
    score: { correct: number; total: number },
    /** Offer Next (a room's teacher paces it instead: no Next, no score). */
    next = true,
  ): void {
    const S = this.strings;
    const lines = revealLines(grade, label, S);
    this.alert.textContent = '';
    const verdict = el(
      this.doc,
      'p',
      grade.correct ? 'ks-exercise-right' : 'ks-exercise-wrong',
      lines[0],
    );
    verdict.setAttribute('data-testid', 'exercise-verdict');
    verdict.setAttribute('data-correct', String(grade.correct));
    const detail = el(this.doc, 'p', 'ks-exercise-detail', lines[1]);
    detail.setAttribute('data-testid', 'exercise-error');
    detail.setAttribute('data-error', String(grade.error));
    if (grade.relative !== null) detail.setAttribute('data-relative', String(grade.relative));
    const why = el(this.doc, 'p', 'ks-exercise-why', lines[2]);
    this.result.replaceChildren(verdict, detail, why);
    if (this.input) this.input.readOnly = true;
    for (const b of this.signButtons) b.disabled = true;
    for (const r of this.radios) r.disabled = true;
    if ('choice' in grade.answer) this.markChoice(grade.answer.choice);
    if (this.revealButton) this.revealButton.disabled = true;
    if (!next) return;
    this.nextButton = this.button(last ? S.finish : S.next, 'exercise-next', () =>
      this.handlers.next(),
    );
    this.revealButton?.after(this.nextButton);
    this.nextButton.focus();
    this.setScore(score);
  }

  /** The set is done: the score, Start again and Leave. */
  showDone(score: { correct: number; total: number }, again: () => void): void {
    this.reset();
    const S = this.strings;
    const row = el(this.doc, 'p', 'ks-exercise-row');
    const restart = this.button(S.again, 'exercise-again', again);
    row.append(
      restart,
      this.button(S.leave, 'exercise-leave', () => this.handlers.leave()),
    );
    this.body.append(
      el(this.doc, 'p', 'ks-exercise-done', S.done(score.correct, score.total)),
      row,
    );
    this.setScore(score);
    restart.focus();
  }

  /** The score line (hook exercise-score, data-correct / data-total). */
  setScore(score: { correct: number; total: number }): void {
    this.scoreEl.hidden = false;
    this.scoreEl.textContent = this.strings.score(score.correct, score.total);
    this.scoreEl.setAttribute('data-correct', String(score.correct));
    this.scoreEl.setAttribute('data-total', String(score.total));
  }

  /**
   * Focuses the question's own field or first button (after Next), without scrolling: the owner
   * brings the figure and the question into view together.
   */
  focusAnswer(): void {
    (this.input ?? this.signButtons[0] ?? this.radios[0] ?? this.guessButton)?.focus({
      preventScroll: true,
    });
  }

  /** The question's part of the section (what moves, what is asked, the answer, the buttons). */
  get question(): HTMLElement {
    return this.body;
  }

  /** A segment picked on the figure goes into the number field (not once revealed). */
  pick(segment: number): void {
    if (!this.input || this.input.readOnly) return;
    this.input.value = String(segment);
    this.alert.textContent = '';
  }

  destroy(): void {
    this.root.replaceChildren();
  }
}
