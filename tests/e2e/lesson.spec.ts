// The lesson page read the way a learner reads it: contents, figures, maths,
// hidden solutions and answer boxes.
import { expect, test } from '@playwright/test';

test('every section in the contents exists and has a link to itself', async ({ page }) => {
  await page.goto('/index.html');
  const links = page.locator('nav.toc a[href^="#"]');
  expect(await links.count()).toBeGreaterThanOrEqual(11);
  for (const link of await links.all()) {
    const id = (await link.getAttribute('href'))!.slice(1);
    const heading = page.locator(`[id="${id}"]`);
    await expect(heading, `section #${id}`).toHaveCount(1);
    await expect(page.locator(`main a.anchor[href="#${id}"]`), `a link to #${id}`).toHaveCount(1);
  }
});

test('the lesson shows the figures of the worked example, the finite step and the null motion', async ({
  page,
}) => {
  await page.goto('/index.html');
  const text = (await page.locator('main').textContent()) ?? '';
  const figures = [
    '0.995004', '1.099833', '0.004999', '0.998750', '1.049979', '0.001250', '1.990008',
    '0.924758', '1.022186', '0.925', '1.025', '0.500000', '1.000000',
  ];
  for (const figure of figures) {
    expect(text, `the lesson mentions ${figure}`).toContain(figure);
  }
});

test('formulas are MathML with a real size', async ({ page }) => {
  await page.goto('/index.html');
  const sizes = await page.locator('math').evaluateAll((formulas) =>
    formulas.slice(0, 40).map((formula) => formula.getBoundingClientRect().width),
  );
  expect(sizes.length).toBeGreaterThan(10);
  expect(sizes.filter((width) => width <= 0)).toEqual([]);
  expect(await page.locator('math mtable').count(), 'matrices').toBeGreaterThan(0);
});

test('solutions stay hidden until opened', async ({ page }) => {
  await page.goto('/index.html');
  const solutions = page.locator('main details:has(form.answer-check) , form.answer-check + details, form.answer-check ~ details');
  expect(await solutions.count()).toBeGreaterThanOrEqual(2);
  const first = solutions.first();
  await expect(first).not.toHaveAttribute('open', '');
  await first.locator('summary').click();
  await expect(first).toHaveAttribute('open', '');
});

test('the answer boxes tell right answers from wrong ones', async ({ page }) => {
  await page.goto('/index.html');
  await expect(page.locator('jacobian-arm#experiment-widget span[data-readout=tip]')).toHaveText('(1.000, 1.000)');
  const one = page.locator('form.answer-check[data-exercise="1"]');
  for (const [name, value] of [['vx', '-0.75'], ['vy', '0.25'], ['px', '0.925'], ['py', '1.025']]) {
    await one.locator(`input[name=${name}]`).fill(value);
  }
  await one.locator('button[type=submit], button:not([type])').first().click();
  await expect(one.locator('.answer-feedback')).toHaveAttribute('data-verdict', 'right');
  await one.locator('input[name=vx]').fill('0.75');
  await one.locator('button[type=submit], button:not([type])').first().click();
  await expect(one.locator('.answer-feedback')).toHaveAttribute('data-verdict', 'close');

  const two = page.locator('form.answer-check[data-exercise="2"]');
  await two.locator('input[name=j1]').fill('3');
  await two.locator('input[name=j2]').fill('6');
  await two.locator('button[type=submit], button:not([type])').first().click();
  await expect(two.locator('.answer-feedback')).toHaveAttribute('data-verdict', 'close');
  await two.locator('input[name=j1]').fill('1');
  await two.locator('input[name=j2]').fill('2');
  await two.locator('button[type=submit], button:not([type])').first().click();
  await expect(two.locator('.answer-feedback')).toHaveAttribute('data-verdict', 'wrong');
  await two.locator('input[name=j1]').fill('6');
  await two.locator('input[name=j2]').fill('3');
  await two.locator('button[type=submit], button:not([type])').first().click();
  await expect(two.locator('.answer-feedback')).toHaveAttribute('data-verdict', 'right');
});

test('at 360 px the lesson and the embed page fit without scrolling sideways; screenshots are saved', async ({
  page,
}, testInfo) => {
  await page.setViewportSize({ width: 360, height: 780 });
  for (const [path, name] of [['/index.html', 'lesson-360.png'], ['/embed.html', 'embed-360.png']]) {
    await page.goto(path);
    await expect(page.locator('jacobian-arm').first().locator('span[data-readout=tip]')).toHaveText('(1.000, 1.000)');
    const widths = await page.evaluate(() => ({
      scroll: document.documentElement.scrollWidth,
      client: document.documentElement.clientWidth,
    }));
    expect(widths.scroll, `${path} scrolls sideways`).toBeLessThanOrEqual(widths.client);
    // The two plots stack: the velocity plot starts below the arm plot, not beside it.
    const [arm, velocity] = await Promise.all(
      ['arm', 'velocity'].map((plot) => page.locator(`jacobian-arm svg[data-plot=${plot}]`).first().boundingBox()),
    );
    expect(velocity!.y, `${path}: plots stacked`).toBeGreaterThanOrEqual(arm!.y + arm!.height - 1);
    await page.screenshot({ path: testInfo.outputPath(name), fullPage: path === '/embed.html' });
  }
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto('/index.html');
  await expect(page.locator('jacobian-arm#experiment-widget span[data-readout=tip]')).toHaveText('(1.000, 1.000)');
  await page.screenshot({ path: testInfo.outputPath('lesson-desktop.png') });
  await page.locator('#experiment').scrollIntoViewIfNeeded();
  await page.screenshot({ path: testInfo.outputPath('lesson-desktop-experiment.png') });
});

test('printed, the lesson keeps its text and shows the experiment as a picture of its current state', async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.goto('/?q1=30&q2=60&rate1=0.5&rate2=1&dt=0.3');
  const widget = page.locator('jacobian-arm#experiment-widget');
  await expect(widget.locator('span[data-readout=tip]')).toHaveText('(0.866, 1.500)');
  const handsOn = page.locator('jacobian-arm#hands-on-widget');
  const stepDown = handsOn.getByRole('button', { name: 'Step down the gradient' });
  const handle = handsOn.locator('.handle').first();
  await expect(stepDown).toBeVisible();
  await expect(handle).toBeAttached();
  await page.emulateMedia({ media: 'print', colorScheme: 'dark' });

  // Paper is light whatever the screen scheme, and buttons that need a pointer are gone.
  expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor)).toBe('rgb(255, 255, 255)');
  await expect(page.locator('.try-row').first()).toBeHidden();
  await expect(page.locator('form.answer-check').first()).toBeHidden();
  await expect(widget.locator('input[type=range]').first()).toBeHidden();
  await expect(widget.locator('.presets')).toBeHidden();
  await expect(widget.locator('.share-tools')).toBeHidden();
  await expect(widget.locator('.motion')).toBeHidden();
  // The hands-on copy prints its panels' figures but not its buttons and handles.
  await expect(stepDown).toBeHidden();
  await expect(handle).toBeHidden();
  await expect(handsOn.locator('[data-readout=loss]')).toBeVisible();
  expect(await widget.evaluate((element) => getComputedStyle(element).backgroundColor)).toBe(
    'rgb(255, 255, 255)',
  );

  // The picture is the state the reader left it in.
  await expect(widget.locator('svg[data-plot=arm]')).toBeVisible();
  await expect(widget.locator('svg[data-plot=velocity]')).toBeVisible();
  await expect(widget.locator('input.number[data-control=q1]')).toHaveValue('30');
  await expect(widget.locator('[data-readout=status]')).toBeVisible();
  await expect(page.locator('h2#singular')).toBeVisible();
});
