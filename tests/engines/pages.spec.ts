// The lesson in Firefox and in WebKit, as a reader there uses it: every page a reader opens
// (the lesson, the embed page plain and with a linked state, the single-file page from
// file://) shows the default figures under the strict Content-Security-Policy with no console
// error, no uncaught exception, no failed request and no malformed formula, lays out all its
// maths (brackets as tall as their matrices and accents on their letters, measured as
// tests/e2e/maths.spec.ts measures them in Chromium), and answers the engine's own pointer and
// keyboard input: a slider dragged, a preset clicked, a number typed, the hands-on copy's tip
// handle dragged. An element a page adds with a state of its own never shows the template's
// figures before the module has drawn its own. Each page leaves a screenshot per engine in
// test-results/engines/screenshots/ for a person to look at.
//
// How problems are caught differs by engine and is in support/engines.ts: Firefox reports its
// console, exceptions and responses over WebDriver BiDi; WebKitWebDriver reports nothing, so
// WebKit opens each page as a copy with an in-page recorder ahead of the page's scripts. The
// first test proves, in each engine, that the check sees every kind of problem.
import { pathToFileURL } from 'node:url';
import path from 'node:path';

import { armAt, DEFAULT_FIGURES, fixed, pair, STRAIGHT_FIGURES } from '../e2e/support/experiment';
import {
  centre,
  boxOf,
  clickButton,
  dragSlider,
  EXPERIMENT,
  expect,
  expectFigures,
  type Figures,
  HANDS_ON,
  inputValue,
  numberField,
  parsePair,
  readouts,
  screenshot,
  scrollToMaths,
  siteDirectory,
  slider,
  test,
  typeNumber,
  unlaidMaths,
  waitForWidget,
  type EngineSession,
  type Widget,
} from './support/engines';
import {
  accentProblems,
  bracketProblems,
  measureAccentsInPage,
  measureMatrixBracketsInPage,
  MIN_BRACKET_RATIO,
  openAllDetailsInPage,
} from '../e2e/support/math-layout';

/** The default figures as the readouts print them, Jacobian cells included. */
const DEFAULT: Figures = {
  tip: DEFAULT_FIGURES.readouts.tip,
  velocity: DEFAULT_FIGURES.readouts.velocity,
  error: DEFAULT_FIGURES.readouts.error,
  rank: DEFAULT_FIGURES.readouts.rank,
  j11: DEFAULT_FIGURES.jacobian[0][0],
  j12: DEFAULT_FIGURES.jacobian[0][1],
  j21: DEFAULT_FIGURES.jacobian[1][0],
  j22: DEFAULT_FIGURES.jacobian[1][1],
};

/** The straight arm's preset, q = (0°, 0°): rank 1. */
const STRAIGHT: Figures = {
  tip: STRAIGHT_FIGURES.readouts!.tip,
  rank: STRAIGHT_FIGURES.readouts!.rank,
  j11: STRAIGHT_FIGURES.jacobian![0][0],
  j12: STRAIGHT_FIGURES.jacobian![0][1],
  j21: STRAIGHT_FIGURES.jacobian![1][0],
  j22: STRAIGHT_FIGURES.jacobian![1][1],
};

/** The state a shared link carries, and what it shows (the share tests' state). */
const LINKED_STATE = 'q1=30&q2=60&rate1=0.50&rate2=1.00&dt=0.30';
const LINKED_VELOCITY = armAt(30, 60, 0.5, 1).velocity;
const LINKED: Figures = { ...poseFigures(30, 60), velocity: pair(LINKED_VELOCITY.x, LINKED_VELOCITY.y) };

/** The tip and the Jacobian at a pose (degrees), from the arm's kinematics worked out here. */
function poseFigures(q1: number, q2: number): Figures {
  const { tip, column1, column2 } = armAt(q1, q2, 0, 0);
  return {
    tip: pair(tip.x, tip.y),
    j11: fixed(column1.x, 3),
    j12: fixed(column2.x, 3),
    j21: fixed(column1.y, 3),
    j22: fixed(column2.y, 3),
  };
}

/** Opens a page and waits for the widget in it to start. */
async function openWidget(session: EngineSession, address: string, widget: Widget = EXPERIMENT): Promise<void> {
  await session.open(address);
  await waitForWidget(session, widget);
}

/** Asserts that the page has maths, if `expected`, and that every formula has a box. */
async function expectMathsLaidOut(session: EngineSession, expected: 'some' | 'any'): Promise<void> {
  const { count, empty } = await unlaidMaths(session);
  if (expected === 'some') expect(count, 'math elements on the page').toBeGreaterThan(0);
  expect(empty, 'math elements with an empty box').toEqual([]);
}

/**
 * Drags q₁'s slider three quarters of the way with the pointer and checks that the widget
 * followed: the number field and the tip readout agree with the value the slider shows.
 */
async function expectSliderDragMovesArm(session: EngineSession, widget: Widget): Promise<void> {
  const q1 = await dragSlider(session, widget, 'q1', 0.75);
  // −180° … 180°: three quarters along is about 90°, give or take the thumb's inset.
  expect(q1, 'q1 after dragging its slider to three quarters').toBeGreaterThan(70);
  expect(q1).toBeLessThan(110);
  await expect.poll(async () => Number(await inputValue(session, widget, numberField('q1')))).toBe(q1);
  const [x, y] = parsePair((await readouts(session, widget, ['tip'])).tip);
  const expected = armAt(q1, 90, 0.5, -0.5).tip;
  expect(x, 'tip x follows q1').toBeCloseTo(expected.x, 2);
  expect(y, 'tip y follows q1').toBeCloseTo(expected.y, 2);
}

test.describe('the problem check', () => {
  test.use({ allowProblems: true });

  test('sees a console error, an uncaught exception, a refused script, failed loads and malformed maths', async ({ session }) => {
    await session.open('/fixtures/problems.html');
    await expect
      .poll(async () => (await session.problems()).join('\n'), { message: 'problems reported' })
      .toMatch(/a console error on purpose[^]*an uncaught exception on purpose/);
    const problems = (await session.problems()).join('\n');
    expect(problems).toMatch(/script-src|CSP/);
    expect(problems).toContain('missing-on-purpose.png');
    // Asked for from inside a shadow root, as the widget's stylesheets are.
    expect(problems).toContain('missing-on-purpose.css');
    expect(problems).toContain('malformed maths: <msub> with 1 child: q');
  });
});

test.describe('the lesson page', () => {
  test('shows the default figures and lays out its maths', async ({ session }) => {
    await openWidget(session, '/');
    await expectFigures(session, EXPERIMENT, DEFAULT, 'default figures of the first widget');
    await expectFigures(session, HANDS_ON, DEFAULT, 'default figures of the hands-on copy');
    await expectMathsLaidOut(session, 'some');
    await scrollToMaths(session);
    await screenshot(session, 'lesson-maths');
    await boxOf(session, EXPERIMENT, '[data-plot=arm]');
    await screenshot(session, 'lesson');
  });

  test('draws each bracket as tall as its matrix and each accent on its letter', async ({ session }) => {
    await openWidget(session, '/');
    await session.evaluate(() => document.fonts.ready.then(() => true));
    await session.evaluate(openAllDetailsInPage);
    const brackets = await session.evaluate(measureMatrixBracketsInPage);
    expect(brackets.length, 'brackets measured, solutions included').toBeGreaterThan(60);
    expect(bracketProblems(brackets), `brackets under ${MIN_BRACKET_RATIO} of their matrix`).toEqual([]);
    const accents = await session.evaluate(measureAccentsInPage);
    expect(accents.length, 'dotted letters measured').toBeGreaterThan(10);
    expect(accentProblems(accents), 'accents off their letters').toEqual([]);
  });

  test('answers the pointer and the keyboard', async ({ session }) => {
    await openWidget(session, '/');
    await expectSliderDragMovesArm(session, EXPERIMENT);

    await clickButton(session, EXPERIMENT, '[data-preset=straight-arm]');
    await expectFigures(session, EXPERIMENT, STRAIGHT, 'after clicking Straight arm');

    await typeNumber(session, EXPERIMENT, 'q2', '45');
    await expectFigures(session, EXPERIMENT, poseFigures(0, 45), 'after typing 45 into q2');
    expect(Number(await inputValue(session, EXPERIMENT, slider('q2'))), 'the q2 slider follows the field').toBe(45);
    await screenshot(session, 'lesson-after-input');
  });

  test("drags the hands-on copy's tip handle", async ({ session }) => {
    await openWidget(session, '/', HANDS_ON);
    const handle = '[data-handle=tip]';
    const start = centre(await boxOf(session, HANDS_ON, handle));
    // Up and to the left on screen, towards −x and +y in the plot, and well within reach:
    // the plot draws about 40 px to the metre.
    const end = { x: start.x - 30, y: start.y - 20 };
    await session.drag(start, end);
    await expect
      .poll(async () => (await readouts(session, HANDS_ON, ['tip'])).tip, { message: 'the tip moved' })
      .not.toBe(DEFAULT.tip);
    // The handle ends under the pointer (once the frame after the last move is drawn), and the
    // angles put the tip where it says. The readout is read only then: the first change seen
    // may be a frame from the middle of the drag.
    await expect
      .poll(async () => {
        const now = centre(await boxOf(session, HANDS_ON, handle, 'stay'));
        return Math.round(Math.hypot(now.x - end.x, now.y - end.y));
      }, { message: 'pixels between the handle and where the pointer let go' })
      .toBeLessThanOrEqual(2);
    const [x, y] = parsePair((await readouts(session, HANDS_ON, ['tip'])).tip);
    expect(x, 'the tip went left').toBeLessThan(1);
    expect(y, 'the tip went up').toBeGreaterThan(1);
    const q1 = Number(await inputValue(session, HANDS_ON, numberField('q1')));
    const q2 = Number(await inputValue(session, HANDS_ON, numberField('q2')));
    const tip = armAt(q1, q2, 0, 0).tip;
    expect(tip.x, 'angles and tip agree (x)').toBeCloseTo(x, 1);
    expect(tip.y, 'angles and tip agree (y)').toBeCloseTo(y, 1);
    // The drag left the handle focused, so the arrow keys carry on from there.
    await session.press('ArrowRight');
    await expectFigures(session, HANDS_ON, { tip: pair(x + 0.05, y) }, 'ArrowRight after the drag');
    await screenshot(session, 'lesson-hands-on');
  });
});

test.describe('the embed page', () => {
  test('shows the default figures and follows its slider', async ({ session }) => {
    await openWidget(session, '/embed.html');
    await expectFigures(session, EXPERIMENT, DEFAULT, 'default figures');
    await expectMathsLaidOut(session, 'any');
    await screenshot(session, 'embed');
    await expectSliderDragMovesArm(session, EXPERIMENT);
  });

  test('opens in the state of a linked URL', async ({ session }) => {
    await openWidget(session, `/embed.html?${LINKED_STATE}`);
    await expectFigures(session, EXPERIMENT, LINKED, `figures of ${LINKED_STATE}`);
    expect(Number(await inputValue(session, EXPERIMENT, slider('q2'))), 'the q2 slider').toBe(60);
    await screenshot(session, 'embed-linked');
  });
});

test.describe('a page that adds an element later', () => {
  test('an element with a state of its own never shows the template’s figures', async ({ session }) => {
    // A page without a widget yet, so that the added element is the first to need the
    // stylesheets. Unlike the Chromium test, this one cannot slow them down: before the fix it
    // caught the fault in 5 of 6 loads, not in every one.
    await session.open('/fixtures/no-widget-yet.html');
    await session.evaluate(async () => {
      await customElements.whenDefined('jacobian-arm');
    });
    // Every frame until the element is ready, since a wrong figure may show for a single one.
    const frames = await session.evaluate(async (publishedTip: string) => {
      const element = document.createElement('jacobian-arm');
      element.id = 'added-widget';
      element.setAttribute('q2', '0');
      const seen: { visible: boolean; tip: string | null }[] = [];
      let sampling = true;
      const sample = () => {
        const widget = element.shadowRoot?.querySelector('.widget');
        if (widget) {
          seen.push({
            visible: widget.checkVisibility({ visibilityProperty: true }),
            tip: element.shadowRoot?.querySelector('[data-readout=tip]')?.textContent ?? null,
          });
        }
        if (sampling) requestAnimationFrame(sample);
      };
      requestAnimationFrame(sample);
      const ready = new Promise((resolve) => element.addEventListener('ready', resolve, { once: true }));
      document.querySelector('main')?.append(element);
      await Promise.race([ready, new Promise((resolve) => setTimeout(resolve, 15_000))]);
      // Two more frames: the one that draws the module's first render, and the next.
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      sampling = false;
      return {
        wrong: seen.filter((frame) => frame.visible && frame.tip === publishedTip).length,
        last: seen[seen.length - 1] ?? null,
        frames: seen.length,
      };
    }, DEFAULT.tip!);
    expect(frames.wrong, `frames showing the template's tip, of ${frames.frames}`).toBe(0);
    expect(frames.last).toEqual({ visible: true, tip: pair(2, 0) });
  });
});

test.describe('the single-file page from file://', () => {
  test('shows the default figures and follows its slider', async ({ session }) => {
    const file = path.join(siteDirectory(), 'jacobian-arm-standalone.html');
    await openWidget(session, pathToFileURL(file).href);
    await expectFigures(session, EXPERIMENT, DEFAULT, 'default figures');
    await expectMathsLaidOut(session, 'any');
    await screenshot(session, 'standalone');
    await expectSliderDragMovesArm(session, EXPERIMENT);
  });
});
