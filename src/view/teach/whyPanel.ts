import { enTeach, type TeachMessages } from '../../i18n/index.ts';
import type { Model } from '../../model/model.ts';
import {
  eliminationStage,
  WHY_MATRIX_MAX_N,
  WHY_R,
  WHY_STEPS,
  type WhyNumbers,
  whyNumbers,
} from '../../model/why.ts';
import { type MathWriter, mathWriter } from './mathml.ts';

type Strings = TeachMessages['why'];

/** What the panel needs from the page: where the step goes, Fig. 3, and the window's timers. */
export interface WhyPanelOptions {
  strings?: Strings;
  /** The step to open on (1 … WHY_STEPS). */
  step: number;
  /** Every change of step made here (the page writes it into the link). */
  onStep(step: number): void;
  /** Loads the paper's Fig. 3 (a closed curve), from step 4 on an open curve. */
  onFig3(): void;
  /** Whether the person asked for reduced motion (no animation then). */
  reducedMotion(): boolean;
}

/** A value as shown: fixed digits and a true minus sign. */
const fx = (v: number, digits = 6) => v.toFixed(digits).replace('-', '−');
/** A small value in scientific notation (3 significant figures). */
const sci = (v: number) =>
  v === 0 ? '0' : v.toExponential(2).replaceAll('-', '−').replace('e+', 'e');
/** Subscript digits, for a′₁₁ and the like in prose. */
const subs = (i: number) => String(i).replace(/\d/g, (d) => '₀₁₂₃₄₅₆₇₈₉'[Number(d)]!);

/** Milliseconds between two elimination steps while playing. */
const PLAY_MS = 900;

/**
 * The "Why √3 and 2 − √3?" panel (issue 12 §1): a derivation in WHY_STEPS steps, one shown at a
 * time (Previous/Next, a step list with aria-current, ←/→ on the focused panel), each with its
 * formulas and the current curve's numbers from model/why.ts. Step 2 plays the forward
 * elimination on the matrix for n ≤ WHY_MATRIX_MAX_N. Draws into `container`'s document.
 */
export class WhyPanel {
  private readonly doc: Document;
  private readonly s: Strings;
  private readonly M: MathWriter;
  private readonly root: HTMLElement;
  private readonly tabs: HTMLButtonElement[] = [];
  private readonly sections: HTMLElement[] = [];
  private readonly live: HTMLElement[] = [];
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly position: HTMLElement;
  private readonly move: HTMLElement;
  private step: number;
  private numbers: WhyNumbers | null = null;
  private stage = 0;
  private stageKey = '';
  private timer: number | null = null;

  constructor(
    container: HTMLElement,
    private readonly options: WhyPanelOptions,
  ) {
    this.doc = container.ownerDocument;
    this.s = options.strings ?? enTeach.why;
    this.M = mathWriter(this.doc);
    this.step = clampStep(options.step);
    const s = this.s;
    const root = this.add(container, 'div', 'ks-why');
    root.setAttribute('data-testid', 'why');
    root.tabIndex = 0;
    root.setAttribute('role', 'group');
    root.setAttribute('aria-labelledby', 'ks-why-title');
    this.root = root;
    const h = this.add(root, 'h2', 'ks-why-title', s.title);
    h.id = 'ks-why-title';
    this.add(root, 'p', 'ks-why-intro', s.intro);
    const nav = this.add(root, 'nav', 'ks-why-nav');
    nav.setAttribute('aria-label', s.steps);
    const list = this.add(nav, 'ol', 'ks-why-list');
    s.stepNames.forEach((name, j) => {
      const b = this.add(this.add(list, 'li'), 'button', 'ks-why-tab', name);
      b.type = 'button';
      b.setAttribute('data-testid', `why-tab-${j + 1}`);
      b.addEventListener('click', () => this.go(j + 1));
      this.tabs.push(b);
    });
    this.position = this.add(root, 'p', 'ks-why-position');
    this.position.setAttribute('aria-live', 'polite');
    this.position.setAttribute('data-testid', 'why-position');
    for (let j = 1; j <= WHY_STEPS; j++) {
      const sec = this.add(root, 'section', 'ks-why-step');
      sec.setAttribute('data-testid', `why-step-${j}`);
      sec.setAttribute('aria-labelledby', `ks-why-h${j}`);
      const h3 = this.add(sec, 'h3', 'ks-why-h', `${j}. ${s.stepNames[j - 1]}`);
      h3.id = `ks-why-h${j}`;
      this.sections.push(sec);
    }
    this.move = this.buildStep1();
    this.buildStep2();
    this.buildStep3();
    this.buildStep4();
    const bar = this.add(root, 'div', 'ks-why-buttons');
    this.prev = this.add(bar, 'button', 'ks-why-prev', `← ${s.previous}`);
    this.next = this.add(bar, 'button', 'ks-why-next', `${s.next} →`);
    this.prev.type = this.next.type = 'button';
    this.prev.setAttribute('data-testid', 'why-prev');
    this.next.setAttribute('data-testid', 'why-next');
    this.prev.addEventListener('click', () => this.go(this.step - 1));
    this.next.addEventListener('click', () => this.go(this.step + 1));
    this.add(root, 'p', 'ks-why-keys', s.keys);
    root.addEventListener('keydown', (e) => this.onKey(e));
    this.show();
  }

  /** Recomputes every number from the current model and redraws the live parts. */
  render(model: Model): void {
    const w = whyNumbers(model);
    this.numbers = w;
    const key = `${w.n}:${w.elimination?.k}`;
    if (key !== this.stageKey) {
      this.stageKey = key;
      this.stage = 0;
      this.stop();
    }
    this.drawStep1(w);
    this.drawStep2(w);
    this.drawStep3(w);
    this.drawStep4(w);
    this.frame(model);
  }

  /** A drag frame: only the move line changes (m does not depend on ΔP). */
  frame(model: Model): void {
    const w = this.numbers;
    const show = w !== null && model.mode === 'knot' && model.k !== null;
    this.move.hidden = !show;
    if (!show) return;
    const dp = Math.hypot(model.d[0], model.d[1]);
    this.move.textContent = this.s.s1Move(fx(dp, 2), fx(Math.abs(w.mk) * dp, 2));
    this.move.setAttribute('data-value', String(Math.abs(w.mk) * dp));
  }

  /** Moves to step `s` (from the link: does not call onStep). */
  setStep(s: number): void {
    this.step = clampStep(s);
    this.show();
  }

  /** The step shown. */
  current(): number {
    return this.step;
  }

  destroy(): void {
    this.stop();
    this.root.remove();
  }

  // ---------------------------------------------------------------------------------------------

  private go(s: number): void {
    const to = clampStep(s);
    if (to === this.step) return;
    this.step = to;
    this.show();
    this.options.onStep(to);
  }

  private onKey(e: KeyboardEvent): void {
    const from = e.target as Element | null;
    if (from?.closest?.('input, select, textarea, .ks-why-matrix-box')) return;
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if (e.key === 'ArrowRight') this.go(this.step + 1);
    else if (e.key === 'ArrowLeft') this.go(this.step - 1);
    else return;
    e.preventDefault();
  }

  private show(): void {
    this.sections.forEach((sec, j) => {
      sec.hidden = j + 1 !== this.step;
    });
    this.tabs.forEach((b, j) => {
      if (j + 1 === this.step) b.setAttribute('aria-current', 'step');
      else b.removeAttribute('aria-current');
    });
    this.prev.disabled = this.step === 1;
    this.next.disabled = this.step === WHY_STEPS;
    this.position.textContent = this.s.position(
      this.step,
      WHY_STEPS,
      this.s.stepNames[this.step - 1]!,
    );
    if (this.step !== 2) this.stop();
  }

  private add<K extends keyof HTMLElementTagNameMap>(
    parent: Element,
    tag: K,
    cls?: string,
    text?: string,
  ): HTMLElementTagNameMap[K] {
    const e = this.doc.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    parent.append(e);
    return e;
  }

  private formula(parent: Element, ...parts: (Element | string | number)[]): void {
    const box = this.add(parent, 'div', 'ks-why-math ks-math');
    box.append(this.M.math(parts, true));
  }

  /** A table with a caption, a header row and rows of cells (strings or [text, testid, value]). */
  private table(
    parent: Element,
    caption: string,
    head: string[],
    rows: (string | [string, string, number])[][],
    rowHooks?: [string, number][],
  ): HTMLTableElement {
    const t = this.add(parent, 'table', 'ks-why-table');
    this.add(t, 'caption', undefined, caption);
    const hr = this.add(this.add(t, 'thead'), 'tr');
    for (const h of head) this.add(hr, 'th', undefined, h).setAttribute('scope', 'col');
    const body = this.add(t, 'tbody');
    rows.forEach((r, j) => {
      const tr = this.add(body, 'tr');
      const hook = rowHooks?.[j];
      if (hook) {
        tr.setAttribute('data-testid', hook[0]);
        tr.setAttribute('data-value', String(hook[1]));
      }
      r.forEach((c, ci) => {
        const cell = this.add(tr, ci === 0 ? 'th' : 'td');
        if (ci === 0) cell.setAttribute('scope', 'row');
        if (typeof c === 'string') cell.textContent = c;
        else {
          cell.textContent = c[0];
          cell.setAttribute('data-testid', c[1]);
          cell.setAttribute('data-value', String(c[2]));
        }
      });
    });
    return t;
  }

  // Step 1 ----------------------------------------------------------------------------------------

  private buildStep1(): HTMLElement {
    const { M, s } = this;
    const sec = this.sections[0]!;
    this.add(sec, 'p', undefined, s.s1Rows);
    const dq = (i: string) => M.sub('ΔQ', i);
    this.formula(
      sec,
      dq('i−1'),
      '+4',
      dq('i'),
      '+',
      dq('i+1'),
      '=0',
      M.op('\u2003'),
      M.text('(i ≠ k)'),
    );
    this.add(sec, 'p', undefined, s.s1Try);
    this.formula(sec, M.sup('r', 2), '+4r+1=0', M.op('⇒'), 'r=−2', M.op('±'), M.sqrt('3'));
    this.add(sec, 'p', undefined, s.s1Root);
    this.add(sec, 'p', undefined, s.s1Centre);
    this.formula(
      sec,
      M.sub('m', 'k'),
      '(4+2r)=6',
      M.op('⇒'),
      M.sub('m', 'k'),
      '=',
      M.frac('6', M.row('2', M.sqrt('3'))),
      '=',
      M.sqrt('3'),
    );
    this.live.push(this.add(sec, 'div', 'ks-why-live'));
    const move = this.add(sec, 'p', 'ks-why-move');
    move.setAttribute('data-testid', 'why-move');
    return move;
  }

  private drawStep1(w: WhyNumbers): void {
    const box = this.live[0]!;
    box.replaceChildren();
    this.head(box, w);
    this.table(
      box,
      this.s.s1Ratios,
      [this.s.indexCol, this.s.ratioCol, this.s.vsR],
      w.ratios.map((r) => [
        `${r.i} / ${r.from}`,
        [fx(r.ratio), `why-ratio-${r.i}`, r.ratio],
        sci(r.ratio - WHY_R),
      ]),
    );
    const p = this.add(
      box,
      'p',
      'ks-why-mk',
      this.s.s1Mk(fx(w.mk), fx(w.mkLimit), sci(w.mk - w.mkLimit)),
    );
    p.setAttribute('data-testid', 'why-mk');
    p.setAttribute('data-value', String(w.mk));
  }

  private head(box: Element, w: WhyNumbers): void {
    const s = this.s;
    this.add(box, 'p', 'ks-why-head', s.head(w.curve, w.n, w.k));
    if (w.assumedK) this.add(box, 'p', 'ks-why-note', s.assumedK(w.k));
    if (w.otherEnds) this.add(box, 'p', 'ks-why-note', s.otherEnds);
  }

  // Step 2 ----------------------------------------------------------------------------------------

  private buildStep2(): void {
    const { M, s } = this;
    const sec = this.sections[1]!;
    this.add(sec, 'p', undefined, s.s2Intro);
    const a = (i: string) => M.sub('a′', i);
    const b = (i: string) => M.sub('b', i);
    this.formula(
      sec,
      a('11'),
      '=5,',
      M.op('\u2003'),
      a('ii'),
      '=4−',
      M.frac(b('i−1'), b('i')),
      ',',
      M.op('\u2003'),
      a('n−1,n−1'),
      '=5−',
      M.frac(b('n−2'), b('n−1')),
    );
    this.add(sec, 'p', undefined, s.s2B);
    this.formula(sec, b('i'), '=4', b('i−1'), '−', b('i−2'));
    this.live.push(this.add(sec, 'div', 'ks-why-live'));
  }

  private drawStep2(w: WhyNumbers): void {
    const { M, s } = this;
    const box = this.live[1]!;
    box.replaceChildren();
    this.table(
      box,
      s.bCaption,
      ['i', ...w.b.map((_, j) => String(j + 1))],
      [['bᵢ', ...w.b.map((v, j): [string, string, number] => [String(v), `b-${j + 1}`, v])]],
    );
    this.add(box, 'p', undefined, s.s2Footnote);
    this.table(
      box,
      s.footnoteCaption,
      ['i', s.ratioB, s.relError],
      w.footnote.map((f) => [String(f.i), fx(f.ratio), sci(f.error)]),
      w.footnote.map((f) => [`footnote-${f.i}`, f.error]),
    );
    const f4 = w.footnote.find((f) => f.i === 4)!;
    const f5 = w.footnote.find((f) => f.i === 5)!;
    const why = this.add(
      box,
      'p',
      undefined,
      s.s2Why(sci(f4.error), (f4.error / f5.error).toFixed(1)),
    );
    why.setAttribute('data-testid', 'why-fold');
    why.setAttribute('data-value', String(f4.error / f5.error));
    const e = w.elimination;
    if (!e) {
      this.add(box, 'p', 'ks-why-note', s.noOpen);
      return;
    }
    if (w.curve === 'closed') this.add(box, 'p', 'ks-why-note', s.openOfClosed(e.n, e.k));
    else this.head(box, w);
    // The pivots: the first rows and the last (a long curve's middle rows are all 2 + √3).
    const size = e.pivots.length;
    const shown = size <= 10 ? e.pivots.map((_, j) => j) : [0, 1, 2, 3, 4, 5, 6, 7, size - 1];
    this.table(
      box,
      s.pivotsCaption,
      ['i', s.pivotCol, s.paperCol, s.relError],
      shown.map((j) => [
        String(j + 1),
        [fx(e.pivots[j]!), `why-pivot-${j + 1}`, e.pivots[j]!],
        fx(e.approx[j]!),
        sci(Math.abs(e.approx[j]! / e.pivots[j]! - 1)),
      ]),
    );
    this.add(box, 'p', undefined, s.s2Rhs);
    this.formula(
      box,
      M.sub('ΔP′', 'i'),
      M.op('≈'),
      M.sup(M.row('(', M.sqrt('3'), '−2)'), 'i−k'),
      M.sub('ΔP', 'k'),
      M.op('\u2003'),
      M.text('(i ≥ k)'),
    );
    this.add(box, 'p', 'ks-why-erratum', s.s2Erratum);
    const below: number[] = [];
    for (let i = e.k + 1; i <= Math.min(size, e.k + 4); i++) below.push(i);
    this.table(
      box,
      s.s2RhsCheck,
      ['i', 'ΔP′ᵢ / ΔP′ᵢ₋₁', s.vsR],
      below.map((i) => {
        const q = e.rhs[i - 1]! / e.rhs[i - 2]!;
        return [String(i), [fx(q), `why-rhs-${i}`, q], sci(q - WHY_R)];
      }),
    );
    if (e.n > WHY_MATRIX_MAX_N) {
      this.add(box, 'p', 'ks-why-note', s.matrixTooBig(e.n, WHY_MATRIX_MAX_N));
      return;
    }
    this.matrix(box, e.n, e.k);
  }

  /** The elimination on the matrix, with its controls; the stage survives renders of one n and k. */
  private matrix(box: Element, n: number, k: number): void {
    const s = this.s;
    const last = n - 2;
    const wrap = this.add(box, 'div', 'ks-why-elim');
    const controls = this.add(wrap, 'div', 'ks-why-elim-controls');
    const back = this.add(controls, 'button', 'ks-why-stage-back', `◀ ${s.stepBack}`);
    const on = this.add(controls, 'button', 'ks-why-stage-on', `${s.stepOn} ▶`);
    back.type = on.type = 'button';
    back.setAttribute('data-testid', 'why-stage-back');
    on.setAttribute('data-testid', 'why-stage-on');
    let play: HTMLButtonElement | null = null;
    if (this.options.reducedMotion()) this.add(controls, 'p', 'ks-why-note', s.reduced);
    else {
      play = this.add(controls, 'button', 'ks-why-play', s.play);
      play.type = 'button';
      play.setAttribute('data-testid', 'why-play');
      play.setAttribute('aria-pressed', 'false');
    }
    const label = this.add(wrap, 'p', 'ks-why-stage');
    label.setAttribute('aria-live', 'polite');
    label.setAttribute('data-testid', 'why-stage');
    const scroller = this.add(wrap, 'div', 'ks-why-matrix-box');
    scroller.tabIndex = 0;
    const caption = s.matrixCaption(n, k);
    scroller.setAttribute('role', 'region');
    scroller.setAttribute('aria-label', caption);
    const t = this.add(scroller, 'table', 'ks-why-matrix');
    this.add(t, 'caption', undefined, caption);
    const size = n - 1;
    const hr = this.add(this.add(t, 'thead'), 'tr');
    this.add(hr, 'td');
    for (let c = 1; c <= size; c++)
      this.add(hr, 'th', undefined, `Q${subs(c)}`).setAttribute('scope', 'col');
    this.add(hr, 'th', 'ks-why-rhs', '6ΔP').setAttribute('scope', 'col');
    const body = this.add(t, 'tbody');
    const cells: HTMLElement[][] = [];
    const rows: HTMLElement[] = [];
    for (let r = 0; r < size; r++) {
      const tr = this.add(body, 'tr');
      tr.setAttribute('data-testid', `why-row-${r + 1}`);
      this.add(tr, 'th', undefined, String(r + 1)).setAttribute('scope', 'row');
      rows.push(tr);
      cells.push(
        Array.from({ length: size + 1 }, (_, c) =>
          this.add(tr, 'td', c === size ? 'ks-why-rhs' : undefined),
        ),
      );
    }
    const draw = () => {
      const m = eliminationStage(n, k, this.stage);
      m.forEach((row, r) => {
        row.forEach((v, c) => {
          const cell = cells[r]![c]!;
          cell.textContent = v === 0 ? '0' : Number.isInteger(v) ? String(v) : fx(v, 4);
          cell.classList.toggle('ks-why-zero', v === 0);
          cell.classList.toggle('ks-why-diag', c === r && r < this.stage + 1);
          if (c === r) cell.setAttribute('data-value', String(v));
        });
      });
      rows.forEach((tr, r) => {
        tr.classList.toggle('ks-why-pivot-row', this.stage > 0 && r === this.stage - 1);
        tr.classList.toggle('ks-why-target-row', this.stage > 0 && r === this.stage);
      });
      label.textContent = s.stage(this.stage, last, `a′${subs(this.stage)}${subs(this.stage)}`);
      label.setAttribute('data-value', String(this.stage));
      back.disabled = this.stage === 0;
      on.disabled = this.stage === last;
      if (play) {
        const playing = this.timer !== null;
        play.textContent = playing ? s.pause : s.play;
        play.setAttribute('aria-pressed', String(playing));
      }
    };
    back.addEventListener('click', () => {
      this.stop();
      this.stage = Math.max(0, this.stage - 1);
      draw();
    });
    on.addEventListener('click', () => {
      this.stop();
      this.stage = Math.min(last, this.stage + 1);
      draw();
    });
    play?.addEventListener('click', () => {
      if (this.timer !== null) {
        this.stop();
        return draw();
      }
      if (this.stage === last) this.stage = 0;
      const win = this.doc.defaultView!;
      this.timer = win.setInterval(() => {
        if (this.stage >= last || this.options.reducedMotion()) this.stop();
        else this.stage += 1;
        if (this.stage >= last) this.stop();
        draw();
      }, PLAY_MS);
      draw();
    });
    this.redrawStage = draw;
    draw();
  }

  /** Redraws the elimination's current stage (set by matrix(); a no-op before). */
  private redrawStage: () => void = () => {};

  private stop(): void {
    if (this.timer === null) return;
    this.doc.defaultView?.clearInterval(this.timer);
    this.timer = null;
    this.redrawStage();
  }

  // Step 3 ----------------------------------------------------------------------------------------

  private buildStep3(): void {
    const { M, s } = this;
    const sec = this.sections[2]!;
    this.add(sec, 'p', undefined, s.s3Intro);
    this.formula(
      sec,
      M.sub('ΔQ', 'n−1'),
      '=',
      M.frac(M.row('6', M.sub('ΔP′', 'n−1')), M.sub('a′', 'n−1,n−1')),
      ',',
      M.op('\u2003'),
      M.sub('ΔQ', 'i'),
      '=',
      M.frac(M.row('6', M.sub('ΔP′', 'i'), '−', M.sub('ΔQ', 'i+1')), M.sub('a′', 'ii')),
    );
    this.add(sec, 'p', undefined, s.s3Closed);
    this.live.push(this.add(sec, 'div', 'ks-why-live'));
    this.add(sec, 'p', undefined, s.s3Ends);
    this.formula(
      sec,
      M.table([
        [
          M.text('k = 1'),
          M.row(M.sub('m', '1'), M.op('≈'), M.frac('90', '71'), M.op('→'), '3−', M.sqrt('3')),
        ],
        [
          M.text('k = 2'),
          M.row(
            M.sub('m', '2'),
            M.op('≈'),
            M.frac('120', '71'),
            M.op('→'),
            M.sqrt('3'),
            '−(2',
            M.sqrt('3'),
            '−3)',
            M.sup(M.row('(2−', M.sqrt('3'), ')'), '2'),
          ),
        ],
      ]),
    );
    this.live.push(this.add(sec, 'div', 'ks-why-live'));
  }

  private drawStep3(w: WhyNumbers): void {
    const s = this.s;
    const box = this.live[2]!;
    box.replaceChildren();
    const e = w.elimination;
    if (!e) this.add(box, 'p', 'ks-why-note', s.noOpen);
    else {
      if (w.curve === 'closed') this.add(box, 'p', 'ks-why-note', s.openOfClosed(e.n, e.k));
      const exact = w.curve === 'open' ? w.m : null;
      const lo = Math.max(0, e.k - 5);
      const hi = Math.min(e.n, e.k + 5);
      const rows: (string | [string, string, number])[][] = [];
      for (let i = lo; i <= hi; i++) {
        const ex = exact ? exact[i]! : e.back[i]!;
        const form = w.paper ? w.paper[i]! : null;
        rows.push([
          String(i),
          [fx(e.back[i]!), `why-back-${i}`, e.back[i]!],
          fx(ex),
          form === null ? '—' : fx(form),
          form === null ? '—' : sci(form - ex),
        ]);
      }
      this.table(box, s.s3Caption, ['i', s.backCol, s.exactCol, s.formCol, s.diffCol], rows);
      if (!w.paper && w.curve === 'open') this.add(box, 'p', 'ks-why-note', s.s3NoForm);
    }
    const ends = this.live[3]!;
    ends.replaceChildren();
    if (!w.ends) return;
    const S3 = Math.sqrt(3);
    const lim1 = 3 - S3;
    const lim2 = S3 - (2 * S3 - 3) * (2 - S3) ** 2;
    this.table(
      ends,
      s.endsCaption,
      [s.endCol, s.printedCol, s.hereCol(w.n), s.limitCol],
      [
        ['1', `90/71 = ${fx(90 / 71)}`, [fx(w.ends.m1), 'why-end-1', w.ends.m1], fx(lim1)],
        ['2', `120/71 = ${fx(120 / 71)}`, [fx(w.ends.m2), 'why-end-2', w.ends.m2], fx(lim2)],
      ],
    );
  }

  // Step 4 ----------------------------------------------------------------------------------------

  private buildStep4(): void {
    const { M, s } = this;
    const sec = this.sections[3]!;
    this.add(sec, 'p', undefined, s.s4Intro);
    this.formula(
      sec,
      M.row(
        '(',
        M.table([
          ['4', '1', '', '1'],
          ['1', '4', M.op('⋱'), ''],
          ['', M.op('⋱'), M.op('⋱'), '1'],
          ['1', '', '1', '4'],
        ]),
        ')',
      ),
    );
    this.add(sec, 'p', undefined, s.s4R);
    this.formula(
      sec,
      M.sub('R', 'i'),
      '=',
      M.frac(M.sqrt('3'), '6'),
      '{',
      M.sup(M.row('(2+', M.sqrt('3'), ')'), 'i'),
      '−',
      M.sup(M.row('(2−', M.sqrt('3'), ')'), 'i'),
      '}',
    );
    this.live.push(this.add(sec, 'div', 'ks-why-live'));
    this.add(sec, 'p', undefined, s.s4Mk);
    this.formula(
      sec,
      M.sub('m', 'k'),
      '=',
      M.frac(M.row('3', M.sub('R', 'n+1')), M.sub('c', '6')),
      ',',
      M.op('\u2003'),
      M.sub('c', '6'),
      '=2',
      M.sub('R', 'n+1'),
      '−',
      M.sub('R', 'n'),
      '+',
      M.sup('(−1)', 'n'),
    );
    this.add(sec, 'p', undefined, s.s4Sym);
    this.formula(sec, M.sub('m', 'k+j'), '=', M.sub('m', 'k−j'));
    this.live.push(this.add(sec, 'div', 'ks-why-live'));
  }

  private drawStep4(w: WhyNumbers): void {
    const s = this.s;
    const rbox = this.live[4]!;
    rbox.replaceChildren();
    this.table(
      rbox,
      'Rᵢ',
      ['i', ...w.R.map((_, j) => String(j + 1))],
      [
        [
          'Rᵢ',
          ...w.R.map((v, j): [string, string, number] => [
            String(Number(v.toFixed(6))),
            `why-R-${j + 1}`,
            v,
          ]),
        ],
      ],
    );
    const box = this.live[5]!;
    box.replaceChildren();
    this.head(box, w);
    const open = w.openPairs;
    const head = [s.jCol, s.plusCol, s.minusCol, s.differenceCol];
    if (open) head.push(`${s.openCol}: ${s.differenceCol}`);
    this.table(
      box,
      `${s.symCaption} (${s.closedCol(w.n)})`,
      head,
      w.closedPairs.map((p, j) => {
        const row: (string | [string, string, number])[] = [
          String(p.j),
          [fx(p.plus), `why-plus-${p.j}`, p.plus],
          [fx(p.minus), `why-minus-${p.j}`, p.minus],
          sci(p.plus - p.minus),
        ];
        const o = open?.[j];
        if (open)
          row.push(o ? [sci(o.plus - o.minus), `why-open-diff-${p.j}`, o.plus - o.minus] : '—');
        return row;
      }),
    );
    if (w.curve === 'closed') {
      const p = this.add(box, 'p', undefined, s.s4Here(fx(w.mk)));
      p.setAttribute('data-testid', 'why-closed-mk');
      p.setAttribute('data-value', String(w.mk));
      return;
    }
    const middle = (open ?? []).every((o) => Math.abs(o.plus - o.minus) < 1e-12);
    this.add(box, 'p', undefined, s.s4Open(w.n, w.k, middle));
    const b = this.add(box, 'button', 'ks-why-fig3', s.fig3);
    b.type = 'button';
    b.setAttribute('data-testid', 'why-fig3');
    b.addEventListener('click', () => this.options.onFig3());
  }
}

function clampStep(s: number): number {
  return Number.isInteger(s) && s >= 1 && s <= WHY_STEPS ? s : 1;
}
