import puppeteer from 'puppeteer-core';
const url = process.argv[2];
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--headless=new','--no-sandbox','--enable-unsafe-swiftshader','--window-size=1280,800'],
  defaultViewport: { width: 1280, height: 800, deviceScaleFactor: 1 } });
const page = await browser.newPage();
let started = false;
page.on('console', (m) => { if (m.text().includes('started on')) started = true; });
await page.goto(url, { waitUntil: 'load' });
while (!started) await new Promise(r => setTimeout(r, 300));
await new Promise(r => setTimeout(r, 3000));
await page.mouse.click(64, 133);
await new Promise(r => setTimeout(r, 1500));
await page.screenshot({ path: '/tmp/wf-debug.png' });
await browser.close();
