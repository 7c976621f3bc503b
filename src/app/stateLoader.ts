import type { Controller } from '../model/controller.ts';
import { isBig } from '../model/limits.ts';
import type { AppState } from '../model/state.ts';
import type { PartHost } from '../parts/part.ts';
import { later } from '../view/steps.ts';

/**
 * Sets a valid state from outside (a link, a file, a message, a part): at once, or from
 * STEP_KNOTS knots in a later task after a "Loading n knots…" status, so the task that read the
 * input does not also solve and draw it. A newer load replaces one still waiting; `preset` is the
 * preset it names, shown in the Example menu from the first render of the new state; `note` is a
 * sentence on what the input's reader left out, said once the state is shown (the load clears
 * the alert line, so it cannot be said before).
 */
export function stateLoader(
  controller: Controller,
  host: PartHost,
  loadingText: (knots: number) => string,
): {
  load(state: AppState, preset?: string | null, note?: string | null): void;
  readonly waiting: AppState | null;
  cancel(): void;
} {
  let loading: { state: AppState; cancel: () => void } | null = null;
  const status = host.layout.status;
  return {
    load(state, preset = null, note = null) {
      loading?.cancel();
      loading = null;
      const apply = () => {
        const previous = host.preset;
        host.preset = preset;
        host.figure?.fitView(false); // a new figure is fitted, whatever the last one's scales
        if (!controller.setState(state)) host.preset = previous;
        else if (note) host.alert(note);
      };
      const knots = state.knots.length / 2;
      if (!isBig(knots)) {
        apply();
        return;
      }
      const text = loadingText(knots);
      controller.notify('status', text);
      const cancel = later(host.win, () => {
        loading = null;
        apply();
        // The status said "Loading…"; unless the load said something else since, it is done.
        if (status.textContent === text) status.textContent = '';
      });
      loading = { state, cancel };
    },
    get waiting() {
      return loading?.state ?? null;
    },
    cancel() {
      loading?.cancel();
    },
  };
}
