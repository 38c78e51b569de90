// The share link is data, never code: markup in it is shown as text, scripts never run,
// and the page ships a Content-Security-Policy that forbids inline script and eval.
import { describe, it } from 'node:test';
import assert from 'node:assert/strict';
import {
  openPage, waitSummaryCount, alertText, within, shareLink, scenarioFromLink, problems, useBrowser,
} from './helpers.mjs';

describe('share link safety', () => {
  const env = useBrowser();

  const link = (doc) => `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`;
  const payload = '<img src=x onerror="window.__pwned=1"><script>window.__pwned=2</script>';

  it('markup in a scenario name or a bad field never becomes elements or runs', async () => {
    for (const doc of [
      { name: payload, starts: [{ x: -1, y: 0.5, heading: 0 }] },
      { starts: [{ x: 1, y: 0, heading: payload }] },
      { [payload]: 1, starts: [{ x: 1, y: 0, heading: 0 }] },
    ]) {
      const p = await openPage(env.context, link(doc));
      const { page } = p;
      // First the positive state that shows the page has finished with the link: it has run
      // the scenario (or rejected it, explained why and run Fig. 5 instead). The link is
      // handled before the page declares itself ready, so anything it injected would be in
      // the document by now; with no element made of the markup, nothing of it can run later.
      await waitSummaryCount(page, doc.name ? 1 : 8);
      const alert = await alertText(page);
      if (!doc.name) assert.match(alert, /share link|starts\[0\]\.heading|unknown field/, 'the rejection is explained');
      if (!doc.name) assert.ok(alert.includes('<img') || alert.includes('heading') || alert.includes('unknown'), 'shown as text');
      if (doc.name) {
        assert.equal(scenarioFromLink(await shareLink(page)).name, payload, 'the name is kept as data (the share link carries it unchanged)');
      }
      assert.equal(await page.locator('img[src="x"]').count(), 0, 'no injected element');
      assert.equal(await page.locator('[onerror]').count(), 0, 'no element with an injected handler');
      assert.equal(await page.locator('body script:not([type="module"])').count(), 0);
      assert.equal(await page.evaluate(() => window.__pwned), undefined, 'no injected script ran');
      const unexpected = p.errors.filter((e) => !/Content Security Policy|Refused/.test(e));
      assert.deepEqual(unexpected, [], problems(p));
      await page.close();
    }
  });

  it('ships a strict Content-Security-Policy without unsafe-inline or unsafe-eval for scripts', async () => {
    const p = await openPage(env.context, env.base);
    const csp = await p.page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
    assert.match(csp, /default-src 'self'/);
    const script = /script-src ([^;]*)/.exec(csp)[1];
    assert.ok(!script.includes('unsafe-inline') && !/'unsafe-eval'/.test(script), script);
    // An inline script, however it got into the document, is refused by the policy.
    // The policy's report of the refusal (a securitypolicyviolation event) shows the browser
    // has dealt with the script; only then is its not having run a result.
    const { ran, violation } = await within(p.page.evaluate(async () => {
      const reported = new Promise((ok) => document.addEventListener('securitypolicyviolation',
        (ev) => ok(`${ev.effectiveDirective} ${ev.blockedURI}`), { once: true }));
      const el = document.createElement('script');
      el.textContent = 'window.__inline = 1';
      document.body.append(el);
      const violation = await reported;
      return { ran: window.__inline === 1, violation };
    }), 'the policy to report refusing the inline script');
    assert.match(violation, /^script-src(-elem)? inline$/, `the policy refused the inline script (${violation})`);
    assert.equal(ran, false, 'inline script blocked');
    p.errors.splice(0, p.errors.length, ...p.errors.filter((e) => !/Content Security Policy/.test(e)));
    assert.deepEqual(p.errors, [], problems(p));
    await p.page.close();
  });

  it('an oversized share link is refused with a message and the page keeps working', async () => {
    const big = { starts: Array.from({ length: 5000 }, (_, i) => ({ x: 1 + i * 1e-3, y: 0, heading: 0 })) };
    const p = await openPage(env.context, link(big));
    assert.match(await alertText(p.page), /starts/);
    await waitSummaryCount(p.page, 8);
    await p.page.close();
  });
});

describe('a share link with one bad start', () => {
  const env = useBrowser();

  it('keeps the good robots and names the dropped start', async () => {
    const doc = { starts: [{ x: -2, y: 0, heading: 0 }, { x: 0, y: 0, heading: 0 }, { x: 1.5, y: 1.5, heading: 3 }] };
    const p = await openPage(env.context, `${env.base}#scenario=${encodeURIComponent(JSON.stringify(doc))}`);
    await waitSummaryCount(p.page, 2);
    assert.match(await alertText(p.page), /dropped starts\[1\]\.x: the start is at the reference point/);
    assert.deepEqual(p.errors, [], problems(p));
  });
});
