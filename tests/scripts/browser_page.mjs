// What the browser tests share: the environment CTest gives them, Debian's chromium through
// playwright-core (from web/node_modules), and a page opened from file:// that records every
// console error, page error and network request (a report page must make none).
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';

export const SOURCE = process.env.GOUGE_SOURCE_DIR;
export const GOUGE = process.env.GOUGE_BINARY;
const CHROMIUM = process.env.GOUGE_CHROMIUM || '/usr/bin/chromium';
const SKIP = 77; // CTest SKIP_RETURN_CODE
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run'];

if (!SOURCE || !GOUGE) { console.error('set GOUGE_SOURCE_DIR and GOUGE_BINARY'); process.exit(2); }
if (!existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} is missing (scripts/install-deps.sh installs chromium)`);
  process.exit(SKIP);
}
let chromium;
try {
  ({ chromium } = createRequire(join(SOURCE, 'web', 'package.json'))('playwright-core'));
} catch {
  console.log('SKIP: web/node_modules is missing (scripts/build.sh runs npm ci)');
  process.exit(SKIP);
}

// Point count and name of every trace of the plotly figure with this element id (x values, or
// theta for polar plots); null when the figure is not drawn.
export function plotTraces(page, id) {
  return page.evaluate((i) => {
    const gd = document.getElementById(i);
    return gd && gd.data ? gd.data.map((t) => ({ n: (t.x || t.theta || []).length, name: t.name })) : null;
  }, id);
}

// Opens `htmlFile` and waits until `readyExpression` (evaluated in the page) is true.
// Returns { browser, page, problems }: problems collects errors and non-file requests.
export async function openPage(htmlFile, readyExpression) {
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('request', (r) => {
    if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) problems.push(`network request ${r.url()}`);
  });
  await page.goto('file://' + htmlFile);
  await page.waitForFunction(readyExpression, null, { timeout: 60000 });
  return { browser, page, problems };
}
