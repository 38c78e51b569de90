// The glossary (data-testid="glossary", a <details> under the law): every symbol and summary
// field the page shows, from lab/lessons.js. Each entry carries data-term (its plain text)
// so that a summary row can point to it.

import { GLOSSARY } from '../lessons.js';

export function mountGlossary(lab) {
  const box = lab.root.querySelector('[data-testid="glossary"] dl');
  // Static markup of this module's own (lessons.js), never user input.
  box.innerHTML = GLOSSARY.map(([term, text]) => `<dt>${term}</dt><dd>${text}</dd>`).join('');
  for (const dt of box.querySelectorAll('dt')) dt.dataset.term = dt.textContent;
}
