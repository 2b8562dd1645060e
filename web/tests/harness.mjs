// What the browser tests share: a static web server on loopback, Debian's chromium headless
// through puppeteer-core (no browser is downloaded), the chartoon command, and comparing a
// canvas with a PNG the desktop drew, in the page itself (docs/web.md, "Tests").
import puppeteer from 'puppeteer-core';
import { execFileSync, spawn } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';

export function args() {
  const out = {};
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; ++i) {
    if (!argv[i].startsWith('--')) throw new Error(`unexpected argument ${argv[i]}`);
    out[argv[i].slice(2)] = argv[i + 1];
    ++i;
  }
  return out;
}

export function need(a, ...names) {
  for (const n of names) if (!a[n]) throw new Error(`--${n} is required`);
}

export function freshDir(dir) {
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  return dir;
}

export function chartoon(bin, ...argv) {
  return execFileSync(bin, argv, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

// `chartoon export-web FACE [MOTION] -o DIR`: the site the element tests open.
export function exportSite(bin, face, motion, dir) {
  console.log(chartoon(bin, 'export-web', face, ...(motion ? [motion] : []), '-o', dir).trim());
  return {
    faceFile: fs.readdirSync(path.join(dir, 'face')).find((f) => f.endsWith('.ctface')),
    motionFile: fs.readdirSync(dir).find((f) => f.endsWith('.ctanim') || f.endsWith('.ctmovie')),
  };
}

// In every page of `page`, before its scripts: counts of what it draws and asks for. Each
// frame the player draws is one replay, which starts with setTransform on the canvas's
// context; window.draws(canvas) is how many there were on that canvas (every canvas without
// one), window.rafs the requestAnimationFrame calls, window.timers the setTimeout calls.
export async function countDraws(page) {
  await page.evaluateOnNewDocument(() => {
    const byCanvas = new WeakMap();
    let all = 0;
    const setTransform = CanvasRenderingContext2D.prototype.setTransform;
    CanvasRenderingContext2D.prototype.setTransform = function (...a) {
      if (a.length === 6 && a.join() === '1,0,0,1,0,0') {
        ++all;
        byCanvas.set(this.canvas, (byCanvas.get(this.canvas) || 0) + 1);
      }
      return setTransform.apply(this, a);
    };
    window.draws = (canvas) => (canvas ? byCanvas.get(canvas) || 0 : all);
    // The canvas of a <chartoon-player>, in its shadow root.
    window.canvasOf = (el) => el.shadowRoot.querySelector('canvas');
    window.rafs = 0;
    const raf = window.requestAnimationFrame;
    window.requestAnimationFrame = function (cb) { ++window.rafs; return raf.call(window, cb); };
    window.timers = 0;
    const timeout = window.setTimeout;
    window.setTimeout = function (...a) { ++window.timers; return timeout.apply(window, a); };
  });
}

// A WebSocket server on loopback, as small as the tests need (RFC 6455: the handshake, text
// messages out, the close): it counts the pages that connect and leave, and sends them text.
export async function wsServer() {
  const sockets = new Set();
  const stats = { connections: 0, closed: 0 };
  const server = http.createServer((req, res) => { res.writeHead(426); res.end(); });
  server.on('upgrade', (req, socket) => {
    const key = req.headers['sec-websocket-key'];
    const accept = crypto.createHash('sha1').update(key + '258EAFA5-E914-47DA-95CA-C5AB0DC85B11').digest('base64');
    socket.write(`HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Accept: ${accept}\r\n\r\n`);
    sockets.add(socket);
    ++stats.connections;
    let gone = false;
    const leave = () => { if (gone) return; gone = true; sockets.delete(socket); ++stats.closed; };
    socket.on('data', (d) => {
      // A close frame from the page (opcode 8): answered, and the connection ends.
      if ((d[0] & 0x0f) === 8) {
        socket.end(Buffer.from([0x88, 0]));
        leave();
      }
    });
    socket.on('close', leave);
    socket.on('error', leave);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const frame = (text) => {
    const payload = Buffer.from(text, 'utf8');
    const head = payload.length < 126 ? Buffer.from([0x81, payload.length]) : Buffer.from([0x81, 126, payload.length >> 8, payload.length & 255]);
    return Buffer.concat([head, payload]);
  };
  return {
    url: `ws://127.0.0.1:${server.address().port}/`,
    stats,
    open: () => sockets.size,
    send: (text) => { for (const s of sockets) s.write(frame(text)); },
    // Ends every connection from this side, as a performer's player does when it stops.
    drop: () => { for (const s of sockets) s.end(Buffer.from([0x88, 0])); },
    close: () => { for (const s of sockets) s.destroy(); return new Promise((r) => server.close(r)); },
  };
}

// A port nothing listens on (taken from the system, then let go).
export async function deadPort() {
  const server = http.createServer();
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  const port = server.address().port;
  await new Promise((r) => server.close(r));
  return port;
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A long-running chartoon (play --serve-ws): resolves once its stderr has said `ready`.
export function startChartoon(bin, argv, ready) {
  const child = spawn(bin, argv, { stdio: ['ignore', 'pipe', 'pipe'] });
  let err = '';
  const started = new Promise((resolve, reject) => {
    child.stderr.on('data', (d) => {
      err += d;
      if (ready.test(err)) resolve(child);
    });
    child.on('exit', (code) => reject(new Error(`chartoon ${argv.join(' ')} ended (${code}) before it was ready:\n${err}`)));
  });
  return { child, started, stderr: () => err };
}

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm',
                '.png': 'image/png', '.jpg': 'image/jpeg', '.gif': 'image/gif', '.ctface': 'application/xml',
                '.ctanim': 'application/xml', '.ctmovie': 'text/plain' };

// Serves `root` on 127.0.0.1 at a port the system picks.
export async function serve(root) {
  const server = http.createServer((req, res) => {
    const p = path.join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname));
    if (!p.startsWith(root) || !fs.existsSync(p) || !fs.statSync(p).isFile()) {
      res.writeHead(404);
      return res.end();
    }
    res.writeHead(200, { 'Content-Type': types[path.extname(p)] || 'application/octet-stream', 'Cache-Control': 'no-store' });
    fs.createReadStream(p).pipe(res);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  return { url: `http://127.0.0.1:${server.address().port}`, close: () => new Promise((r) => server.close(r)) };
}

export async function browser(extraArgs = [], chromium = '/usr/bin/chromium') {
  if (!fs.existsSync(chromium)) throw new Error(`${chromium} is not there: scripts/setup.sh installs Debian's chromium`);
  return puppeteer.launch({
    executablePath: chromium,
    headless: true,
    userDataDir: fs.mkdtempSync(path.join(os.tmpdir(), 'chartoon-chromium-')),
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--hide-scrollbars', '--force-color-profile=srgb', ...extraArgs],
  });
}

// Page messages go to the test's output; page errors fail the test.
export function watch(page, errors) {
  page.on('console', (m) => console.log(`page: ${m.text()}`));
  page.on('pageerror', (e) => errors.push(e.message));
}

// In the page: the canvas against a PNG (a URL on the same server). Returns the largest
// difference of any channel of any pixel, the mean, and the share of pixels differing by more
// than `loose`, and writes a diff image (red where they differ) when asked.
export async function compareCanvas(page, canvasSelector, pngUrl, loose = 48) {
  return page.evaluate(async (sel, url, looseBy) => {
    const canvas = document.querySelector(sel);
    const w = canvas.width, h = canvas.height;
    const got = canvas.getContext('2d').getImageData(0, 0, w, h).data;
    const bitmap = await createImageBitmap(await (await fetch(url)).blob(), { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
    if (bitmap.width !== w || bitmap.height !== h) return { error: `the canvas is ${w}x${h}, the PNG ${bitmap.width}x${bitmap.height}` };
    const c = new OffscreenCanvas(w, h);
    const cx = c.getContext('2d');
    cx.drawImage(bitmap, 0, 0);
    const want = cx.getImageData(0, 0, w, h).data;
    const diff = cx.createImageData(w, h);
    let max = 0, sum = 0, far = 0;
    for (let i = 0; i < got.length; i += 4) {
      let d = 0;
      for (let k = 0; k < 4; ++k) d = Math.max(d, Math.abs(got[i + k] - want[i + k]));
      max = Math.max(max, d);
      sum += d;
      if (d > looseBy) ++far;
      const shade = 255 - Math.min(255, d * 4);
      diff.data.set(d ? [255, shade, shade, 255] : [want[i] / 3 + 170, want[i + 1] / 3 + 170, want[i + 2] / 3 + 170, 255], i);
    }
    cx.putImageData(diff, 0, 0);
    const blob = await c.convertToBlob({ type: 'image/png' });
    const bytes = new Uint8Array(await blob.arrayBuffer());
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return { max, mean: sum / (got.length / 4), farShare: far / (got.length / 4), diffPng: btoa(s) };
  }, canvasSelector, pngUrl, loose);
}

// The canvas size a face asks for (its <chartoon-face width height>), in CSS pixels.
export function faceSize(file) {
  const text = fs.readFileSync(file, 'utf8');
  const attr = (n) => Number(new RegExp(`<chartoon-face[^>]*\\s${n}="([\\d.]+)"`).exec(text)[1]);
  return [attr('width'), attr('height')];
}

// In the page: a second player, window.probe, on a canvas #probe of w × h CSS pixels at the
// top left, with the face (and the motion, when given) loaded from the page's folder.
export async function openProbe(page, w, h, faceUrl, motionUrl = null) {
  await page.evaluate(async (cw, ch, f, m) => {
    document.getElementById('probe')?.remove();
    const c = document.createElement('canvas');
    c.id = 'probe';
    c.style.cssText = `width:${cw}px;height:${ch}px;position:absolute;left:0;top:0`;
    document.body.append(c);
    const { ChartoonPlayer } = await import('./chartoon-player.js');
    window.probe = await ChartoonPlayer.create(c);
    await window.probe.loadFace(f);
    if (m) await window.probe.loadMotion(m);
  }, w, h, faceUrl, motionUrl);
}

// The canvas as a PNG file.
export async function saveCanvas(page, canvasSelector, file) {
  const data = await page.evaluate((sel) => document.querySelector(sel).toDataURL('image/png'), canvasSelector);
  fs.writeFileSync(file, Buffer.from(data.split(',')[1], 'base64'));
}

export function check(ok, message) {
  if (!ok) throw new Error(message);
  console.log(`ok: ${message}`);
}

export async function main(run) {
  try {
    await run();
    process.exit(0);
  } catch (e) {
    console.error(`FAILED: ${e.message}`);
    process.exit(1);
  }
}
