// Browser check for the static HTML report pages (results/index.html,
// results/sweeps/<name>/index.html) that the command-line tool writes.
//
// Each page is loaded from disk in Debian's headless Chromium, as a reader
// would open it, and it fails on:
//   - console errors, uncaught page errors, failed requests, HTTP status >= 400;
//   - an <img> that did not load, or that has no alt text;
//   - an <a href> to a #fragment with no such id on the page, to a relative or
//     file: path that does not exist on disk, or to any other scheme
//     (http:, https:, mailto: ...): the pages must work with no network;
//   - a <script src>, stylesheet, @import or url() that points at http(s);
//   - with --rows SELECTOR=N, the first page not having exactly N matches;
//   - at a phone's width, the page as a whole scrolling sideways (wide tables
//     must scroll inside their own container).
// It also saves screenshots at a laptop and a phone viewport, of the first
// screen (<stem>-laptop.png, <stem>-phone.png) and of the whole page
// (<stem>-laptop-full.png, ...), so that a person (or a CI artefact) can see
// what the pages look like.
//
// Usage: node tools/browser-check/check.mjs --screenshots DIR
//          [--rows SELECTOR=N ...] PAGE.html [PAGE.html ...]
// Prints "ok PAGE (I images, L links)" or one "FAIL PAGE: reason" per problem;
// exits 1 if anything failed, 2 on bad arguments, 0 otherwise.

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const USAGE = 'usage: node tools/browser-check/check.mjs --screenshots DIR [--rows SELECTOR=N ...] PAGE.html [PAGE.html ...]';

function parseArgs(argv) {
  const opts = { screenshots: null, rows: [], pages: [] };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--screenshots' && i + 1 < argv.length) opts.screenshots = argv[++i];
    else if (a === '--rows' && i + 1 < argv.length) {
      const m = /^(.+)=(\d+)$/.exec(argv[++i]);
      if (!m) return null;
      opts.rows.push({ selector: m[1].trim(), count: Number(m[2]) });
    } else if (a.startsWith('-')) return null;
    else opts.pages.push(a);
  }
  return opts.screenshots && opts.pages.length ? opts : null;
}

// Chromium's own background connections fail noisily with no network.
const LAUNCH = {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
};
const VIEWPORTS = {
  laptop: { viewport: { width: 1366, height: 900 }, deviceScaleFactor: 1 },
  phone: { viewport: { width: 390, height: 844 }, deviceScaleFactor: 1, isMobile: true, hasTouch: true },
};
const NETWORK_CSS = /@import\s+(url\(\s*)?['"]?\s*https?:|url\(\s*['"]?\s*https?:/i;

// "results/sweeps/envelope/index.html" -> "results_sweeps_envelope_index"
function stem(abs) {
  return path.relative(process.cwd(), abs).split(path.sep)
    .filter((s) => s && s !== '.' && s !== '..').join('_').replace(/\.html?$/i, '');
}

// Opens the page in a new context, recording every console error, page error
// and failed request in `problems`, and waits for all images (even lazy ones).
async function open(browser, url, device, problems) {
  const context = await browser.newContext(VIEWPORTS[device]);
  const page = await context.newPage();
  page.on('console', (m) => {
    // "Failed to load resource" repeats a requestfailed/response event below.
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) {
      problems.add(`console error: ${m.text()}`);
    }
  });
  page.on('pageerror', (e) => problems.add(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.add(`request failed: ${r.url()} (${r.failure()?.errorText})`));
  page.on('response', (r) => { if (r.status() >= 400) problems.add(`HTTP ${r.status()}: ${r.url()}`); });
  try {
    await page.goto(url, { waitUntil: 'load', timeout: 30_000 });
    await page.evaluate(() => {
      document.querySelectorAll('img').forEach((i) => { i.loading = 'eager'; });
      window.scrollTo(0, document.documentElement.scrollHeight);
    });
    await page.waitForFunction(() => [...document.images].every((i) => i.complete), null, { timeout: 15_000 })
      .catch(() => problems.add('images still loading after 15 s'));
    await page.evaluate(() => window.scrollTo(0, 0));
  } catch (e) {
    await context.close();
    throw e;
  }
  return { context, page };
}

// Everything the checks need from the DOM, gathered in the page.
function inspect() {
  const attr = (sel, name) => [...document.querySelectorAll(sel)].map((e) => ({ raw: e.getAttribute(name), abs: e[name] }));
  return {
    images: [...document.images].map((i) => ({
      src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0, alt: (i.getAttribute('alt') || '').trim(),
    })),
    links: attr('a[href]', 'href'),
    ids: [...document.querySelectorAll('[id]')].map((e) => e.id),
    scripts: attr('script[src]', 'src'),
    sheets: attr('link[rel~="stylesheet" i][href]', 'href'),
    html: document.documentElement.outerHTML,
  };
}

// Adds every problem with the page to `problems`; returns its counts.
async function checkPage(browser, file, opts, first, problems) {
  const abs = path.resolve(file);
  if (!fs.statSync(abs, { throwIfNoEntry: false })?.isFile()) { problems.add('no such file'); return null; }
  const url = pathToFileURL(abs).href;
  const shot = (device) => path.join(opts.screenshots, `${stem(abs)}-${device}.png`);
  let counts = { images: 0, links: 0 };

  // Laptop: all content checks and a screenshot.
  const laptop = await open(browser, url, 'laptop', problems);
  try {
    const dom = await laptop.page.evaluate(inspect);
    counts = { images: dom.images.length, links: dom.links.length };
    for (const img of dom.images) {
      if (!img.ok) problems.add(`broken image ${img.src}`);
      if (!img.alt) problems.add(`image without alt text ${img.src}`);
    }
    const ids = new Set(dom.ids);
    for (const { raw, abs: href } of dom.links) {
      if (raw.startsWith('#')) {
        if (!ids.has(decodeURIComponent(raw.slice(1)))) problems.add(`link to a missing anchor ${raw}`);
        continue;
      }
      const u = new URL(href);
      if (u.protocol !== 'file:') { problems.add(`link to the network: ${raw}`); continue; }
      u.search = ''; u.hash = '';
      if (!fs.existsSync(fileURLToPath(u))) problems.add(`broken link ${raw}`);
    }
    for (const { raw, abs: src } of [...dom.scripts, ...dom.sheets]) {
      if (/^https?:/i.test(src)) problems.add(`loads from the network: ${raw}`);
    }
    // @import / url() in the page itself and in its local stylesheets.
    const css = [dom.html];
    for (const { abs: href } of dom.sheets) {
      const p = href.startsWith('file:') && fileURLToPath(new URL(href.split(/[?#]/)[0]));
      if (p && fs.existsSync(p)) css.push(fs.readFileSync(p, 'utf8'));
    }
    if (css.some((t) => NETWORK_CSS.test(t))) problems.add('CSS @import or url() loads from the network');
    if (first) {
      for (const { selector, count } of opts.rows) {
        const n = await laptop.page.locator(selector).count();
        if (n !== count) problems.add(`expected ${count} of "${selector}", found ${n}`);
      }
    }
    await laptop.page.screenshot({ path: shot('laptop'), fullPage: false });
    await laptop.page.screenshot({ path: shot('laptop-full'), fullPage: true });
  } finally {
    await laptop.context.close();
  }

  // Phone: the page must not scroll sideways as a whole; and a screenshot.
  const phone = await open(browser, url, 'phone', problems);
  try {
    // Against the device's width: a mobile browser widens its layout
    // viewport (and innerWidth) to fit content that is too wide.
    const wide = await phone.page.evaluate(() => document.documentElement.scrollWidth);
    const width = VIEWPORTS.phone.viewport.width;
    if (wide > width + 1) problems.add(`page wider than the phone viewport: ${wide}px > ${width}px`);
    await phone.page.screenshot({ path: shot('phone'), fullPage: false });
    await phone.page.screenshot({ path: shot('phone-full'), fullPage: true });
  } finally {
    await phone.context.close();
  }
  return counts;
}

const opts = parseArgs(process.argv.slice(2));
if (!opts) { console.error(USAGE); process.exit(2); }
fs.mkdirSync(opts.screenshots, { recursive: true });

let failed = false;
const browser = await chromium.launch(LAUNCH);
try {
  for (const [i, file] of opts.pages.entries()) {
    const problems = new Set();
    let counts = null;
    try {
      counts = await checkPage(browser, file, opts, i === 0, problems);
    } catch (e) {
      problems.add(`could not check: ${e.message.split('\n')[0]}`);
    }
    if (problems.size) {
      failed = true;
      for (const p of problems) console.log(`FAIL ${file}: ${p}`);
    } else {
      console.log(`ok ${file} (${counts.images} images, ${counts.links} links)`);
    }
  }
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
