// The README's screenshot (docs/screenshot.png): the lab at 1280 x 860 in headless Chromium,
// Fig. 5 at t = 12 s. Usage, after ./dev build: node scripts/screenshot.mjs [out.png]
import { startServer, stopServer, launchProfile, openPage } from '../tests/e2e/helpers.mjs';

const out = process.argv[2] ?? new URL('../docs/screenshot.png', import.meta.url).pathname;
const { server, base } = await startServer();
const profile = await launchProfile({ width: 1280, height: 860 });
try {
  const { page } = await openPage(profile.context, base);
  await page.locator('[data-testid="scrub"]').fill('12');
  await page.waitForFunction(() => $lab('[data-testid="geometry-values"]')?.dataset.time === '12');
  await page.locator('[data-testid="scrub"]').blur(); // no focus ring
  await page.mouse.move(1270, 850); // no hover on a handle
  await page.evaluate(() => new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok))));
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await profile.close();
  await stopServer(server);
}
