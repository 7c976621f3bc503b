import type { TeachMessages } from '../../i18n/index.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import teach from '../../view/styles/teach.css?inline';
import type { PartFactory } from '../part.ts';
import { createWhyPart } from './part.ts';
import css from './why.css?inline';

/** The why part in one language's words, with its stylesheet. */
export const make =
  (T: TeachMessages): PartFactory =>
  (host, slots) => {
    adoptPartStyles(slots.get('why')!, teach, 0);
    adoptPartStyles(slots.get('why')!, css, 1);
    return createWhyPart(host, slots, T.why);
  };
