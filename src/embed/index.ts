import { KnotShiftDemo } from './KnotShiftDemo.ts';

// The one place that defines the element (importing this module registers it, once).
if (!customElements.get('knot-shift-demo')) customElements.define('knot-shift-demo', KnotShiftDemo);

declare global {
  interface HTMLElementTagNameMap {
    'knot-shift-demo': KnotShiftDemo;
  }
}

export type { PlainState } from '../formats/plainState.ts';
export type { KnotShiftExerciseDetail } from '../model/exerciseEvent.ts';
export type { KnotShiftChangeDetail, KnotShiftDemoEventMap } from './KnotShiftDemo.ts';
export { KnotShiftDemo };
