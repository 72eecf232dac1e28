// The replay page in headless Chromium (Debian's /usr/bin/chromium, driven by playwright-core):
//   1. it loads with no console error, no page error and no request but the file itself, and
//      plays (space starts it, the time advances);
//   2. moving the time slider (mouse clicks on it) moves the robot: the robot's pixels at two
//      slider positions differ;
//   3. at the grasp key moment, with only the robot drawn (mask=robot), the robot's pixels
//      match those of MuJoCo's own off-screen render of that moment from the key frames'
//      camera: intersection over union (|A and B| / |A or B| of the two pixel sets) >= 0.8.
//
//   node tests/replay_test.mjs NODE_MODULES RUN.html ROBOT_MASK.png OUT_DIR
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { deflateSync, inflateSync } from 'node:zlib';

const [nodeModules, htmlPath, maskPath, outDir] = process.argv.slice(2);
if (!outDir) {
  console.error('usage: node replay_test.mjs NODE_MODULES RUN.html ROBOT_MASK.png OUT_DIR');
  process.exit(2);
}
const { chromium } = await import(pathToFileURL(join(nodeModules, 'playwright-core', 'index.mjs')).href);
mkdirSync(outDir, { recursive: true });

let passed = 0, failed = 0;
function check(ok, what) {
  if (ok) {
    ++passed;
    console.log(`ok: ${what}`);
  } else {
    ++failed;
    console.log(`FAIL: ${what}`);
  }
}

// A PNG decoder for what Chromium and libpng write here: 8-bit grey, RGB or RGBA, no interlace.
function readPng(buffer) {
  if (buffer.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let offset = 8, width = 0, height = 0, type = 0;
  const idat = [];
  while (offset < buffer.length) {
    const length = buffer.readUInt32BE(offset);
    const kind = buffer.toString('ascii', offset + 4, offset + 8);
    const body = buffer.subarray(offset + 8, offset + 8 + length);
    if (kind === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error('only 8-bit, non-interlaced PNGs');
      type = body[9];
    } else if (kind === 'IDAT') {
      idat.push(body);
    }
    offset += 12 + length;
  }
  const channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[type];
  if (!channels) throw new Error(`PNG colour type ${type}`);
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = new Uint8Array(width * height * channels);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, data: out };
}

// An 8-bit RGB PNG of `rgb` (width x height x 3 bytes).
const crcTable = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = crcTable[(c ^ b) & 255] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function writePng(path, width, height, rgb) {
  const chunk = (kind, body) => {
    const out = Buffer.alloc(12 + body.length);
    out.writeUInt32BE(body.length, 0);
    out.write(kind, 4, 'ascii');
    body.copy(out, 8);
    out.writeUInt32BE(crc32(out.subarray(4, 8 + body.length)), 8 + body.length);
    return out;
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(width, 0);
  header.writeUInt32BE(height, 4);
  header[8] = 8;
  header[9] = 2;
  const raw = Buffer.alloc(height * (3 * width + 1));
  for (let y = 0; y < height; ++y) {
    Buffer.from(rgb.buffer, rgb.byteOffset + 3 * width * y, 3 * width).copy(raw, y * (3 * width + 1) + 1);
  }
  writeFileSync(path, Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header), chunk('IDAT', deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]));
}

// Pixels brighter than mid-grey (the mask's white) as a boolean array; `skip(x, y)` leaves
// pixels out (the page's controls).
function brightPixels(png, skip = () => false) {
  const out = new Uint8Array(png.width * png.height);
  for (let y = 0; y < png.height; ++y) {
    for (let x = 0; x < png.width; ++x) {
      const i = (y * png.width + x) * png.channels;
      const grey = png.channels >= 3 ? (png.data[i] + png.data[i + 1] + png.data[i + 2]) / 3 : png.data[i];
      out[y * png.width + x] = !skip(x, y) && grey > 127 ? 1 : 0;
    }
  }
  return out;
}

function compare(a, b) {
  let both = 0, either = 0, onlyA = 0, onlyB = 0, countA = 0, countB = 0;
  for (let i = 0; i < a.length; ++i) {
    countA += a[i];
    countB += b[i];
    if (a[i] && b[i]) ++both;
    if (a[i] || b[i]) ++either;
    if (a[i] && !b[i]) ++onlyA;
    if (b[i] && !a[i]) ++onlyB;
  }
  return { both, either, onlyA, onlyB, countA, countB, iou: either ? both / either : 1 };
}

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  headless: true,
  // WebGL on the CPU (SwiftShader): the test machines have no GPU.
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox'],
});
const url = pathToFileURL(resolve(htmlPath)).href;

async function openPage(hash, size = { width: 640, height: 480 }) {
  const context = await browser.newContext({ viewport: size, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const log = { errors: [], requests: [] };
  page.on('console', (m) => { if (m.type() === 'error') log.errors.push(m.text()); });
  page.on('pageerror', (e) => log.errors.push(String(e)));
  page.on('request', (r) => log.requests.push(r.url()));
  await page.goto(url + hash);
  await page.waitForFunction(() => document.body.dataset.ready === '1', null, { timeout: 60000 });
  return { page, context, log };
}

try {
  // 1. The page as a user opens it.
  {
    const { page, context, log } = await openPage('', { width: 1280, height: 720 });
    const duration = await page.evaluate(() => window.jistReplay.duration);
    check(duration > 1, `the replay lasts ${duration.toFixed(2)} s of simulated time`);
    await page.screenshot({ path: join(outDir, 'page.png') });
    // Software WebGL draws slowly on a busy machine: the test waits for the time to move
    // rather than for a fixed while.
    await page.keyboard.press('Space');
    const played = await page.waitForFunction(() => window.jistReplay.time > 0.3, null, { timeout: 60000 })
      .then(() => true, () => false);
    check(played, 'space plays it: the time advances');
    await page.keyboard.press('Space');
    const paused = await page.evaluate(() => window.jistReplay.time);
    await page.waitForTimeout(500);
    check(await page.evaluate(() => window.jistReplay.time) === paused, 'space again pauses it');
    await page.screenshot({ path: join(outDir, 'page_playing.png') });
    check(log.errors.length === 0, `no console or page error${log.errors.length ? ': ' + log.errors.join(' | ') : ''}`);
    const others = log.requests.filter((r) => r !== url);
    check(others.length === 0 && log.requests.length === 1,
          `the only request is the file itself${others.length ? '; also: ' + others.join(', ') : ''}`);
    const phases = await page.locator('#bands .band').count();
    check(phases >= 5, `the slider shows the ${phases} phases`);
    const verdict = await page.locator('#verdict').textContent();
    check(/^(success|failure)/.test(verdict), `the verdict is shown: ${verdict}`);
    await context.close();
  }

  // 2. Moving the slider moves the robot.
  {
    const { page, context, log } = await openPage('#mask=robot&ui=1&static=1');
    const box = await page.locator('#time').boundingBox();
    const bar = await page.locator('#ui').boundingBox();
    const skip = (x, y) => y >= bar.y - 2;
    const shots = [];
    for (const fraction of [0.05, 0.6]) {
      await page.mouse.click(box.x + fraction * box.width, box.y + box.height / 2);
      const t = await page.evaluate(() => window.jistReplay.time);
      const file = join(outDir, `slider_${fraction}.png`);
      await page.screenshot({ path: file });
      shots.push({ t, robot: brightPixels(readPng(readFileSync(file)), skip) });
    }
    const c = compare(shots[0].robot, shots[1].robot);
    check(shots[1].t > shots[0].t + 1, `the slider moved the time: ${shots[0].t.toFixed(2)} s, then ${shots[1].t.toFixed(2)} s`);
    check(c.countA > 500 && c.countB > 500, `the robot shows at both times (${c.countA} and ${c.countB} pixels)`);
    check(c.onlyA + c.onlyB > 0.2 * Math.min(c.countA, c.countB),
          `the robot moved: ${c.onlyA + c.onlyB} of its pixels differ (IoU ${c.iou.toFixed(3)})`);
    check(log.errors.length === 0, `no console error with the mask${log.errors.length ? ': ' + log.errors.join(' | ') : ''}`);
    await context.close();
  }

  // 3. The grasp key moment against MuJoCo's render of it.
  {
    const mask = readPng(readFileSync(maskPath));
    const { page, context } = await openPage('#key=grasp&mask=robot&static=1',
                                             { width: mask.width, height: mask.height });
    const file = join(outDir, 'grasp_robot_page.png');
    await page.screenshot({ path: file });
    const shot = readPng(readFileSync(file));
    const a = brightPixels(shot), b = brightPixels(mask);
    const c = compare(a, b);
    // The two masks over each other, for a person to look at: white in both, red in the
    // page's only, green in MuJoCo's only.
    const overlap = new Uint8Array(3 * a.length);
    for (let i = 0; i < a.length; ++i) {
      overlap.set(a[i] && b[i] ? [255, 255, 255] : a[i] ? [255, 0, 0] : b[i] ? [0, 255, 0] : [0, 0, 0], 3 * i);
    }
    writePng(join(outDir, 'grasp_overlap.png'), mask.width, mask.height, overlap);
    check(c.countB > 1000, `MuJoCo's render shows the robot (${c.countB} pixels)`);
    check(c.iou >= 0.8, `the page's robot at the grasp matches MuJoCo's: IoU ${c.iou.toFixed(3)} ` +
                        `(${c.both} pixels in both, ${c.onlyA} only in the page, ${c.onlyB} only in MuJoCo's)`);
    await context.close();
  }
} finally {
  await browser.close();
}
console.log(`replay_test: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
