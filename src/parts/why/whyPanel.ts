import { enTeach } from '../../i18n/teach/en.ts';
import type { Model } from '../../model/model.ts';
import { WHY_STEPS, type WhyNumbers, whyNumbers } from '../../model/why.ts';
import { type WhyStep, type WhyStrings, whyKit } from './kit.ts';
import { WhyMatrix } from './matrix.ts';
import { buildStep1, type WhyStep1 } from './step1.ts';
import { buildStep2 } from './step2.ts';
import { buildStep3 } from './step3.ts';
import { buildStep4 } from './step4.ts';

/** What the panel needs from the page: where the step goes, Fig. 3, and the window's timers. */
export interface WhyPanelOptions {
  strings?: WhyStrings;
  /** The step to open on (1 … WHY_STEPS). */
  step: number;
  /** Every change of step made here (the page writes it into the link). */
  onStep(step: number): void;
  /** Loads the paper's Fig. 3 (a closed curve), from step 4 on an open curve. */
  onFig3(): void;
  /** Whether the person asked for reduced motion (no animation then). */
  reducedMotion(): boolean;
}

/**
 * The "Why √3 and 2 − √3?" panel: a derivation in WHY_STEPS steps, one shown at a
 * time (Previous/Next, a step list with aria-current, ←/→ on the focused panel), each with its
 * formulas and the current curve's numbers from model/why.ts. Step 2 plays the forward
 * elimination on the matrix for n ≤ WHY_MATRIX_MAX_N. Draws into `container`'s document.
 * Each step's content is built in why/stepN.ts; this file is the shell around them.
 */
export class WhyPanel {
  private readonly s: WhyStrings;
  private readonly root: HTMLElement;
  private readonly tabs: HTMLButtonElement[] = [];
  private readonly sections: HTMLElement[] = [];
  private readonly prev: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly position: HTMLElement;
  private readonly matrix: WhyMatrix;
  private readonly step1: WhyStep1;
  /** Steps 1 … WHY_STEPS in order, for render. */
  private readonly steps: WhyStep[];
  private step: number;
  private numbers: WhyNumbers | null = null;

  constructor(
    container: HTMLElement,
    private readonly options: WhyPanelOptions,
  ) {
    this.s = options.strings ?? enTeach.why;
    const kit = whyKit(container.ownerDocument, this.s);
    this.step = clampStep(options.step);
    const s = this.s;
    const root = kit.add(container, 'div', 'ks-why');
    root.setAttribute('data-testid', 'why');
    root.tabIndex = 0;
    root.setAttribute('role', 'group');
    root.setAttribute('aria-labelledby', 'ks-why-title');
    this.root = root;
    const h = kit.add(root, 'h2', 'ks-why-title', s.title);
    h.id = 'ks-why-title';
    kit.add(root, 'p', 'ks-why-intro', s.intro);
    const nav = kit.add(root, 'nav', 'ks-why-nav');
    nav.setAttribute('aria-label', s.steps);
    const list = kit.add(nav, 'ol', 'ks-why-list');
    s.stepNames.forEach((name, j) => {
      const b = kit.add(kit.add(list, 'li'), 'button', 'ks-why-tab', name);
      b.type = 'button';
      b.setAttribute('data-testid', `why-tab-${j + 1}`);
      b.addEventListener('click', () => this.go(j + 1));
      this.tabs.push(b);
    });
    this.position = kit.add(root, 'p', 'ks-why-position');
    this.position.setAttribute('aria-live', 'polite');
    this.position.setAttribute('data-testid', 'why-position');
    for (let j = 1; j <= WHY_STEPS; j++) {
      const sec = kit.add(root, 'section', 'ks-why-step');
      sec.setAttribute('data-testid', `why-step-${j}`);
      sec.setAttribute('aria-labelledby', `ks-why-h${j}`);
      const h3 = kit.add(sec, 'h3', 'ks-why-h', `${j}. ${s.stepNames[j - 1]}`);
      h3.id = `ks-why-h${j}`;
      this.sections.push(sec);
    }
    // A closure, not the bare method: the option is called on `options`, as the page wrote it.
    this.matrix = new WhyMatrix(kit, () => this.options.reducedMotion());
    const sec = this.sections;
    this.step1 = buildStep1(kit, sec[0]!);
    this.steps = [
      this.step1,
      buildStep2(kit, sec[1]!, this.matrix),
      buildStep3(kit, sec[2]!),
      buildStep4(kit, sec[3]!, () => this.options.onFig3()),
    ];
    const bar = kit.add(root, 'div', 'ks-why-buttons');
    this.prev = kit.add(bar, 'button', 'ks-why-prev', `← ${s.previous}`);
    this.next = kit.add(bar, 'button', 'ks-why-next', `${s.next} →`);
    this.prev.type = this.next.type = 'button';
    this.prev.setAttribute('data-testid', 'why-prev');
    this.next.setAttribute('data-testid', 'why-next');
    this.prev.addEventListener('click', () => this.go(this.step - 1));
    this.next.addEventListener('click', () => this.go(this.step + 1));
    kit.add(root, 'p', 'ks-why-keys', s.keys);
    root.addEventListener('keydown', (e) => this.onKey(e));
    this.show();
  }

  /** Recomputes every number from the current model and redraws the live parts. */
  render(model: Model): void {
    const w = whyNumbers(model);
    this.numbers = w;
    this.matrix.follow(w);
    for (const step of this.steps) step.draw(w);
    this.frame(model);
  }

  /** A drag frame: only the move line changes (m does not depend on ΔP). */
  frame(model: Model): void {
    this.step1.frame(model, this.numbers);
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

  /** Stops the elimination's timer and removes the panel. */
  destroy(): void {
    this.matrix.stop();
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
    if (this.step !== 2) this.matrix.stop();
  }
}

/** A step from the link or a button, as a valid step (1 when it is not one). */
function clampStep(s: number): number {
  return Number.isInteger(s) && s >= 1 && s <= WHY_STEPS ? s : 1;
}
