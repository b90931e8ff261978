// A widget's markup shows the state the page was published with. When the address or the
// element's own attributes ask for another state, a reader must never see the published
// figures in its place: the widget stays hidden until the module has drawn the state asked
// for. Without such a state, the published picture shows at once, before the module starts.
//
// The module is held back here, so that the time before it starts is long enough to look at,
// and a sampler in the page records what each widget showed on every frame from the first.
import { expect, test, type Page } from '@playwright/test';
import { DEFAULT_FIGURES } from './support/experiment';

/** What a reader could see of one widget in one frame. */
interface Seen {
  id: string;
  visible: boolean;
  tip: string | null;
}

declare global {
  interface Window {
    seenFrames?: Seen[];
  }
}

const PUBLISHED_TIP = DEFAULT_FIGURES.readouts.tip ?? '(1.000, 1.000)';

/** Holds every request for the module until the returned function is called. */
async function holdModule(page: Page): Promise<() => void> {
  let release = () => {};
  const released = new Promise<void>((resolve) => {
    release = resolve;
  });
  await page.route('**/*.wasm', async (route) => {
    await released;
    await route.continue();
  });
  return release;
}

/** Samples, on every animation frame, whether each widget is visible and what its tip readout says. */
async function sampleEveryFrame(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const seen: Seen[] = [];
    window.seenFrames = seen;
    const sample = () => {
      document.querySelectorAll('jacobian-arm').forEach((element, index) => {
        const widget = element.shadowRoot?.querySelector('.widget');
        if (!widget) return;
        seen.push({
          id: element.id || `widget ${index}`,
          visible: widget.checkVisibility({ visibilityProperty: true }),
          tip: element.shadowRoot?.querySelector('[data-readout=tip]')?.textContent ?? null,
        });
      });
      requestAnimationFrame(sample);
    };
    requestAnimationFrame(sample);
  });
}

async function framesSeen(page: Page, id: string): Promise<Seen[]> {
  const seen = await page.evaluate(() => window.seenFrames ?? []);
  return seen.filter((frame) => frame.id === id);
}

/** Waits until the sampler has seen `id` in at least `count` frames. */
async function waitForFrames(page: Page, id: string, count: number): Promise<void> {
  await expect.poll(async () => (await framesSeen(page, id)).length, { timeout: 10_000 }).toBeGreaterThanOrEqual(count);
}

/** Makes `css/widget.css`, which holds the rule that hides a pending widget, arrive 500 ms late. */
async function slowWidgetStylesheet(page: Page): Promise<void> {
  await page.route('**/css/widget.css', async (route) => {
    await new Promise((resolve) => setTimeout(resolve, 500));
    await route.continue();
  });
}

/** Adds `<jacobian-arm id="added-widget" q2="0">` to the page's main element, as a page script would. */
async function addElementInItsOwnState(page: Page): Promise<void> {
  await page.evaluate(() => {
    const element = document.createElement('jacobian-arm');
    element.id = 'added-widget';
    element.setAttribute('q2', '0');
    document.querySelector('main')?.append(element);
  });
}

function shownWithPublishedFigures(frames: Seen[]): Seen[] {
  return frames.filter((frame) => frame.visible && frame.tip === PUBLISHED_TIP);
}

for (const [path, id] of [
  ['/embed.html', 'experiment-widget'],
  ['/index.html', 'experiment-widget'],
] as const) {
  test(`${path} with a state in its address never shows the published figures in its place`, async ({ page }) => {
    await sampleEveryFrame(page);
    const release = await holdModule(page);
    await page.goto(`${path}?q2=0`);
    await waitForFrames(page, id, 10);
    const before = await framesSeen(page, id);
    expect(before.filter((frame) => frame.visible), 'shown before the module drew the linked state').toEqual([]);

    release();
    const widget = page.locator(`jacobian-arm#${id}`);
    await expect(widget).toHaveAttribute('data-live', '');
    await expect(widget.locator('[data-readout=tip]')).toHaveText('(2.000, 0.000)');
    await expect(widget.locator('.widget')).toBeVisible();
    expect(shownWithPublishedFigures(await framesSeen(page, id))).toEqual([]);
  });

  test(`${path} without a state in its address shows the published picture before the module starts`, async ({
    page,
  }) => {
    await sampleEveryFrame(page);
    const release = await holdModule(page);
    await page.goto(path);
    await waitForFrames(page, id, 10);
    // A frame may come while the parser is still inside the widget, before its readouts.
    const before = (await framesSeen(page, id)).filter((frame) => frame.tip !== null);
    expect(before.length).toBeGreaterThan(0);
    for (const frame of before) expect(frame).toEqual({ id, visible: true, tip: PUBLISHED_TIP });
    release();
    await expect(page.locator(`jacobian-arm#${id}`)).toHaveAttribute('data-live', '');
  });
}

test('on the lesson page, the widget that does not read the address shows at once even with a state in it', async ({
  page,
}) => {
  await sampleEveryFrame(page);
  const release = await holdModule(page);
  await page.goto('/index.html?q2=0');
  await waitForFrames(page, 'hands-on-widget', 10);
  const handsOn = await framesSeen(page, 'hands-on-widget');
  expect(handsOn.every((frame) => frame.visible)).toBe(true);
  release();
  await expect(page.locator('jacobian-arm#hands-on-widget')).toHaveAttribute('data-live', '');
});

test('an element a page adds with a state of its own never shows the template’s figures in its place', async ({
  page,
}) => {
  await sampleEveryFrame(page);
  const release = await holdModule(page);
  // A page whose widgets are filled from the template, with the stylesheet slow to come.
  await slowWidgetStylesheet(page);
  await page.goto('/fixtures/mixed-modules.html');
  await addElementInItsOwnState(page);
  // The template arrives without the module: the element is filled, and stays hidden.
  await expect(page.locator('jacobian-arm#added-widget [data-readout=tip]')).toHaveCount(1);
  await waitForFrames(page, 'added-widget', 10);
  expect((await framesSeen(page, 'added-widget')).filter((frame) => frame.visible)).toEqual([]);

  release();
  const added = page.locator('jacobian-arm#added-widget');
  await expect(added).toHaveAttribute('data-live', '');
  await expect(added.locator('[data-readout=tip]')).toHaveText('(2.000, 0.000)');
  await expect(added.locator('.widget')).toBeVisible();
  expect(shownWithPublishedFigures(await framesSeen(page, 'added-widget'))).toEqual([]);
});

test('an added element whose module fails while its stylesheets load ends as an inert still picture', async ({
  page,
}) => {
  await page.route('**/*.wasm', (route) => route.fulfill({ status: 404, body: 'gone' }));
  await slowWidgetStylesheet(page);
  page.on('console', () => {});
  await page.goto('/fixtures/no-widget-yet.html');
  await addElementInItsOwnState(page);
  const added = page.locator('jacobian-arm#added-widget');
  await expect(added).toHaveAttribute('data-failed', '');
  // The failure is handled once the markup is in: it is there, and inert.
  await expect(added.locator('.widget')).toHaveAttribute('inert', '');
  await expect(added.locator('.fallback-note')).toBeVisible();
});
