import type { TeachMessages } from '../../i18n/index.ts';
import { adoptPartStyles } from '../../view/styles/index.ts';
import teach from '../../view/styles/teach.css?inline';
import type { PartFactory } from '../part.ts';
import css from './magnify.css?inline';
import { createMagnifyPart } from './part.ts';

/** The decay drawn in the figure (segment labels, ×1/×10/×100), with its stylesheet. */
export const make =
  (T: TeachMessages): PartFactory =>
  (host) => {
    adoptPartStyles(host.layout.figure ?? host.layout.lower, teach, 0);
    adoptPartStyles(host.layout.figure ?? host.layout.lower, css, 3);
    return createMagnifyPart(host, T.decay);
  };
