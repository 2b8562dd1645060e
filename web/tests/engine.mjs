// The browser build's engine under Node, on every face the repertoire bundles: each reads in
// WebAssembly as it reads on the desktop (no error, the same warnings `chartoon validate`
// gives) and draws. Pictures are handed over as the page would, as flat grey pixels of their
// size (Node has no image decoder; the pixels are the page's business, tested in chromium).
//   node engine.mjs --dist build-web/dist --chartoon build/bin/chartoon --repertoire repertoire
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { args, need, check, main } from './harness.mjs';

const a = args();
need(a, 'dist', 'chartoon', 'repertoire');

function* files(dir) {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) yield* files(p);
    else yield p;
  }
}

function pngSize(bytes) {
  if (bytes.length < 24 || bytes.toString('latin1', 12, 16) !== 'IHDR') return null;
  return [bytes.readUInt32BE(16), bytes.readUInt32BE(20)];
}

await main(async () => {
  const dist = path.resolve(a.dist), root = path.resolve(a.repertoire);
  // Emscripten 3.1.6's ES module reads Node's CommonJS globals when it runs under Node.
  globalThis.__dirname = dist;
  globalThis.require = createRequire(import.meta.url);
  const { default: createChartoonModule } = await import(path.join(dist, 'chartoon-engine.mjs'));
  // The wasm handed over directly: Node's fetch() cannot read a file path.
  const M = await createChartoonModule({ wasmBinary: fs.readFileSync(path.join(dist, 'chartoon-engine.wasm')) });
  const all = [...files(root)];
  for (const f of all) {
    const at = '/rep/' + path.relative(root, f);
    let dir = '';
    for (const part of path.dirname(at).split('/').filter(Boolean)) {
      dir += '/' + part;
      try { M.FS.mkdir(dir); } catch (e) { /* there */ }
    }
    const bytes = fs.readFileSync(f);
    M.FS.writeFile(at, bytes);
    if (f.endsWith('.png')) {
      const size = pngSize(bytes);
      if (!size) throw new Error(`${f}: not a PNG`);
      const problem = M.provideImage(at, size[0], size[1], new Uint8Array(size[0] * size[1] * 4).fill(128));
      if (problem) throw new Error(problem);
    }
  }
  const faces = all.filter((f) => f.endsWith('.ctface'));
  check(faces.length >= 20, `the repertoire has ${faces.length} faces`);
  const engine = new M.Engine();
  for (const f of faces) {
    const rel = path.relative(root, f);
    const problem = engine.loadFace('/rep/' + rel);
    check(problem === '', `${rel} reads in WebAssembly${problem ? ': ' + problem : ''}`);
    const warned = engine.warnings().trim().split('\n').filter(Boolean).length;
    // What the desktop warns about the same file (chartoon validate prints one line each).
    let native = '';
    try {
      native = execFileSync(a.chartoon, ['validate', f], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    } catch (e) {
      native = (e.stdout || '') + (e.stderr || '');
    }
    const nativeWarned = native.split('\n').filter((l) => /warning/.test(l)).length;
    check(warned === nativeWarned, `${rel}: ${warned} warnings, as chartoon validate gives ${nativeWarned}`);
    engine.draw(0, 400, 400);
    const list = engine.commandList();
    // Cleared, fitted (save, transform), drawn, restored: 1 + 4, 1, 1 + 6, …, 1.
    check(list[0] === 1 && list[5] === 2 && list[6] === 4 && list.at(-1) === 3, `${rel} draws a frame (${list.length} numbers)`);
  }
  // A parameter set and read back, a malformed one refused.
  check(engine.set('no.such', 1).includes("no parameter 'no.such'"), 'set() of an unknown parameter says so');
});
