// Browser check for the static HTML report pages (results/index.html,
// results/sweeps/<name>/index.html, a case's own page) that the
// command-line tool writes.
//
// Each page is loaded from disk in Debian's headless Chromium, as a reader
// would open it, at a laptop's width (1366 px) and a phone's (390 px), and it
// fails on:
//   - console errors, uncaught page errors, failed requests, HTTP status >= 400;
//   - an <img> that did not load, or that has no alt text;
//   - figure text too small to read as displayed: for every shown <img> of an
//     .svg file on disk, each <text>'s font size (its font-size attribute or
//     style, or one inherited from an ancestor) times the image's displayed
//     width over the drawing's width (its viewBox's, else its width), must be
//     at least 12 CSS px at both viewports; images are loaded eagerly and
//     scrolled into view first, <details> are opened, hidden images skipped;
//     per figure the smallest text is reported, with a count, and at most a
//     few figures per page and viewport;
//   - a case without both verdicts: every element with data-case="NAME" (a
//     row of the cases' table, the header of a case's own page) must hold one
//     [data-verdict="theory"] and one [data-verdict="regression"], each with
//     text; every row of a table.cases body must carry data-case;
//   - an <a href> to a #fragment with no such id on the page, to a relative or
//     file: path that does not exist on disk, or to any other scheme
//     (http:, https:, mailto: ...): the pages must work with no network;
//   - a <script src>, stylesheet, @import or url() that points at http(s);
//   - with --rows SELECTOR=N, the first page not having exactly N matches;
//   - at a phone's width, the page as a whole scrolling sideways (wide tables
//     must scroll inside their own container), naming the element that
//     reaches furthest right.
// It also saves screenshots at the laptop and the phone viewport, of the first
// screen (<stem>-laptop.png, <stem>-phone.png) and of the whole page
// (<stem>-laptop-full.png, ...), so that a person (or a CI artefact) can see
// what the pages look like.
//
// Usage: node tools/browser-check/check.mjs --screenshots DIR
//          [--rows SELECTOR=N ...] PAGE [PAGE ...]
// A PAGE is an HTML file, or a directory, meaning every index.html below it
// (DIR/index.html first, then each subdirectory's in name order, recursively;
// hidden directories and node_modules are skipped). --rows applies to the
// first page in that order. In CI:
//   node tools/browser-check/check.mjs --screenshots target/browser-check \
//       --rows "table.cases tbody tr=$(ls cases/*.toml | wc -l)" results
// Prints "ok PAGE (I images, L links)" or one "FAIL PAGE: reason" per problem;
// exits 1 if anything failed, 2 on bad arguments, 0 otherwise.

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL, fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const USAGE = 'usage: node tools/browser-check/check.mjs --screenshots DIR [--rows SELECTOR=N ...] PAGE [PAGE ...]\n'
  + '  (a PAGE is an .html file or a directory: every index.html below it)';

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
// The smallest figure text, in CSS px as displayed, and how many of the
// figures below it are named per page and viewport.
const MIN_TEXT_PX = 12;
const FIGURES_LISTED = 3;
// How many cases with a missing verdict are named per page.
const CASES_LISTED = 8;

const byName = (a, b) => (a < b ? -1 : a > b ? 1 : 0);

// The pages a PAGE argument stands for: itself if it is not a directory
// (checkPage reports a missing file), else every index.html below it, the
// directory's own first, then its subdirectories' in name order.
function expand(arg) {
  if (!fs.statSync(arg, { throwIfNoEntry: false })?.isDirectory()) return [arg];
  const found = [];
  const walk = (dir) => {
    const entries = fs.readdirSync(dir, { withFileTypes: true });
    const index = path.join(dir, 'index.html');
    if (fs.statSync(index, { throwIfNoEntry: false })?.isFile()) found.push(index);
    entries.filter((e) => e.isDirectory() && !e.name.startsWith('.') && e.name !== 'node_modules')
      .map((e) => e.name).sort(byName).forEach((name) => walk(path.join(dir, name)));
  };
  walk(arg);
  return found;
}

// "results/sweeps/envelope/index.html" -> "results_sweeps_envelope_index"
function stem(abs) {
  return path.relative(process.cwd(), abs).split(path.sep)
    .filter((s) => s && s !== '.' && s !== '..').join('_').replace(/\.html?$/i, '');
}

const shorten = (s, n = 30) => {
  const t = s.replace(/\s+/g, ' ').trim();
  return t.length > n ? `${t.slice(0, n - 1)}…` : t;
};
// A font size for a message: one decimal, more if that would round a size
// under the limit up to it.
const fmt = (x) => {
  for (const d of [1, 2, 3]) {
    const s = x.toFixed(d);
    if (!(x < MIN_TEXT_PX && Number(s) >= MIN_TEXT_PX)) return s;
  }
  return String(x);
};
// A width for a message: whole px, or one decimal if it has a fraction.
const whole = (x) => (Math.abs(x - Math.round(x)) < 0.05 ? String(Math.round(x)) : x.toFixed(1));

// ---- SVG: the drawing's size and the font size of each text ----

const ENTITIES = { lt: '<', gt: '>', amp: '&', quot: '"', apos: "'", nbsp: '\u00a0' };
const decode = (s) => s.replace(/&(#x[0-9a-f]+|#\d+|\w+);/gi, (m, e) => {
  if (e[0] === '#') {
    const n = e[1] === 'x' || e[1] === 'X' ? parseInt(e.slice(2), 16) : parseInt(e.slice(1), 10);
    return Number.isFinite(n) && n <= 0x10ffff ? String.fromCodePoint(n) : m;
  }
  return ENTITIES[e.toLowerCase()] ?? m;
});
const ABSOLUTE = { '': 1, px: 1, pt: 4 / 3, pc: 16, in: 96, cm: 96 / 2.54, mm: 96 / 25.4, q: 96 / 101.6 };
const KEYWORDS = { 'xx-small': 9, 'x-small': 10, small: 13, medium: 16, large: 18, 'x-large': 24, 'xx-large': 32, 'xxx-large': 48 };

// A CSS/SVG length in user units (px), or null if it is relative to
// something unknown (a percentage of a viewport, calc()...).
function length(v) {
  const m = /^\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)\s*([a-z]*)\s*$/i.exec(v ?? '');
  if (!m || !(m[2].toLowerCase() in ABSOLUTE)) return null;
  return Number(m[1]) * ABSOLUTE[m[2].toLowerCase()];
}

// A font-size value given the parent's size, in user units.
function fontSize(v, parent) {
  const s = v.replace(/!important/i, '').trim().toLowerCase();
  if (s === '' || s === 'inherit' || s === 'unset') return parent;
  if (s === 'initial') return 16;
  if (s in KEYWORDS) return KEYWORDS[s];
  if (s === 'smaller') return parent / 1.2;
  if (s === 'larger') return parent * 1.2;
  const m = /^([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)(em|ex|ch|rem|%)$/.exec(s);
  if (m) {
    const n = Number(m[1]);
    return { em: n * parent, ex: n * parent / 2, ch: n * parent / 2, rem: n * 16, '%': n * parent / 100 }[m[2]];
  }
  return length(s) ?? parent;
}

// The font size an element sets, from its style (font-size, or the size in a
// font shorthand) over its font-size attribute; undefined if none.
function ownFontSize(attrs) {
  let v;
  if (attrs['font-size'] !== undefined) v = attrs['font-size'];
  for (const decl of (attrs.style ?? '').split(';')) {
    const i = decl.indexOf(':');
    if (i < 0) continue;
    const prop = decl.slice(0, i).trim().toLowerCase();
    const val = decl.slice(i + 1).trim();
    if (prop === 'font-size') v = val;
    else if (prop === 'font') {
      const m = /(?:^|\s)((?:\d+\.?\d*|\.\d+)(?:[a-z]+|%)?|(?:xx?x?-)?(?:small|large)|medium|smaller|larger)(?:\s*\/\s*\S+)?\s+\S/i.exec(val);
      if (m) v = m[1];
    }
  }
  return v;
}

const TAG = /<!--[\s\S]*?-->|<!\[CDATA\[([\s\S]*?)\]\]>|<![^>]*>|<\?[\s\S]*?\?>|<(\/?)([A-Za-z_][\w:.-]*)((?:[^>"']|"[^"]*"|'[^']*')*)>|([^<]+)/g;
const ATTR = /([^\s=/]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/g;
const TEXTS = new Set(['text', 'tspan', 'textpath']);
const UNRENDERED = new Set(['defs', 'symbol', 'clippath', 'mask', 'pattern', 'title', 'desc', 'metadata', 'style', 'script']);

// { width, height, texts: [{ content, size }] } of an SVG file, sizes in
// user units; or { error }.
function parseSvg(source) {
  let root = null;
  const texts = [];
  const stack = [{ name: '#document', size: 16, skip: false, item: null }];
  for (const m of source.matchAll(TAG)) {
    const top = stack[stack.length - 1];
    if (m[5] !== undefined || m[1] !== undefined) {
      if (top.item && !top.skip) top.item.content += m[5] !== undefined ? decode(m[5]) : m[1];
      continue;
    }
    if (m[3] === undefined) continue; // comment, doctype, processing instruction
    const name = m[3].replace(/^.*:/, '').toLowerCase();
    if (m[2]) { // a closing tag: pop to its opening
      const at = stack.findLastIndex((f) => f.name === name);
      if (at > 0) stack.length = at;
      continue;
    }
    const selfClosing = /\/\s*$/.test(m[4]);
    const attrs = {};
    for (const a of m[4].matchAll(ATTR)) attrs[a[1].toLowerCase()] = decode(a[2] ?? a[3]);
    if (name === 'svg' && !root) root = attrs;
    const own = ownFontSize(attrs);
    const size = own === undefined ? top.size : fontSize(own, top.size);
    const skip = top.skip || UNRENDERED.has(name) || attrs.display === 'none' || /(^|;)\s*display\s*:\s*none/i.test(attrs.style ?? '');
    let item = null;
    if (TEXTS.has(name)) { item = { content: '', size }; if (!skip) texts.push(item); }
    if (!selfClosing) stack.push({ name, size, skip, item: item ?? (top.item && name === 'a' ? top.item : null) });
  }
  if (!root) return { error: 'no <svg> element' };
  const box = (root.viewbox ?? '').trim().split(/[\s,]+/).map(Number);
  let width = null;
  let height = null;
  if (box.length === 4 && box.every(Number.isFinite) && box[2] > 0 && box[3] > 0) [, , width, height] = box;
  else { width = length(root.width); height = length(root.height); }
  if (!(width > 0)) return { error: `cannot tell the drawing's width (no viewBox, width="${root.width ?? ''}")` };
  return {
    width,
    height: height > 0 ? height : null,
    texts: texts.map((t) => ({ content: t.content.replace(/\s+/g, ' ').trim(), size: t.size }))
      .filter((t) => t.content && t.size > 0),
  };
}

const svgs = new Map();
function readSvg(file) {
  if (!svgs.has(file)) {
    try {
      svgs.set(file, parseSvg(fs.readFileSync(file, 'utf8')));
    } catch (e) {
      svgs.set(file, { error: e.message });
    }
  }
  return svgs.get(file);
}

// ---- The page ----

// Opens the page in a new context, recording every console error, page error
// and failed request in `problems`, and waits for all images: each is made
// eager and scrolled into view, so that lazy ones load too.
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
    await loadImages(page, problems);
  } catch (e) {
    await context.close();
    throw e;
  }
  return { context, page };
}

async function loadImages(page, problems) {
  await page.evaluate(async () => {
    const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
    const images = [...document.images];
    images.forEach((i) => { i.loading = 'eager'; });
    for (const i of images) {
      i.scrollIntoView({ block: 'center' });
      await frame();
    }
    window.scrollTo(0, document.documentElement.scrollHeight);
    await frame();
  });
  await page.waitForFunction(() => [...document.images].every((i) => i.complete), null, { timeout: 15_000 })
    .catch(() => problems.add('images still loading after 15 s'));
  await page.evaluate(() => window.scrollTo(0, 0));
}

// Everything the content checks need from the DOM, gathered in the page.
function inspect() {
  const attr = (sel, name) => [...document.querySelectorAll(sel)].map((e) => ({ raw: e.getAttribute(name), abs: e[name] }));
  const text = (e) => (e?.textContent ?? '').replace(/\s+/g, ' ').trim();
  const rows = [...document.querySelectorAll('table.cases')].flatMap((t) => [...t.tBodies].flatMap((b) => [...b.rows]));
  const verdicts = (e, kind) => {
    const found = [...e.querySelectorAll(`[data-verdict="${kind}"]`)];
    return { count: found.length, empty: found.filter((v) => !text(v)).length };
  };
  return {
    images: [...document.images].map((i) => ({
      src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0, alt: (i.getAttribute('alt') || '').trim(),
    })),
    links: attr('a[href]', 'href'),
    ids: [...document.querySelectorAll('[id]')].map((e) => e.id),
    scripts: attr('script[src]', 'src'),
    sheets: attr('link[rel~="stylesheet" i][href]', 'href'),
    html: document.documentElement.outerHTML,
    caseRows: rows.map((r, n) => ({ n: n + 1, marked: r.hasAttribute('data-case'), text: text(r.cells[0] ?? r) })),
    cases: [...document.querySelectorAll('[data-case]')].map((e) => ({
      name: e.getAttribute('data-case').trim(),
      tag: e.tagName.toLowerCase(),
      text: text(e),
      theory: verdicts(e, 'theory'),
      regression: verdicts(e, 'regression'),
    })),
  };
}

// The displayed size of every image, in the page.
function measureImages() {
  const px = (v) => parseFloat(v) || 0;
  return {
    scale: window.visualViewport?.scale ?? 1,
    images: [...document.images].map((i) => {
      const cs = getComputedStyle(i);
      const shown = i.clientWidth > 0 && (i.checkVisibility?.({ visibilityProperty: true }) ?? true);
      // clientWidth, unrounded: the border box less borders and padding.
      const r = i.getBoundingClientRect();
      return {
        src: i.getAttribute('src'),
        url: i.currentSrc || i.src,
        shown,
        width: r.width - px(cs.borderLeftWidth) - px(cs.borderRightWidth) - px(cs.paddingLeft) - px(cs.paddingRight),
        height: r.height - px(cs.borderTopWidth) - px(cs.borderBottomWidth) - px(cs.paddingTop) - px(cs.paddingBottom),
      };
    }),
  };
}

// At a phone's width: what makes the page wider than `limit`, described for
// a message. The outermost element whose box reaches furthest past the limit
// while its parent's does not; else (content such as a long line spilling
// out of a box that fits) the innermost element whose content reaches past.
// Inside a container that scrolls or clips sideways only that container's
// own box counts.
function widest(limit) {
  let box = null;
  let spill = null;
  const walk = (e, parentOut) => {
    const r = e.getBoundingClientRect();
    const left = r.left + window.scrollX;
    const right = r.right + window.scrollX;
    const out = right > limit + 1;
    if (out && !parentOut && (!box || right > box.right + 0.5)) box = { e, right };
    const root = e === document.documentElement || e === document.body;
    if (!root && getComputedStyle(e).overflowX !== 'visible') return out;
    let inner = false;
    for (const c of e.children) inner = walk(c, parentOut || out) || inner;
    const reach = left + Math.max(e.scrollWidth || 0, r.width);
    if (!inner && reach > limit + 1 && (!spill || reach > spill.right + 0.5)) spill = { e, right: reach };
    return out || inner || reach > limit + 1;
  };
  walk(document.documentElement, false);
  const found = box ?? spill;
  if (!found || found.e === document.documentElement || found.e === document.body) return null;
  const { e } = found;
  let name = e.tagName.toLowerCase();
  if (e.id) name += `#${e.id}`;
  name += [...e.classList].slice(0, 3).map((c) => `.${c}`).join('');
  if (e.getAttribute('src')) name += `[src="${e.getAttribute('src')}"]`;
  const text = (e.innerText ?? e.textContent ?? '').replace(/\s+/g, ' ').trim();
  return {
    name,
    text: text.length > 40 ? `${text.slice(0, 39)}…` : text,
    right: Math.round(found.right),
    how: box ? 'reaching' : 'its content reaching',
  };
}

// Checks the figures' text as displayed at `device`: adds up to
// FIGURES_LISTED lines, the figures with the smallest text first, then a
// count of the rest.
function checkFigureText(measured, pageUrl, device, problems) {
  const at = VIEWPORTS[device].viewport.width;
  const zoom = measured.scale > 0 && Math.abs(measured.scale - 1) > 0.01 ? measured.scale : 1;
  const small = [];
  for (const img of measured.images) {
    if (!img.shown || !img.url.startsWith('file:')) continue;
    const u = new URL(img.url, pageUrl);
    u.search = ''; u.hash = '';
    if (!/\.svg$/i.test(u.pathname)) continue;
    const file = fileURLToPath(u);
    if (!fs.statSync(file, { throwIfNoEntry: false })?.isFile()) continue; // reported as a broken image
    const svg = readSvg(file);
    if (svg.error) { problems.add(`figure ${img.src}: cannot read its SVG: ${svg.error}`); continue; }
    if (!svg.texts.length || img.width <= 0) continue;
    // An <img> fits the drawing's viewBox into its box (preserveAspectRatio
    // meet): the smaller of the two scales applies; the height's only when
    // the box is out of the drawing's proportions (not by rounding).
    const sx = img.width / svg.width;
    const sy = svg.height && img.height > 0 ? img.height / svg.height : sx;
    const tall = sy < sx * 0.99;
    const scale = (tall ? sy : sx) * zoom;
    const under = svg.texts.filter((t) => t.size * scale < MIN_TEXT_PX);
    if (!under.length) continue;
    const least = under.reduce((a, b) => (b.size < a.size ? b : a));
    small.push({ img, svg, least, shownPx: least.size * scale, under: under.length, tall });
  }
  small.sort((a, b) => a.shownPx - b.shownPx);
  for (const { img, svg, least, shownPx, under, tall } of small.slice(0, FIGURES_LISTED)) {
    const shown = tall
      ? `shown ${whole(img.width)} × ${whole(img.height)} px, its height limiting`
      : `shown ${whole(img.width)} px wide`;
    const zoomed = zoom !== 1 ? `, the page zoomed to ${zoom.toFixed(2)}` : '';
    const count = svg.texts.length > 1 ? ` (${under} of ${svg.texts.length} texts under ${MIN_TEXT_PX} px)` : '';
    problems.add(`figure ${img.src}: text "${shorten(least.content, 24)}" is ${fmt(shownPx)} px as displayed at ${at} px`
      + ` (font ${fmt(least.size)} px in a ${whole(svg.width)} px drawing ${shown}${zoomed}); at least ${MIN_TEXT_PX}${count}`);
  }
  if (small.length > FIGURES_LISTED) {
    const texts = small.reduce((n, s) => n + s.under, 0);
    problems.add(`figure text under ${MIN_TEXT_PX} px as displayed at ${at} px in ${small.length} figures in all`
      + ` (${texts} texts; the ${FIGURES_LISTED} with the smallest are named above)`);
  }
}

// Every case marked with data-case must hold both verdicts, each with text;
// every row of the cases' table must be marked.
function checkVerdicts(dom, problems) {
  const unmarked = dom.caseRows.filter((r) => !r.marked);
  if (unmarked.length) {
    const [r] = unmarked;
    const more = unmarked.length > 1 ? `, and ${unmarked.length - 1} more of ${dom.caseRows.length} rows` : '';
    problems.add(`a case row without data-case: table.cases row ${r.n} ("${shorten(r.text)}")${more}`);
  }
  const bad = [];
  for (const c of dom.cases) {
    if (!c.name) { bad.push(`an element with an empty data-case (<${c.tag}> "${shorten(c.text)}")`); continue; }
    const wrong = [];
    for (const kind of ['theory', 'regression']) {
      const v = c[kind];
      if (v.count === 0) wrong.push(`no ${kind} verdict ([data-verdict="${kind}"])`);
      else if (v.count > 1) wrong.push(`${v.count} ${kind} verdicts, one expected`);
      else if (v.empty) wrong.push(`an empty ${kind} verdict`);
    }
    if (wrong.length) bad.push(`case "${c.name}" (<${c.tag} data-case>): ${wrong.join(', ')}`);
  }
  bad.slice(0, CASES_LISTED).forEach((b) => problems.add(b));
  if (bad.length > CASES_LISTED) {
    problems.add(`and ${bad.length - CASES_LISTED} more cases without both verdicts (${bad.length} of ${dom.cases.length})`);
  }
}

// Adds every problem with the page to `problems`; returns its counts.
async function checkPage(browser, file, opts, first, problems) {
  const abs = path.resolve(file);
  if (!fs.statSync(abs, { throwIfNoEntry: false })?.isFile()) { problems.add('no such file'); return null; }
  const url = pathToFileURL(abs).href;
  const shot = (device) => path.join(opts.screenshots, `${stem(abs)}-${device}.png`);
  let counts = { images: 0, links: 0 };

  // Laptop: all content checks, a screenshot, then the figures' text.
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
    checkVerdicts(dom, problems);
    if (first) {
      for (const { selector, count } of opts.rows) {
        const n = await laptop.page.locator(selector).count();
        if (n !== count) problems.add(`expected ${count} of "${selector}", found ${n}`);
      }
    }
    await laptop.page.screenshot({ path: shot('laptop'), fullPage: false });
    await laptop.page.screenshot({ path: shot('laptop-full'), fullPage: true });
    checkFigureText(await figures(laptop.page, problems), url, 'laptop', problems);
  } finally {
    await laptop.context.close();
  }

  // Phone: the page must not scroll sideways as a whole; a screenshot; the
  // figures' text.
  const phone = await open(browser, url, 'phone', problems);
  try {
    // Against the device's width: a mobile browser widens its layout
    // viewport (and innerWidth) to fit content that is too wide.
    const wide = await phone.page.evaluate(() => document.documentElement.scrollWidth);
    const width = VIEWPORTS.phone.viewport.width;
    if (wide > width + 1) {
      const w = await phone.page.evaluate(widest, width);
      const culprit = w ? `; widest: <${w.name}>${w.text ? ` "${w.text}"` : ''}, ${w.how} ${w.right}px` : '';
      problems.add(`page wider than the phone viewport: ${wide}px > ${width}px${culprit}`);
    }
    await phone.page.screenshot({ path: shot('phone'), fullPage: false });
    await phone.page.screenshot({ path: shot('phone-full'), fullPage: true });
    checkFigureText(await figures(phone.page, problems), url, 'phone', problems);
  } finally {
    await phone.context.close();
  }
  return counts;
}

// The images' displayed sizes, with every <details> opened first (a figure
// in one is read once the reader opens it) and any image in them loaded.
async function figures(page, problems) {
  const closed = await page.evaluate(() => document.querySelectorAll('details:not([open])').length);
  if (closed) {
    await page.evaluate(() => document.querySelectorAll('details:not([open])').forEach((d) => { d.open = true; }));
    await loadImages(page, problems);
  }
  return page.evaluate(measureImages);
}

const opts = parseArgs(process.argv.slice(2));
if (!opts) { console.error(USAGE); process.exit(2); }
fs.mkdirSync(opts.screenshots, { recursive: true });

let failed = false;
// Each argument's pages, in order, each page once.
const pages = [];
const seen = new Set();
for (const arg of opts.pages) {
  const found = expand(arg);
  if (!found.length) { console.log(`FAIL ${arg}: no index.html below this directory`); failed = true; }
  for (const file of found) {
    const key = path.resolve(file);
    if (!seen.has(key)) { seen.add(key); pages.push(file); }
  }
}

const browser = await chromium.launch(LAUNCH);
try {
  for (const [i, file] of pages.entries()) {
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
