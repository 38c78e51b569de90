// Builds the npm package of <pathmanifold-lab> into target/npm/pathmanifold-lab/ from the
// built page (www/ after `./dev build`): the element and every module it imports, its
// workers, the wasm package, the CSS, vendor uPlot, the full lab page (which the element's
// "open in the full lab" and share links point at) and the demo, plus npm/README.md and a
// package.json. Nothing is bundled or rewritten: the package keeps www/'s layout, and every
// module finds its workers, wasm and styles relative to its own URL (import.meta.url).
//   node scripts/package.mjs [out-dir]
import { cp, mkdir, readFile, rm, stat, writeFile } from 'node:fs/promises';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const www = join(repo, 'www');
export const PACKAGE_DIR = join(repo, 'target', 'npm', 'pathmanifold-lab');

/** What the package holds, as paths relative to www/ (directories copied whole). */
const FILES = ['js', 'pkg', 'vendor', 'lab.css', 'index.html', 'style.css', 'embed-demo.html', 'demo.css'];

export async function buildPackage(out = PACKAGE_DIR) {
  for (const need of ['pkg/pathmanifold_web_bg.wasm', 'vendor/uPlot.esm.js']) {
    await stat(join(www, need)).catch(() => { throw new Error(`www/${need} is missing: run ./dev build first`); });
  }
  const cargo = await readFile(join(repo, 'Cargo.toml'), 'utf8');
  const version = /^version = "([^"]+)"/m.exec(cargo)[1];
  const license = /^license = "([^"]+)"/m.exec(cargo)[1];
  await rm(out, { recursive: true, force: true });
  await mkdir(out, { recursive: true });
  // wasm-pack's pkg/.gitignore (`*`) would keep the wasm out of the tarball: npm pack honours it.
  const kept = (path) => !path.endsWith('.gitignore');
  for (const f of FILES) await cp(join(www, f), join(out, f), { recursive: true, filter: kept });
  await cp(join(repo, 'npm', 'README.md'), join(out, 'README.md'));
  for (const f of ['LICENSE-MIT', 'LICENSE-APACHE']) await cp(join(repo, f), join(out, f));
  const manifest = {
    name: 'pathmanifold-lab',
    version,
    description: "<pathmanifold-lab>: Kim & Minor's path-manifold controller as a custom element for course notes and slides (WebAssembly, no bundler, no CDN)",
    type: 'module',
    license,
    keywords: ['custom-element', 'web-component', 'robotics', 'control', 'unicycle', 'wasm', 'teaching'],
    exports: {
      '.': './js/lab-element.js',
      './lab-element.js': './js/lab-element.js',
      './lab.css': './lab.css',
      './package.json': './package.json',
    },
    module: './js/lab-element.js',
    browser: './js/lab-element.js',
    sideEffects: ['./js/lab-element.js'],
    files: [...FILES.map((f) => (f.includes('.') ? f : `${f}/`)), 'README.md', 'LICENSE-MIT', 'LICENSE-APACHE'],
  };
  await writeFile(join(out, 'package.json'), `${JSON.stringify(manifest, null, 2)}\n`);
  return out;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const out = await buildPackage(process.argv[2] ? resolve(process.argv[2]) : undefined);
  console.log(`the npm package of <pathmanifold-lab>: ${out} (npm pack there makes the tarball)`);
}
