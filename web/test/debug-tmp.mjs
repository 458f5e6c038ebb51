import puppeteer from 'puppeteer-core';
const url = process.argv[2];
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--headless=new','--no-sandbox','--enable-unsafe-swiftshader','--window-size=1280,800'],
  defaultViewport: { width: 1280, height: 800 } });
const page = await browser.newPage();
let started = false;
page.on('console', (m) => { if (m.text().includes('started on')) started = true; if (m.text().includes('picker')) console.log('LOG', m.text()); });
await page.goto(url, { waitUntil: 'load' });
while (!started) await new Promise(r => setTimeout(r, 300));
await new Promise(r => setTimeout(r, 3000));
await page.mouse.click(900, 200);
console.log('after click', await page.evaluate(() => [navigator.userActivation.isActive, navigator.userActivation.hasBeenActive]));
const cdp = await page.createCDPSession();
await cdp.send('Log.enable');
cdp.on('Log.entryAdded', (e) => console.log('LOGENTRY', e.entry.text));
const p = page.waitForFileChooser({ timeout: 8000 }).then(() => 'chooser!').catch(e => 'no chooser: ' + e.message);
await page.keyboard.down('Control'); await page.keyboard.press('o'); await page.keyboard.up('Control');
console.log('after ctrl+o', await page.evaluate(() => [navigator.userActivation.isActive]));
console.log(await p);
await page.screenshot({ path: '/tmp/wf-debug.png' });
await browser.close();
