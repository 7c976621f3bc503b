// The SCORM 1.2 glue of the launch page (dist/knotshift-scorm.zip's index.html), inlined by
// scripts/scorm.ts as a classic script: no imports, nothing of the element's bundle. It finds the
// LMS's API object (SCORM 1.2 RTE §3.3: window.parent up to the top, then window.opener and its
// parents), and reports the exercise part's own events (embed.html's knotshift:exercise messages)
// as cmi.core.score.raw/min/max (per cent, 0–100, the scale of the mastery score) and
// cmi.core.lesson_status, committing after each question and finishing when the page is left.
// Without an LMS the page works as it is and says that the score is not being recorded.

/** The part of the SCORM 1.2 API this page calls (every value is a string). */
interface Scorm12 {
  LMSInitialize(arg: ''): string | boolean;
  LMSFinish(arg: ''): string | boolean;
  LMSGetValue(key: string): string;
  LMSSetValue(key: string, value: string): string | boolean;
  LMSCommit(arg: ''): string | boolean;
}

/** What scripts/scorm.ts writes into the page: the frame's URL, the mastery, the sentences. */
interface ScormConfig {
  mastery: number | null;
  words: { recorded: string; notRecorded: string; noConnection: string };
}

type WithApi = Window & { API?: Scorm12 };

/** The nearest window up the parent chain (at most 10 steps) that has an `API` object. */
function findIn(start: Window | null): Scorm12 | null {
  let win = start as WithApi | null;
  for (let i = 0; win && i <= 10; i++) {
    try {
      if (win.API) return win.API;
    } catch {
      return null; // a window of another origin: the search stops there
    }
    if (win.parent === win) break;
    win = win.parent as WithApi;
  }
  return null;
}

/** The standard search: this window and its parents, then the opener and its parents. */
export function findApi(win: Window): Scorm12 | null {
  return findIn(win) ?? findIn(win.opener as Window | null);
}

/** SCORM 1.2's CMITimespan: HHHH:MM:SS.SS. */
function timespan(ms: number): string {
  const s = ms / 1000;
  const h = Math.floor(s / 3600);
  const m = Math.floor((s % 3600) / 60);
  const sec = (s % 60).toFixed(2).padStart(5, '0');
  return `${String(h).padStart(4, '0')}:${String(m).padStart(2, '0')}:${sec}`;
}

/** Runs the launch page: `frame` is embed.html's iframe, `status` the line that says what is recorded. */
export function startScorm(win: Window, frame: HTMLIFrameElement, status: HTMLElement): void {
  const config = JSON.parse(
    win.document.getElementById('knotshift-scorm')!.textContent ?? '{}',
  ) as ScormConfig;
  const api = findApi(win);
  const ok = (r: string | boolean) => r === true || r === 'true';
  const live = api !== null && ok(api.LMSInitialize(''));
  status.textContent = !api
    ? config.words.notRecorded
    : live
      ? config.words.recorded
      : config.words.noConnection;
  const started = Date.now();
  let mastery = config.mastery;
  if (live) {
    // The LMS's own mastery score (from the manifest, or set by the teacher there) comes first.
    const lms = api.LMSGetValue('cmi.student_data.mastery_score');
    if (lms !== '' && Number.isFinite(Number(lms))) mastery = Number(lms);
    const was = api.LMSGetValue('cmi.core.lesson_status');
    if (was === 'not attempted' || was === '')
      api.LMSSetValue('cmi.core.lesson_status', 'incomplete');
    api.LMSCommit('');
  }
  let finished = false;
  const finish = () => {
    if (!live || finished) return;
    finished = true;
    api.LMSSetValue('cmi.core.session_time', timespan(Date.now() - started));
    api.LMSSetValue('cmi.core.exit', '');
    api.LMSCommit('');
    api.LMSFinish('');
  };
  win.addEventListener('pagehide', finish);
  win.addEventListener('beforeunload', finish);

  win.addEventListener('message', (event: MessageEvent) => {
    const d = event.data as {
      type?: unknown;
      height?: unknown;
      score?: { correct: number; total: number };
      of?: number;
      done?: boolean;
    } | null;
    if (event.source !== frame.contentWindow || !d || typeof d !== 'object') return;
    if (d.type === 'knotshift:resize' && typeof d.height === 'number')
      frame.style.height = `${Math.ceil(d.height)}px`;
    if (d.type !== 'knotshift:exercise' || !live || finished || !d.score || !d.of) return;
    // Per cent of the set's questions answered right, the scale of the mastery score.
    const raw = Math.round((10000 * d.score.correct) / d.of) / 100;
    api.LMSSetValue('cmi.core.score.min', '0');
    api.LMSSetValue('cmi.core.score.max', '100');
    api.LMSSetValue('cmi.core.score.raw', String(raw));
    // The last question's reveal ends the set for the gradebook (a student may close the page
    // before the score screen); the end itself (done) says it again.
    if (d.done || (d as { question?: number }).question === d.of)
      api.LMSSetValue(
        'cmi.core.lesson_status',
        mastery === null ? 'completed' : raw >= mastery ? 'passed' : 'failed',
      );
    api.LMSCommit('');
  });
}
