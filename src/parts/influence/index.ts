import type { TeachMessages } from '../../i18n/index.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import teach from '../../view/styles/teach.css?inline';
import type { PartFactory } from '../part.ts';
import css from './influence.css?inline';
import { createInfluencePart } from './influenceMap.ts';

/** The influence matrix part in one language's words, with its stylesheet. */
export const make =
  (T: TeachMessages): PartFactory =>
  (host, slots) => {
    adoptPartStyles(slots.get('influence')!, teach, 0);
    adoptPartStyles(slots.get('influence')!, css, 2);
    return createInfluencePart(host, slots, T.influence);
  };
