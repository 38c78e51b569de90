// The hint under the world view says what dragging the scene's own handles does in the
// scene shown (edits.js holds the rule): the goal or the path's start carries every robot,
// a waypoint reshapes the path alone.

import { dragRule } from '../edits.js';

export function mountDragRule(lab) {
  const { root, store } = lab;
  const what = root.querySelector('[data-testid="drag-rule-what"]');
  store.subscribe(['doc', 'results'], ({ doc, results }) => {
    const text = dragRule(doc, results?.plan);
    if (what.textContent !== text) what.textContent = text;
  });
}
