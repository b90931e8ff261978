// Accessibility tests for the lesson page, the embed page and the standalone file: axe-core
// (WCAG 2.0–2.2 A and AA rules) in the light and dark schemes, in the default state and every
// preset; a keyboard-only walk with a visible focus indicator on every stop; names, roles and
// units of the controls; plot descriptions, the live region and a data-table alternative;
// forced colours (marks distinguishable by shape and dash); reduced motion; and the contrast
// of text and plot marks computed from the styles the browser applies.
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import AxeBuilder from '@axe-core/playwright';
import { test, expect, type Locator, type Page } from '@playwright/test';

import {
  CONTROL_KEYS,
  PRESET_KEYS,
  type PresetKey,
  announcement,
  focusedInWidget,
  host,
  nextFrames,
  openWidget,
  presetButton,
  readout,
  slider,
} from './support/experiment';

const REPO = path.resolve(__dirname, '..', '..');
const STANDALONE_FILE_URL = pathToFileURL(
  path.join(REPO, 'dist', 'jacobian-arm-standalone.html'),
).href;
const SCREENSHOTS = path.join('test-results', 'screenshots');

const WCAG_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa'];
const SCHEMES = ['light', 'dark'] as const;

/** Runs axe on the page and returns its violations, one readable line per failing node. */
async function axeViolations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).withTags(WCAG_TAGS).analyze();
  return results.violations.flatMap((violation) =>
    violation.nodes.map(
      (node) =>
        `${violation.id} (${violation.impact}): ${violation.help} — ${node.target.join(' ')}: ` +
        `${(node.failureSummary ?? '').replace(/\s+/g, ' ').trim()}`,
    ),
  );
}

/** Clicks a preset and waits until the widget shows it. */
async function choosePreset(page: Page, key: PresetKey): Promise<void> {
  await presetButton(page, key).click();
  await expect(presetButton(page, key)).toHaveAttribute('aria-pressed', 'true');
  await nextFrames(page);
}

// ---------------------------------------------------------------------------
// axe
// ---------------------------------------------------------------------------

const AXE_PAGES: [string, string][] = [
  ['the lesson page', '/'],
  ['the embed page', '/embed.html'],
  ['the standalone file (file://)', STANDALONE_FILE_URL],
];

for (const scheme of SCHEMES) {
  test.describe(`axe, ${scheme} scheme`, () => {
    test.use({ colorScheme: scheme });

    for (const [name, url] of AXE_PAGES) {
      test(`${name}: no violations in the default state and every preset`, async ({ page }) => {
        test.setTimeout(120_000);
        await openWidget(page, url);
        expect.soft(await axeViolations(page), `${name}, default state`).toEqual([]);
        for (const key of PRESET_KEYS) {
          await choosePreset(page, key);
          expect.soft(await axeViolations(page), `${name}, preset ${key}`).toEqual([]);
        }
      });
    }

    for (const url of ['/', '/embed.html']) {
      test(`${url}: no violations in the static picture shown when the module cannot start`, async ({
        page,
      }) => {
        test.setTimeout(60_000);
        await page.route('**/*.wasm', (route) => route.abort('failed'));
        await page.goto(url);
        await expect(page.locator('jacobian-arm#experiment-widget')).toHaveAttribute(
          'data-failed',
          '',
        );
        await expect(page.locator('.jacobian-arm-static')).toBeVisible();
        expect(await axeViolations(page)).toEqual([]);
      });
    }
  });
}

test('axe: the standalone file served over HTTP has no violations either', async ({ page }) => {
  // Served without the test server's header policy, so only the file's own meta policy applies.
  await page.route('**/jacobian-arm-standalone.html', async (route) => {
    const response = await route.fetch();
    const headers = { ...response.headers() };
    delete headers['content-security-policy'];
    await route.fulfill({ response, headers });
  });
  await openWidget(page, '/jacobian-arm-standalone.html');
  expect(await axeViolations(page)).toEqual([]);
});

// ---------------------------------------------------------------------------
// Keyboard
// ---------------------------------------------------------------------------

interface FocusStop {
  name: string;
  inWidget: boolean;
  focusVisible: boolean;
  outline: string;
  outlineWidth: number;
  boxShadow: string;
  visible: boolean;
  inViewport: boolean;
}

/** Describes the deepest focused element and how its focus is shown. */
async function focusStop(page: Page): Promise<FocusStop> {
  const widgetName = await focusedInWidget(page);
  return page.evaluate((name) => {
    let active: Element | null = document.activeElement;
    let inWidget = false;
    while (active?.shadowRoot?.activeElement) {
      inWidget = true;
      active = active.shadowRoot.activeElement;
    }
    const element = active as HTMLElement;
    const style = getComputedStyle(element);
    const rect = element.getBoundingClientRect();
    const label =
      element.tagName === 'BODY'
        ? 'body'
        : inWidget
          ? name
          : `${element.tagName.toLowerCase()}${element.id ? `#${element.id}` : ''}` +
            `${element.getAttribute('href') ? `[href=${element.getAttribute('href')}]` : ''}` +
            `${element.textContent ? ` “${element.textContent.trim().slice(0, 30)}”` : ''}`;
    return {
      name: label,
      inWidget,
      focusVisible: element.matches(':focus-visible'),
      outline: `${style.outlineStyle} ${style.outlineWidth} ${style.outlineColor}`,
      outlineWidth: style.outlineStyle === 'none' ? 0 : parseFloat(style.outlineWidth),
      boxShadow: style.boxShadow,
      visible: rect.width > 0 && rect.height > 0 && style.visibility !== 'hidden',
      inViewport: rect.bottom > 0 && rect.top < innerHeight && rect.right > 0 && rect.left < innerWidth,
    };
  }, widgetName);
}

/** Whether a focused element shows a focus indicator that can be seen. */
function hasVisibleIndicator(stop: FocusStop): boolean {
  return stop.focusVisible && (stop.outlineWidth >= 2 || (stop.boxShadow !== 'none' && stop.boxShadow !== ''));
}

const WIDGET_ORDER = [
  ...CONTROL_KEYS.flatMap((key) => [`#slider-${key}`, `input.number[${key}]`]),
  ...PRESET_KEYS.map((key) => `button[${key}]`),
  'button[reset]',
];

test.describe('keyboard', () => {
  test('the embed page: Tab visits every control in order, each with a visible focus ring, and leaves', async ({
    page,
  }) => {
    await openWidget(page, '/embed.html');
    await page.locator('h1').click();
    const stops: FocusStop[] = [];
    for (let index = 0; index < WIDGET_ORDER.length; index += 1) {
      await page.keyboard.press('Tab');
      stops.push(await focusStop(page));
    }
    expect(stops.map((stop) => stop.name)).toEqual(WIDGET_ORDER);
    for (const stop of stops) {
      expect(hasVisibleIndicator(stop), `focus indicator on ${stop.name}: ${stop.outline}`).toBe(true);
      expect(stop.outline, `outline on ${stop.name}`).not.toMatch(/^none/);
      expect(stop.visible && stop.inViewport, `${stop.name} is on screen when focused`).toBe(true);
    }
    // No trap: Tab leaves the widget after Reset, and Shift+Tab comes back the same way.
    await page.keyboard.press('Tab');
    expect((await focusStop(page)).inWidget, 'focus leaves the widget after Reset').toBe(false);
    await page.keyboard.press('Shift+Tab');
    expect(await focusedInWidget(page)).toBe('button[reset]');
    const backwards: string[] = [];
    for (let index = 1; index < WIDGET_ORDER.length; index += 1) {
      await page.keyboard.press('Shift+Tab');
      backwards.push(await focusedInWidget(page));
    }
    expect(backwards).toEqual([...WIDGET_ORDER].reverse().slice(1));
  });

  test('the embed page works by keyboard alone: sliders, number fields, presets and Reset', async ({
    page,
  }) => {
    await openWidget(page, '/embed.html');
    await page.locator('h1').click();
    await page.keyboard.press('Tab'); // q1 slider
    expect(await focusedInWidget(page)).toBe('#slider-q1');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await expect(host(page).locator('input.number[data-control=q1]')).toHaveValue('3');
    await page.keyboard.press('Tab'); // q1 number field
    await page.keyboard.press('ControlOrMeta+a');
    await page.keyboard.type('90');
    await page.keyboard.press('Enter');
    await expect(readout(page, 'tip')).toHaveText('(-1.000, 1.000)');
    expect(await slider(page, 'q1').inputValue()).toMatch(/^90(\.0+)?$/);
    await page.keyboard.press('Tab'); // q2 slider
    await page.keyboard.press('Home');
    await expect(host(page).locator('input.number[data-control=q2]')).toHaveValue('-180');
    // On to the presets: nine more stops to Worked example, then Straight.
    for (let index = 0; index < 9; index += 1) await page.keyboard.press('Tab');
    expect(await focusedInWidget(page)).toBe('button[straight]');
    await page.keyboard.press('Enter');
    await expect(readout(page, 'rank')).toHaveText('1 of 2');
    await expect(presetButton(page, 'straight')).toHaveAttribute('aria-pressed', 'true');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Space');
    await expect(readout(page, 'tip')).toHaveText('(0.000, 0.000)');
    await expect(presetButton(page, 'folded')).toHaveAttribute('aria-pressed', 'true');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Tab');
    expect(await focusedInWidget(page)).toBe('button[reset]');
    await page.keyboard.press('Enter');
    await expect(readout(page, 'velocity')).toHaveText('(0.000, 0.500)');
    // Activating a button keeps focus on it, so a reader does not lose their place.
    expect(await focusedInWidget(page)).toBe('button[reset]');
  });

  test('the lesson page: skip link first, every stop shows focus, the widget in its place', async ({
    page,
  }) => {
    test.setTimeout(90_000);
    await openWidget(page, '/');
    await page.keyboard.press('Tab');
    const first = await focusStop(page);
    expect(first.name, 'the first stop is the skip link').toMatch(/^a.*href=#main/);
    expect(first.visible && first.inViewport, 'the skip link shows when focused').toBe(true);
    expect(hasVisibleIndicator(first), `skip link focus: ${first.outline}`).toBe(true);

    const stops: FocusStop[] = [first];
    for (let index = 0; index < 400; index += 1) {
      await page.keyboard.press('Tab');
      let stop = await focusStop(page);
      // The lesson scrolls smoothly (when motion is allowed): give it time to bring the
      // focused element into view.
      for (let wait = 0; wait < 20 && stop.visible && !stop.inViewport; wait += 1) {
        await page.waitForTimeout(50);
        stop = await focusStop(page);
      }
      if (stop.name === 'body' || stop.name === first.name) break;
      stops.push(stop);
    }
    const problems = stops
      .filter((stop) => !hasVisibleIndicator(stop) || !stop.visible || !stop.inViewport)
      .map((stop) => `${stop.name}: focus-visible=${stop.focusVisible} outline=${stop.outline} shadow=${stop.boxShadow} visible=${stop.visible} inViewport=${stop.inViewport}`);
    expect(problems, 'tab stops without a visible focus indicator, or off screen').toEqual([]);
    // The widget's controls appear once, together and in their own order.
    const widgetStops = stops.filter((stop) => stop.inWidget).map((stop) => stop.name);
    expect(widgetStops).toEqual(WIDGET_ORDER);
    const firstWidget = stops.findIndex((stop) => stop.inWidget);
    expect(
      stops.slice(firstWidget, firstWidget + WIDGET_ORDER.length).every((stop) => stop.inWidget),
      'the widget’s stops are consecutive',
    ).toBe(true);
  });

  test('the skip link moves focus to the lesson', async ({ page }) => {
    await openWidget(page, '/');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Enter');
    await expect(page).toHaveURL(/#main$/);
    // The next Tab continues from the start of the lesson, not from the top of the page.
    await page.keyboard.press('Tab');
    const inMain = await page.evaluate(() => !!document.activeElement?.closest('main'));
    expect(inMain, 'focus continues inside <main>').toBe(true);
  });

  test('no positive tabindex anywhere, in the page or the widget', async ({ page }) => {
    for (const url of ['/', '/embed.html']) {
      await openWidget(page, url);
      const positive = await page.evaluate(() => {
        const found: string[] = [];
        const visit = (root: Document | ShadowRoot) => {
          for (const element of root.querySelectorAll('*')) {
            const value = element.getAttribute('tabindex');
            if (value !== null && Number(value) > 0) found.push(`${element.tagName}[tabindex=${value}]`);
            if (element.shadowRoot) visit(element.shadowRoot);
          }
        };
        visit(document);
        return found;
      });
      expect(positive, url).toEqual([]);
    }
  });
});

// ---------------------------------------------------------------------------
// Names, roles and descriptions
// ---------------------------------------------------------------------------

const SLIDER_NAMES: Record<(typeof CONTROL_KEYS)[number], [string, string]> = {
  q1: ['Shoulder angle q₁ (°)', 'degrees'],
  q2: ['Elbow angle q₂ (°)', 'degrees'],
  rate1: ['Shoulder rate q̇₁ (rad/s)', 'radians per second'],
  rate2: ['Elbow rate q̇₂ (rad/s)', 'radians per second'],
  dt: ['Step duration Δt (s)', 'seconds'],
};

test.describe('names, roles and descriptions', () => {
  test('sliders are native range inputs named by quantity and unit', async ({ page }) => {
    await openWidget(page, '/embed.html');
    for (const key of CONTROL_KEYS) {
      const [name, spoken] = SLIDER_NAMES[key];
      const bySlider = page.getByRole('slider', { name, exact: true });
      await expect(bySlider, `a slider named “${name}”`).toHaveCount(1);
      expect(await bySlider.evaluate((element) => element.tagName + ':' + (element as HTMLInputElement).type)).toBe(
        'INPUT:range',
      );
      await expect(bySlider).toHaveAttribute('aria-valuetext', new RegExp(` ${spoken}$`));
      const field = page.getByRole('textbox', { name: new RegExp(`exact value in ${spoken}$`) });
      expect(await field.count(), `number fields in ${spoken}`).toBeGreaterThanOrEqual(1);
    }
    // Each number field is named after its own control.
    for (const key of CONTROL_KEYS) {
      const label = SLIDER_NAMES[key][0].replace(/ \(.*\)$/, '');
      await expect(
        host(page).locator(`input.number[data-control=${key}]`),
      ).toHaveAccessibleName(`${label}, exact value in ${SLIDER_NAMES[key][1]}`);
    }
  });

  test('presets are buttons in a named group, with their state exposed', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const group = page.getByRole('group', { name: 'Presets' });
    await expect(group).toHaveCount(1);
    for (const label of ['Worked example', 'Straight arm', 'Folded arm', 'Straight-arm null motion', 'Reset']) {
      const button = group.getByRole('button', { name: label, exact: true });
      await expect(button, label).toHaveCount(1);
      expect(await button.evaluate((element) => element.tagName + ':' + element.getAttribute('type'))).toBe(
        'BUTTON:button',
      );
    }
    await expect(group.getByRole('button', { name: 'Worked example', pressed: true })).toHaveCount(1);
    await group.getByRole('button', { name: 'Folded arm' }).click();
    await expect(group.getByRole('button', { name: 'Folded arm', pressed: true })).toHaveCount(1);
    await expect(group.getByRole('button', { name: 'Worked example', pressed: false })).toHaveCount(1);
  });

  test('each plot is an image with a name and a description that follows the state', async ({
    page,
  }) => {
    await openWidget(page, '/embed.html');
    const plots = host(page).locator('svg.plot');
    const count = await plots.count();
    expect(count, 'plots in the widget').toBeGreaterThanOrEqual(2);
    const before: string[] = [];
    for (const plot of await plots.all()) {
      await expect(plot).toHaveAttribute('role', 'img');
      await expect(plot).toHaveAccessibleName(/\S/);
      await expect(plot).toHaveAccessibleDescription(/\S{10}/);
      before.push((await plot.evaluate((element) => {
        const ids = (element.getAttribute('aria-describedby') ?? '').split(/\s+/);
        const root = element.getRootNode() as ShadowRoot;
        return ids.map((id) => root.getElementById(id)?.textContent ?? '').join(' ');
      })));
    }
    await expect(page.getByRole('img', { name: 'Arm and step positions (m)' })).toHaveAccessibleDescription(
      /tip at \(1\.000, 1\.000\)/,
    );
    await choosePreset(page, 'straight');
    await expect(page.getByRole('img', { name: 'Arm and step positions (m)' })).toHaveAccessibleDescription(
      /tip at \(2\.000, 0\.000\)/,
    );
    await expect(page.getByRole('img', { name: 'Velocity contributions (m/s)' })).toHaveAccessibleDescription(
      /\(0\.000, 0\.500\) m\/s/,
    );
    let index = 0;
    for (const plot of await plots.all()) {
      const after = await plot.evaluate((element) => {
        const ids = (element.getAttribute('aria-describedby') ?? '').split(/\s+/);
        const root = element.getRootNode() as ShadowRoot;
        return ids.map((id) => root.getElementById(id)?.textContent ?? '').join(' ');
      });
      expect(after, `description ${index} changes with the state`).not.toBe(before[index]);
      index += 1;
    }
  });

  test('a polite live region announces velocity and rank once a change settles', async ({ page }) => {
    await openWidget(page, '/embed.html');
    const live = announcement(page);
    await expect(live).toHaveAttribute('aria-live', 'polite');
    await expect(live).toHaveText('');
    const q2 = slider(page, 'q2');
    await q2.focus();
    for (let index = 0; index < 10; index += 1) await page.keyboard.press('ArrowLeft');
    // Debounced: nothing is read out while keys are still going…
    await nextFrames(page);
    await expect(live).toHaveText('');
    // …then one announcement of the settled state.
    await expect(live).toHaveText(/Tip velocity \(.+\) metres per second.*rank 2 of 2/, { timeout: 3000 });
    await presetButton(page, 'straight').click();
    await expect(live).toHaveText(/rank 1 of 2/, { timeout: 3000 });
  });

  test('a data table alternative to the plots is available', async ({ page }) => {
    // Required by the issue ("a data-table alternative to the plots is available"). The
    // readouts list and the Jacobian table do not carry every plotted point (the elbow
    // position, for one), so this looks for a table of the plotted values.
    await openWidget(page, '/embed.html');
    const tables = await host(page).evaluate((element) => {
      const root = element.shadowRoot!;
      return [...root.querySelectorAll('table')]
        .filter((table) => !table.classList.contains('jacobian'))
        .map((table) => ({
          caption: table.caption?.textContent ?? table.getAttribute('aria-label') ?? '',
          headers: table.querySelectorAll('th').length,
          text: table.textContent ?? '',
          inFigure: !!table.closest('figure, details'),
        }));
    });
    expect(tables.length, 'tables other than the Jacobian').toBeGreaterThan(0);
    const all = tables.map((table) => table.text).join(' ');
    for (const figure of ['1.000', '0.995', '1.100', '-0.500', '0.500']) {
      expect(all, `the plotted value ${figure} is in a table`).toContain(figure);
    }
    for (const table of tables) {
      expect(table.headers, `header cells in “${table.caption}”`).toBeGreaterThan(0);
      expect(table.caption, 'each data table has a caption or name').toMatch(/\S/);
    }
  });
});

// ---------------------------------------------------------------------------
// Forced colours and reduced motion
// ---------------------------------------------------------------------------

/** Computed styles of the widget's marks, by mark key. */
async function markStyles(widget: Locator): Promise<Record<string, Record<string, string>>> {
  return widget.evaluate((element) => {
    const out: Record<string, Record<string, string>> = {};
    for (const mark of element.shadowRoot!.querySelectorAll('svg.plot [data-key]')) {
      const style = getComputedStyle(mark);
      out[mark.getAttribute('data-key')!] = {
        tag: mark.tagName.toLowerCase(),
        class: mark.getAttribute('class') ?? '',
        stroke: style.stroke,
        fill: style.fill,
        dash: style.strokeDasharray,
        width: style.strokeWidth,
        visibility: mark.getAttribute('visibility') ?? style.visibility,
      };
    }
    return out;
  });
}

/** The key of the first mark with this class and tag. */
function keyOf(styles: Record<string, Record<string, string>>, className: string, tag: string): string {
  const entry = Object.entries(styles).find(
    ([, style]) => style.tag === tag && style.class.split(/\s+/).includes(className),
  );
  expect(entry, `a ${tag}.${className} mark`).toBeDefined();
  return entry![0];
}

test.describe('forced colours', () => {
  for (const scheme of SCHEMES) {
    test(`${scheme}: arrows keep distinct dashes and the step marks distinct shapes`, async ({
      page,
    }) => {
      mkdirSync(SCREENSHOTS, { recursive: true });
      await page.emulateMedia({ forcedColors: 'active', colorScheme: scheme });
      await openWidget(page, '/embed.html');
      expect(await page.evaluate(() => matchMedia('(forced-colors: active)').matches)).toBe(true);
      await nextFrames(page);
      await page.screenshot({
        path: path.join(SCREENSHOTS, `forced-colors-${scheme}.png`),
        fullPage: true,
      });
      const styles = await markStyles(host(page));
      const shoulder = styles[keyOf(styles, 'mark-shoulder', 'line')];
      const elbow = styles[keyOf(styles, 'mark-elbow', 'line')];
      const sum = styles[keyOf(styles, 'mark-sum', 'line')];
      // Shoulder dashed, elbow dotted, sum solid.
      expect(shoulder.dash, 'shoulder arrow is dashed').not.toBe('none');
      expect(elbow.dash, 'elbow arrow is dotted').not.toBe('none');
      expect(sum.dash, 'sum arrow is solid').toBe('none');
      expect(new Set([shoulder.dash, elbow.dash, sum.dash]).size, 'three different dash patterns').toBe(3);
      const dashes = (dash: string) => dash.split(/[ ,]+/).map(parseFloat);
      expect(dashes(shoulder.dash)[0], 'shoulder dashes are longer than elbow dots').toBeGreaterThan(
        dashes(elbow.dash)[0],
      );
      // The sum is wider than the contributions, so it shows beside them when they overlap.
      expect(parseFloat(sum.width)).toBeGreaterThan(parseFloat(shoulder.width));
      // Arm plot: the tip is a circle, the linear prediction an open square, the exact step a
      // filled one.
      const tip = styles[keyOf(styles, 'mark-tip', 'circle')];
      const linear = styles[keyOf(styles, 'mark-linear', 'rect')];
      const exact = styles[keyOf(styles, 'mark-exact', 'rect')];
      expect(tip.fill).not.toBe('none');
      expect(linear.fill, 'the linear prediction is an open square').toBe('none');
      expect(linear.stroke).not.toBe('none');
      expect(exact.fill, 'the exact step is a filled square').not.toBe('none');
      // The marks are drawn in system colours, not the theme's.
      const themeColours = await host(page).evaluate((element) => {
        const style = getComputedStyle(element);
        return ['--ja-shoulder', '--ja-elbow', '--ja-tip'].map((name) => style.getPropertyValue(name).trim());
      });
      for (const mark of [shoulder, elbow]) {
        expect(themeColours, `${mark.class} stroke ${mark.stroke} is a system colour`).not.toContain(
          rgbToHex(mark.stroke),
        );
      }
    });
  }
});

test.describe('reduced motion', () => {
  test('the widget runs no animation or transition after input', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openWidget(page, '/embed.html');
    expect(await page.evaluate(() => matchMedia('(prefers-reduced-motion: reduce)').matches)).toBe(true);
    await slider(page, 'q1').focus();
    await page.keyboard.press('ArrowRight');
    await presetButton(page, 'folded').click();
    await presetButton(page, 'straight').hover();
    await nextFrames(page);
    const running = await host(page).evaluate((element) => {
      const root = element.shadowRoot!;
      const animations = [...document.getAnimations(), ...root.getAnimations()].map(
        (animation) => `${animation.constructor.name} ${(animation as CSSAnimation).animationName ?? (animation as CSSTransition).transitionProperty ?? ''}`,
      );
      const moving: string[] = [];
      for (const node of root.querySelectorAll('*')) {
        const style = getComputedStyle(node);
        const durations = [style.transitionDuration, style.animationDuration].join(',');
        if (durations.split(',').some((duration) => parseFloat(duration) > 0) && style.animationName !== 'none') {
          moving.push(`${node.tagName.toLowerCase()}.${node.getAttribute('class') ?? ''}`);
        }
        if (style.transitionDuration.split(',').some((duration) => parseFloat(duration) > 0)) {
          moving.push(`${node.tagName.toLowerCase()}.${node.getAttribute('class') ?? ''} transition ${style.transitionDuration}`);
        }
      }
      return { animations, moving };
    });
    expect(running.animations, 'running animations').toEqual([]);
    expect(running.moving, 'elements with transitions or animations').toEqual([]);
  });

  test('the lesson page jumps instead of scrolling smoothly', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openWidget(page, '/');
    expect(await page.evaluate(() => getComputedStyle(document.documentElement).scrollBehavior)).toBe('auto');
    const link = page.locator('nav.toc a[href="#exercises"]');
    await link.click();
    const now = await page.evaluate(() => scrollY);
    await page.waitForTimeout(400);
    expect(await page.evaluate(() => scrollY), 'no smooth scroll after the click').toBe(now);
    expect(await page.evaluate(() => document.getAnimations().length)).toBe(0);
  });
});

// ---------------------------------------------------------------------------
// Contrast
// ---------------------------------------------------------------------------

type Rgba = [number, number, number, number];

/** Parses a colour: `#rrggbb`, or as computed, `rgb(…)`, `rgba(…)` or `color(srgb …)`. */
function parseColour(text: string): Rgba | null {
  const hex = text.trim().match(/^#([0-9a-f]{2})([0-9a-f]{2})([0-9a-f]{2})$/i);
  if (hex) return [parseInt(hex[1], 16), parseInt(hex[2], 16), parseInt(hex[3], 16), 1];
  const rgb = text.match(/rgba?\(\s*([\d.]+)[ ,]+([\d.]+)[ ,]+([\d.]+)(?:[ ,/]+([\d.]+))?\s*\)/);
  if (rgb) return [Number(rgb[1]), Number(rgb[2]), Number(rgb[3]), rgb[4] === undefined ? 1 : Number(rgb[4])];
  const srgb = text.match(/color\(srgb\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)(?:\s*\/\s*([\d.]+))?\)/);
  if (srgb) {
    return [Number(srgb[1]) * 255, Number(srgb[2]) * 255, Number(srgb[3]) * 255, srgb[4] === undefined ? 1 : Number(srgb[4])];
  }
  return null;
}

function rgbToHex(text: string): string {
  const colour = parseColour(text);
  if (!colour) return text;
  return `#${colour.slice(0, 3).map((channel) => Math.round(channel).toString(16).padStart(2, '0')).join('')}`;
}

/** WCAG relative luminance of an sRGB colour. */
function luminance([r, g, b]: Rgba): number {
  const linear = (channel: number) => {
    const c = channel / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * linear(r) + 0.7152 * linear(g) + 0.0722 * linear(b);
}

/** WCAG contrast ratio of two opaque colours. */
function contrast(a: Rgba, b: Rgba): number {
  const [light, dark] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (light + 0.05) / (dark + 0.05);
}

/** `top` composited over the opaque `bottom`. */
function over(top: Rgba, bottom: Rgba): Rgba {
  const alpha = top[3];
  return [0, 1, 2].map((i) => top[i] * alpha + bottom[i] * (1 - alpha)).concat(1) as Rgba;
}

test('the luminance helper agrees with known WCAG ratios', () => {
  expect(contrast([0, 0, 0, 1], [255, 255, 255, 1])).toBeCloseTo(21, 5);
  expect(contrast([255, 255, 255, 1], [255, 255, 255, 1])).toBeCloseTo(1, 5);
  // #767676 on white is the classic 4.54:1.
  expect(contrast([0x76, 0x76, 0x76, 1], [255, 255, 255, 1])).toBeCloseTo(4.54, 2);
  expect(parseColour('rgb(29, 78, 216)')).toEqual([29, 78, 216, 1]);
  expect(parseColour('rgba(0, 0, 0, 0.5)')).toEqual([0, 0, 0, 0.5]);
  expect(rgbToHex('rgb(29, 78, 216)')).toBe('#1d4ed8');
  expect(parseColour('#B45309')).toEqual([0xb4, 0x53, 0x09, 1]);
});

/** The data marks (those in a legend) and the colour property that draws each. */
const DATA_MARKS: [string, 'stroke' | 'fill'][] = [
  ['mark-link', 'stroke'],
  ['mark-joint', 'stroke'],
  ['mark-tip', 'fill'],
  ['mark-linear', 'stroke'],
  ['mark-exact', 'fill'],
  ['mark-shoulder', 'stroke'],
  ['mark-elbow', 'stroke'],
  ['mark-sum', 'stroke'],
  ['plot-axis', 'stroke'],
];

for (const scheme of SCHEMES) {
  test(`${scheme}: plot marks ≥ 3:1 and plot text ≥ 4.5:1 against the plot background`, async ({
    page,
  }) => {
    await page.emulateMedia({ colorScheme: scheme });
    await openWidget(page, '/embed.html');
    const colours = await host(page).evaluate((element) => {
      const root = element.shadowRoot!;
      const marks: { key: string; classes: string; tag: string; stroke: string; fill: string }[] = [];
      for (const mark of root.querySelectorAll('svg.plot [data-key]')) {
        const style = getComputedStyle(mark);
        marks.push({
          key: mark.getAttribute('data-key')!,
          classes: mark.getAttribute('class') ?? '',
          tag: mark.tagName.toLowerCase(),
          stroke: style.stroke,
          fill: style.fill,
        });
      }
      const frame = root.querySelector('svg.plot .plot-frame');
      const widget = getComputedStyle(element);
      const focus = widget.getPropertyValue('--ja-focus').trim();
      return {
        marks,
        frame: frame ? getComputedStyle(frame).fill : '',
        background: widget.backgroundColor,
        text: widget.color,
        focus,
      };
    });
    const background = parseColour(colours.background) ?? [255, 255, 255, 1];
    const opaqueBackground = over(background, scheme === 'dark' ? [0, 0, 0, 1] : [255, 255, 255, 1]);
    const plotBackground = colours.frame && colours.frame !== 'none'
      ? over(parseColour(colours.frame)!, opaqueBackground)
      : opaqueBackground;

    const low: string[] = [];
    const report: string[] = [];
    for (const [className, property] of DATA_MARKS) {
      const marks = colours.marks.filter((mark) => mark.classes.split(/\s+/).includes(className));
      expect(marks.length, `marks with class ${className}`).toBeGreaterThan(0);
      for (const mark of marks) {
        // Arrowheads (polygons) are filled; shafts and outlines are stroked.
        const which = mark.tag === 'polygon' ? 'fill' : property;
        const colour = parseColour(mark[which]);
        expect(colour, `${mark.key} ${which} ${mark[which]}`).not.toBeNull();
        const ratio = contrast(over(colour!, plotBackground), plotBackground);
        report.push(`${mark.key} ${ratio.toFixed(2)}`);
        if (ratio < 3) low.push(`${mark.key} (${className}) ${which} ${mark[which]}: ${ratio.toFixed(2)}:1`);
      }
    }
    for (const mark of colours.marks.filter((mark) => /tick-label|axis-label/.test(mark.classes))) {
      const colour = parseColour(mark.fill);
      // Tick labels sit outside the frame, on the widget's own background.
      const ratio = Math.min(
        contrast(over(colour!, plotBackground), plotBackground),
        contrast(over(colour!, opaqueBackground), opaqueBackground),
      );
      if (ratio < 4.5) low.push(`${mark.key} text ${mark.fill}: ${ratio.toFixed(2)}:1`);
    }
    const text = parseColour(colours.text)!;
    const textRatio = contrast(over(text, opaqueBackground), opaqueBackground);
    if (textRatio < 4.5) low.push(`widget text ${colours.text}: ${textRatio.toFixed(2)}:1`);
    const focus = parseColour(colours.focus);
    if (focus) {
      const focusRatio = contrast(over(focus, opaqueBackground), opaqueBackground);
      if (focusRatio < 3) low.push(`focus ring ${colours.focus}: ${focusRatio.toFixed(2)}:1`);
    }
    test.info().annotations.push({ type: `${scheme} mark contrast`, description: report.join(', ') });
    expect(low, `${scheme}: colours below the WCAG minimum`).toEqual([]);
  });
}
