// ctest's entry for the page of `skinpose serve`, in Debian's headless Chromium: the page
// loads, an uploaded source and an example reference are rigged, a transfer round-trips, the
// result panel shows it, the GLB downloads; the bundled animated example as the reference
// gives an animated result that plays, pauses, scrubs and downloads as an animated GLB; and a
// bad upload is a one-line error on the page.
// Skips (exit 77) with a message where Chromium or playwright-core is absent. Without
// MakeHuman's data the source is a bundled example (examples/bodies/) instead of a fresh body.
// Usage: node tests/web/browser_test.mjs SKINPOSE_BINARY WORK_DIR [SCREENSHOT.png]
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const [binary, work, screenshotPath] = process.argv.slice(2);
const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const chromiumPath = '/usr/bin/chromium';
const makehuman = process.env.SKINPOSE_MAKEHUMAN || join(repo, '../shared/data/makehuman');
const background = [242, 242, 242];  // the panels' clear colour (web/skinpose_page.js)

function skip(reason) {
  console.log(`skipped: ${reason}`);
  process.exit(77);
}
function check(condition, message) {
  if (!condition) throw new Error(message);
}

if (!existsSync(chromiumPath)) skip(`${chromiumPath} not found (Debian: apt-get install chromium)`);
const haveMakehuman = existsSync(makehuman);
let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch {
  skip('playwright-core is not installed in tests/web (scripts/setup.sh runs npm ci there)');
}

// Starts `skinpose serve` on a free port; resolves with the server and its address.
function startServer() {
  const server = spawn(binary, ['--threads', '2', 'serve', '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolveStart, rejectStart) => {
    let output = '';
    server.stdout.on('data', (chunk) => {
      output += chunk;
      const match = output.match(/serving on (http:\/\/[^ ]+)/);
      if (match) resolveStart({ server, url: `${match[1]}/` });
    });
    server.on('exit', (code) => rejectStart(new Error(`skinpose serve exited (${code}) before serving: ${output}`)));
  });
}

// The share of a PNG's pixels (decoded by the page itself) that differ from the background.
async function foregroundShare(page, png) {
  return page.evaluate(async ({ base64, background }) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = Object.assign(document.createElement('canvas'), { width: image.width, height: image.height });
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let foreground = 0;
    for (let at = 0; at < pixels.length; at += 4) {
      const difference = Math.abs(pixels[at] - background[0]) + Math.abs(pixels[at + 1] - background[1]) + Math.abs(pixels[at + 2] - background[2]);
      if (difference > 40) ++foreground;
    }
    return foreground / (pixels.length / 4);
  }, { base64: png.toString('base64'), background });
}

rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
if (haveMakehuman) {
  execFileSync(binary, ['generate', '--out', join(work, 'pair'), '--pairs', '1', '--seed', '5', '--vertices', '3000',
    '--body', `makehuman:${makehuman}`], { stdio: ['ignore', 'ignore', 'inherit'] });
}
const sourceFile = haveMakehuman ? join(work, 'pair/00000_source.obj') : join(repo, 'examples/bodies/body_1.ply');
const brokenMesh = join(work, 'broken.obj');
writeFileSync(brokenMesh, 'v 0 0 0\nf 1 2 3\n');

const { server, url } = await startServer();
const browser = await chromium.launch({ executablePath: chromiumPath, args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'] });
let failed = false;
const page = await browser.newPage({ viewport: { width: 1500, height: 700 } });
const pageErrors = [];
page.on('pageerror', (error) => pageErrors.push(error.message));
// The page's own errors; a failed request shows on the page (the bad upload below is one).
page.on('console', (message) => {
  if (message.type() === 'error' && !message.text().startsWith('Failed to load resource')) pageErrors.push(message.text());
});
try {
  await page.goto(url);
  const state = (value) => page.waitForFunction((expected) => document.body.dataset.state === expected, value, { timeout: Number(process.env.SKINPOSE_PAGE_TIMEOUT_MS || 120000) });
  await state('idle');
  const examples = await page.locator('#reference-example option').count() - 1;
  const bundled = existsSync(join(dirname(binary), 'web/examples/examples.json'));
  check(!bundled || examples >= 4, `the page lists ${examples} example references; web/examples has more`);
  if (!bundled && !haveMakehuman) skip(`neither the page's examples (scripts/web_examples.sh) nor MakeHuman's data at ${makehuman}`);

  await page.setInputFiles('#source-file', sourceFile);
  await state('ready');
  if (bundled) await page.selectOption('#reference-example', { index: 2 });
  else await page.setInputFiles('#reference-file', join(work, 'pair/00000_reference.obj'));
  await page.waitForFunction(() => !document.getElementById('transfer').disabled, null, { timeout: Number(process.env.SKINPOSE_PAGE_TIMEOUT_MS || 120000) });
  await page.click('#transfer');
  await state('done');
  const done = await page.locator('#status').textContent();
  check(done.includes('(reading: ') || done.includes('(note: '), `the result's status says nothing of how the meshes were read: ${done}`);
  // The result panel says how far to trust it, as the reading does: a fit's distance, or a warning.
  const trust = await page.evaluate(() => ({ kind: document.body.dataset.confidence, text: document.getElementById('confidence').textContent,
                                            shown: !document.getElementById('confidence').hidden }));
  check(trust.shown && (trust.kind === 'fitted') === done.includes('(reading: '), `the result's confidence disagrees with its reading: ${JSON.stringify(trust)}`);
  check(trust.kind === 'fitted' ? /within \d+\.\d cm/.test(trust.text) : trust.text.startsWith('no reading explains'), `the confidence reads: ${trust.text}`);

  const download = await page.evaluate(async () => {
    const link = document.getElementById('download');
    const bytes = new Uint8Array(await (await fetch(link.href)).arrayBuffer());
    return { hidden: link.hidden, size: bytes.length, magic: String.fromCharCode(...bytes.slice(0, 4)) };
  });
  check(!download.hidden && download.magic === 'glTF' && download.size > 10000, `download: ${JSON.stringify(download)}`);
  for (const panel of ['source', 'reference', 'result']) {
    const share = await foregroundShare(page, await page.locator(`#${panel}-panel`).screenshot());
    console.log(`${panel} panel: ${(100 * share).toFixed(1)} % of pixels are not background`);
    check(share > 0.03, `the ${panel} panel shows nothing (${(100 * share).toFixed(2)} % foreground)`);
  }
  if (screenshotPath) await page.screenshot({ path: screenshotPath });

  if (bundled) {
    // The bundled animated example: 3.3 s of BCN's dance, sampled at the page's 30 a second.
    await page.selectOption('#reference-example', 'motion_1.glb');
    await state('ready');
    check(await page.isChecked('#reference-animated'), 'an animated example did not tick "animation"');
    await page.click('#transfer');
    await state('done');
    const keys = Number(await page.evaluate(() => document.body.dataset.animationKeys));
    const seconds = Number(await page.evaluate(() => document.body.dataset.animationSeconds));
    check(keys >= 99 && keys <= 100 && Math.abs(seconds - 3.3) < 0.05, `the result's animation: ${keys} keys over ${seconds} s (expected 3.3 s at 30 a second)`);
    check(await page.isVisible('#playback'), 'no playback controls for an animated result');
    await page.click('#play');  // pause
    check((await page.locator('#play').textContent()) === 'Play', 'pausing did not');
    const frameAt = async (value) => {
      await page.locator('#scrub').fill(String(value));
      return page.locator('#result-panel').screenshot();
    };
    const start = await frameAt(0), middle = await frameAt(500);
    const moved = await page.evaluate(async ([a, b]) => {
      const decode = async (base64) => {
        const image = new Image();
        image.src = `data:image/png;base64,${base64}`;
        await image.decode();
        const canvas = Object.assign(document.createElement('canvas'), { width: image.width, height: image.height });
        canvas.getContext('2d').drawImage(image, 0, 0);
        return canvas.getContext('2d').getImageData(0, 0, image.width, image.height).data;
      };
      const [first, second] = [await decode(a), await decode(b)];
      let changed = 0;
      for (let at = 0; at < first.length; at += 4) if (Math.abs(first[at] - second[at]) + Math.abs(first[at + 1] - second[at + 1]) > 60) ++changed;
      return changed / (first.length / 4);
    }, [start.toString('base64'), middle.toString('base64')]);
    console.log(`animation: ${keys} keys over ${seconds} s; scrubbing to the middle changes ${(100 * moved).toFixed(1)} % of the result panel`);
    check(moved > 0.005, `scrubbing to the middle of the animation changed ${(100 * moved).toFixed(2)} % of the result panel`);
    check((await page.locator('#clock').textContent()).startsWith(`${(seconds / 2).toFixed(2)} s`), `the clock at the middle: ${await page.locator('#clock').textContent()}`);
    const animatedDownload = await page.evaluate(async () => {
      const link = document.getElementById('download');
      const bytes = new Uint8Array(await (await fetch(link.href)).arrayBuffer());
      const jsonLength = new DataView(bytes.buffer).getUint32(12, true);
      const json = JSON.parse(new TextDecoder().decode(bytes.slice(20, 20 + jsonLength)));
      return { name: link.download, animations: (json.animations || []).length, skins: (json.skins || []).length };
    });
    check(animatedDownload.animations === 1 && animatedDownload.skins === 1 && animatedDownload.name.endsWith('_animated.glb'),
      `the animated download: ${JSON.stringify(animatedDownload)}`);
  }

  await page.setInputFiles('#reference-file', brokenMesh);
  await state('error');
  const message = await page.locator('#status').textContent();
  check(message.includes('broken.obj') && !message.includes('\n'), `bad upload's message: ${message}`);
  check((await fetch(`${url}health`)).ok, 'the server stopped answering after a bad upload');
  check(pageErrors.length === 0, `errors on the page: ${pageErrors.join('; ')}`);
  console.log(`page test passed: ${url}, status "${message}"`);
} catch (error) {
  const status = await page.locator('#status').textContent().catch(() => '(no page)');
  console.error(`page test failed: ${error.message}\n  page status: ${status}\n  page errors: ${pageErrors.join('; ') || 'none'}`);
  failed = true;
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
process.exit(failed ? 1 : 0);
