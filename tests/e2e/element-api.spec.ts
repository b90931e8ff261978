// The element's programming interface as a host page's script uses it: `state` read and set
// (refusals thrown as TypeError or RangeError naming the key), `figures`, the `change` event,
// `ready`, boolean attributes by presence and view attributes changed after start.
import { test, expect, type Locator, type Page } from '@playwright/test';
import { host, openWidget, presetButton, readout, slider, watchProblems } from './support/experiment';

/** Sets `state` on the page's widget and reports what was thrown, if anything. */
const setState = (page: Page, value: unknown) => setStateOf(host(page), value);

/** Sets `state` on `widget` and reports what was thrown, if anything. */
async function setStateOf(widget: Locator, value: unknown): Promise<{ name: string; message: string } | null> {
  return widget.evaluate((element, given) => {
    try {
      (element as unknown as { state: unknown }).state = given;
      return null;
    } catch (error) {
      const thrown = error as Error;
      return { name: thrown.name, message: thrown.message };
    }
  }, value);
}

const stateOf = (widget: Locator) =>
  widget.evaluate((element) => (element as unknown as { state: Record<string, number> }).state);
const state = (page: Page) => stateOf(host(page));

/** Adds a `<jacobian-arm>` with these interactions to the page, as a host's script would, and
 * waits until it answers. */
async function addWidget(page: Page, interactions: string): Promise<Locator> {
  await page.evaluate(async (interactions) => {
    const element = document.createElement('jacobian-arm') as HTMLElement & { ready: Promise<void> };
    element.id = 'added-widget';
    element.setAttribute('interactions', interactions);
    document.body.append(element);
    await element.ready;
  }, interactions);
  return page.locator('#added-widget');
}
const figures = (page: Page) =>
  host(page).evaluate((element) => (element as unknown as { figures: Record<string, unknown> }).figures);

test.describe('element.state', () => {
  test('reads the five controls and sets any of them', async ({ page }) => {
    await openWidget(page, '/embed.html');
    expect(await state(page)).toEqual({ q1: 0, q2: 90, rate1: 0.5, rate2: -0.5, dt: 0.2 });
    expect(await setState(page, { q2: 0, dt: 0.1 })).toBeNull();
    await expect(readout(page, 'tip')).toHaveText('(2.000, 0.000)');
    expect(await state(page)).toEqual({ q1: 0, q2: 0, rate1: 0.5, rate2: -0.5, dt: 0.1 });
  });

  test('refuses a wrong object whole, naming the key, and keeps working', async ({ page }) => {
    const problems = watchProblems(page);
    await openWidget(page, '/embed.html');
    const cases: [unknown, string, RegExp][] = [
      [{ q1: 30, q2: '45' }, 'TypeError', /state\.q2 must be a number, not a string/],
      [{ q1: 30, bogus: 1 }, 'TypeError', /no key “bogus”/],
      [{ q1: Number.NaN }, 'RangeError', /state\.q1 .* not NaN/],
      [{ rate1: 5 }, 'RangeError', /state\.rate1 must be a number from -2\.00 to 2\.00 rad\/s/],
      [{ l1: 1.2 }, 'TypeError', /state\.l1 needs interactions="link-lengths"/],
      [42, 'TypeError', /state must be an object/],
      [[1, 2], 'TypeError', /state must be an object/],
    ];
    for (const [value, name, message] of cases) {
      const thrown = await setState(page, value);
      expect(thrown, JSON.stringify(value)).not.toBeNull();
      expect(thrown!.name, JSON.stringify(value)).toBe(name);
      expect(thrown!.message).toMatch(message);
    }
    // Nothing of any refused object was applied: q1 is not 30.
    await expect(readout(page, 'tip')).toHaveText('(1.000, 1.000)');
    expect((await state(page)).q1).toBe(0);
    // The widget is not stopped by a host's mistake.
    await expect(host(page).locator('[role=alert]')).toHaveCount(0);
    await presetButton(page, 'straight-arm').click();
    await expect(readout(page, 'rank')).toHaveText('1 of 2');
    expect(problems).toEqual([]);
  });

  test('carries the interactions keys while they are on', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const added = await addWidget(page, 'link-lengths');
    expect(await stateOf(added)).toEqual({ q1: 0, q2: 90, rate1: 0.5, rate2: -0.5, dt: 0.2, l1: 1, l2: 1 });
    expect(await setStateOf(added, { l2: 0.5 })).toBeNull();
    expect((await stateOf(added)).l2).toBe(0.5);
  });

  test('lists its keys in the order of the registry, as the type declarations do', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const added = await addWidget(page, 'all');
    expect(await setStateOf(added, { vx: 0.25, vy: -0.5 })).toBeNull();
    expect(Object.keys(await stateOf(added))).toEqual([
      'q1', 'q2', 'rate1', 'rate2', 'dt', 'l1', 'l2', 'damping', 'tx', 'ty', 'vx', 'vy',
    ]);
  });
});

test.describe('element.figures', () => {
  test('every number the readouts round, unrounded, following the state', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const worked = await figures(page);
    const near = (value: unknown, expected: number) =>
      expect(Math.abs((value as number) - expected)).toBeLessThan(1e-12);
    const jacobian = worked.jacobian as number[][];
    near(jacobian[0][0], -1);
    near(jacobian[0][1], -1);
    near(jacobian[1][0], 1);
    near(jacobian[1][1], 0);
    near((worked.tip as number[])[0], 1);
    near((worked.tip as number[])[1], 1);
    near((worked.velocity as number[])[1], 0.5);
    near(worked.speed, 0.5);
    expect(worked.rank).toBe(2);
    near(worked.determinant, 1);
    expect(worked.singularValues).toHaveLength(2);
    expect(worked.stepError as number).toBeGreaterThan(0.004);
    expect(worked.stepError as number).toBeLessThan(0.006);
    expect(typeof worked.slope).toBe('number');
    expect(Object.keys(worked).sort()).toEqual(
      [
        'contributions',
        'determinant',
        'elbow',
        'exact',
        'jacobian',
        'linear',
        'rank',
        'shoulder',
        'singularValues',
        'slope',
        'speed',
        'stepError',
        'tip',
        'velocity',
      ].sort(),
    );
    // The readouts are these figures rounded.
    const shownTip = await readout(page, 'tip').innerText();
    const tip = worked.tip as number[];
    expect(shownTip).toBe(`(${tip[0].toFixed(3)}, ${tip[1].toFixed(3)})`);

    await presetButton(page, 'folded-arm').click();
    await expect(readout(page, 'rank')).toHaveText('1 of 2');
    const folded = await figures(page);
    expect(folded.rank).toBe(1);
    expect(folded.determinant).toBe(0);
    // Δt = 0: no step, so no slope, and null rather than a made-up number.
    expect(await setState(page, { dt: 0 })).toBeNull();
    expect((await figures(page)).slope).toBeNull();
  });
});

test.describe('events and start-up', () => {
  test('change carries the state a learner set with a slider', async ({ page }) => {
    await openWidget(page, '/embed.html');
    await host(page).evaluate((element) => {
      (window as unknown as { details: unknown[] }).details = [];
      element.addEventListener('change', (event) =>
        (window as unknown as { details: unknown[] }).details.push((event as CustomEvent).detail),
      );
    });
    await slider(page, 'q2').focus();
    await page.keyboard.press('Home');
    await expect(readout(page, 'tip')).toHaveText('(0.000, 0.000)');
    const details = await page.evaluate(() => (window as unknown as { details: { q2: number }[] }).details);
    expect(details.at(-1)).toEqual({ q1: 0, q2: -180, rate1: 0.5, rate2: -0.5, dt: 0.2 });
  });

  test('an element a page adds resolves ready and fires ready, then takes a state', async ({ page }) => {
    const problems = watchProblems(page);
    await openWidget(page, '/embed.html');
    const result = await page.evaluate(async () => {
      const element = document.createElement('jacobian-arm') as HTMLElement & {
        ready: Promise<void>;
        state: Record<string, number>;
        figures: { tip: number[] };
      };
      let fired = false;
      element.addEventListener('ready', () => (fired = true));
      document.body.append(element);
      await element.ready;
      element.state = { q2: 0 };
      return { fired, tip: element.figures.tip };
    });
    expect(result.fired).toBe(true);
    expect(result.tip).toEqual([2, 0]);
    // A second copy of the element's script on the same page defines nothing twice.
    await page.evaluate(async () => {
      const script = document.querySelector<HTMLScriptElement>('script[src*="jacobian-arm.js"]')!;
      await import(`${new URL(script.src).href}?second-copy`);
    });
    expect(problems).toEqual([]);
  });
});

test.describe('attributes after start', () => {
  test('no-controls hides by its presence; controls="false" still works', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const controls = host(page).locator('[part=controls]');
    await expect(controls).toBeVisible();
    await host(page).evaluate((element) => element.setAttribute('no-controls', ''));
    await expect(controls).toBeHidden();
    await host(page).evaluate((element) => element.removeAttribute('no-controls'));
    await expect(controls).toBeVisible();
    await host(page).evaluate((element) => element.setAttribute('controls', 'false'));
    await expect(controls).toBeHidden();
    await host(page).evaluate((element) => element.removeAttribute('controls'));
    await expect(controls).toBeVisible();

    const presets = host(page).locator('[part=presets]');
    await host(page).evaluate((element) => element.setAttribute('no-presets', 'no-presets'));
    await expect(presets).toBeHidden();
    const readouts = host(page).locator('[part=readouts]');
    await host(page).evaluate((element) => element.setAttribute('no-readouts', ''));
    await expect(readouts).toBeHidden();
  });

  test('plots and overlays follow their attributes', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const velocity = host(page).locator('[part~=plot-velocity]');
    await expect(velocity).toBeVisible();
    await host(page).evaluate((element) => element.setAttribute('plots', 'arm convergence'));
    await expect(velocity).toBeHidden();
    await expect(host(page).locator('[part~=plot-arm]')).toBeVisible();
    await host(page).evaluate((element) => element.removeAttribute('plots'));
    await expect(velocity).toBeVisible();
  });

  test('interactions switched on after start bring their handles, keeping the state', async ({ page }) => {
    const problems = watchProblems(page);
    await openWidget(page, '/embed.html');
    expect(await setState(page, { q1: 30 })).toBeNull();
    await expect(readout(page, 'tip')).toHaveText('(0.366, 1.366)');
    const tipHandle = host(page).locator('.handle[data-handle=tip]');
    await expect(tipHandle).toBeHidden();
    await host(page).evaluate((element) => element.setAttribute('interactions', 'drag-arm'));
    await expect(tipHandle).toBeVisible();
    await expect(readout(page, 'tip')).toHaveText('(0.366, 1.366)');
    await expect(host(page)).toHaveAttribute('data-live', '');
    // The full module's widget listens for the handles, which the light one had none of.
    await tipHandle.focus();
    await page.keyboard.press('ArrowLeft');
    await expect(readout(page, 'tip')).not.toHaveText('(0.366, 1.366)');
    const moved = await readout(page, 'tip').textContent();
    await slider(page, 'q2').focus();
    await page.keyboard.press('Home');
    await expect(readout(page, 'tip')).not.toHaveText(moved ?? '');
    expect(problems).toEqual([]);
  });
});
