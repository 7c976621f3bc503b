// The share dialog's authoring view (src/view/share/authoring.ts): a teacher makes an exercise set
// from the figure. Only its lazily loaded chunk carries these words, not the page's bundle.
import type { Curve } from '../../spline/index.ts';
import { subscript } from '../en.ts';

/** The kinds of question (src/model/exercises.ts's ExerciseKind). */
type Kind = 'where' | 'sign' | 'segment' | 'distance' | 'degree' | 'spacing';

/** The authoring view's strings, in English. */
export const enAuthor = {
  intro:
    'Each question asks about the figure and the move shown now. For the next one, close this dialog, move a knot and come back: a question on the same move as an earlier one is refused, because the earlier reveal would answer it.',
  current: (curve: Curve, count: number, k: number, dx: string, dy: string) =>
    `Now on the figure: ${curve === 'open' ? 'an open' : 'a closed'} curve of ${count} knots, knot P${subscript(k)} moved by (${dx}, ${dy}).`,
  noMove: 'Move a knot first: a question asks about the move shown on the figure.',
  controlMode:
    'A question asks about a moved knot: switch the figure from moving control points to moving knots, and move one.',
  setTitle: 'Title of the set',
  defaultTitle: 'My questions',
  mastery: 'Pass mark in per cent (optional, for a gradebook)',
  kind: 'Kind of question',
  kinds: {
    where: 'Where Qₖ₊₁ goes (a dragged guess)',
    sign: 'The sign of mₖ₊₂',
    segment: 'First segment with Dᵢ below 4 %',
    distance: 'How far Qₖ moves, per |ΔP|',
    degree: 'Which degree (2, 3, 5) is the most or least local',
    spacing: 'Does chord spacing keep the ratio −0.268',
  } as Record<Kind, string>,
  /** A question's kind, short, in the list. */
  shortKinds: {
    where: 'Where Qₖ₊₁ goes',
    sign: 'Sign of mₖ₊₂',
    segment: 'First segment below 4 %',
    distance: '|ΔQₖ| / |ΔP|',
    degree: 'Most or least local degree',
    spacing: 'Chord spacing’s ratio',
  } as Record<Kind, string>,
  words: 'Your words above the question (optional)',
  add: 'Add the question',
  added: (n: number) => `Question ${n} added.`,
  sameMove: (n: number, j: number) =>
    `Not added: question ${j} asks about this same move, so its reveal would answer question ${n}. Close this dialog, move a knot somewhere else, and add it then.`,
  refused: (why: string) => `Not added: ${why}`,
  list: 'The questions, in the order a student gets them',
  empty: 'No questions yet.',
  summary: (kind: string, curve: Curve, count: number, k: number, dx: string, dy: string) =>
    `${kind}: ${curve} curve of ${count} knots, P${subscript(k)} moved by (${dx}, ${dy})`,
  up: 'Up',
  down: 'Down',
  remove: 'Remove',
  upHelp: (i: number) => `Move question ${i} up`,
  downHelp: (i: number) => `Move question ${i} down`,
  removeHelp: (i: number) => `Remove question ${i}`,
  moved: (i: number, to: number) => `Question ${i} is now question ${to}.`,
  removed: (i: number) => `Question ${i} removed.`,
  preview: 'Preview as a student',
  previewTitle: 'The set as a student gets it',
  copyAs: 'Copy the set as',
  link: 'Link to this page, running the set',
  element: 'Element snippet',
  iframe: 'Iframe snippet',
  none: 'Add a question first.',
  json: 'Download the JSON file',
  scorm: 'Download the SCORM package',
  saved: (name: string) => `Saved ${name}.`,
  building: 'Building the SCORM package…',
  needsBuild:
    'The SCORM package holds this site’s embed.html as one self-contained file, which only the built site has: run npm run build and open the built page.',
  scormFailed: (why: string) => `The SCORM package could not be made (${why}).`,
};

/** The shape of the authoring view's strings in every language. */
export type AuthorMessages = typeof enAuthor;
