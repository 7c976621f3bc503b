// @vitest-environment happy-dom

import { describe, expect, it } from 'vitest';
import { pickLang } from '../../src/app/lang.ts';
import { parseLink } from '../../src/formats/link.ts';
import { parseStateJson, stateToJson } from '../../src/formats/stateFile.ts';
import {
  CATALOGUES,
  ERRATA_JA,
  enParts,
  ja,
  jaParts,
  joinSentences,
  PAGE_CATALOGUES,
  SHARE_CATALOGUES,
  TEACH_CATALOGUES,
} from '../../src/i18n/all.ts';
import { enAuthor } from '../../src/i18n/author/en.ts';
import { jaAuthor } from '../../src/i18n/author/ja.ts';
import { AUTHOR_OPEN } from '../../src/i18n/author/open.ts';
import { enDegreeFindings } from '../../src/i18n/degrees/en.ts';
import { jaDegreeFindings } from '../../src/i18n/degrees/ja.ts';
import { Controller, type Notice } from '../../src/model/controller.ts';
import { buildModel } from '../../src/model/model.ts';
import { presetState } from '../../src/model/presets.ts';
import { errata } from '../../src/spline/index.ts';
import { hasMath } from '../../src/view/math.ts';

/** The two catalogues, walked side by side. */
const EN = CATALOGUES.en;
const JA = CATALOGUES.ja;

/** Entries that are mathematics or numbers only, the same in every language. */
const NEUTRAL = new Set([
  'decayPlot.yTitle',
  'decayPlot.reference',
  'decayPlot.referenceExp',
  'decayPlot.k',
  'differencesPlot.yTitle',
  'differencesPlot.fourPercent',
  'differencesPlot.one',
  'findingsPanel.listSeparator',
  'findingsPanel.emptyList',
  'stateFile.move',
  // Names the end condition and the comparison curve keep in Japanese too.
  'ends.names.not-a-knot',
  'controls.ends.not-a-knot',
  'controls.compare',
  // The decay in the figure (issue 12 §3): a factor and a percentage.
  'teach.decay.factor',
  'teach.decay.percent',
  // The guessed point's name, Qᵢ′.
  'teach.exercise.point',
  // A measured ratio, mᵢ₊₁/mᵢ = −0.258 (the spacing question's reveal).
  'teach.exercise.ratioItem',
  // The authoring view's short name of a distance question: a formula alone.
  'author.shortKinds.distance',
]);

const model = buildModel(presetState('fig2')!);
const closedModel = buildModel(presetState('fig3')!);
const head = 'open curve, n = 12, k = 6';

/** Sample arguments for every function entry, by path; each list is one call. */
const SAMPLES: Record<string, unknown[][]> = {
  'figure.knot': [[6, '10.00', '50.00']],
  'tables.caption1': [[model], [closedModel]],
  'tables.degreeNote': [
    [5, 'chord', '2.1889', '−0.4306'],
    [2, 'uniform', '1.4142', '−0.1716'],
  ],
  'tables.caption2': [[model], [closedModel]],
  'tables.caption1Control': [[model], [closedModel]],
  'tables.caption2Control': [[model], [closedModel]],
  'tables.more': [[5, '1.2e-5']],
  'tables.differs': [
    ['0.1244', '0.124343', '0.124359', false],
    ['0.1243', '0.124343', null, true],
    ['1.7321', '1.7320494', '1.7320499', true, '1.7320', true],
  ],
  'tables.fromTable1': [
    [
      '0.1368',
      '0.136792',
      '0.136706',
      ['m₄ = 0.1244 (exact 0.1243)', 'm₅ = −0.4643 (exact −0.4641)'],
    ],
    ['0.0367', '0.036663', '0.036627', []],
  ],
  'tables.slip': [[5, '−0.4643', '−0.4641']],
  'tables.measuredDigits': [
    [5, '8.9e-7', '1.0e3', '1.0e-6'],
    [1, '0.02', '1.0e3', '1.0e-11'],
    [-1, '2', '1.0e3', '1.0e-13'],
  ],
  'tables.provenance': [
    [{ from: 10, exact: 6, total: 10 }, { from: 16, exact: 12, total: 16 }, true],
    [{ from: 6, exact: 5, total: 6 }, { from: 15, exact: 12, total: 16 }, false],
  ],
  'controls.removeHelp': [[null], [6]],
  'exportMenu.pngFailed': [['no canvas']],
  'share.tooLong': [[1_200_000, 1_000_000]],
  'author.current': [
    ['open', 11, 6, '0', '14'],
    ['closed', 12, 0, '-2.5', '3'],
  ],
  'author.added': [[2]],
  'author.sameMove': [[3, 1]],
  'author.refused': [['question 2: k must be a knot of the curve, 1…11 (got 40).']],
  'author.summary': [['Sign of mₖ₊₂', 'open', 11, 3, '0', '5.17']],
  'author.upHelp': [[2]],
  'author.downHelp': [[2]],
  'author.removeHelp': [[2]],
  'author.moved': [[3, 2]],
  'author.removed': [[3]],
  'author.saved': [['lesson-3.json']],
  'author.scormFailed': [['embed.html: HTTP 404']],
  'exportMenu.loadFailed': [['not JSON.']],
  'exportMenu.captionRefused': [['U+0001']],
  'exportSvg.title': [
    [{ curve: 'open', knots: new Float64Array(4), k: 6, d: [0, 14] }, 12],
    [{ curve: 'closed', knots: new Float64Array(6), k: null, d: [0, 0] }, 11],
  ],
  'exportSvg.desc': [['curve=open&knots=0,0;1,1']],
  'decayPlot.k': [[6]],
  'decayPlot.curve': [
    ['open', 12, 6],
    ['closed', 11, 6],
  ],
  'decayPlot.window': [[1, 51, 100]],
  'decayPlot.clipped': [[3, '1e−6']],
  'decayPlot.head': [['open', 12, 6]],
  'decayPlot.aria': [
    [head, 6, '1.732', ['−0.4641', '0.1243'], '0.268', true],
    [head, 1, '1.268', [], null, false],
  ],
  'differencesPlot.knot': [[6]],
  'differencesPlot.curve': [['closed', 11, 6]],
  'differencesPlot.window': [[1, 50, 1, 98]],
  'differencesPlot.clipped': [[3, '1e−6']],
  'differencesPlot.overNote': [['segment 1 (D = 1.0004)']],
  'differencesPlot.overItem': [[1, '1.0004']],
  'differencesPlot.head': [['open', 12, 6]],
  'differencesPlot.aria': [
    [head, ['D_5 = 1', 'D_6 = 1'], 6, ['0.1367', '0.0366'], 3],
    [head, ['D_1 = 1'], 1, [], null],
  ],
  'differencesPlot.ariaOver': [['Summary.', 'note']],
  'errataPanel.checkLine': [['m_i', 'printed off by 1']],
  // The first erratum has prose TeX, so even its forms differ; the errata test below does the rest.
  'errataPanel.where': [[errata[0]]],
  'errataPanel.note': [[errata[0]]],
  'errataPanel.show': [[7]],
  'errataPanel.measure': [[errata[0], 'max |m(k−i) − m(k+i)|']],
  'errataPanel.printedTex': [[errata[0]]],
  'errataPanel.correctedTex': [[errata[0]]],
  'announce.zero': [[6]],
  'announce.moving': [[6]],
  'announce.moved': [
    [6, '14.00', '24.25', '1.732', true],
    [1, '10.00', '12.68', '1.268', false],
  ],
  'announce.neighbours': [
    ['−0.464, +0.124', '-0.268'],
    ['−0.464, +0.124', '−0.268, −0.200', false],
  ],
  'announce.far': [['8', '3.7%']],
  'controller.invalid': [['k must be an integer from 1 to 11']],
  'controller.unknownPreset': [['nope']],
  'controller.closedNeeds': [[3]],
  'controller.endNeeds': [
    ['not-a-knot', 4],
    ['natural', 2],
    ['paper', 2],
  ],
  'controller.endSet': [['paper'], ['natural'], ['not-a-knot']],
  'controller.degreeNeeds': [[5, 6]],
  'controller.degreeSet': [[2], [3], [5]],
  'controller.spacingNeeds': [['chord', 2, 3]],
  'controller.spacingSet': [['uniform'], ['chord'], ['centripetal']],
  'controls.degrees': [[3], [5]],
  'controls.endUnavailable': [['paper'], ['natural']],
  'app.cubicOnly': [
    [5, 'chord'],
    [3, 'centripetal'],
  ],
  'figure.beyondNote': [
    [5, 'chord', 'not-a-knot'],
    [2, 'uniform', null],
  ],
  'degreeFindings.ratio.spacing': [['chord'], ['centripetal']],
  lock: [['quiz', 'end, degree, spacing']],
  'findingsPanel.headingDegree': [
    [5, 'chord'],
    [2, 'uniform'],
  ],
  'stateFile.choice.tooFewForDegree': [[5, 6, 4]],
  'stateFile.choice.equalNeighbours': [['chord', 2, 3]],
  'ends.note': [[1, '1.2679', '1.0000', '0.6220', '1.2679']],
  'ends.mCaption': [[6]],
  'ends.dCaption': [[6]],
  'link.choice.bad': [['mode', 'edge', 'knot, control']],
  'link.choice.tooFewForEnd': [['not-a-knot', 4, 3]],
  'link.choice.tooFewForDegree': [[5, 6, 4]],
  'link.choice.equalNeighbours': [['chord', 2, 3]],
  'plainState.choice.tooFewForDegree': [[4, 5, 3]],
  'plainState.choice.equalNeighbours': [['centripetal', 0, 1]],
  'stateFile.choice.bad': [['end', 'clamped', 'paper, natural, not-a-knot']],
  'stateFile.choice.tooFewForEnd': [['not-a-knot', 4, 3]],
  'plainState.choice.bad': [['compare', '7', 'none, catmull-rom']],
  'plainState.choice.tooFewForEnd': [['not-a-knot', 4, 3]],
  'controller.countRange': [[2, 100000]],
  'controller.atMost': [[100000]],
  'controller.added': [[3]],
  'controller.addedOnSegment': [[3, 2]],
  'controller.cannotRemove': [
    ['open', 2],
    ['closed', 3],
  ],
  'controller.removed': [[3]],
  'controller.kept': [
    [6, '0', '14'],
    [6, '−12.5', '0.25'],
  ],
  'controller.switched': [['open'], ['closed']],
  'announce.controlZero': [[4]],
  'announce.controlMoving': [[4]],
  'announce.controlMoved': [
    [4, 4, 10, 10],
    [1, 2, 10, 9],
  ],
  'announce.controlAway': [[3, '3.7 %']],
  'announce.controlKnots': [['P₃, P₄, P₅', '0.167, 0.667, 0.167']],
  'announce.controlEnd': [[0, 1, '0.833']],
  'announce.controlEndOther': [
    ['natural', 0, '2.000', 1, '1.000'],
    ['not-a-knot', 12, '−6.000', 10, null],
  ],
  'legend.qLabel': [
    [[]],
    [
      [
        [0, 1],
        [12, 11],
      ],
    ],
  ],
  'figure.control': [[4, '1.00', '−2.50']],
  'controller.keptControl': [[4, '2', '−1.5']],
  'controller.modeSwitched': [['knot'], ['control']],
  'controller.resampled': [[5]],
  'toolbarOption.unknown': [['some', 'none, minimal, full']],
  'link.tooLong': [[20001, 20000]],
  'link.unsolvable': [['knots must be coordinates small enough to solve without overflow']],
  'link.badEscape': [['%zz']],
  'link.unknownKey': [['foo', 'curve, knots']],
  'link.twice': [['k']],
  'link.unknownPreset': [['nope', 'fig2, fig3']],
  'link.badCurve': [['line']],
  'link.tooMany': [[100001, 100000]],
  'link.tooFew': [
    ['open', 2, 1],
    ['closed', 3, 2],
  ],
  'link.knot': [[2]],
  'link.notPair': [['Knot 2', '1']],
  'link.notFinite': [['Knot 2', '1,nope']],
  'link.badK': [[1, 11, '99']],
  'plainState.unknownKey': [['foo']],
  'plainState.odd': [[3]],
  'plainState.tooMany': [[100001, 100000]],
  'plainState.tooFew': [['closed', 3, 2]],
  'plainState.badKnot': [[2]],
  'plainState.badK': [[1, 11]],
  'stateFile.tooLarge': [[10]],
  'stateFile.tooDeep': [[32]],
  'stateFile.tooManyKeys': [[64, 'format, version, curve']],
  'stateFile.endOpenOnly': [['natural']],
  'stateFile.forbidden': [['__proto__']],
  'stateFile.unknownKey': [['"foo"', 'format, version, curve']],
  'stateFile.notState': [['knotshift-state']],
  'stateFile.version': [['2', 1]],
  'stateFile.badCurve': [['"line"']],
  'stateFile.tooMany': [[100001, 100000]],
  'stateFile.tooFew': [
    ['open', 2, 1],
    ['closed', 3, 2],
  ],
  'stateFile.badK': [[1, 11, '99']],
  'stateFile.knot': [[2]],
  'stateFile.x': [['Knot 2']],
  'stateFile.y': [['Knot 2']],
  'stateFile.notPair': [['Knot 2', '[1]']],
  'stateFile.tooLargeNumber': [['The x of knot 2']],
  'stateFile.nanString': [['The x of knot 2', '"NaN"']],
  'stateFile.notNumber': [['The x of knot 2', '"a"']],
  'panels.none': [['figure, table1']],
  'panels.unknown': [['plot', 'figure, table1']],
  'app.copyThis': [['http://127.0.0.1/#preset=fig2']],
  'app.partFailed': [['why']],
  'partParams.badStep': [['9', 4]],
  'partParams.badExercise': [['nope', 'basics, closed']],
  'partParams.twice': [['step']],
  'app.linkTooLong': [[1_234_567, 1_000_000]],
  'app.loading': [[100_000]],
  // Predict, then reveal (the exercise part).
  'teach.exercise.progress': [['Basics', 2, 5]],
  'teach.lesson.position': [[2, 9, 'x10']],
  'teach.lesson.badSteps': [
    ['nope', 'move, x10'],
    ['', 'move, x10'],
  ],
  'teach.exercise.move': [
    ['open', 12, 6, '0', '14', 'paper'],
    ['closed', 11, 6, '−12', '6', 'paper'],
    ['open', 12, 2, '0', '14', 'not-a-knot'],
    ['open', 12, 2, '0', '14', 'natural'],
  ],
  'teach.exercise.ask.where': [[7]],
  'teach.exercise.ask.sign': [[8]],
  'teach.exercise.ask.segment': [
    [6, 7],
    [11, 0],
  ],
  'teach.exercise.ask.distance': [[1]],
  'teach.exercise.ask.degree': [['most'], ['least']],
  'teach.exercise.ask.spacing': [[5]],
  'teach.exercise.choices.degree': [['2'], ['3'], ['5']],
  'teach.exercise.choices.spacing': [['stays'], ['varies']],
  'teach.exercise.degreeCount': [[2, 6]],
  'teach.exercise.degreeResult': [
    ['5', 'least', 'degree 2: 6, degree 3: 6, degree 5: 10', 10],
    ['2', 'most', 'degree 2: 6, degree 3: 8, degree 5: 8', 8],
  ],
  'teach.exercise.degreeRatio': [[3, '−0.268']],
  'teach.exercise.degreeWhy': [['−0.172 at degree 2, −0.268 at degree 3, −0.431 at degree 5']],
  'teach.exercise.ratioItem': [[6, 5, '−0.258']],
  'teach.exercise.spacingResult': [
    [5, false, 'm₆/m₅ = −0.258, m₇/m₆ = −0.326', '0.058', '0.02'],
    [2, true, 'm₃/m₂ = −0.268, m₄/m₃ = −0.269', '0.001', '0.02'],
  ],
  'teach.exercise.spacingWhy': [
    [true, null],
    [false, 'natural'],
    [true, 'not-a-knot'],
  ],
  'teach.exercise.file.localNotDegree': [['question 1']],
  'teach.exercise.file.badLocal': [['question 1', '"very"']],
  'teach.exercise.file.noAnswer.degreeTie': [
    [
      'question 1',
      'most',
      [
        [2, 6],
        [3, 6],
        [5, 10],
      ],
    ],
    [
      'question 1',
      'least',
      [
        [2, 6],
        [3, 8],
        [5, 8],
      ],
    ],
  ],
  'teach.exercise.file.noAnswer.degreeFew': [['question 1', 5, 6]],
  'teach.exercise.file.noAnswer.spacingSteps': [['question 1']],
  'teach.exercise.file.noAnswer.spacingEnd': [['question 1', '0.123']],
  'teach.exercise.file.noAnswer.spacingClose': [['question 1', '0.026']],
  'teach.exercise.point': [[7]],
  'teach.exercise.room.distanceTruth': [[1, '1.2679']],
  'teach.exercise.marker': [['Q₇′', '58.00', '35.23']],
  'teach.exercise.truth': [['Q₇′', '58.01', '28.73']],
  'teach.exercise.segmentLabel': [[1, 10]],
  'teach.exercise.badSegment': [['x', 1, 10]],
  'teach.exercise.badNumber': [['abc']],
  'teach.exercise.whereResult': [['Q₇′', '58.01', '28.73', '1.00', '15.4']],
  'teach.exercise.whereWhy': [
    [6, 7, '−0.4641', true],
    [10, 11, '0.1243', false],
  ],
  'teach.exercise.signResult': [[8, '0.1243']],
  'teach.exercise.segmentResult': [[8, '3.66', '13.67']],
  'teach.exercise.distanceResult': [[1, '1.2679', '0.0021']],
  'teach.exercise.score': [[2, 3]],
  'teach.exercise.done': [[4, 5]],
  'teach.exercise.noQuestion': [['Basics: open curves', 3]],
  'teach.exercise.file.question': [[2]],
  'teach.exercise.file.tooLong': [['10,485,760', '1,000,000']],
  'teach.exercise.file.badFormat': [['"x"']],
  'teach.exercise.file.badVersion': [['2']],
  'teach.exercise.file.badTitle': [[200, '""']],
  'teach.exercise.file.badId': [['"a b"']],
  'teach.exercise.file.badMastery': [['120']],
  'teach.exercise.file.badQuestions': [[50, '51']],
  'teach.exercise.file.unknownKey': [['question 1', '"hint"', 'kind, figure, k, d, limit, words']],
  'teach.exercise.file.notQuestion': [['question 1']],
  'teach.exercise.file.badKind': [['question 1', '"colour"', 'where, sign, segment, distance']],
  'teach.exercise.file.badFigure': [['question 1']],
  'teach.exercise.file.presetAndKnots': [['question 1']],
  'teach.exercise.file.unknownPreset': [['question 1', '"nope"', 'fig2, fig3']],
  'teach.exercise.file.badCurve': [['question 1', '"round"']],
  'teach.exercise.file.badKnots': [['question 1', 2, 1000, '1']],
  'teach.exercise.file.badKnot': [['question 1', 7, '[1,"x"]']],
  'teach.exercise.file.badEnd': [['question 1', '"loose"', 'paper, natural, not-a-knot']],
  'teach.exercise.file.tooFewForEnd': [['question 1', 'not-a-knot', 4, 3]],
  'teach.exercise.file.noMove': [['question 1']],
  'teach.exercise.file.badK': [['question 1', 1, 11, '14']],
  'teach.exercise.file.badD': [['question 1', '[0,0]']],
  'teach.exercise.file.badLimit': [['question 1', '2']],
  'teach.exercise.file.limitNotSegment': [['question 1']],
  'teach.exercise.file.badWords': [['question 1', 1000]],
  'teach.exercise.file.unsolvable': [['question 1', 'overflow']],
  'teach.exercise.file.noAnswer.where': [['question 1']],
  'teach.exercise.file.noAnswer.sign': [['question 1']],
  'teach.exercise.file.noAnswer.segment': [['question 1', '4']],
  'teach.exercise.file.noAnswer.distance': [['question 1']],
  'teach.exercise.file.repeats': [['question 2', 1]],
  'teach.exercise.file.fetchFailed': [['sets/a.json', 'HTTP 404']],
  'teach.exercise.file.otherOrigin': [['https://example.com/a.json']],
  'teach.exercise.segmentWhy': [['100 %, 13.7 %, 3.7 %', '0.137', '0.268']],
  'teach.exercise.distanceWhy.paperEnd': [
    [1, 0, 2],
    [11, 12, 10],
  ],
  'teach.exercise.distanceWhy.otherEnd': [[1]],
  'teach.exercise.distanceWhy.inner': [
    [6, 5, 7],
    [0, 11, 1],
  ],
  // The why panel (issue 12 §1).
  'teach.why.position': [[2, 4, 'The finite curve']],
  'teach.why.head': [
    ['open', 12, 6],
    ['closed', 11, 6],
  ],
  'teach.why.assumedK': [[6]],
  'teach.why.s1Mk': [
    ['1.732049', '1.732051', '−1.6e−6', false],
    ['1.267949', '1.267949', '−3.0e−9', true],
  ],
  'teach.why.s1Move': [
    ['14.00', '24.25', null],
    ['14.00', '14.00', { end: 'natural', mk: '1.000000' }],
    ['14.00', '8.71', { end: 'not-a-knot', mk: '0.622008' }],
  ],
  'teach.why.matrixCaption': [[12, 6]],
  'teach.why.matrixTooBig': [[20, 12]],
  'teach.why.stage': [
    [0, 10, 'a′₁₁'],
    [3, 10, 'a′₃₃'],
  ],
  'teach.why.openOfClosed': [[11, 6]],
  'teach.why.hereCol': [[12]],
  'teach.why.closedCol': [[12]],
  'teach.why.s4Here': [['1.732051']],
  'teach.why.s2Why': [['1.28e−3', '3.43e−4', '13.9']],
  'teach.why.s4Open': [
    [12, 6, 'middle', '0'],
    [12, 5, 'nearly', '0.11'],
    [12, 2, 'lopsided', '6.8'],
    [12, 1, 'none', '0'],
  ],
  'teach.influence.mapLabel': [
    ['open', 11],
    ['closed', 12],
  ],
  'teach.influence.row': [
    [6, true, true],
    [3, false, true],
    [2, false, false],
  ],
  'teach.influence.full': [[143, '1.8e−6']],
  'teach.degrees.panel': [[2], [3], [5]],
  'teach.degrees.ratio': [['−0.172']],
  'teach.degrees.changed': [
    [4, 10],
    [1, 1],
  ],
  'teach.degrees.ends': [['not-a-knot'], ['paper'], ['natural']],
  'teach.degrees.tooFew': [[5, 6]],
  'teach.degrees.stretch': [[940, 1060, 100000]],
  'teach.degrees.label': [
    [5, '9 of 10 segments changed by more than 1 %'],
    [2, ''],
  ],
  'teach.influence.zeros': [[12, 3600]],
  'teach.influence.exactZeros': [
    [20, 143, 'natural', [1, 11]],
    [16, 143, 'not-a-knot', [2, 10]],
    [1, 2, 'natural', [1]],
  ],
  'teach.influence.others': [['2.4e−6']],
  'teach.influence.readout': [
    [3, 8, '0.1243', null],
    [2, 1, '0', 'exact'],
    [1, 12, '0', 'underflow'],
  ],
  'teach.influence.profileTitle': [[6]],
  'teach.influence.profileLabel': [[6, 0, 12]],
  'teach.influence.band': [[6, '−0.2679', '−0.2679']],
  'teach.influence.endsOpen': [
    [[1, '1.268'], [11, '1.268'], 6, '1.732'],
    [[1, '1.268'], null, 30, '1.732'],
    [null, null, 500, '1.732'],
  ],
  'teach.influence.endsClosed': [['1.732']],
  'teach.influence.window': [[470, 529, 470, 529, 1000]],
  'teach.influence.legend': [['√3'], ['5.43']],
  'teach.influence.live': [
    [6, 'm₆ = 1.732', 6, [0, '0.001751']],
    [4, 'm₄ = 1.723', 6, [0, '1.723']],
    [1, 'm₁ = 1.268', 0, null],
    [2, 'm₂ = 1', 1, [11, '0']],
    [2, 'm₂ = 1', 3, [11, '0']],
  ],
  'teach.decay.factor': [[1], [10], [100]],
  'teach.decay.percent': [['14'], ['0.27']],
  'teach.decay.badge': [[10], [100]],
  'teach.decay.note': [[1], [10]],
  'page.restoreUnfinished': [[100_000]],
  'page.restoreSlow': [[100_000, 12.5]],
  'page.restoreBig': [[100_000]],
  'page.addressTooLong': [[1_234_567, 1_000_000]],
  'page.fallback': [['The link has no knots.']],
  'page.fallbackSaved': [['The link has no knots.']],
  'page.unchanged': [['The link has no knots.']],
  'page.questionShown': [['The link has no knots.']],
  'page.unread': [['The link has no knots.']],
  'element.unchanged': [['The link has no knots.']],
  'tables.nNote': [
    ['open', 12],
    ['closed', 11],
    ['open', 12, 'natural'],
    ['open', 12, 'not-a-knot'],
  ],
  'tables.compareNote': [
    [['1', '1', '7.4 %', '7.4 %'], 10, 10, '3.7 %', '12.3', 6, '1.2e−14'],
    [['1', '7.4 %'], 20, 19, null, '0.5', 1, '0.0e0'],
  ],
  'controls.countNote': [
    ['open', 12],
    ['closed', 11],
  ],
  'controls.instruction': [
    ['knot', 6],
    ['knot', null],
    ['control', 4],
    ['control', null],
  ],
};

const JAPANESE = /[\u3000-\u30ff\u3400-\u9fff\uff01-\uff5e]/;
const placeholders = (s: string) => [...new Set(s.match(/\{\w+\}/g) ?? [])].sort();

/** Every problem found walking both trees side by side: one line each, naming the path. */
function compare(en: unknown, ja: unknown, path: string, out: string[]): void {
  const where = path || '(root)';
  if (typeof en !== typeof ja || Array.isArray(en) !== Array.isArray(ja)) {
    out.push(`${where}: ${typeof en} in English, ${typeof ja} in Japanese`);
  } else if (typeof en === 'string') {
    const j = ja as string;
    if (en === '' || j === '') out.push(`${where}: empty string`);
    else if (!NEUTRAL.has(path) && j === en) out.push(`${where}: Japanese equals English "${en}"`);
    else if (!NEUTRAL.has(path) && !JAPANESE.test(j)) out.push(`${where}: no Japanese in "${j}"`);
    if (JAPANESE.test(en)) out.push(`${where}: Japanese in the English "${en}"`);
    if (placeholders(en).join() !== placeholders(j).join())
      out.push(`${where}: placeholders ${placeholders(en)} vs ${placeholders(j)}`);
  } else if (Array.isArray(en)) {
    const j = ja as unknown[];
    if (en.length !== j.length) out.push(`${where}: ${en.length} items vs ${j.length}`);
    if (en.some((s) => s === '') || j.some((s) => s === '')) out.push(`${where}: empty item`);
    if (JSON.stringify(en) === JSON.stringify(j)) out.push(`${where}: Japanese equals English`);
  } else if (typeof en === 'function') {
    const samples = SAMPLES[path];
    if (!samples) return void out.push(`${where}: no sample arguments in SAMPLES`);
    for (const args of samples) {
      const call = (f: unknown) => (f as (...a: unknown[]) => unknown)(...args);
      const [a, b] = [call(en), call(ja)];
      if (typeof a !== 'string' || typeof b !== 'string')
        out.push(`${where}: returns ${typeof a} / ${typeof b}, not strings`);
      else compare(a, b, path, out);
    }
  } else if (typeof en === 'object' && en !== null) {
    const a = en as Record<string, unknown>;
    const b = ja as Record<string, unknown>;
    for (const key of new Set([...Object.keys(a), ...Object.keys(b)])) {
      const sub = path ? `${path}.${key}` : key;
      if (!(key in b)) out.push(`${sub}: only in English`);
      else if (!(key in a)) out.push(`${sub}: only in Japanese`);
      else compare(a[key], b[key], sub, out);
    }
  }
}

describe('the Japanese strings', () => {
  it('have exactly the English keys, none empty, none left in English, placeholders kept', () => {
    const problems: string[] = [];
    compare(EN, JA, '', problems);
    expect(problems).toEqual([]);
  });

  it('of the share dialog (a catalogue of its own, page only) have the English keys too', () => {
    const problems: string[] = [];
    compare(SHARE_CATALOGUES.en, SHARE_CATALOGUES.ja, 'share', problems);
    expect(problems).toEqual([]);
  });

  it('of the authoring view (its chunk’s catalogue, and its button’s) have the English keys too', () => {
    const problems: string[] = [];
    compare(enAuthor, jaAuthor, 'author', problems);
    compare(AUTHOR_OPEN.en, AUTHOR_OPEN.ja, 'authorOpen', problems);
    expect(problems).toEqual([]);
  });

  it('of the parts in chunks (tables, plots, panels, export) have the English keys too', () => {
    const problems: string[] = [];
    compare(enParts, jaParts, '', problems);
    expect(problems).toEqual([]);
  });

  it('of the restated findings (issue 27: their chunk’s catalogue) have the English keys too', () => {
    const problems: string[] = [];
    compare(enDegreeFindings, jaDegreeFindings, 'degreeFindings', problems);
    expect(problems).toEqual([]);
  });

  it('of the teaching page (a catalogue of its own, page only) have the English keys too', () => {
    const problems: string[] = [];
    compare(PAGE_CATALOGUES.en, PAGE_CATALOGUES.ja, 'page', problems);
    expect(problems).toEqual([]);
  });

  it('of the teaching parts (why, influence, decay, exercises: page only) have the English keys too', () => {
    const problems: string[] = [];
    compare(TEACH_CATALOGUES.en, TEACH_CATALOGUES.ja, 'teach', problems);
    expect(problems).toEqual([]);
  });

  it('cover every erratum: where, note and measure, and prose TeX that the build renders', () => {
    expect(Object.keys(ERRATA_JA).sort()).toEqual(errata.map((e) => e.id).sort());
    for (const e of errata) {
      const t = ERRATA_JA[e.id]!;
      const english = [e.where, e.note, e.check().measure];
      [t.where, t.note, t.measure].forEach((text, j) => {
        expect(text, e.id).toMatch(JAPANESE);
        expect(text, e.id).not.toBe(english[j]);
      });
      for (const tex of [t.printed, t.corrected]) if (tex) expect(hasMath(tex), tex).toBe(true);
      // Only prose (\text{…}) is translated; formulas stay as in the paper.
      if (t.printed || t.corrected) expect(e.printed).toMatch(/^\\text\{/);
    }
  });

  it('reach the person: a link error, and a library error with its English detail', () => {
    const r = parseLink('curve=line&knots=0,0;1,1', ja.link);
    expect(r.ok ? '' : r.error).toBe(
      'curve は "open" か "closed" で指定してください（指定値は "line"）。',
    );
    const c = new Controller(presetState('fig2')!, ja.controller);
    const notices: Notice[] = [];
    c.onNotice((n) => notices.push(n));
    expect(c.setState({ ...presetState('fig2')!, k: 99 })).toBe(false);
    expect(notices[0]!.text).toMatch(/^この状態は表示できません（k .*）。$/);
  });

  it('a state file is refused in Japanese, down to the number that is wrong', () => {
    const text = stateToJson(presetState('fig2')!).replace('[10, 55.32]', '["NaN", 55.32]');
    const r = parseStateJson(text, jaParts.stateFile);
    expect(r.ok).toBe(false);
    if (!r.ok)
      expect(r.error).toBe(
        '節点 1 の x が文字列 "NaN" になっています。JSON には NaN や Infinity はありません。',
      );
    expect(parseStateJson('{', jaParts.stateFile)).toEqual({
      ok: false,
      error: 'ファイルが正しい JSON ではありません。',
    });
  });
});

describe('pickLang', () => {
  const doc = (lang: string | null) => {
    const d = document.implementation.createHTMLDocument('');
    if (lang !== null) d.documentElement.setAttribute('lang', lang);
    return d;
  };
  const nav = (languages: string[], language = languages[0] ?? '') => ({ languages, language });

  it('takes the element’s lang first, then the document’s, then the browser’s, else English', () => {
    expect(pickLang('ja', doc('en'), nav(['en']))).toBe('ja');
    expect(pickLang('ja-JP', doc(null), nav([]))).toBe('ja');
    expect(pickLang('JA_jp', doc(null), nav([]))).toBe('ja');
    expect(pickLang('en-GB', doc('ja'), nav(['ja']))).toBe('en');
    expect(pickLang(null, doc('ja-JP'), nav(['en']))).toBe('ja');
    expect(pickLang('', doc('ja'), nav(['en']))).toBe('ja'); // lang="" is "unknown"
    expect(pickLang(null, doc(null), nav(['fr', 'ja-JP', 'en']))).toBe('ja');
    expect(pickLang(null, doc(null), nav([], 'ja'))).toBe('ja');
    expect(pickLang(null, doc(null), nav(['de']))).toBe('en');
    expect(pickLang(null, doc(null), undefined)).toBe('en');
  });

  it('answers an unsupported declared language with English', () => {
    expect(pickLang('fr', doc('ja'), nav(['ja']))).toBe('en');
    expect(pickLang(null, doc('zh-Hant'), nav(['ja']))).toBe('en');
  });
});

describe('joinSentences', () => {
  it('puts a space after an English full stop and none after a Japanese one', () => {
    expect(joinSentences(['One.', 'Two.'])).toBe('One. Two.');
    expect(joinSentences(['一つ。', '二つ（注）', '三つ。'])).toBe('一つ。二つ（注）三つ。');
  });
});

/** Samples whose arguments are themselves sentences: in Japanese, the Japanese ones. */
const jaHead = jaParts.decayPlot.head('open', 12, 6);
const SAMPLES_JA: Record<string, unknown[][]> = {
  'decayPlot.aria': SAMPLES['decayPlot.aria']!.map(([, ...rest]) => [jaHead, ...rest]),
  'differencesPlot.aria': SAMPLES['differencesPlot.aria']!.map(([, ...rest]) => [jaHead, ...rest]),
};

/** Every string of a catalogue, with each function entry called on its SAMPLES: [path, text]. */
function strings(node: unknown, path = ''): [string, string][] {
  if (typeof node === 'string') return [[path, node]];
  if (typeof node === 'function')
    return (SAMPLES_JA[path] ?? SAMPLES[path] ?? []).flatMap((args) =>
      strings((node as (...a: unknown[]) => unknown)(...args), path),
    );
  if (Array.isArray(node)) return node.flatMap((v, j) => strings(v, `${path}[${j}]`));
  if (typeof node === 'object' && node !== null)
    return Object.entries(node).flatMap(([k, v]) => strings(v, path ? `${path}.${k}` : k));
  return [];
}

const JA_CHAR = '[\\u3040-\\u30ff\\u3400-\\u9fff\\uff01-\\uff5e]';
/**
 * The other punctuation style, or a Latin comma or colon where Japanese text continues: full-width
 * ，．; ", " or ": " beside a Japanese character; ", n = " between a setting's terms.
 */
const OTHER_STYLE = new RegExp(
  `[，．]|${JA_CHAR}[ \\u00a0]*[,:]|,[ \\u00a0]*${JA_CHAR}|, ?[A-Za-z][ \\u00a0]*=`,
);

describe('one Japanese punctuation style', () => {
  const all = [
    ...strings(JA),
    ...strings(ERRATA_JA, 'errata'),
    ...strings(PAGE_CATALOGUES.ja, 'page'),
    ...strings(TEACH_CATALOGUES.ja, 'teach'),
    ...strings(jaParts),
    ...strings(jaDegreeFindings, 'degreeFindings'),
  ];

  it('walks every string (the functions through their sample arguments)', () => {
    expect(all.length).toBeGreaterThan(300);
  });

  it('uses 、 and 。 everywhere: no ，．, no Latin comma or colon inside Japanese text', () => {
    const found = all.filter(([, text]) => OTHER_STYLE.test(text)).map(([p, t]) => `${p}: ${t}`);
    expect(found).toEqual([]);
  });

  it('spells 一様3次Bスプライン (other degrees: 次数 … の一様Bスプライン) one way wherever a spline is named', () => {
    const splines = all.filter(([, text]) => /スプライン/.test(text));
    expect(splines.length).toBeGreaterThan(0);
    // Each スプライン follows 一様3次B (not 3次式, ３次, 三次, B-スプライン, ユニフォームな …).
    const oneSpelling = (text: string) =>
      text
        .split('スプライン')
        .slice(0, -1)
        // Beyond the paper (issue 27), other degrees: 次数 2、3、5 の一様Bスプライン.
        .every((before) => before.endsWith('一様3次B') || /次数[^。]*の一様B$/.test(before));
    for (const [path, text] of splines) expect(oneSpelling(text), `${path}: ${text}`).toBe(true);
    expect(oneSpelling('ユニフォームな3次式Bスプライン')).toBe(false);
    expect(oneSpelling('次数 2 の一様な B スプライン')).toBe(false);
  });

  it('catches the other style (the check itself can fail)', () => {
    for (const bad of [
      '開曲線, n = 12',
      'n = 12, k = 6',
      '（山崎・相澤, 1987）',
      '図：A，B',
      '失敗: 理由',
    ])
      expect(OTHER_STYLE.test(bad), bad).toBe(true);
    for (const good of ['開曲線、n = 12、k = 6', '(0, 14)', '−0.464, +0.124', 'curve, knots, k, d'])
      expect(OTHER_STYLE.test(good), good).toBe(false);
  });
});
