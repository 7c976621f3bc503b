import type { TeachLink } from '../formats/teachLink.ts';
import type { TeachMessages } from '../i18n/index.ts';
import { presetState } from '../model/presets.ts';
import { WhyPanel } from '../view/teach/whyPanel.ts';
import type { ExtrasHost } from './extras.ts';
import type { TeachPart } from './teach.ts';

/**
 * The "Why √3 and 2 − √3?" part of the teaching page (issue 12 §1): the panel in its slot, opened
 * on the link's step; every step change made in it goes to `onStep` (the page writes `step=`),
 * and a hashchange's step moves it (follow).
 */
export function createWhyPart(
  host: ExtrasHost,
  slot: HTMLElement,
  strings: TeachMessages['why'],
  current: TeachLink,
  onStep: (step: number) => void,
): TeachPart {
  const reduced = host.win.matchMedia?.('(prefers-reduced-motion: reduce)');
  const panel = new WhyPanel(slot, {
    strings,
    step: current.step ?? 1,
    onStep,
    onFig3: () => {
      const state = presetState('fig3');
      if (state) host.load(state, 'fig3');
    },
    reducedMotion: () => reduced?.matches ?? false,
  });
  return {
    render: () => panel.render(host.controller.model),
    frame: () => panel.frame(host.controller.model),
    destroy: () => panel.destroy(),
    follow: (link) => panel.setStep(link.step ?? 1),
  };
}
