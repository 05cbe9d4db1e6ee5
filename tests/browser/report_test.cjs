// SPDX-License-Identifier: MIT
// Browser test of report.html: runs attcal on a trial, opens the page it wrote in headless
// Chromium (Debian's, driven by playwright-core) and checks what a reader would see:
//   - no console error, no uncaught exception, no request leaving the page (it must open offline);
//   - every chart drew, with the expected number of series, each series visible in its colour
//     on the canvas;
//   - every number the tables show is the summary.json number it names (data-summary), read
//     back from the displayed text in its unit, to the displayed precision; the numbers each
//     table must show are all there;
//   - the figures are the run's: the page's embedded summary equals summary.json, each histogram
//     counts every compared epoch, the drawn difference series reach summary.json's min and max
//     (min/max reduction keeps the extremes), at most 2 points per display bucket;
//   - zooming one time chart zooms them all;
// and saves a full-page screenshot.
//
// node report_test.cjs --attcal EXE --node-modules DIR --chromium EXE --out DIR --screenshot PNG
//                      [--survey SURVEY.toml] [--simulate SCENARIO.toml] [--expect-reduced]
// Without --survey and --simulate it runs `attcal demo`; with --simulate it first simulates the
// scenario into OUT/trial and runs its survey. A survey with [reference] (the sensor against
// another attitude source) gives the reference page: its charts are those of the compared angles,
// its tables those of summary.json's reference comparison.
'use strict';

const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');

function parseArgs(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i++) {
    const key = argv[i].replace(/^--/, '');
    if (key === 'expect-reduced') args[key] = true;
    else args[key] = argv[++i];
  }
  for (const required of ['attcal', 'node-modules', 'chromium', 'out', 'screenshot']) {
    if (!args[required]) throw new Error('missing --' + required);
  }
  return args;
}

const args = parseArgs(process.argv.slice(2));
const { chromium } = require(path.resolve(args['node-modules'], 'playwright-core'));

const failures = [];
let checks = 0;
function check(ok, what) {
  checks++;
  if (!ok) failures.push(what);
}

// What report.html must draw: chart id -> series (beyond x), which of them must show in their
// own colour (indices into uPlot's series), and whether the +-1 sigma band is shaded.
const fieldCheckCharts = {
  'attitude-heading': { series: 2, coloured: [1, 2] },
  'attitude-pitch': { series: 2, coloured: [1, 2] },
  'attitude-roll': { series: 2, coloured: [1, 2] },
  'difference-heading': { series: 4, coloured: [3, 4], band: true },
  'difference-pitch': { series: 4, coloured: [3, 4], band: true },
  'difference-roll': { series: 4, coloured: [3, 4], band: true },
  'histogram-heading': { series: 2, coloured: [1, 2] },
  'histogram-pitch': { series: 2, coloured: [1, 2] },
  'histogram-roll': { series: 2, coloured: [1, 2] },
  'precision': { series: 3, coloured: [1, 2, 3] },
  'track': { series: 1, coloured: [] },
  'cross-correlation': { series: 1, coloured: [1] },
  'bins-heading': { series: 3, coloured: [1, 2, 3] },
  'bins-turn_rate': { series: 3, coloured: [1, 2, 3] },
  'bins-speed': { series: 3, coloured: [1, 2, 3] },
  'bins-roll': { series: 3, coloured: [1, 2, 3] },
  'bins-pitch': { series: 3, coloured: [1, 2, 3] },
};
const fieldCheckTimeCharts = ['attitude-heading', 'attitude-pitch', 'attitude-roll', 'difference-heading', 'difference-pitch',
  'difference-roll', 'precision'];

// The reference page: per compared angle its attitude (reference and sensor), its difference with
// the mean, its histogram; the cross-correlation where pitch or roll is compared.
function referenceCharts(summary) {
  const charts = {};
  for (const a of summary.angles.compared) {
    charts['attitude-' + a] = { series: 2, coloured: [1, 2] };
    charts['difference-' + a] = { series: 2, coloured: [1, 2] };
    charts['histogram-' + a] = { series: 2, coloured: [1, 2] };
  }
  if (summary.angles.compared.some((a) => a !== 'heading')) charts['cross-correlation'] = { series: 1, coloured: [1] };
  return charts;
}

function run(command, commandArgs) {
  execFileSync(command, commandArgs, { stdio: ['ignore', 'ignore', 'inherit'] });
}

function runAttcal() {
  fs.rmSync(args.out, { recursive: true, force: true });
  fs.mkdirSync(args.out, { recursive: true });
  const outputs = path.join(args.out, 'outputs');
  let survey = args.survey;
  if (args.simulate) {
    const trial = path.join(args.out, 'trial');
    run(args.attcal, ['simulate', args.simulate, '--out', trial]);
    survey = path.join(trial, 'survey.toml');
  }
  if (survey) run(args.attcal, ['run', survey, '--out', outputs, '--quiet']);
  else run(args.attcal, ['demo', '--out', outputs]);
  return outputs;
}

// JSON pointer (RFC 6901) lookup.
function resolve(doc, pointer) {
  let v = doc;
  for (const raw of pointer.split('/').slice(1)) {
    const key = raw.replace(/~1/g, '/').replace(/~0/g, '~');
    if (v == null || typeof v !== 'object' || !(key in v)) return undefined;
    v = v[key];
  }
  return v;
}

// The paper's DMS form (`-1° 02' 03.45"`, `7' 24.60"`, `51.12"`) to arc seconds.
function parseDms(text) {
  const m = /^(-)?(?:(\d+)\u00b0\s*)?(?:(\d+)'\s*)?(?:(\d+(?:\.\d+)?)")?$/.exec(text.trim());
  if (!m || (m[2] === undefined && m[3] === undefined && m[4] === undefined)) return NaN;
  const v = 3600 * Number(m[2] || 0) + 60 * Number(m[3] || 0) + Number(m[4] || 0);
  return m[1] ? -v : v;
}

// Displayed text -> [value in summary.json's unit, half of the last displayed digit].
function readBack(text, unit) {
  const t = text.trim();
  const num = (re) => {
    const m = re.exec(t);
    return m ? Number(m[1]) : NaN;
  };
  switch (unit) {
    case 'dms': return [parseDms(t), 0.005];
    case 'arcsec': return [num(/^([+-]?\d+\.\d)"$/), 0.05];
    case 'count': return [/^\d+$/.test(t) ? Number(t) : NaN, 0];
    case 'ms': return [num(/^(-?\d+\.\d\d) ms$/) / 1e3, 0.005e-3];
    case 'm': return [num(/^(-?\d+\.\d{3}) m$/), 0.0005];
    case 'share': return [num(/^(-?\d+) %$/) / 100, 0.005];
    case 'fixed6': return [num(/^(-?\d+\.\d{6})$/), 0.5e-6];
    case 'verdict': return [t === 'pass' ? true : t === 'FAIL' ? false : undefined, 0];
    default: return [undefined, 0];
  }
}

function requiredPointers(summary) {
  const p = [];
  for (const a of ['heading', 'pitch', 'roll']) {
    for (const s of ['mean', 'std', 'min', 'max']) p.push(`/gnss_precision_arcsec/${a}/${s}`);
    for (const s of ['n', 'mean', 'std', 'min', 'max', 'rmse']) p.push(`/sensor_minus_gnss_arcsec/${a}/${s}`);
    p.push(`/correction_arcsec/${a}`, `/nominal_pass/${a}`);
    for (const s of ['random', 'systematic', 'combined', 'ci95/0', 'ci95/1']) p.push(`/correction_uncertainty_arcsec/${a}/${s}`);
    if (summary.diagnostics.misalignment.ok) p.push(`/misalignment_arcsec/${a}/estimate`, `/misalignment_arcsec/${a}/sd`);
  }
  if (summary.diagnostics.latency.ok) p.push('/latency_s/estimate', '/latency_s/sd');
  for (const state of ['installed', 'corrected']) {
    for (const k of ['depth_m', 'across_m', 'along_m', 'tvu95_m', 'thu95_m']) p.push(`/soundings/${state}/${k}`);
  }
  summary.soundings.s44.forEach((o, i) => {
    for (const k of ['tvu_limit_m', 'thu_limit_m', 'installed/tvu_share', 'installed/thu_share', 'corrected/tvu_share',
      'corrected/thu_share']) p.push(`/soundings/s44/${i}/${k}`);
  });
  for (const k of ['gnss', 'solved', 'compared', 'global_test_failed']) p.push(`/epochs/${k}`);
  for (const reason of Object.keys(summary.epochs.rejected)) p.push('/epochs/rejected/' + reason.replace(/~/g, '~0').replace(/\//g, '~1'));
  const lines = summary.position_lines.map((l, i) => [`/position_lines/${i}`, l]).concat([['/sensor_lines', summary.sensor_lines]]);
  for (const [base, l] of lines) {
    p.push(base + '/read', base + '/used');
    for (const reason of Object.keys(l.rejected)) p.push(base + '/rejected/' + reason.replace(/~/g, '~0').replace(/\//g, '~1'));
  }
  for (const key of ['heading', 'turn_rate', 'speed', 'roll', 'pitch']) {
    summary.diagnostics.bins[key].forEach((b, i) => {
      p.push(`/diagnostics/bins/${key}/${i}/epochs`);
      for (const a of ['heading', 'pitch', 'roll']) {
        if (b[a].n > 0) p.push(`/diagnostics/bins/${key}/${i}/${a}/mean_arcsec`, `/diagnostics/bins/${key}/${i}/${a}/se_arcsec`);
      }
    });
  }
  return p;
}

function referencePointers(summary) {
  const p = [];
  for (const a of summary.angles.compared) {
    for (const s of ['n', 'mean', 'std', 'min', 'max', 'rmse']) p.push(`/sensor_minus_reference_arcsec/${a}/${s}`);
    p.push(`/correction_arcsec/${a}`, `/nominal_pass/${a}`);
    for (const s of ['random', 'combined', 'ci95/0', 'ci95/1']) p.push(`/correction_uncertainty_arcsec/${a}/${s}`);
    if (summary.diagnostics.misalignment.ok) p.push(`/misalignment_arcsec/${a}/estimate`, `/misalignment_arcsec/${a}/sd`);
  }
  if (summary.diagnostics.latency.ok) p.push('/latency_s/estimate', '/latency_s/sd');
  const escaped = (k) => k.replace(/~/g, '~0').replace(/\//g, '~1');
  for (const k of ['reference', 'compared']) p.push(`/epochs/${k}`);
  for (const reason of Object.keys(summary.epochs.rejected)) p.push('/epochs/rejected/' + escaped(reason));
  for (const base of ['/sensor_lines', '/reference_lines']) {
    const l = resolve(summary, base);
    p.push(base + '/read', base + '/used');
    for (const reason of Object.keys(l.rejected)) p.push(base + '/rejected/' + escaped(reason));
  }
  summary.clocks.forEach((c, i) => {
    for (const type of Object.keys(c.sentences)) {
      for (const k of ['compared', 'consistent']) p.push(`/clocks/${i}/sentences/${type}/${k}`);
    }
    for (const reason of Object.keys(c.untrusted)) p.push(`/clocks/${i}/untrusted/${escaped(reason)}/count`);
  });
  return p;
}

function deepEqual(a, b) {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a), kb = Object.keys(b);
  return ka.length === kb.length && ka.every((k) => k in b && deepEqual(a[k], b[k]));
}

async function main() {
  const outputs = runAttcal();
  const summary = JSON.parse(fs.readFileSync(path.join(outputs, 'summary.json'), 'utf8'));
  const reference = summary.compared_with === 'reference';
  const expectedCharts = reference ? referenceCharts(summary) : fieldCheckCharts;
  const timeCharts = reference ? Object.keys(expectedCharts).filter((id) => /^(attitude|difference)-/.test(id)) : fieldCheckTimeCharts;
  const differenceKey = reference ? 'sensor_minus_reference_arcsec' : 'sensor_minus_gnss_arcsec';
  const compared = reference ? summary.angles.compared : ['heading', 'pitch', 'roll'];
  const page_file = path.join(outputs, 'report.html');
  const size = fs.statSync(page_file).size;

  const browser = await chromium.launch({
    executablePath: args.chromium,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking'],
  });
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 });
    const page = await context.newPage();
    const problems = [];
    page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') problems.push(`console ${m.type()}: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push('uncaught: ' + e.message));
    page.on('request', (r) => { if (!/^(file|data):/.test(r.url())) problems.push('request: ' + r.url()); });
    page.on('requestfailed', (r) => problems.push('request failed: ' + r.url()));
    await page.goto('file://' + path.resolve(page_file), { waitUntil: 'load' });
    await page.waitForFunction(() => document.documentElement.dataset.chartsReady !== undefined, null, { timeout: 20000 });

    // Charts: series count, data, and each series' colour on the canvas.
    const drawn = await page.evaluate((expected) => {
      const parse = (c) => {
        const m = /rgba?\((\d+),\s*(\d+),\s*(\d+)/.exec(c);
        if (m) return [+m[1], +m[2], +m[3]];
        const h = /^#([0-9a-f]{6})$/i.exec(c);
        return h ? [0, 2, 4].map((i) => parseInt(h[1].substr(i, 2), 16)) : null;
      };
      const out = {};
      for (const { id, plot, drawnPoints } of window.attcalCharts) {
        const canvas = plot.ctx.canvas;
        const img = plot.ctx.getImageData(0, 0, canvas.width, canvas.height).data;
        const inked = (rgb) => {
          let n = 0;
          for (let i = 0; i < img.length; i += 4) {
            if (img[i + 3] > 160 && Math.abs(img[i] - rgb[0]) + Math.abs(img[i + 1] - rgb[1]) + Math.abs(img[i + 2] - rgb[2]) < 60) n++;
          }
          return n;
        };
        const series = plot.series.slice(1).map((s, k) => {
          const values = plot.mode === 2 ? plot.data[k + 1][1] : plot.data[k + 1];
          const finite = values.filter((v) => v != null && isFinite(v)).length;
          const stroke = typeof s._stroke === 'string' ? s._stroke : null;
          const fill = typeof s._fill === 'string' ? s._fill : null;
          const rgb = parse(stroke || '') || parse(fill || '');
          return { label: s.label, finite, stroke, pixels: rgb ? Math.max(inked(rgb), fill && parse(fill) ? inked(parse(fill)) : 0) : 0 };
        });
        const bands = (plot.bands || []).map((b) => b.series.map((k) => plot.series[k].label));
        out[id] = { series, bands, drawnPoints: drawnPoints ? drawnPoints() : null };
      }
      return out;
    }, expectedCharts);
    for (const [id, want] of Object.entries(expectedCharts)) {
      const c = drawn[id];
      check(c !== undefined, `chart ${id} was not drawn`);
      if (!c) continue;
      check(c.series.length === want.series, `chart ${id}: ${c.series.length} series, expected ${want.series}`);
      c.series.forEach((s, k) => check(s.finite > 0, `chart ${id}: series '${s.label}' has no value`));
      if (want.band) {
        check(c.bands.length === 1 && /\+ 1\u03c3/.test(c.bands[0][0]) && /\u2212 1\u03c3/.test(c.bands[0][1]),
          `chart ${id}: bands ${JSON.stringify(c.bands)}, expected one between mean + 1\u03c3 and mean \u2212 1\u03c3`);
      }
      for (const k of want.coloured) {
        const s = c.series[k - 1];
        check(s && s.pixels >= 20, `chart ${id}: series '${s && s.label}' (${s && s.stroke}) shows ${s && s.pixels} pixels of its colour`);
      }
    }
    check(Object.keys(drawn).length === Object.keys(expectedCharts).length,
      `charts drawn: ${Object.keys(drawn).join(', ')}; expected ${Object.keys(expectedCharts).join(', ')}`);

    // The page's data: the summary it embeds, histograms over every epoch, extremes kept.
    const data = await page.evaluate(() => JSON.parse(document.getElementById('attcal-data').textContent));
    check(deepEqual(data.summary, summary), 'the summary embedded in the page differs from summary.json');
    for (const a of compared) {
      const n = summary[differenceKey][a].n;
      const counted = data.histograms[a].counts.reduce((s, c) => s + c, 0);
      check(counted === n, `histogram ${a}: counts sum to ${counted}, summary.json n = ${n}`);
      const shown = data.differences[a].filter((v) => v != null);
      const lo = Math.min(...shown), hi = Math.max(...shown);
      const s = summary[differenceKey][a];
      check(Math.abs(lo - s.min) <= 0.0006 && Math.abs(hi - s.max) <= 0.0006,
        `differences ${a}: drawn range [${lo}, ${hi}], summary.json [${s.min}, ${s.max}]`);
    }
    const gaps = (x, ys) => x.filter((_, i) => ys.every((y) => y[i] == null)).length;
    const d = data.differences;
    const points = d.x.length - gaps(d.x, [d.heading, d.pitch, d.roll, d.sigma_heading, d.sigma_pitch, d.sigma_roll].filter((y) => y));
    check(d.epochs === summary.epochs.compared, `differences: ${d.epochs} epochs given, ${summary.epochs.compared} compared`);
    if (args['expect-reduced']) {
      check(d.reduced && points <= 2 * data.display_buckets,
        `differences: reduced ${d.reduced}, ${points} points for ${data.display_buckets} buckets`);
    } else {
      check(!d.reduced && points === d.epochs, `differences: ${points} points drawn for ${d.epochs} epochs`);
    }
    if (!reference) {
      const track = drawn.track;
      const trackPoints = data.track.lat.filter((v, i) => v != null && data.track.lon[i] != null).length;
      check(track && track.drawnPoints === trackPoints && trackPoints > 0, `track: ${track && track.drawnPoints} of ${trackPoints} points drawn`);
      const antennas = await page.locator('#geometry circle.antenna').count();
      check(antennas === summary.position_lines.length, `geometry: ${antennas} antennas drawn, ${summary.position_lines.length} position files`);
    }

    // Tables: every number shown is its summary.json number; the required ones are all there.
    const cells = await page.$$eval('[data-summary]', (els) => els.map((e) => ({ ptr: e.dataset.summary, unit: e.dataset.unit, text: e.textContent })));
    const shown = new Set();
    for (const c of cells) {
      const want = resolve(summary, c.ptr);
      shown.add(c.ptr);
      check(want !== undefined, `table cell ${c.ptr}: not in summary.json`);
      if (want === undefined) continue;
      if (want === null) {
        check(c.text.trim() === '\u2013', `table cell ${c.ptr}: null in summary.json, shown '${c.text}'`);
        continue;
      }
      const [got, tolerance] = readBack(c.text, c.unit);
      if (typeof want === 'boolean') {
        check(got === want, `table cell ${c.ptr}: shown '${c.text}', summary.json ${want}`);
      } else {
        check(Number.isFinite(got) && Math.abs(got - want) <= tolerance + 1e-9 * Math.abs(want),
          `table cell ${c.ptr} (${c.unit}): shown '${c.text}' = ${got}, summary.json ${want}`);
      }
    }
    for (const p of (reference ? referencePointers : requiredPointers)(summary)) check(shown.has(p), `no table shows ${p}`);

    // Zoom: dragging across one time chart narrows every time chart to the same span.
    const over = page.locator('#chart-attitude-heading .u-over');
    await over.scrollIntoViewIfNeeded();
    const box = await over.boundingBox();
    await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 8 });
    await page.mouse.up();
    const ranges = await page.evaluate((ids) => window.attcalCharts.filter((c) => ids.includes(c.id)).map((c) =>
      ({ id: c.id, min: c.plot.scales.x.min, max: c.plot.scales.x.max, full: c.plot.data[0][c.plot.data[0].length - 1] - c.plot.data[0][0] })), timeCharts);
    const first = ranges[0];
    check(ranges.length === timeCharts.length, `time charts found: ${ranges.map((r) => r.id).join(', ')}`);
    check(first.max - first.min < 0.5 * first.full, `zoom: span ${first.max - first.min} s of ${first.full} s after dragging 30 %`);
    for (const r of ranges) check(Math.abs(r.min - first.min) < 1e-6 && Math.abs(r.max - first.max) < 1e-6, `zoom: ${r.id} did not follow`);
    await page.dblclick('#chart-attitude-heading .u-over');

    for (const p of problems) check(false, p);
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: args.screenshot, fullPage: true });
  } finally {
    await browser.close();
  }
  console.log(`report.html (${(size / 1024).toFixed(0)} KiB): ${checks} checks, ${failures.length} failed; screenshot ${args.screenshot}`);
  for (const f of failures) console.log('FAIL ' + f);
  process.exit(failures.length === 0 ? 0 : 1);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
