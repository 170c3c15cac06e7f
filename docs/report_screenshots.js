// The README's report screenshots: a run's report.html in headless Chromium,
// the front explorer with a representative selected, and its 3-D view.
//   NODE_PATH=build/npm/node_modules node docs/report_screenshots.js RUN_DIR LABEL OUT_DIR
'use strict';
const path = require('path');
const puppeteer = require('puppeteer-core');

(async () => {
  const [run, label, out] = process.argv.slice(2);
  const browser = await puppeteer.launch({executablePath: '/usr/bin/chromium', headless: true,
      args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader']});
  const page = await browser.newPage();
  await page.setViewport({width: 1320, height: 900, deviceScaleFactor: 1});
  await page.goto('file://' + path.resolve(run, 'report.html'));
  await page.waitForSelector('body[data-app-ready="1"]');
  const i = await page.evaluate((label) => window.rdoptReport.data.designs.find((d) => d.rep === label).i, label);
  await page.evaluate((i) => window.rdoptReport.select(i), i);
  const box = await (await page.$(`#front-plot circle[data-i="${i}"]`)).boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);  // its tooltip
  const explorer = await page.$('#explorer');
  await explorer.screenshot({path: path.join(out, 'report-explorer.png')});
  await page.click('#detail-targets button:nth-child(3)');
  const view = await page.$('#detail-3d');
  await view.screenshot({path: path.join(out, 'report-3d.png')});
  await browser.close();
  console.log(`wrote ${out}/report-explorer.png, ${out}/report-3d.png: design #${i} (${label})`);
})();
