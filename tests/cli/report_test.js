// report.html in headless Chromium (puppeteer-core driving Debian's chromium)
// with real mouse events: hovering a front point shows its numbers, clicking
// it shows that design's numbers (checked against front.json), its 3-D view
// renders and the page's forward kinematics puts the end effector where
// front.json's position errors say; the filters hide points, the wheel zooms,
// a table row selects its design; a workcell's obstacles and clearances are
// shown; an interrupted run's report says so; names
// written as an attacker would (tests/fixtures/hostile/) are shown as text and
// run no script.
//   node tests/cli/report_test.js RDOPT SOURCE_DIR   (NODE_PATH: puppeteer-core)
'use strict';
const assert = require('assert');
const child = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

let puppeteer;
try {
  puppeteer = require('puppeteer-core');
} catch (e) {
  console.error('puppeteer-core is not installed: run scripts/bootstrap.sh (npm install into build/npm)');
  process.exit(1);
}

const [rdopt, root] = process.argv.slice(2);
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'rdopt-report-'));
const arm = path.join(root, 'problems', 'arm.yaml');

function solve(out, extra) {
  child.execFileSync(rdopt, ['solve', '--problem', arm, '--out', out, ...extra], {stdio: 'ignore'});
}

// A timed run stopped by SIGINT after its first snapshot: its report is the interrupted one.
function interruptedRun(out) {
  return new Promise((resolve, reject) => {
    const p = child.spawn(rdopt, ['solve', '--problem', arm, '--out', out, '--time', '120', '--seed', '2'],
                          {stdio: 'ignore'});
    setTimeout(() => p.kill('SIGINT'), 4000);
    p.on('exit', (code) => (code === 130 ? resolve() : reject(new Error('exit ' + code))));
  });
}

const dialogs = [];  // alert(), confirm(), ... opened by any page: a name ran as script

async function open(browser, file) {
  const page = await browser.newPage();
  await page.setViewport({width: 1400, height: 1000});
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('dialog', (d) => { dialogs.push(d.message()); d.dismiss(); });
  await page.goto('file://' + file);
  await page.waitForSelector('body[data-app-ready="1"]', {timeout: 30000});
  assert.deepStrictEqual(errors, [], 'script errors');
  return page;
}

// A design whose point is on top at its centre (a real click there hits it).
async function clickable(page, front) {
  const n = front.designs.length;
  for (let step = 0; step < n; ++step) {
    const k = (Math.floor(n / 2) + step) % n;
    const at = await page.evaluate((k) => {
      const c = document.querySelector(`#front-plot circle[data-i="${k}"]`);
      const r = c.getBoundingClientRect(), x = r.left + r.width / 2, y = r.top + r.height / 2;
      return document.elementFromPoint(x, y) === c ? {x: x, y: y} : null;
    }, k);
    if (at) return {k: k, at: at};
  }
  throw new Error('no front point is clickable');
}

// The hostile catalog's and problem's names: in the tooltip, the detail panel
// and the table as the text they are; no dialog opened, no element injected.
async function hostileNames(browser, run) {
  const front = JSON.parse(fs.readFileSync(path.join(run, 'front.json'), 'utf8'));
  const page = await open(browser, path.join(run, 'report.html'));
  const {k, at} = await clickable(page, front);
  await page.mouse.move(at.x, at.y);
  const tip = await page.$eval('#front-tip', (e) => e.textContent);
  assert.ok(tip.includes(front.designs[k].modules), 'the tooltip shows the names as text: ' + tip);
  await page.mouse.click(at.x, at.y);
  const errors = await page.$eval('#detail-errors', (e) => e.innerText);
  for (const name of ['<svg/onload=alert(2)>', 'a</script><script>alert(3)</script>', '<!--<script>', 't&3 "q" \'r\'']) {
    assert.ok(errors.includes(name + ': '), 'the detail panel shows target ' + name + ': ' + errors);
  }
  const cells = await page.$$eval('#designs tbody tr td:nth-child(3)', (tds) => tds.map((td) => td.textContent));
  assert.deepStrictEqual(new Set(cells), new Set(front.designs.filter((d) => d.e_task < 6 && d.e_design < 8)
                                                               .map((d) => d.modules)));
  const obstacle = '<img src=x onerror=alert(4)>&amp;';
  assert.ok((await page.$eval('table.summary', (e) => e.innerText)).includes('1 obstacle (' + obstacle + ')'));
  assert.deepStrictEqual(await page.evaluate(() => window.rdoptReport.obstacles()), [obstacle]);
  assert.strictEqual(await page.evaluate(() => document.querySelectorAll('img, x, #front-tip *:not(br)').length), 0,
                     'no element made of a name');
  assert.deepStrictEqual(dialogs, [], 'no name ran as script');
  await page.close();
}

// A 6,000-target run's explorer: the detail panel lists the first 50
// targets' errors and says where the rest are; the target-number box shows a
// target the report carries and names one it does not.
async function largeTargetSet(browser) {
  const dir = path.join(scratch, 'large');
  fs.mkdirSync(dir);
  let csv = 'x,y,z,kind\n';
  for (let i = 0; i < 6000; ++i) {
    csv += `${0.25 + 0.3 * ((i * 37) % 101) / 100},${-0.3 + 0.6 * ((i * 53) % 97) / 96},` +
           `${-0.05 - 0.3 * ((i * 71) % 89) / 88},position\n`;
  }
  fs.writeFileSync(path.join(dir, 't.csv'), csv);
  fs.writeFileSync(path.join(dir, 't.yaml'), 'chain_axis: -z\nmodules: 6\nreference_point: [6000, 8]\ntargets_csv: t.csv\n');
  child.execFileSync(rdopt, ['solve', '--problem', path.join(dir, 't.yaml'), '--structures', '1', '--workers', '2',
                             '--out', path.join(dir, 'run')], {stdio: 'ignore'});
  const page = await open(browser, path.join(dir, 'run', 'report.html'));
  const rep = await page.evaluate(() => window.rdoptReport.data.designs.findIndex((d) => d.err !== null));
  assert.ok(rep >= 0, 'a representative carries its errors');
  await page.evaluate((k) => window.rdoptReport.select(k), rep);
  const listed = await page.$eval('#detail-errors', (e) => e.innerText.trim().split('\n'));
  assert.strictEqual(listed.length, 51, listed.slice(-2).join(' | '));
  assert.ok(listed[50].includes('5950 more targets'), listed[50]);
  const carried = await page.evaluate(() => window.rdoptReport.data.problem.targets.map((t) => t.i));
  const missing = [...Array(6000).keys()].find((i) => !carried.includes(i));
  const before = await page.evaluate(() => window.rdoptReport.frames());
  await page.$eval('#detail-targets input', (e, v) => { e.value = v; e.dispatchEvent(new Event('change')); }, carried[4000] + 1);
  assert.ok(await page.evaluate(() => window.rdoptReport.frames()) > before, 'a carried target is drawn');
  await page.$eval('#detail-targets input', (e, v) => { e.value = v; e.dispatchEvent(new Event('change')); }, missing + 1);
  const note = await page.$eval('#detail-3d-note', (e) => e.textContent);
  assert.ok(note.includes(`Target ${missing + 1} is not in this report`), note);
  await page.close();
}

// A task with torque limits (servo-pick-load): points coloured by their
// largest load (grey: no joint limited), the tooltip, the detail panel and
// the table's load column give front.json's max_load; the box switches the
// colours back to DOF.
async function loadColours(browser) {
  const run = path.join(scratch, 'loaded');
  child.execFileSync(rdopt, ['solve', '--problem', path.join(root, 'problems', 'servo-pick-load.yaml'), '--out', run,
                             '--structures', '6', '--seed', '1', '--workers', '1'], {stdio: 'ignore'});
  const front = JSON.parse(fs.readFileSync(path.join(run, 'front.json'), 'utf8'));
  const page = await open(browser, path.join(run, 'report.html'));
  const {k, at} = await clickable(page, front);
  const want = front.designs[k].max_load;
  const expected = want === null || want === undefined ? '-' : want.toFixed(3);
  const fill = await page.$eval(`#front-plot circle[data-i="${k}"]`, (c) => c.getAttribute('fill'));
  assert.ok(want === null || want === undefined ? fill === '#888888' : fill.startsWith('hsl('), fill);
  await page.mouse.move(at.x, at.y);
  const tip = await page.$eval('#front-tip', (e) => e.textContent);
  assert.ok(tip.includes('largest load ' + expected), tip);
  await page.mouse.click(at.x, at.y);
  assert.strictEqual(await page.$eval('#detail-load', (e) => e.textContent), expected);
  assert.ok((await page.$$eval('#designs thead th', (t) => t.map((e) => e.textContent))).includes('load'));
  await page.click('#colour-by-load');
  assert.ok(!(await page.$eval(`#front-plot circle[data-i="${k}"]`, (c) => c.getAttribute('fill'))).startsWith('hsl('));
  await page.close();
}

// A task with a workcell (bookshelf): the 3-D view holds every obstacle of
// the problem, the tooltip, the detail panel and the table's column give
// front.json's least clearance, each target's error names its closest pair.
async function workcell(browser) {
  const run = path.join(scratch, 'shelf');
  child.execFileSync(rdopt, ['solve', '--problem', path.join(root, 'problems', 'bookshelf.yaml'), '--out', run,
                             '--structures', '12', '--seed', '1', '--workers', '1'], {stdio: 'ignore'});
  const front = JSON.parse(fs.readFileSync(path.join(run, 'front.json'), 'utf8'));
  const names = fs.readFileSync(path.join(root, 'problems', 'bookshelf.yaml'), 'utf8')
                    .split('\n').map((l) => /^\s*- \{name: ([a-z-]+), shape:/.exec(l)).filter((m) => m).map((m) => m[1]);
  assert.ok(names.length >= 7, names.join(' '));
  const page = await open(browser, path.join(run, 'report.html'));
  const {k, at} = await clickable(page, front);
  const d = front.designs[k], mm = (m) => (1000 * m).toFixed(1) + ' mm';
  await page.mouse.move(at.x, at.y);
  const tip = await page.$eval('#front-tip', (e) => e.textContent);
  assert.ok(tip.includes('least clearance ' + mm(d.clearance)), tip);
  await page.mouse.click(at.x, at.y);
  assert.ok((await page.$eval('#detail-clear', (e) => e.textContent)).startsWith(mm(d.clearance)));
  assert.deepStrictEqual(await page.evaluate(() => window.rdoptReport.obstacles()), names);
  // A representative's poses are carried, with their closest pairs.
  const rep = await page.evaluate(() => window.rdoptReport.data.designs.find((x) => x.rep).i);
  await page.evaluate((i) => window.rdoptReport.select(i), rep);
  const errors = await page.$eval('#detail-errors', (e) => e.innerText.trim().split('\n'));
  front.designs[rep].closest.forEach((c, t) => assert.ok(
      errors[t].includes(`(closest: ${c.link} - ${c.other} ${mm(c.distance)})`), errors[t] + ' vs ' + JSON.stringify(c)));
  assert.ok((await page.$$eval('#designs thead th', (t) => t.map((e) => e.textContent))).includes('clear. [mm]'));
  const summary = await page.$eval('table.summary', (e) => e.innerText);
  assert.ok(summary.includes(names.length + ' obstacles (' + names.join(', ') + '), clearance 0.01 m'), summary);
  await page.close();
}

async function main() {
  const run = path.join(scratch, 'run'), stopped = path.join(scratch, 'stopped');
  const hostile = path.join(scratch, 'hostile');
  solve(run, ['--structures', '12', '--workers', '2', '--seed', '3']);
  child.execFileSync(rdopt, ['solve', '--problem', path.join(root, 'tests', 'fixtures', 'hostile', 'problem.yaml'),
                             '--out', hostile, '--structures', '12', '--workers', '1'], {stdio: 'ignore'});
  await interruptedRun(stopped);
  const front = JSON.parse(fs.readFileSync(path.join(run, 'front.json'), 'utf8'));
  const browser = await puppeteer.launch({
    executablePath: '/usr/bin/chromium', headless: true,
    args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-dev-shm-usage'],
  });
  try {
    const page = await open(browser, path.join(run, 'report.html'));
    assert.strictEqual(await page.$('#interrupted'), null, 'a complete run has no interruption banner');
    const count = await page.$$eval('#front-plot circle.pt', (cs) => cs.length);
    assert.strictEqual(count, front.designs.length, 'every design of the front is a point');

    // Hover, then click, a design that is not necessarily a representative.
    const {k, at} = await clickable(page, front);
    const d = front.designs[k];
    await page.mouse.move(at.x, at.y);
    const tip = await page.$eval('#front-tip', (e) => (e.style.display === 'block' ? e.textContent : ''));
    assert.ok(tip.includes('#' + k + ' ') && tip.includes('E_task ' + d.e_task.toFixed(6)), 'hover: ' + tip);
    await page.mouse.click(at.x, at.y);
    const shown = await page.evaluate(() => ({
      title: document.getElementById('detail-title').textContent,
      etask: document.getElementById('detail-etask').textContent,
      edesign: document.getElementById('detail-edesign').textContent,
      lengths: document.getElementById('detail-lengths').textContent,
      errors: document.getElementById('detail-errors').innerText,
    }));
    assert.ok(shown.title.startsWith('Design #' + k) && shown.title.endsWith(d.modules), shown.title);
    assert.strictEqual(shown.etask, d.e_task.toFixed(6));
    assert.strictEqual(shown.edesign, d.e_design.toFixed(6));
    assert.strictEqual(shown.lengths, d.lengths.map((l) => l.toFixed(4)).join(' '));
    const targets = Array.isArray(d.targets) ? d.targets : [d.targets];
    assert.strictEqual(shown.errors.trim(), targets.map((t, i) => `${i + 1}: ${t.error.toFixed(6)}`).join('\n'));

    // The 3-D view rendered, and its kinematics reaches the targets as front.json says.
    assert.ok(await page.evaluate(() => window.rdoptReport.frames()) > 0, 'the 3-D view rendered');
    const gaps = await page.evaluate((k) => {
      const R = window.rdoptReport, d = R.data.designs[k];
      return d.x.map((x, t) => {
        const p = R.chain(d, x).p, T = R.data.problem.targets[t].p;
        return Math.hypot(p[0] - T[0], p[1] - T[1], p[2] - T[2]);
      });
    }, k);
    targets.forEach((t, i) => assert.ok(Math.abs(gaps[i] - t.position_error) < 1e-4,
                                        `target ${i + 1}: page ${gaps[i]} vs front.json ${t.position_error}`));
    await page.click('#detail-targets button:nth-child(2)');  // one target pose
    assert.ok(await page.evaluate(() => window.rdoptReport.frames()) > 1);

    // Filter the design's DOF off and on; zoom with the wheel; reset.
    const key = `input[data-key="dof:${d.dof}"]`;
    await page.click(key);
    assert.strictEqual(await page.$eval(`#front-plot circle[data-i="${k}"]`, (c) => c.style.display), 'none');
    await page.click(key);
    assert.strictEqual(await page.$eval(`#front-plot circle[data-i="${k}"]`, (c) => c.style.display), '');
    const before = await page.evaluate(() => window.rdoptReport.view());
    await page.mouse.move(at.x, at.y);
    await page.mouse.wheel({deltaY: -400});
    const after = await page.evaluate(() => window.rdoptReport.view());
    assert.ok(after.x1 - after.x0 < before.x1 - before.x0, 'the wheel zooms in');
    await page.click('#front-reset');
    assert.deepStrictEqual(await page.evaluate(() => window.rdoptReport.view()), before);

    // A table row selects its design.
    const row = await page.$('#designs tbody tr:last-child');
    const index = Number(await row.$eval('td', (td) => td.textContent));
    await row.click();
    assert.ok((await page.$eval('#detail-title', (e) => e.textContent)).startsWith('Design #' + index));
    await page.close();

    await hostileNames(browser, hostile);
    await largeTargetSet(browser);
    await loadColours(browser);
    await workcell(browser);

    const interrupted = await open(browser, path.join(stopped, 'report.html'));
    const banner = await interrupted.$eval('#interrupted', (e) => e.textContent);
    assert.ok(banner.includes('This run was interrupted') && banner.includes('rdopt solve --resume'), banner);
  } finally {
    await browser.close();
  }
  fs.rmSync(scratch, {recursive: true, force: true});
  console.log('report: hover, click, 3-D view, filters, zoom, table, load colours, workcell and the interrupted banner checked');
}

main().catch((e) => {
  console.error(e.stack || e.message);
  process.exit(1);
});
