import type { TeachMessages } from '../../i18n/index.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import teach from '../../view/styles/teach.css?inline';
import type { PartFactory } from '../part.ts';
import css from './degrees.css?inline';
import { createDegreesPart } from './degreesPart.ts';

/** The "Compare degrees" view in one language's words, with its stylesheet. */
export const make =
  (T: TeachMessages): PartFactory =>
  (host, slots) => {
    adoptPartStyles(slots.get('degrees')!, teach, 0);
    adoptPartStyles(slots.get('degrees')!, css, 4);
    return createDegreesPart(host, slots, T.degrees);
  };
