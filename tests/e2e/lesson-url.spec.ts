// The lesson page restores the experiment's state from its own URL, so a
// shared link opens the experiment where the sender left it.
import { expect, test } from '@playwright/test';

test('a lesson link with a state in its query opens the experiment in that state', async ({ page }) => {
  await page.goto('/index.html?q1=0&q2=0&rate1=0.5&rate2=-1&dt=0.2');
  const widget = page.locator('jacobian-arm#experiment-widget');
  await expect(widget.locator('span[data-readout=velocity]')).toHaveText('(0.000, 0.000)');
  await expect(widget.locator('span[data-readout=exact]')).toHaveText('(1.990, 0.000)');
  await expect(widget.locator('span[data-readout=rank]')).toHaveText('1 of 2');
});

test('without a query the lesson opens on the worked example', async ({ page }) => {
  await page.goto('/index.html');
  const widget = page.locator('jacobian-arm#experiment-widget');
  await expect(widget.locator('span[data-readout=velocity]')).toHaveText('(0.000, 0.500)');
  await expect(widget.locator('.notice')).toBeHidden();
});
