// The npm package of <pathmanifold-lab> (scripts/package.mjs, built by ./dev build): packed
// with `npm pack`, installed from the tarball into a scratch site without the network, and
// loaded from node_modules/ by a page in a folder of its own, offline. The element must
// find its styles, workers and wasm relative to its own module, not to the host page.
import { describe, it, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { mkdtemp, mkdir, readdir, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { promisify } from 'node:util';
import { buildPackage } from '../../scripts/package.mjs';
import { serve } from '../../scripts/serve.mjs';
import { launchProfile, stopServer, waitForState, scenarioFromLink, READY_TIMEOUT } from './helpers.mjs';

const run = promisify(execFile);
const SCENARIO = { name: 'Two robots', starts: [{ x: 2, y: 0.5, heading: 0 }, { x: -1.5, y: 1, heading: 1 }] };

/** A page of notes in notes/ that loads the element from ../node_modules/, under a strict CSP. */
const LESSON = `<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; worker-src 'self'">
<title>Lesson</title>
<script type="module" src="../node_modules/pathmanifold-lab/js/lab-element.js"></script>
</head><body>
<p>Two robots, posture regulation.</p>
<pathmanifold-lab embed caption="From the package" scenario='${JSON.stringify(SCENARIO)}'></pathmanifold-lab>
</body></html>`;

describe('the npm package', () => {
  let dir, site, tarball, server, base, profile;

  before(async () => {
    dir = await mkdtemp(join(tmpdir(), 'pathmanifold-npm-'));
    const src = await buildPackage(join(dir, 'pathmanifold-lab'));
    const packed = await run('npm', ['pack', '--pack-destination', dir, '--json'], { cwd: src });
    tarball = join(dir, JSON.parse(packed.stdout)[0].filename);
    site = join(dir, 'site');
    await mkdir(join(site, 'notes'), { recursive: true });
    await writeFile(join(site, 'package.json'), JSON.stringify({ name: 'course-site', private: true }));
    // From the tarball alone: no registry, no network.
    await run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tarball], { cwd: site });
    await writeFile(join(site, 'notes', 'lesson.html'), LESSON);
    server = await serve(0, site);
    base = `http://127.0.0.1:${server.address().port}/`;
    profile = await launchProfile({ width: 900, height: 700 });
  });

  after(async () => {
    await profile?.close();
    await stopServer(server);
    if (dir) await rm(dir, { recursive: true, force: true });
  });

  it('packs with package.json, the README, the element, its workers, the wasm, the CSS and uPlot', async () => {
    const { stdout } = await run('tar', ['-tzf', tarball]);
    const files = stdout.split('\n').filter(Boolean).map((f) => f.replace(/^package\//, ''));
    for (const f of ['package.json', 'README.md', 'js/lab-element.js', 'js/lab/wasm.js', 'js/workers/sim-worker.js', 'js/workers/map-worker.js',
      'pkg/pathmanifold_web.js', 'pkg/pathmanifold_web_bg.wasm', 'lab.css', 'vendor/uPlot.esm.js', 'vendor/uPlot.min.css', 'index.html']) {
      assert.ok(files.includes(f), `the tarball holds ${f}`);
    }
    const installed = join(site, 'node_modules', 'pathmanifold-lab');
    const manifest = JSON.parse(await (await import('node:fs/promises')).readFile(join(installed, 'package.json'), 'utf8'));
    assert.equal(manifest.name, 'pathmanifold-lab');
    assert.equal(manifest.type, 'module');
    assert.equal(manifest.exports['.'], './js/lab-element.js');
    assert.ok(manifest.files.includes('pkg/') && manifest.license, 'files and license');
    assert.ok((await readdir(join(installed, 'js', 'workers'))).includes('sim-worker.js'), 'installed into node_modules/');
    const readme = await (await import('node:fs/promises')).readFile(join(installed, 'README.md'), 'utf8');
    for (const word of ['scenario', 'embed', 'caption', 'autoplay', 'controls', '`run`', '`error`', 'play()', 'exportSVG()']) {
      assert.ok(readme.includes(word), `the README documents ${word}`);
    }
  });

  it('a page in another folder loads the element from node_modules/, offline, and it renders and emits run', async () => {
    const page = await profile.context.newPage();
    const foreign = [];
    const bad = [];
    const errors = [];
    // Offline: anything not asked of the scratch site's own server fails.
    await page.route('**/*', (route) => {
      if (route.request().url().startsWith(base)) return route.continue();
      foreign.push(route.request().url());
      return route.abort();
    });
    page.on('response', (r) => { if (r.status() >= 400) bad.push(`${r.status()} ${r.url()}`); });
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    const workers = [];
    page.on('worker', (w) => workers.push(w.url()));
    const requests = [];
    page.on('request', (r) => requests.push(r.url()));
    await page.addInitScript(() => {
      window.__runs = [];
      document.addEventListener('run', (e) => window.__runs.push(e.detail), true);
    });
    await page.goto(`${base}notes/lesson.html`);
    await waitForState(page, 'the packaged element\'s first run event', () => window.__runs.length >= 1, null, { timeout: READY_TIMEOUT });
    const [first] = await page.evaluate(() => window.__runs);
    assert.equal(first.summaries.length, 2, 'two robots ran');
    assert.ok(first.summaries.every((s) => s.converged), 'both converged');
    assert.deepEqual(first.scenario, SCENARIO);
    await waitForState(page, 'the element ready', () => document.querySelector('pathmanifold-lab').dataset.ready === 'true');
    const lab = page.locator('pathmanifold-lab');
    assert.ok(await lab.locator('canvas[data-testid="world"]').isVisible(), 'the canvas renders');
    assert.ok(await lab.locator('[data-testid="play"]').isVisible(), 'the play controls render');
    assert.equal(await lab.locator('[data-handle]').count(), 6, 'goal and two robots have handles');
    // The element's own stylesheet applies (it came from the package, next to the module).
    assert.equal(await lab.locator('.transport').evaluate((el) => getComputedStyle(el).display), 'flex');
    assert.match(await lab.locator('[data-testid="caption"]').textContent(), /From the package/);
    const pkg = `${base}node_modules/pathmanifold-lab/`;
    assert.ok(workers.some((u) => u === `${pkg}js/workers/sim-worker.js`), `the simulation worker from the package (${workers})`);
    assert.ok(requests.includes(`${pkg}pkg/pathmanifold_web_bg.wasm`), 'the wasm from the package');
    assert.ok(requests.includes(`${pkg}lab.css`), 'the CSS from the package');
    assert.equal(requests.filter((u) => u.endsWith('.wasm')).length, 1, 'the wasm is fetched once');
    // "Full lab" opens the package's own lab page with the scenario.
    const href = await lab.locator('[data-testid="open-lab"]').getAttribute('href');
    assert.ok(href.startsWith(`${pkg}index.html#scenario=`), `the full lab link points into the package: ${href}`);
    assert.deepEqual(scenarioFromLink(href), SCENARIO);
    assert.deepEqual(foreign, [], 'nothing asked of the network');
    assert.deepEqual(bad, [], 'every file found');
    assert.deepEqual(errors, []);
    await page.close();
  });
});
