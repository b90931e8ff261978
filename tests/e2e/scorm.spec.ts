// The SCORM 1.2 package as a learning platform runs it: its manifest, and the lesson reporting to scorm-again's runtime and resuming from it.
import { readdirSync, statSync } from 'node:fs';
import path from 'node:path';

import { expect, test, type FrameLocator, type Page } from '@playwright/test';

import { watchProblems } from './support/experiment';

/**
 * The unpacked SCORM package that the test server serves at /scorm/ (see crates/xtask/src/checks.rs):
 * under TEST_SITE, which `cargo xtask e2e` sets, or the test site `cargo xtask serve --fixtures` serves.
 */
const PACKAGE_DIR = path.join(
  process.env.TEST_SITE ?? path.resolve(__dirname, '../..', process.env.CARGO_TARGET_DIR ?? 'target', 'e2e-site'),
  'scorm',
);

/** Every file under `dir`, relative to it, with `/` between folders. */
function filesUnder(dir: string, prefix = ''): string[] {
  return readdirSync(dir).flatMap((name) => {
    const full = path.join(dir, name);
    return statSync(full).isDirectory() ? filesUnder(full, `${prefix}${name}/`) : [`${prefix}${name}`];
  });
}

/** What the platform holds: scorm-again's record of the data model, as it would store it. */
type Cmi = {
  suspend_data: string;
  core: { lesson_status: string; exit: string; score: { raw: string; min: string; max: string } };
  interactions: Record<string, { id: string; type: string; student_response: string; result: string }>;
};

async function platformData(page: Page): Promise<Cmi> {
  return page.evaluate(() => (window as unknown as { API: { renderCMIToJSONObject(): { cmi: Cmi } } }).API.renderCMIToJSONObject().cmi);
}

async function launch(page: Page, saved: unknown): Promise<FrameLocator> {
  await page.goto('/fixtures/scorm-host.html');
  await page.evaluate((data) => (window as unknown as { launch(saved: unknown): void }).launch(data), saved);
  const lesson = page.frameLocator('#sco');
  for (const id of ['experiment-widget', 'hands-on-widget']) {
    await expect(lesson.locator(`jacobian-arm#${id}`)).toHaveAttribute('data-live', '');
  }
  return lesson;
}

/** Types `answers` into the exercise's boxes in the framed lesson and checks them. */
async function answer(lesson: FrameLocator, exercise: string, answers: Record<string, string>): Promise<void> {
  const form = lesson.locator(`form.answer-check[data-exercise="${exercise}"]`);
  for (const [name, text] of Object.entries(answers)) await form.locator(`input[name="${name}"]`).fill(text);
  await form.locator('button[type=submit]').click();
}

const RIGHT_1 = { vx: '-0.75', vy: '0.25', px: '0.925', py: '1.025' };
const RIGHT_2 = { j1: '6', j2: '3', h1: '16', h2: '8' };

test('the manifest is well formed and its one SCO lists every file of the package', async ({ page, request }) => {
  const response = await request.get('/scorm/imsmanifest.xml');
  expect(response.ok()).toBe(true);
  const xml = await response.text();
  await page.goto('/fixtures/scorm-host.html');
  const manifest = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'application/xml');
    const adlcp = 'http://www.adlnet.org/xsd/adlcp_rootv1p2';
    const resources = [...doc.getElementsByTagName('resource')];
    return {
      parseErrors: doc.getElementsByTagName('parsererror').length,
      root: doc.documentElement.localName,
      schemaVersion: doc.getElementsByTagName('schemaversion')[0]?.textContent,
      organizations: doc.getElementsByTagName('organization').length,
      resources: resources.map((resource) => ({
        type: resource.getAttributeNS(adlcp, 'scormtype'),
        href: resource.getAttribute('href'),
        files: [...resource.getElementsByTagName('file')].map((file) => file.getAttribute('href')),
      })),
    };
  }, xml);
  expect(manifest.parseErrors).toBe(0);
  expect(manifest.root).toBe('manifest');
  expect(manifest.schemaVersion).toBe('1.2');
  expect(manifest.organizations).toBe(1);
  expect(manifest.resources).toHaveLength(1);
  const [sco] = manifest.resources;
  expect(sco.type).toBe('sco');
  expect(sco.href).toBe('index.html');
  const packaged = filesUnder(PACKAGE_DIR).filter((file) => file !== 'imsmanifest.xml').sort();
  expect(packaged).toContain('index.html');
  expect(packaged).toContain('js/scorm.js');
  expect([...sco.files].sort()).toEqual(packaged);
});

test('a platform hears each checked exercise, the score and the pass, and the next launch resumes', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = watchProblems(page);
  let lesson = await launch(page, null);
  await expect.poll(async () => (await platformData(page)).core.lesson_status).toBe('incomplete');

  // One wrong answer, then both exercises right.
  await answer(lesson, '1', { ...RIGHT_1, vx: '0.75' });
  await expect(lesson.locator('form[data-exercise="1"] .answer-feedback')).toHaveAttribute('data-verdict', 'close');
  await expect.poll(async () => Object.keys((await platformData(page)).interactions).length).toBe(1);
  let cmi = await platformData(page);
  expect(cmi.interactions['0']).toMatchObject({
    id: 'exercise-1',
    type: 'fill-in',
    student_response: 'vx=0.75;vy=0.25;px=0.925;py=1.025',
    result: 'wrong',
  });
  expect(cmi.core.score).toEqual({ raw: '0', min: '0', max: '2' });
  expect(cmi.core.lesson_status).toBe('incomplete');

  await answer(lesson, '1', RIGHT_1);
  await expect.poll(async () => (await platformData(page)).core.score.raw).toBe('1');
  expect((await platformData(page)).core.lesson_status).toBe('incomplete');
  await answer(lesson, '2', RIGHT_2);
  await expect.poll(async () => (await platformData(page)).core.lesson_status).toBe('passed');
  cmi = await platformData(page);
  expect(cmi.core.score).toEqual({ raw: '2', min: '0', max: '2' });
  expect(Object.values(cmi.interactions).map(({ id, result }) => `${id} ${result}`)).toEqual([
    'exercise-1 wrong',
    'exercise-1 correct',
    'exercise-2 correct',
  ]);

  // Move the experiment; the platform keeps its state with the answers.
  const widget = lesson.locator('jacobian-arm#experiment-widget');
  const tip = widget.locator('span[data-readout=tip]');
  await expect(tip).toHaveText('(1.000, 1.000)');
  await widget.locator('input[type=range]#slider-q1').focus();
  await page.keyboard.press('ArrowRight');
  await expect(tip).not.toHaveText('(1.000, 1.000)');
  const movedTip = await tip.textContent();
  const movedQ1 = await widget.locator('input[type=range]#slider-q1').inputValue();
  await expect
    .poll(async () => {
      const data = (await platformData(page)).suspend_data;
      return data ? JSON.parse(data).states?.['experiment-widget'] : undefined;
    })
    .toEqual(await widget.evaluate((element) => (element as unknown as { state: object }).state));
  const suspended = JSON.parse((await platformData(page)).suspend_data);
  expect(suspended.answers['1']).toEqual(RIGHT_1);
  expect(suspended.answers['2']).toEqual(RIGHT_2);

  // Leaving the lesson ends the attempt as suspended.
  await page.evaluate(() => document.getElementById('sco')!.remove());
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { API: { isTerminated(): boolean } }).API.isTerminated()))
    .toBe(true);
  const saved = await page.evaluate(() => (window as unknown as { API: { renderCMIToJSONObject(): unknown } }).API.renderCMIToJSONObject());
  expect((saved as { cmi: Cmi }).cmi.core.exit).toBe('suspend');

  // The next launch shows the answers, judged again, and the experiment as it was left. The
  // answers come back once the relaunched lesson has loaded its module, which on a busy
  // machine can take longer than an expectation's usual 5 s.
  lesson = await launch(page, saved);
  for (const [exercise, answers] of [['1', RIGHT_1], ['2', RIGHT_2]] as const) {
    const form = lesson.locator(`form.answer-check[data-exercise="${exercise}"]`);
    for (const [name, text] of Object.entries(answers)) {
      await expect(form.locator(`input[name="${name}"]`)).toHaveValue(text, { timeout: 20_000 });
    }
    await expect(form.locator('.answer-feedback')).toHaveAttribute('data-verdict', 'right');
  }
  const resumed = lesson.locator('jacobian-arm#experiment-widget');
  await expect(resumed.locator('span[data-readout=tip]')).toHaveText(movedTip!);
  await expect(resumed.locator('input[type=range]#slider-q1')).toHaveValue(movedQ1);
  cmi = await platformData(page);
  expect(cmi.core.lesson_status).toBe('passed');
  expect(cmi.core.score.raw).toBe('2');
  expect(Object.keys(cmi.interactions), 'judging the restored answers records no new attempt').toHaveLength(3);
  expect(problems).toEqual([]);
});

test('outside a platform the lesson reports nothing and asks for nothing', async ({ page }) => {
  const problems = watchProblems(page);
  const warnings: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'warning') warnings.push(message.text());
  });
  await page.goto('/scorm/index.html');
  await expect(page.locator('jacobian-arm#experiment-widget')).toHaveAttribute('data-live', '');
  await page.locator('form[data-exercise="2"] input[name="j1"]').fill('6');
  expect(warnings.filter((text) => text.includes('learning platform'))).toEqual([]);
  expect(problems).toEqual([]);
});
