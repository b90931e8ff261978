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

/**
 * Runs axe on the page (or only inside `include`, a CSS selector) and returns its
 * violations, one readable line per failing node.
 */
async function axeViolations(page: Page, include?: string): Promise<string[]> {
  const builder = new AxeBuilder({ page }).withTags(WCAG_TAGS);
  if (include) builder.include(include);
  const results = await builder.analyze();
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
        test.setTimeout(180_000);
        await openWidget(page, url);
        expect.soft(await axeViolations(page), `${name}, default state`).toEqual([]);
        // A preset changes only the widget; on the long lesson page only it is checked again.
        const scope = url === '/' ? 'jacobian-arm#experiment-widget' : undefined;
        for (const key of PRESET_KEYS) {
          await choosePreset(page, key);
          expect.soft(await axeViolations(page, scope), `${name}, preset ${key}`).toEqual([]);
        }
      });
    }

    for (const url of ['/', '/embed.html']) {
      test(`${url}: no violations in the static picture shown when the module cannot start`, async ({
        page,
      }) => {
        // axe over the whole lesson page takes most of a minute on a busy two-core machine.
        test.setTimeout(180_000);
        await page.route('**/*.wasm', (route) => route.abort('failed'));
        await page.goto(url);
        await expect(page.locator('jacobian-arm#experiment-widget')).toHaveAttribute(
          'data-failed',
          '',
        );
        await expect(page.locator('jacobian-arm#experiment-widget .fallback-note')).toBeVisible();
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
  /** The id of the widget the stop is in ('' outside any). */
  widgetId: string;
  /** Position of the focused element among the widget's elements in tree order (−1 outside). */
  treeIndex: number;
  focusVisible: boolean;
  outline: string;
  outlineWidth: number;
  boxShadow: string;
  visible: boolean;
  inViewport: boolean;
}

/** Describes the deepest focused element and how its focus is shown. */
async function focusStop(page: Page): Promise<FocusStop> {
  return page.evaluate(() => {
    let active: Element | null = document.activeElement;
    let root: ShadowRoot | null = null;
    while (active?.shadowRoot?.activeElement) {
      root = active.shadowRoot;
      active = active.shadowRoot.activeElement;
    }
    const element = active as HTMLElement;
    const style = getComputedStyle(element);
    const rect = element.getBoundingClientRect();
    const inWidget = root !== null;
    // Named as support/experiment.ts's focusedInWidget() names widget elements.
    const widgetName = () => {
      if (element.id) return `#${element.id}`;
      const control = element.getAttribute('data-control');
      if (control) return `${element.tagName.toLowerCase()}.${element.className}[${control}]`;
      const preset = element.getAttribute('data-preset');
      if (preset) return `button[${preset}]`;
      return element.tagName.toLowerCase();
    };
    const label =
      element.tagName === 'BODY'
        ? 'body'
        : inWidget
          ? widgetName()
          : `${element.tagName.toLowerCase()}${element.id ? `#${element.id}` : ''}` +
            `${element.getAttribute('href') ? `[href=${element.getAttribute('href')}]` : ''}` +
            `${element.textContent ? ` “${element.textContent.trim().slice(0, 30)}”` : ''}`;
    return {
      name: label,
      inWidget,
      widgetId: root ? (root.host as HTMLElement).id : '',
      treeIndex: root ? [...root.querySelectorAll('*')].indexOf(element) : -1,
      focusVisible: element.matches(':focus-visible'),
      outline: `${style.outlineStyle} ${style.outlineWidth} ${style.outlineColor}`,
      outlineWidth: style.outlineStyle === 'none' ? 0 : parseFloat(style.outlineWidth),
      boxShadow: style.boxShadow,
      visible: rect.width > 0 && rect.height > 0 && style.visibility !== 'hidden',
      inViewport:
        rect.bottom > 0 && rect.top < innerHeight && rect.right > 0 && rect.left < innerWidth,
    };
  });
}

/** Presses Tab and describes the new stop, waiting for a smooth scroll to bring it into view. */
async function tab(page: Page, key = 'Tab'): Promise<FocusStop> {
  await page.keyboard.press(key);
  let stop = await focusStop(page);
  for (let wait = 0; wait < 20 && stop.visible && !stop.inViewport; wait += 1) {
    await page.waitForTimeout(50);
    stop = await focusStop(page);
  }
  return stop;
}

/** Whether a focused element shows a focus indicator that can be seen. */
function hasVisibleIndicator(stop: FocusStop): boolean {
  return (
    stop.focusVisible &&
    (stop.outlineWidth >= 2 || (stop.boxShadow !== 'none' && stop.boxShadow !== ''))
  );
}

function describeStop(stop: FocusStop): string {
  return (
    `${stop.name}: focus-visible=${stop.focusVisible} outline=${stop.outline} ` +
    `shadow=${stop.boxShadow} visible=${stop.visible} inViewport=${stop.inViewport}`
  );
}

/** The controls every reader needs, in the order they must be reached. */
const WIDGET_ORDER = [
  ...CONTROL_KEYS.flatMap((key) => [`#slider-${key}`, `input.number[${key}]`]),
  ...PRESET_KEYS.map((key) => `button[${key}]`),
  'button[reset]',
];

/** The tree positions of the widget's focusable, shown, enabled elements. */
async function widgetFocusables(widget: Locator): Promise<number[]> {
  return widget.evaluate((element) => {
    const all = [...element.shadowRoot!.querySelectorAll('*')];
    return all
      .map((node, index) => ({ node: node as HTMLElement, index }))
      .filter(({ node }) => {
        const focusable =
          node.matches('input, button, select, textarea, a[href], summary, [tabindex]') &&
          !(node as HTMLInputElement).disabled &&
          node.tabIndex >= 0;
        return focusable && node.checkVisibility({ visibilityProperty: true });
      })
      .map(({ index }) => index);
  });
}

/** Asserts the widget's tab stops: every focusable element once, in tree order, each with a
 * visible focus indicator, and the named controls in their order. */
async function expectWidgetStops(
  page: Page,
  stops: FocusStop[],
  widget: Locator = host(page),
): Promise<void> {
  // On a page with several widgets (the lesson has a second, hands-on copy), each is
  // checked on its own: its stops, in its reading order, one run of consecutive stops.
  const id = (await widget.getAttribute('id')) ?? '';
  const inWidget = stops.filter((stop) => stop.inWidget && stop.widgetId === id);
  const names = inWidget.map((stop) => stop.name);
  expect(
    names.filter((name) => WIDGET_ORDER.includes(name)),
    'the controls, number fields, presets and Reset in order',
  ).toEqual(WIDGET_ORDER);
  expect(
    inWidget.map((stop) => stop.treeIndex),
    `the widget's tab order follows its reading order: ${names.join(', ')}`,
  ).toEqual(await widgetFocusables(widget));
  const first = stops.findIndex((stop) => stop.inWidget && stop.widgetId === id);
  expect(
    stops.slice(first, first + inWidget.length).every((stop) => stop.widgetId === id),
    'the widget’s stops are consecutive',
  ).toBe(true);
  const problems = inWidget
    .filter((stop) => !hasVisibleIndicator(stop) || !stop.visible || !stop.inViewport)
    .map(describeStop);
  expect(problems, 'widget stops without a visible focus indicator, or off screen').toEqual([]);
}

test.describe('keyboard', () => {
  test('the embed page: Tab visits every control in order, each with a visible focus ring, and leaves', async ({
    page,
  }) => {
    await openWidget(page, '/embed.html');
    await page.locator('h1').click();
    const stops: FocusStop[] = [];
    for (let index = 0; index < 80; index += 1) {
      const stop = await tab(page);
      if (!stop.inWidget) break;
      stops.push(stop);
    }
    await expectWidgetStops(page, stops);
    for (const stop of stops) {
      expect(stop.outline, `outline on ${stop.name}`).not.toMatch(/^none/);
    }
    // No trap: Tab left the widget after its last stop; Shift+Tab comes back the same way.
    const backwards: string[] = [];
    for (let index = 0; index < stops.length; index += 1) {
      backwards.push((await tab(page, 'Shift+Tab')).name);
    }
    expect(backwards).toEqual(stops.map((stop) => stop.name).reverse());
  });

  test('the embed page works by keyboard alone: sliders, number fields, presets and Reset', async ({
    page,
  }) => {
    await openWidget(page, '/embed.html');
    await page.locator('h1').click();
    const tabTo = async (name: string) => {
      for (let index = 0; index < 80 && (await focusedInWidget(page)) !== name; index += 1) {
        await page.keyboard.press('Tab');
      }
      expect(await focusedInWidget(page)).toBe(name);
    };
    await tabTo('#slider-q1');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowUp');
    await expect(host(page).locator('input.number[data-control=q1]')).toHaveValue('3');
    await tabTo('input.number[q1]');
    await page.keyboard.press('ControlOrMeta+a');
    await page.keyboard.type('90');
    await page.keyboard.press('Enter');
    await expect(readout(page, 'tip')).toHaveText('(-1.000, 1.000)');
    expect(await slider(page, 'q1').inputValue()).toMatch(/^90(\.0+)?$/);
    await tabTo('#slider-q2');
    await page.keyboard.press('Home');
    await expect(host(page).locator('input.number[data-control=q2]')).toHaveValue('-180');
    await tabTo('button[straight-arm]');
    await page.keyboard.press('Enter');
    await expect(readout(page, 'rank')).toHaveText('1 of 2');
    await expect(presetButton(page, 'straight-arm')).toHaveAttribute('aria-pressed', 'true');
    await tabTo('button[folded-arm]');
    await page.keyboard.press('Space');
    await expect(readout(page, 'tip')).toHaveText('(0.000, 0.000)');
    await expect(presetButton(page, 'folded-arm')).toHaveAttribute('aria-pressed', 'true');
    await tabTo('button[reset]');
    await page.keyboard.press('Enter');
    await expect(readout(page, 'velocity')).toHaveText('(0.000, 0.500)');
    // Activating a button keeps focus on it, so a reader does not lose their place.
    expect(await focusedInWidget(page)).toBe('button[reset]');
  });

  test('the lesson page: skip link first, every stop shows focus, the widget in its place', async ({
    page,
  }) => {
    // Some 130 stops, each a key press and a look at the focused element.
    test.setTimeout(300_000);
    await openWidget(page, '/');
    const first = await tab(page);
    expect(first.name, 'the first stop is the skip link').toMatch(/^a.*href=#main/);
    expect(first.visible && first.inViewport, 'the skip link shows when focused').toBe(true);
    const stops: FocusStop[] = [first];
    for (let index = 0; index < 400; index += 1) {
      const stop = await tab(page);
      if (stop.name === 'body' || stop.name === first.name) break;
      stops.push(stop);
    }
    const problems = stops
      .filter((stop) => !hasVisibleIndicator(stop) || !stop.visible || !stop.inViewport)
      .map(describeStop);
    expect(problems, 'tab stops without a visible focus indicator, or off screen').toEqual([]);
    await expectWidgetStops(page, stops);
    // The hands-on copy (every interaction on) has the same controls first, then its
    // handles, motion control and panels, all in reading order.
    await expectWidgetStops(page, stops, page.locator('jacobian-arm#hands-on-widget'));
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
            if (value !== null && Number(value) > 0) {
              found.push(`${element.tagName}[tabindex=${value}]`);
            }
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

  test('every slider in the widget is a native range input whose name gives quantity and unit', async ({
    page,
  }) => {
    await openWidget(page, '/embed.html');
    const sliders = await host(page).evaluate((element) => {
      const root = element.shadowRoot!;
      return [...root.querySelectorAll<HTMLElement>('[role=slider], input[type=range]')]
        .filter((node) => node.checkVisibility())
        .map((node) => ({
          id: node.id,
          native: node instanceof HTMLInputElement && node.type === 'range',
          label: node.id
            ? (root.querySelector(`label[for="${node.id}"]`)?.textContent ?? '')
            : '',
          valueText: node.getAttribute('aria-valuetext') ?? '',
        }));
    });
    expect(sliders.length).toBeGreaterThanOrEqual(CONTROL_KEYS.length);
    const UNIT = /\((°|rad\/s|s|m|m\/s|rad)\)\s*$/;
    for (const item of sliders) {
      expect(item.native, `${item.id} is a native <input type=range>`).toBe(true);
      expect(item.label, `${item.id}: its <label> names the quantity and the unit`).toMatch(UNIT);
      expect(item.valueText, `${item.id}: aria-valuetext speaks the value with its unit`).toMatch(
        /\d.*\b(degrees|radians per second|seconds|metres)\b/,
      );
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
      await expect(plot).toHaveAccessibleDescription(/\S.{20,}/);
      before.push((await plot.evaluate((element) => {
        const ids = (element.getAttribute('aria-describedby') ?? '').split(/\s+/);
        const root = element.getRootNode() as ShadowRoot;
        return ids.map((id) => root.getElementById(id)?.textContent ?? '').join(' ');
      })));
    }
    await expect(page.getByRole('img', { name: 'Arm and step positions (m)' })).toHaveAccessibleDescription(
      /tip at \(1\.000, 1\.000\)/,
    );
    await choosePreset(page, 'straight-arm');
    await expect(page.getByRole('img', { name: 'Arm and step positions (m)' })).toHaveAccessibleDescription(
      /tip at \(2\.000, 0\.000\)/,
    );
    await expect(page.getByRole('img', { name: 'Velocity contributions (m/s)' })).toHaveAccessibleDescription(
      /\(0\.000, 0\.500\) m\/s/,
    );
    // A change of every control changes what every plot shows, and so its description, once
    // the change has settled: the descriptions are not rewritten on every frame of a drag.
    await host(page).evaluate((element) => {
      (element as unknown as { state: object }).state = { q1: 30, q2: 45, rate1: 1, rate2: 0.3, dt: 0.5 };
    });
    await nextFrames(page);
    let index = 0;
    for (const plot of await plots.all()) {
      const described = () =>
        plot.evaluate((element) => {
          const ids = (element.getAttribute('aria-describedby') ?? '').split(/\s+/);
          const root = element.getRootNode() as ShadowRoot;
          return ids.map((id) => root.getElementById(id)?.textContent ?? '').join(' ');
        });
      await expect.poll(described, { message: `description ${index} changes with the state` }).not.toBe(before[index]);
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
    await presetButton(page, 'straight-arm').click();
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
    await presetButton(page, 'folded-arm').click();
    await presetButton(page, 'straight-arm').hover();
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

  test('Play is switched off, with a note saying why, when motion is reduced', async ({ page }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openWidget(page, '/embed.html');
    const play = host(page).locator('button.motion-play');
    await expect(play, 'the Play button').toHaveCount(1);
    await expect(play).toBeDisabled();
    await expect(host(page).locator('.motion-note')).toBeVisible();
    // The time slider still moves the arm, in one jump per input.
    const scrub = host(page).locator('input[type=range].motion-scrub');
    await scrub.focus();
    await page.keyboard.press('End');
    await nextFrames(page);
    const animations = await host(page).evaluate(
      (element) => document.getAnimations().length + element.shadowRoot!.getAnimations().length,
    );
    expect(animations).toBe(0);
    // With motion allowed, Play is available.
    await page.emulateMedia({ reducedMotion: 'no-preference' });
    await expect(play).toBeEnabled();
    await expect(host(page).locator('.motion-note')).toBeHidden();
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

/** Marks every plot must have, whatever else a build adds. */
const REQUIRED_MARKS = [
  'mark-link',
  'mark-joint',
  'mark-tip',
  'mark-linear',
  'mark-exact',
  'mark-shoulder',
  'mark-elbow',
  'mark-sum',
];

/**
 * Reference guides drawn faint on purpose (not data): checked and reported, but not failed,
 * since whether WCAG 1.4.11 covers them is a judgement call.
 */
const FAINT_GUIDES = ['mark-reference'];

interface MarkColour {
  key: string;
  classes: string[];
  tag: string;
  stroke: string;
  fill: string;
  strokeOpacity: number;
  fillOpacity: number;
  opacity: number;
}

/**
 * The colours a mark is drawn in: its stroke, and its fill when it is a shape with an
 * opaque-enough fill. A mark is seen by whichever stands out more (a hollow joint by its
 * outline, the tip dot by its fill inside a halo of the background colour).
 */
function drawnColours(mark: MarkColour): { property: string; colour: Rgba }[] {
  const out: { property: string; colour: Rgba }[] = [];
  const stroke = parseColour(mark.stroke);
  if (mark.stroke !== 'none' && stroke) {
    out.push({
      property: `stroke ${mark.stroke} × ${mark.strokeOpacity}`,
      colour: [stroke[0], stroke[1], stroke[2], stroke[3] * mark.strokeOpacity * mark.opacity],
    });
  }
  const fill = parseColour(mark.fill);
  const shape = ['circle', 'rect', 'polygon', 'ellipse', 'path'].includes(mark.tag);
  if (shape && mark.fill !== 'none' && fill && mark.fillOpacity >= 0.5) {
    out.push({
      property: `fill ${mark.fill}`,
      colour: [fill[0], fill[1], fill[2], fill[3] * mark.fillOpacity * mark.opacity],
    });
  }
  return out;
}

for (const scheme of SCHEMES) {
  test(`${scheme}: plot marks ≥ 3:1 and plot text ≥ 4.5:1 against the plot background`, async ({
    page,
  }) => {
    await page.emulateMedia({ colorScheme: scheme });
    await openWidget(page, '/embed.html');
    const colours = await host(page).evaluate((element) => {
      const root = element.shadowRoot!;
      const legendClasses = new Set(
        [...root.querySelectorAll('.legend svg.swatch > *')].flatMap((node) =>
          (node.getAttribute('class') ?? '').split(/\s+/).filter(Boolean),
        ),
      );
      const marks = [];
      for (const mark of root.querySelectorAll('svg.plot [data-key]')) {
        if (mark.getAttribute('visibility') === 'hidden') continue;
        const style = getComputedStyle(mark);
        marks.push({
          key: mark.getAttribute('data-key')!,
          classes: (mark.getAttribute('class') ?? '').split(/\s+/).filter(Boolean),
          tag: mark.tagName.toLowerCase(),
          stroke: style.stroke,
          fill: style.fill,
          strokeOpacity: Number(style.strokeOpacity),
          fillOpacity: Number(style.fillOpacity),
          opacity: Number(style.opacity),
        });
      }
      const frame = root.querySelector('svg.plot .plot-frame');
      const widget = getComputedStyle(element);
      return {
        legendClasses: [...legendClasses],
        marks,
        frame: frame ? getComputedStyle(frame).fill : '',
        background: widget.backgroundColor,
        text: widget.color,
        focus: widget.getPropertyValue('--ja-focus').trim(),
      };
    });
    const background = parseColour(colours.background) ?? [255, 255, 255, 1];
    const opaqueBackground = over(background, scheme === 'dark' ? [0, 0, 0, 1] : [255, 255, 255, 1]);
    const plotBackground =
      colours.frame && colours.frame !== 'none'
        ? over(parseColour(colours.frame)!, opaqueBackground)
        : opaqueBackground;

    for (const className of REQUIRED_MARKS) {
      expect(
        colours.marks.some((mark) => mark.classes.includes(className)),
        `a visible ${className} mark`,
      ).toBe(true);
    }
    const low: string[] = [];
    const faint: string[] = [];
    const report: string[] = [];
    const dataClasses = new Set([...colours.legendClasses, ...REQUIRED_MARKS, 'plot-axis']);
    for (const mark of colours.marks) {
      if (!mark.classes.some((name) => dataClasses.has(name))) continue;
      const candidates = drawnColours(mark).map((candidate) => ({
        ...candidate,
        ratio: contrast(over(candidate.colour, plotBackground), plotBackground),
      }));
      expect(candidates.length, `${mark.key} is drawn in some colour`).toBeGreaterThan(0);
      const drawn = candidates.sort((a, b) => b.ratio - a.ratio)[0];
      const ratio = drawn.ratio;
      report.push(`${mark.key} ${ratio.toFixed(2)}`);
      if (ratio >= 3) continue;
      const line = `${mark.key} (${mark.classes.join(' ')}) ${drawn.property}: ${ratio.toFixed(2)}:1`;
      (mark.classes.some((name) => FAINT_GUIDES.includes(name)) ? faint : low).push(line);
    }
    for (const mark of colours.marks.filter((mark) =>
      mark.classes.some((name) => /^(tick-label|axis-label|plot-note)$/.test(name)),
    )) {
      const colour = parseColour(mark.fill)!;
      // Tick labels sit outside the frame, on the widget's own background.
      const ratio = Math.min(
        contrast(over(colour, plotBackground), plotBackground),
        contrast(over(colour, opaqueBackground), opaqueBackground),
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
    if (faint.length > 0) {
      test.info().annotations.push({ type: `${scheme} faint guides below 3:1`, description: faint.join('; ') });
    }
    expect(low, `${scheme}: colours below the WCAG minimum`).toEqual([]);
  });
}
