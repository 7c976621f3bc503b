import type { TeachMessages } from '../../i18n/index.ts';
import { presetState } from '../../model/presets.ts';
import { cubicOnlyLine } from '../cubicOnly.ts';
import type { Part, PartHost } from '../part.ts';
import { WhyPanel } from './whyPanel.ts';

/**
 * "Why √3 and 2 − √3?": the derivation in four steps, opened on the host's `step`; a step
 * chosen in it goes back to the host (the page's link, the element's attribute), and a new
 * `step` from outside moves it. A drag frame updates only the numbers of the step shown.
 */
export function createWhyPart(
  host: PartHost,
  slots: ReadonlyMap<string, HTMLElement>,
  strings: TeachMessages['why'],
): Part {
  const reduced = host.win.matchMedia?.('(prefers-reduced-motion: reduce)');
  const line = cubicOnlyLine(host, slots.get('why')!);
  const panel = new WhyPanel(slots.get('why')!, {
    strings,
    step: host.params.step ?? 1,
    onStep: (step) => host.setParams({ step }),
    onFig3: () => {
      const state = presetState('fig3');
      if (state) host.load(state, 'fig3');
    },
    reducedMotion: () => reduced?.matches ?? false,
  });
  return {
    render: () => {
      line.update();
      panel.render(host.controller.model);
    },
    frame: () => panel.frame(host.controller.model),
    destroy: () => {
      line.remove();
      panel.destroy();
    },
    follow: (params) => panel.setStep(params.step ?? 1),
  };
}
