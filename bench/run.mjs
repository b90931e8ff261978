// The browser half of `cargo xtask bench`: measures the built site in headless Chromium against
// the hand-written baseline (bench/baseline/), alternating the two in every round, and prints
// and writes the figures. Run it through `cargo xtask bench`, which builds dist/, assembles the
// bench site (dist/ plus baseline/), serves it, runs the native bench and passes its result here.
//
//   node bench/run.mjs --base-url http://127.0.0.1:PORT --site DIR [--rounds 5] [--steps 300]
//                      [--updates 90] [--loads 4] [--native view_ns,analyse_ns]
//                      [--out bench-results/latest.json] [--md bench-results/latest.md]
//
// A round loads ours and the baseline (in alternating order), each in its own fresh context,
// waits for both first complete paints, then drags the q1 slider and sets `state`
// programmatically on both, in chunks that alternate between the two pages; then it loads each
// `--loads` more times for interactive samples (which put q₁ on the slider) and `--loads` more
// for first-paint samples (which send no input), with a copy of our embed page without its
// scripts between the two of each such pair, and the lesson page once. Every figure is a median;
// ratios are ours / baseline from the same run, because the machine is noisy and only ratios
// measured side by side hold. Budgets are checked by reading these figures, never by a timed
// test.

import { chromium } from 'playwright-core';
import { readFileSync, writeFileSync, mkdirSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { gzipSync } from 'node:zlib';
import os from 'node:os';

const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const LAUNCH_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];
const VIEWPORT = { width: 1280, height: 720 };
/** The drag and the updates are split into this many chunks, alternating the two pages. */
const DRAG_CHUNKS = 6;
const UPDATE_CHUNKS = 6;
/** Longer than the widget's 700 ms live-region delay, with room for a busy machine. */
const ANNOUNCEMENT_SETTLE_MS = 1500;
/** The readouts of the default state, which mark the first complete render. */
const DEFAULT_READOUTS = { tip: '(1.000, 1.000)', velocity: '(0.000, 0.500)', error: '0.004999' };
/** The q₁ the interactive probe puts on the slider, and the tip that answers it. */
const PROBE_Q1 = '30';
const PROBE_TIP = '(0.366, 1.366)';
/** What the first-render probe logs once it has every time it was asked for. */
const PROBE_DONE = 'jacobian-arm bench: first render measured';
const BUDGETS = {
  embedGzip: 40_000,
  wasmGzip: 30_000,
  firstPaintRatio: 0.5,
  interactiveRatio: 1.0,
  dragScriptRatio: 1.1,
  dragTaskRatio: 1.1,
  nativeUpdateNs: 20_000,
  laidOutNodes: 700,
};

const VARIANTS = {
  ours: { label: 'ours', path: '/embed.html', host: 'jacobian-arm' },
  baseline: { label: 'baseline', path: '/baseline/embed.html', host: 'baseline-arm' },
  lesson: { label: 'lesson', path: '/index.html', host: 'jacobian-arm' },
  // Written by `cargo xtask bench` (see crates/xtask/src/bench.rs).
  withoutScripts: { label: 'without scripts', path: '/embed-without-scripts.html', host: 'jacobian-arm' },
};
/** The Performance domain's cumulative durations we report, in seconds there, ms here. */
const METRICS = [
  ['task', 'TaskDuration', 'task'],
  ['script', 'ScriptDuration', 'script'],
  ['style', 'RecalcStyleDuration', 'style'],
  ['layout', 'LayoutDuration', 'layout'],
  // Main-thread CPU time: unlike the durations above it does not grow while another process
  // holds the core, so it shows whether a difference is work or the machine.
  ['cpu', 'ThreadTime', 'main-thread CPU'],
  // The bench's own frame waits (Runtime.evaluate), included in task above, same for both.
  ['devtools', 'DevToolsCommandDuration', 'of which DevTools commands'],
];

function parseArgs(argv) {
  const options = {
    baseUrl: 'http://127.0.0.1:8000', site: 'dist', rounds: 5, steps: 300, updates: 90,
    loads: 4, native: null, out: 'bench-results/latest.json', md: 'bench-results/latest.md',
  };
  const names = {
    '--base-url': 'baseUrl', '--site': 'site', '--rounds': 'rounds', '--steps': 'steps',
    '--updates': 'updates', '--loads': 'loads', '--native': 'native', '--out': 'out',
    '--md': 'md',
  };
  for (let i = 0; i < argv.length; i += 2) {
    const name = names[argv[i]];
    if (!name || argv[i + 1] === undefined) throw new Error(`bad argument ${argv[i]}`);
    options[name] = argv[i + 1];
  }
  for (const key of ['rounds', 'steps', 'updates', 'loads']) {
    options[key] = Number(options[key]);
    if (!Number.isInteger(options[key]) || options[key] < (key === 'loads' ? 0 : 1)) throw new Error(`--${key}: not a valid count`);
  }
  if (options.native) {
    const [viewNs, analyseNs, viewCpuNs, analyseCpuNs] = options.native.split(',').map(Number);
    options.native = { viewNs, analyseNs, viewCpuNs, analyseCpuNs };
  }
  return options;
}

const median = (values) => {
  const sorted = values.filter(Number.isFinite).sort((a, b) => a - b);
  if (sorted.length === 0) return NaN;
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
};

/** How many times `ratioInterval` resamples; enough for steady 2.5 % and 97.5 % points. */
const RESAMPLES = 4000;
/** Fewer pairs than this get no interval: the resampled medians could take too few values. */
const MIN_PAIRS = 10;

/**
 * A 95 % bootstrap interval for median(ours) / median(baseline) from pairs of samples taken side
 * by side (same round, same position): pairs are drawn again, with replacement, both samples of a
 * pair together, so that the machine's drift between rounds moves both pages alike, and the
 * middle 95 % of the resampled ratios is kept. It says how closely this run's samples pin the
 * ratio down; runs at other times have moved further (see BENCHMARKS.md). The generator is
 * seeded, so the same samples always give the same interval.
 * @param {number[]} ours
 * @param {number[]} baseline the same length as `ours`, sample i taken beside ours[i]
 * @returns {{ low: number, high: number } | null}
 */
function ratioInterval(ours, baseline) {
  const pairs = ours
    .map((value, i) => [value, baseline[i]])
    .filter(([a, b]) => Number.isFinite(a) && Number.isFinite(b));
  if (pairs.length < MIN_PAIRS) return null;
  let seed = 0x9e3779b9;
  // mulberry32: small, fast and good enough to pick sample indices.
  const random = () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const ratios = [];
  for (let i = 0; i < RESAMPLES; i += 1) {
    const drawn = pairs.map(() => pairs[Math.floor(random() * pairs.length)]);
    ratios.push(median(drawn.map(([a]) => a)) / median(drawn.map(([, b]) => b)));
  }
  ratios.sort((x, y) => x - y);
  return { low: ratios[Math.floor(0.025 * RESAMPLES)], high: ratios[Math.ceil(0.975 * RESAMPLES) - 1] };
}

/**
 * Runs before any page script, once an animation frame from the start: finds the widget's
 * shadow root (rendered in the page's HTML, or attached by a script), notes when it first shows
 * the default readouts with its stylesheets loaded (`complete`), then when that frame has been
 * painted (`painted`). With `interactive`, from then on it also puts q₁ = 30° on the slider and
 * fires `input` every frame, as a reader who does not wait would, until the tip readout answers
 * (`interactive`). Times are performance.now(): milliseconds since navigation start.
 */
function firstRenderProbe([expected, interactive, q1, tip, PROBE_DONE]) {
  window.__bench = { complete: null, painted: null, interactive: null };
  const host = () => document.querySelector('jacobian-arm, baseline-arm');
  const readout = (root, key) => root.querySelector(`span[data-readout="${key}"]`)?.textContent;
  const styled = (root) => [...root.querySelectorAll('link[rel="stylesheet"]')].every((link) => link.sheet)
    && root.querySelectorAll('link[rel="stylesheet"], style').length > 0;
  const check = () => {
    const root = host()?.shadowRoot;
    const bench = window.__bench;
    if (root && bench.complete === null && styled(root)
      && Object.entries(expected).every(([key, text]) => readout(root, key) === text)) {
      bench.complete = performance.now();
      // A message posted from a frame callback arrives once that frame has been rendered.
      requestAnimationFrame(() => {
        const channel = new MessageChannel();
        channel.port1.onmessage = () => { bench.painted = performance.now(); };
        channel.port2.postMessage(null);
      });
    }
    if (interactive && root && bench.complete !== null && bench.interactive === null) {
      if (readout(root, 'tip') === tip) {
        bench.interactive = performance.now();
      } else {
        const slider = root.querySelector('#slider-q1');
        if (slider) {
          slider.value = q1;
          slider.dispatchEvent(new Event('input', { bubbles: true, composed: true }));
        }
      }
    }
    if (bench.painted === null || (interactive && bench.interactive === null)) requestAnimationFrame(check);
    // Said on the console, which the driver hears without running anything in the page: a
    // script evaluated to poll for it would land in the start-up being measured.
    else console.log(PROBE_DONE);
  };
  requestAnimationFrame(check);
}

/** The page's DOM nodes, shadow trees included, and how many of them have a layout box. */
async function nodeCounts(page, cdp) {
  const dom = await page.evaluate(() => {
    let count = 0;
    const walk = (node) => {
      count += 1;
      if (node.shadowRoot) walk(node.shadowRoot);
      for (const child of node.childNodes) walk(child);
    };
    walk(document);
    return count;
  });
  const snapshot = await cdp.send('DOMSnapshot.captureSnapshot', { computedStyles: [] });
  const laidOut = snapshot.documents.reduce((sum, document) => sum + document.layout.nodeIndex.length, 0);
  return { dom, laidOut };
}

async function metrics(cdp) {
  const { metrics: list } = await cdp.send('Performance.getMetrics');
  const byName = Object.fromEntries(list.map(({ name, value }) => [name, value]));
  return Object.fromEntries(METRICS.map(([key, name]) => [key, (byName[name] ?? NaN) * 1000]));
}

const perStep = (before, after, count) =>
  Object.fromEntries(METRICS.map(([key]) => [key, (after[key] - before[key]) / count]));

const FRAME = 'new Promise((resolve) => requestAnimationFrame(() => resolve()))';
const nextFrame = (cdp) => cdp.send('Runtime.evaluate', { expression: FRAME, awaitPromise: true });
const mouse = (cdp, type, x, y, pressed) => cdp.send('Input.dispatchMouseEvent', {
  type, x, y, button: pressed || type !== 'mouseMoved' ? 'left' : 'none',
  buttons: pressed ? 1 : 0, clickCount: type === 'mouseMoved' ? 0 : 1,
});

/**
 * Loads one page in a fresh browser context (cold cache) and waits for its first complete
 * render. Returns the open page, to be driven and then closed with `close()`.
 */
async function open(browser, options, variant, interactive = false) {
  const context = await browser.newContext({ viewport: VIEWPORT, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (error) => errors.push(String(error)));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.addInitScript(firstRenderProbe, [DEFAULT_READOUTS, interactive, PROBE_Q1, PROBE_TIP, PROBE_DONE]);
  const cdp = await context.newCDPSession(page);
  const requests = new Map();
  cdp.on('Network.requestWillBeSent', ({ requestId, request }) => {
    if (!request.url.startsWith('data:')) requests.set(requestId, { url: request.url, done: false });
  });
  cdp.on('Network.responseReceived', ({ requestId, response }) => {
    const entry = requests.get(requestId);
    if (entry) entry.status = response.status;
  });
  cdp.on('Network.loadingFinished', ({ requestId, encodedDataLength }) => {
    const entry = requests.get(requestId);
    if (entry) Object.assign(entry, { wire: encodedDataLength, done: true });
  });
  cdp.on('Network.loadingFailed', ({ requestId, errorText }) => {
    const entry = requests.get(requestId);
    if (entry) Object.assign(entry, { failed: errorText, done: true });
  });
  await cdp.send('Network.enable');
  await cdp.send('Performance.enable');

  // Listened for before the page starts, so the probe's word cannot be missed.
  const measured = page
    .waitForEvent('console', { predicate: (message) => message.text() === PROBE_DONE, timeout: 30_000 })
    .then(() => true, () => false);
  await page.goto(options.baseUrl + variant.path, { waitUntil: 'load' });
  if (!(await measured)) {
    await context.close();
    throw new Error(`${variant.path}: the default readouts never appeared in <${variant.host}>'s shadow root${errors.length ? `; page errors: ${errors.join(' | ')}` : ''}`);
  }
  const firstRender = await page.evaluate(() => ({ ...window.__bench }));
  for (let wait = 0; [...requests.values()].some((r) => !r.done) && wait < 50; wait += 1) {
    await page.waitForTimeout(100);
  }
  const files = [...requests.values()].map((r) => ({
    path: new URL(r.url).pathname, status: r.status, wire: r.wire, failed: r.failed,
  }));
  const bad = files.filter((f) => f.failed || f.status !== 200);
  if (bad.length) {
    await context.close();
    throw new Error(`${variant.path}: requests failed: ${JSON.stringify(bad)}`);
  }
  const nodes = await nodeCounts(page, cdp);
  return { variant, page, cdp, errors, firstRender, files, nodes, close: () => context.close() };
}

/** Loads a page, records its first render (and, with `interactive`, its first answer to
 * input) and transfer, and closes it. */
async function load(browser, options, variant, interactive = false) {
  const opened = await open(browser, options, variant, interactive);
  await opened.close();
  return { firstRender: opened.firstRender, files: opened.files, nodes: opened.nodes };
}

const zero = () => Object.fromEntries(METRICS.map(([key]) => [key, 0]));
const accumulate = (sum, before, after) => {
  for (const [key] of METRICS) sum[key] += after[key] - before[key];
};
const divide = (sum, count) => Object.fromEntries(METRICS.map(([key]) => [key, sum[key] / count]));

/**
 * Drives ours and the baseline, both open, in chunks that alternate between them (ABBA), so
 * that each ratio compares work done seconds apart, not a round apart: the drag of the q1
 * slider and the programmatic updates. Returns each page's figures.
 */
async function interact(options, pages, order) {
  const chunkOrder = (chunk) => (chunk % 2 === 0 ? order : [...order].reverse());
  const results = {};
  for (const opened of pages) {
    const { page, cdp, variant } = opened;
    await page.locator(variant.host).evaluate((element) => {
      window.__inputs = 0;
      element.addEventListener('input', () => { window.__inputs += 1; });
    });
    const box = await page.locator('#slider-q1').boundingBox();
    opened.drag = { y: box.y + box.height / 2, left: box.x + 1, right: box.x + box.width - 1, sum: zero() };
    await mouse(cdp, 'mouseMoved', opened.drag.left, opened.drag.y, false);
    await nextFrame(cdp);
    await nextFrame(cdp);
  }
  // The drag: press at the left end of the track, move to the right end in `steps` moves, one
  // a frame, release; chunk 0 holds the press and the last chunk the release.
  const chunks = DRAG_CHUNKS;
  for (let chunk = 0; chunk < chunks; chunk += 1) {
    for (const opened of chunkOrder(chunk).map((name) => pages.find((p) => p.variant === VARIANTS[name]))) {
      const { cdp, drag: { y, left, right, sum } } = opened;
      const before = await metrics(cdp);
      if (chunk === 0) {
        await mouse(cdp, 'mousePressed', left, y, true);
        await nextFrame(cdp);
      }
      const [from, to] = [Math.round((options.steps * chunk) / chunks), Math.round((options.steps * (chunk + 1)) / chunks)];
      for (let step = from + 1; step <= to; step += 1) {
        await mouse(cdp, 'mouseMoved', left + ((right - left) * step) / options.steps, y, true);
        await nextFrame(cdp);
      }
      if (chunk === chunks - 1) {
        await mouse(cdp, 'mouseReleased', right, y, true);
        await nextFrame(cdp);
        await nextFrame(cdp);
      }
      accumulate(sum, before, await metrics(cdp));
    }
  }
  // The live region speaks 700 ms after the last change; let both have spoken.
  await new Promise((resolve) => { setTimeout(resolve, ANNOUNCEMENT_SETTLE_MS); });
  for (const opened of pages) {
    const { page, variant } = opened;
    results[variant.label] = {
      drag: divide(opened.drag.sum, options.steps),
      dragInputs: await page.evaluate(() => window.__inputs),
      dragEnd: await markup(page, variant.host),
    };
    opened.update = zero();
  }
  // Programmatic updates: `element.state = { q1 }` for q1 from −180° to 180° in `updates`
  // steps, one a frame, each set from an animation-frame callback (so the work counts as
  // script on both pages), and one more frame for a widget that renders on the next frame.
  const total = options.updates + 1;
  for (let chunk = 0; chunk < UPDATE_CHUNKS; chunk += 1) {
    const [from, to] = [Math.round((total * chunk) / UPDATE_CHUNKS), Math.round((total * (chunk + 1)) / UPDATE_CHUNKS)];
    for (const opened of chunkOrder(chunk).map((name) => pages.find((p) => p.variant === VARIANTS[name]))) {
      const before = await metrics(opened.cdp);
      await opened.page.locator(opened.variant.host).evaluate((element, [start, end, count]) => new Promise((resolve) => {
        let i = start;
        const tick = () => {
          element.state = { q1: -180 + (360 * i) / count };
          i += 1;
          requestAnimationFrame(i < end ? tick : () => requestAnimationFrame(() => resolve()));
        };
        requestAnimationFrame(tick);
      }), [from, to, options.updates]);
      accumulate(opened.update, before, await metrics(opened.cdp));
    }
  }
  await new Promise((resolve) => { setTimeout(resolve, ANNOUNCEMENT_SETTLE_MS); });
  for (const opened of pages) {
    const result = results[opened.variant.label];
    result.update = divide(opened.update, total);
    result.updateEnd = await markup(opened.page, opened.variant.host);
    result.firstRender = opened.firstRender;
    result.files = opened.files;
    result.nodes = opened.nodes;
    if (opened.errors.length) result.errors = opened.errors;
  }
  return results;
}

/**
 * The shadow root's content in a canonical form: elements with their attributes sorted, text,
 * and no stylesheet links (their URLs differ). Attribute order is how the markup was written,
 * not work done per input, so it is left out of the comparison.
 */
const markup = (page, host) => page.locator(host).evaluate((element) => {
  const write = (node) => {
    if (node.nodeType === Node.TEXT_NODE) return JSON.stringify(node.data);
    if (node.nodeType !== Node.ELEMENT_NODE || node.localName === 'link') return '';
    const attributes = [...node.attributes].map((a) => `${a.name}=${JSON.stringify(a.value)}`).sort();
    return `<${[node.localName, ...attributes].join(' ')}>${[...node.childNodes].map(write).join('')}</>`;
  };
  return [...element.shadowRoot.childNodes].map(write).join('');
});

function fileSizes(site, path) {
  const file = join(site, path.endsWith('/') ? `${path}index.html` : path);
  const bytes = readFileSync(file);
  return { raw: statSync(file).size, gzip: gzipSync(bytes, { level: 9 }).length };
}

function kind(path) {
  if (path.endsWith('.wasm')) return 'wasm';
  if (path.endsWith('.html')) return 'HTML';
  if (path.endsWith('.css')) return 'CSS';
  if (path.startsWith('/pkg/')) return 'JS glue';
  if (path.endsWith('.js')) return 'JS';
  return 'other';
}

function transferTable(site, loads) {
  // Files are the same in every round; wire bytes (headers included) are medians.
  const paths = [...new Set(loads.flatMap((load) => load.files.map((f) => f.path)))];
  const files = paths.map((path) => ({
    path, kind: kind(path), ...fileSizes(site, path),
    wire: median(loads.map((load) => load.files.find((f) => f.path === path)?.wire)),
  }));
  const total = (key) => files.reduce((sum, f) => sum + f[key], 0);
  return { files, total: { raw: total('raw'), gzip: total('gzip'), wire: total('wire') } };
}

const fmt = (value, digits = 3) => (Number.isFinite(value) ? value.toFixed(digits) : '–');

function table(headers, rows) {
  const widths = headers.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
  const line = (cells) => `| ${cells.map((c, i) => (i === 0 ? String(c).padEnd(widths[i]) : String(c).padStart(widths[i]))).join(' | ')} |`;
  return [line(headers), `|${widths.map((w, i) => (i === 0 ? `:${'-'.repeat(w + 1)}` : `${'-'.repeat(w + 1)}:`)).join('|')}|`, ...rows.map(line)].join('\n');
}

async function main() {
  const options = parseArgs(process.argv.slice(2));
  const started = Date.now();
  const loadAtStart = os.loadavg()[0];
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  const chromiumVersion = browser.version();
  const runs = { ours: [], baseline: [], lesson: [] };
  // First-render samples: each round's first load of each page and `--loads` more, none of
  // them sent any input, so that the frame a first paint waits for holds no answer to one.
  const loads = { ours: [], baseline: [], lesson: [] };
  // The extra pairs of those loads, each with the page without scripts loaded between the two.
  const turns = [];
  // Interactive samples: `--loads` more of each page per round, which put q₁ on the slider
  // from their first complete render on.
  const answers = { ours: [], baseline: [] };
  try {
    // One untimed load of each page, so that no variant pays for a cold disk cache.
    for (const variant of Object.values(VARIANTS)) await load(browser, options, variant);
    for (let round = 0; round < options.rounds; round += 1) {
      // Alternate which goes first, so neither always runs on a warmer or busier machine.
      const order = round % 2 === 0 ? ['ours', 'baseline'] : ['baseline', 'ours'];
      const pages = [];
      try {
        for (const name of order) {
          pages.push(await open(browser, options, VARIANTS[name]));
          loads[name].push(pages.at(-1).firstRender);
        }
        // Let both settle (fonts, the resize observer, the first announcement timer).
        await new Promise((resolve) => { setTimeout(resolve, 800); });
        const results = await interact(options, pages, order);
        for (const name of order) runs[name].push(results[name]);
      } finally {
        for (const opened of pages) await opened.close();
      }
      for (let extra = 0; extra < options.loads; extra += 1) {
        for (const name of order) answers[name].push((await load(browser, options, VARIANTS[name], true)).firstRender);
        const turn = { [order[0]]: (await load(browser, options, VARIANTS[order[0]])).firstRender };
        turn.withoutScripts = (await load(browser, options, VARIANTS.withoutScripts)).firstRender;
        turn[order[1]] = (await load(browser, options, VARIANTS[order[1]])).firstRender;
        for (const name of order) loads[name].push(turn[name]);
        turns.push(turn);
      }
      runs.lesson.push(await load(browser, options, VARIANTS.lesson));
      loads.lesson.push(runs.lesson.at(-1).firstRender);
      const [o, b] = [runs.ours.at(-1), runs.baseline.at(-1)];
      console.log(`    round ${round + 1}/${options.rounds}: first paint ${fmt(o.firstRender.painted, 1)} / ${fmt(b.firstRender.painted, 1)} ms, `
        + `drag task ${fmt(o.drag.task)} / ${fmt(b.drag.task)} ms per step (ours / baseline)`);
    }
  } finally {
    await browser.close();
  }

  // Same DOM work: after the same drag and the same updates, both shadow roots must hold the
  // same markup, or the comparison is not like for like.
  const sameMarkup = runs.ours.every((o, i) => o.dragEnd === runs.baseline[i].dragEnd && o.updateEnd === runs.baseline[i].updateEnd);
  let markupDifference = null;
  if (!sameMarkup) {
    const pair = runs.ours.map((o, i) => [o.dragEnd, runs.baseline[i].dragEnd]).find(([a, b]) => a !== b)
      ?? runs.ours.map((o, i) => [o.updateEnd, runs.baseline[i].updateEnd]).find(([a, b]) => a !== b);
    let at = 0;
    while (pair[0][at] === pair[1][at]) at += 1;
    const around = (text) => text.slice(Math.max(0, at - 160), at + 160);
    markupDifference = { ours: around(pair[0]), baseline: around(pair[1]) };
  }
  const errors = [...runs.ours, ...runs.baseline].flatMap((r) => r.errors ?? []);

  // A figure: medians of ours and the baseline, their ratio, and the range of the ratios of
  // samples taken side by side (same round, same position), to show how much the machine moved.
  const intervalText = (f) => (f.interval ? `${fmt(f.interval.low, 2)}–${fmt(f.interval.high, 2)}` : '–');
  const ratioText = (f) => `${fmt(f.ratio, 3)}×${f.interval ? ` (95 % interval ${intervalText(f)})` : ''}`;
  const figure = (samples, label, unit, pick, { digits = 3 } = {}) => {
    const ours = samples.ours.map(pick);
    const base = samples.baseline?.map(pick);
    const paired = base ? ours.map((value, i) => value / base[i]).filter(Number.isFinite) : [];
    return {
      label, unit, digits, ours: { median: median(ours), samples: ours },
      baseline: base ? { median: median(base), samples: base } : null,
      ratio: base ? median(ours) / median(base) : NaN,
      interval: base ? ratioInterval(ours, base) : null,
      pairedRatios: paired.length ? { min: Math.min(...paired), max: Math.max(...paired) } : null,
    };
  };
  const embedRuns = { ours: runs.ours, baseline: runs.baseline };
  const figures = {
    firstComplete: figure(loads, 'embed: the complete widget in the DOM (styled, default readouts)', 'ms', (r) => r.complete, { digits: 1 }),
    firstPaint: figure(loads, 'embed: first paint of the complete widget', 'ms', (r) => r.painted, { digits: 1 }),
    interactive: figure(
      // Loads where either page never answered are left out as pairs, so that ours[i] and
      // baseline[i] stay side by side.
      (() => {
        const answered = answers.ours.map((r, i) => r.interactive !== null && answers.baseline[i]?.interactive != null);
        return { ours: answers.ours.filter((_, i) => answered[i]), baseline: answers.baseline.filter((_, i) => answered[i]) };
      })(),
      'embed: interactive (first slider input answered)', 'ms', (r) => r.interactive, { digits: 1 },
    ),
    withoutScriptsFirstPaint: figure(
      { ours: turns.map((t) => t.withoutScripts), baseline: turns.map((t) => t.baseline) },
      'the embed page without its scripts (a floor): first paint of the complete widget', 'ms', (r) => r.painted, { digits: 1 },
    ),
    scriptsFirstPaint: figure(
      { ours: turns.map((t) => t.ours), baseline: turns.map((t) => t.withoutScripts) },
      'embed: first paint of the complete widget, against the page without its scripts (in the baseline column)', 'ms', (r) => r.painted, { digits: 1 },
    ),
    lessonFirstRender: figure({ ours: loads.lesson }, 'lesson page: first paint of the complete widget', 'ms', (r) => r.painted, { digits: 1 }),
    domNodes: figure(embedRuns, 'embed page: DOM nodes (shadow trees included)', '', (r) => r.nodes.dom, { digits: 0 }),
    laidOutNodes: figure(embedRuns, 'embed page: nodes laid out (layout objects)', '', (r) => r.nodes.laidOut, { digits: 0 }),
    ...Object.fromEntries(METRICS.map(([key, , label]) => [`drag_${key}`, figure(embedRuns, `drag q₁, per step: ${label}`, 'ms', (r) => r.drag[key])])),
    ...Object.fromEntries(METRICS.map(([key, , label]) => [`update_${key}`, figure(embedRuns, `programmatic update (state = {q1}), each: ${label}`, 'ms', (r) => r.update[key])])),
    dragInputs: figure(embedRuns, `input events during the ${options.steps}-step drag`, '', (r) => r.dragInputs, { digits: 0 }),
  };

  const transfer = {
    ours: transferTable(options.site, runs.ours),
    baseline: transferTable(options.site, runs.baseline),
    lesson: transferTable(options.site, runs.lesson),
  };
  const wasm = transfer.ours.files.find((f) => f.kind === 'wasm');
  const native = options.native;
  const check = (label, value, limit, text) => ({ label, value, limit, met: Number.isFinite(value) && value <= limit, text });
  const budgets = [
    check('embed page, gzip total', transfer.ours.total.gzip, BUDGETS.embedGzip, `${transfer.ours.total.gzip} B ≤ 40 KB (40 000 B)`),
    check('wasm, gzip', wasm?.gzip ?? NaN, BUDGETS.wasmGzip, `${wasm?.gzip} B ≤ 30 KB (30 000 B)`),
    check('first paint of the complete widget vs baseline', figures.firstPaint.ratio, BUDGETS.firstPaintRatio,
      `${ratioText(figures.firstPaint)} ≤ 0.500×; the page without its scripts: ${ratioText(figures.withoutScriptsFirstPaint)}`),
    check('interactive vs baseline', figures.interactive.ratio, BUDGETS.interactiveRatio, `${ratioText(figures.interactive)} ≤ 1.000×`),
    check('drag, script per input vs baseline', figures.drag_script.ratio, BUDGETS.dragScriptRatio, `${ratioText(figures.drag_script)} ≤ 1.100×`),
    check('drag, task per input vs baseline', figures.drag_task.ratio, BUDGETS.dragTaskRatio, `${ratioText(figures.drag_task)} ≤ 1.100×`),
    // CPU time where the native bench could read it: wall-clock time grows with the load.
    (() => {
      const cpu = Number.isFinite(native?.viewCpuNs);
      const value = cpu ? native.viewCpuNs : native?.viewNs ?? NaN;
      const text = native ? `${fmt(value / 1000, 2)} µs ${cpu ? 'CPU time' : 'wall clock'} ≤ 20 µs` : 'not measured';
      return check('one view-model update, native', value, BUDGETS.nativeUpdateNs, text);
    })(),
    check('embed page, nodes laid out (aim)', figures.laidOutNodes.ours.median, BUDGETS.laidOutNodes, `${fmt(figures.laidOutNodes.ours.median, 0)} ≤ 700`),
  ];

  const sections = [];
  const sizeRows = (t) => [
    ...t.files.map((f) => [`${f.path} (${f.kind})`, f.raw, f.gzip, f.wire]),
    ['total', t.total.raw, t.total.gzip, t.total.wire],
  ];
  sections.push('### Bytes transferred\n\nraw and gzip -9 per file as served; wire = bytes Chromium received (headers included, the test server does not compress).\n');
  sections.push(`**embed page (ours)**\n\n${table(['file', 'raw B', 'gzip B', 'wire B'], sizeRows(transfer.ours))}\n`);
  sections.push(`**embed page (baseline)**\n\n${table(['file', 'raw B', 'gzip B', 'wire B'], sizeRows(transfer.baseline))}\n`);
  sections.push(`**lesson page (ours)**\n\n${table(['file', 'raw B', 'gzip B', 'wire B'], sizeRows(transfer.lesson))}\n`);
  sections.push(`embed page gzip total, ours / baseline: ${fmt(transfer.ours.total.gzip / transfer.baseline.total.gzip, 2)}×\n`);
  const timeRows = Object.values(figures).map((f) => [
    f.unit ? `${f.label} (${f.unit})` : f.label, fmt(f.ours.median, f.digits),
    f.baseline ? fmt(f.baseline.median, f.digits) : '–', f.baseline ? `${fmt(f.ratio, 2)}×` : '–',
    intervalText(f),
    f.pairedRatios ? `${fmt(f.pairedRatios.min, 2)}–${fmt(f.pairedRatios.max, 2)}` : '–',
  ]);
  const plural = (n, word) => `${n} ${word}${n === 1 ? '' : 's'}`;
  sections.push(`### Time (medians; first render over ${plural(loads.ours.length, 'load')} of each page and ${plural(turns.length, 'load')} of the page without scripts, interactive over ${plural(answers.ours.length, 'load')}, the rest over ${plural(options.rounds, 'round')})\n\n`
    + 'ratio = median of ours / median of the baseline; 95 % interval = where that ratio falls in 95 % of bootstrap resamples of this run\'s side-by-side pairs of samples (none below ' + MIN_PAIRS + ' pairs), which says how closely this run pins it down, not how far another run may move; side-by-side ratios = the smallest and largest ratio of two samples taken in the same round.\n\n'
    + `${table(['figure', 'ours', 'baseline', 'ratio', '95 % interval', 'side-by-side ratios'], timeRows)}\n`);
  if (native) {
    sections.push(`### Native view model (cargo bench -p experiment --bench update --no-default-features --features interactions)\n\n${table(['figure', 'wall clock, median ns', 'CPU time, ns'], [
      ['experiment::view, one update', fmt(native.viewNs, 0), fmt(native.viewCpuNs, 0)],
      ['experiment::analyse only (the maths, no text)', fmt(native.analyseNs, 0), fmt(native.analyseCpuNs, 0)],
      ['ratio view / analyse', `${fmt(native.viewNs / native.analyseNs, 1)}×`, `${fmt(native.viewCpuNs / native.analyseCpuNs, 1)}×`],
    ])}\n`);
  }
  sections.push(`### Budgets\n\n${budgets.map((b) => `- ${b.met ? 'met' : '**NOT MET**'}: ${b.label}: ${b.text}`).join('\n')}\n`);
  sections.push(`Same shadow-root markup as the baseline after the drag and after the updates, every round: ${sameMarkup ? 'yes' : '**NO: the comparison is not like for like**'}.`
    + `${markupDifference ? `\n\nFirst difference (canonical markup; update bench/baseline/baseline.js to build and update the same DOM as the widget):\n\n    ours:     ${markupDifference.ours}\n    baseline: ${markupDifference.baseline}` : ''}`
    + `${errors.length ? `\n\nPage errors: ${errors.join(' | ')}` : ''}\n`);
  const header = `Chromium ${chromiumVersion}, ${os.cpus().length} × ${os.cpus()[0]?.model ?? 'CPU'}, Node ${process.version}; `
    + `${options.rounds} rounds, ${options.steps}-step drag, ${options.updates} updates, viewport ${VIEWPORT.width}×${VIEWPORT.height}; `
    + `${new Date().toISOString()}; ${((Date.now() - started) / 1000).toFixed(0)} s; `
    + `load average ${loadAtStart.toFixed(1)} at the start, ${os.loadavg()[0].toFixed(1)} at the end.`;
  const report = `${header}\n\n${sections.join('\n')}`;
  console.log(`\n${report}`);

  mkdirSync(dirname(options.out), { recursive: true });
  writeFileSync(options.out, `${JSON.stringify({
    date: new Date().toISOString(), chromium: chromiumVersion, node: process.version,
    cpus: os.cpus().length, cpuModel: os.cpus()[0]?.model, viewport: VIEWPORT,
    loadAverage: { start: loadAtStart, end: os.loadavg()[0] },
    config: { rounds: options.rounds, steps: options.steps, updates: options.updates, loads: options.loads },
    transfer, figures, native, budgets, sameMarkup, markupDifference, errors,
  }, null, 2)}\n`);
  mkdirSync(dirname(options.md), { recursive: true });
  writeFileSync(options.md, `# Latest bench results\n\nWritten by \`cargo xtask bench\`; see BENCHMARKS.md.\n\n${report}`);
  console.log(`\n    wrote ${options.out} and ${options.md}`);
  if (!sameMarkup) process.exitCode = 1;
}

main().catch((error) => {
  console.error(`bench: ${error.stack ?? error}`);
  process.exit(1);
});
