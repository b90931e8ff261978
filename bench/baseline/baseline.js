/**
 * @file The benchmark's baseline: the same experiment as `<jacobian-arm>`,
 * written by hand in plain JavaScript, with no WebAssembly and no view model.
 *
 * It builds the same shadow-root DOM (same elements, classes, attributes and
 * stylesheets) and, on each input event, computes the arm's kinematics with
 * inline formulas and sets attributes and text in place, skipping values that
 * did not change, exactly as the widget does. `bench/run.mjs` checks that both
 * produce the same shadow-root markup for the states it visits.
 *
 * Only used by `cargo xtask bench`; it is not part of the shipped site.
 */

const CONTROLS = [
  { key: 'q1', label: 'Shoulder angle q₁', unit: '°', spoken: 'degrees', min: -180, max: 180, step: 1, value: 0, decimals: 0 },
  { key: 'q2', label: 'Elbow angle q₂', unit: '°', spoken: 'degrees', min: -180, max: 180, step: 1, value: 90, decimals: 0 },
  { key: 'rate1', label: 'Shoulder rate q̇₁', unit: 'rad/s', spoken: 'radians per second', min: -2, max: 2, step: 0.05, value: 0.5, decimals: 2 },
  { key: 'rate2', label: 'Elbow rate q̇₂', unit: 'rad/s', spoken: 'radians per second', min: -2, max: 2, step: 0.05, value: -0.5, decimals: 2 },
  { key: 'dt', label: 'Step duration Δt', unit: 's', spoken: 'seconds', min: 0, max: 1, step: 0.01, value: 0.2, decimals: 2 },
];
const DEFAULTS = CONTROLS.map((c) => c.value);
const PRESETS = [
  ['worked-example', 'Worked example', DEFAULTS],
  ['straight', 'Straight arm', [0, 0, 0.5, -0.5, 0.2]],
  ['folded', 'Folded arm', [0, 180, 0.5, -0.5, 0.2]],
  ['null-motion', 'Straight-arm null motion', [0, 0, 0.5, -1, 0.2]],
];
const READOUTS = [
  ['tip', 'Tip position', 'm'], ['shoulder', 'Shoulder contribution', 'm/s'],
  ['elbow', 'Elbow contribution', 'm/s'], ['velocity', 'Tip velocity', 'm/s'],
  ['speed', 'Tip speed', 'm/s'], ['rank', 'Rank', ''], ['determinant', 'Determinant', 'm²/rad²'],
  ['duration', 'Step duration', 's'], ['angle-change', 'Joint angle change', 'rad'],
  ['linear', 'Linear step prediction', 'm'], ['exact', 'Exact step position', 'm'],
  ['error', 'Step error', 'm'],
];
const PLOTS = [
  { key: 'arm', title: 'Arm and step positions (m)', legend: [
    ['mark-link', 'Links and joints', 'line'], ['mark-tip', 'Current tip', 'dot'],
    ['mark-linear', 'Linear prediction f(q) + JΔq', 'open'], ['mark-exact', 'Exact step f(q + Δq)', 'filled'],
  ] },
  { key: 'velocity', title: 'Velocity contributions (m/s)', legend: [
    ['mark-shoulder', 'Shoulder: column 1 × q̇₁ (dashed)', 'line'],
    ['mark-elbow', 'Elbow: column 2 × q̇₂ (dotted)', 'line'],
    ['mark-sum', 'Sum: tip velocity (solid)', 'line'],
  ] },
];
const SWATCHES = {
  dot: ['circle', { cx: '12', cy: '6', r: '4.5' }],
  open: ['rect', { x: '7', y: '1', width: '10', height: '10' }],
  filled: ['rect', { x: '8', y: '2', width: '8', height: '8' }],
  line: ['line', { x1: '1', y1: '6', x2: '23', y2: '6' }],
};
const SVG = 'http://www.w3.org/2000/svg';
const HALF_PI = Math.PI / 2;
const LEFT = 44, TOP = 12, INNER = 264, MAX_TICKS = 11;

// ---- numbers as text: fixed decimals, half away from zero, never "-0.000" ----

function fixed(value, decimals) {
  if (Number.isNaN(value)) return 'NaN';
  if (!Number.isFinite(value)) return value > 0 ? '∞' : '-∞';
  if (Math.abs(value) >= 1e15) return value > 0 ? '≥1e15' : '≤-1e15';
  const scale = 10 ** decimals;
  const magnitude = Math.abs(value);
  let whole = Math.trunc(magnitude);
  let fraction = Math.round((magnitude - whole) * scale);
  if (fraction >= scale) { whole += 1; fraction -= scale; }
  const sign = (whole !== 0 || fraction !== 0) && value < 0 ? '-' : '';
  return decimals > 0 ? `${sign}${whole}.${String(fraction).padStart(decimals, '0')}` : `${sign}${whole}`;
}
const pair = (v, d) => `(${fixed(v[0], d)}, ${fixed(v[1], d)})`;
const px = (value) => fixed(value, 2);
const len = (v) => Math.sqrt(v[0] * v[0] + v[1] * v[1]);
const perp = (v) => [-v[1], v[0]];

function formatControl(c, value) {
  let d = c.decimals;
  while (d < c.decimals + 3) {
    const scaled = value * 10 ** d;
    if (Math.abs(scaled - Math.round(scaled)) < 1e-9) break;
    d += 1;
  }
  return fixed(value, d);
}

// ---- the arm's kinematics ----

function radians(degrees) {
  const quarters = degrees / 90;
  return Number.isInteger(quarters) && Math.abs(quarters) <= 8 ? quarters * HALF_PI : degrees * (Math.PI / 180);
}

function sinCos(angle) {
  const quarters = angle / HALF_PI;
  if (Number.isInteger(quarters) && quarters * HALF_PI === angle && Math.abs(quarters) <= 8) {
    return [[0, 1], [1, 0], [0, -1], [-1, 0]][((quarters % 4) + 4) % 4];
  }
  return [Math.sin(angle), Math.cos(angle)];
}

function links(a1, a2) {
  const [s1, c1] = sinCos(a1);
  const [s2, c2] = sinCos(a2);
  return [[c1, s1], [c1 * c2 - s1 * s2, s1 * c2 + c1 * s2]];
}

function positiveFirst(v) {
  const leading = Math.abs(v[0]) > 1e-12 ? v[0] : v[1];
  const snapped = v.map((x) => (Math.abs(x) < 1e-12 ? 0 : x));
  return leading < 0 ? [-snapped[0], -snapped[1]] : snapped;
}

function normalised(v) {
  const rcp = 1 / len(v);
  return Number.isFinite(rcp) && rcp > 0 ? [v[0] * rcp, v[1] * rcp] : [0, 0];
}

function analyse(values) {
  const [q1, q2, rate1, rate2, dt] = values;
  const a1 = radians(q1), a2 = radians(q2);
  const [upper, fore] = links(a1, a2);
  const tip = [upper[0] + fore[0], upper[1] + fore[1]];
  const col0 = perp(tip), col1 = perp(fore);
  const shoulder = [col0[0] * rate1, col0[1] * rate1];
  const elbow = [col1[0] * rate2, col1[1] * rate2];
  const velocity = [shoulder[0] + elbow[0], shoulder[1] + elbow[1]];
  const singular = a2 % Math.PI === 0 && Math.abs(a2) <= 4 * Math.PI;
  let rank1 = null;
  if (singular) {
    const rows = [[col0[0], col1[0]], [col0[1], col1[1]]];
    const sq = (v) => v[0] * v[0] + v[1] * v[1];
    const row = sq(rows[0]) >= sq(rows[1]) ? rows[0] : rows[1];
    const column = sq(col0) >= sq(col1) ? col0 : col1;
    const reachable = positiveFirst(normalised(column));
    rank1 = { nullRates: positiveFirst(normalised(perp(row))), reachable, lost: positiveFirst(perp(reachable)) };
  }
  const change = [rate1 * dt, rate2 * dt];
  const linear = [tip[0] + (col0[0] * change[0] + col1[0] * change[1]), tip[1] + (col0[1] * change[0] + col1[1] * change[1])];
  const [eu, ef] = links(a1 + change[0], a2 + change[1]);
  const exact = [eu[0] + ef[0], eu[1] + ef[1]];
  return {
    values, elbow: upper, tip, col0, col1, shoulder, elbowRate: elbow, velocity, rank1,
    determinant: singular ? 0 : Math.sin(a2), change, linear, exact,
    error: len([exact[0] - linear[0], exact[1] - linear[1]]),
  };
}

// ---- readouts and sentences ----

function readoutTexts(s) {
  return [
    pair(s.tip, 3), pair(s.shoulder, 3), pair(s.elbowRate, 3), pair(s.velocity, 3),
    fixed(len(s.velocity), 3), s.rank1 ? '1 of 2' : '2 of 2', fixed(s.determinant, 3),
    fixed(s.values[4], 2), pair(s.change, 3), pair(s.linear, 3), pair(s.exact, 3), fixed(s.error, 6),
  ];
}

function statusSentence(s) {
  const duration = fixed(s.values[4], 2);
  if (!s.rank1) {
    const full = 'Full rank: the columns of J point in different directions, so some pair of rates drives the tip any way you like.';
    if (s.change[0] === 0 && s.change[1] === 0) {
      return `${full} With no joint motion over the step (Δt = ${duration} s or zero rates) the prediction and the exact position coincide; lengthen Δt or set a rate to compare them.`;
    }
    return `${full} Over ${duration} s the straight-line prediction misses the exact position by ${fixed(s.error, 6)} m; shorten Δt to see how quickly the linear model becomes exact.`;
  }
  const shape = s.values[1] === 0 ? 'straight (q₂ = 0°)' : 'folded (q₂ = ±180°)';
  const drift = fixed(len([s.exact[0] - s.tip[0], s.exact[1] - s.tip[1]]), 6);
  const motion = len(s.velocity) < 5e-4
    ? `The current rates are such a pair: the tip starts at rest, yet over ${duration} s it moves ${drift} m, because J changes as the arm turns.`
    : `Over ${duration} s the current rates move the tip ${drift} m.`;
  return `Rank 1: the arm is ${shape}, so both columns of J lie along ${pair(s.rank1.reachable, 3)} and no choice of rates moves the tip along ${pair(s.rank1.lost, 3)} at this instant. Rates along ${pair(s.rank1.nullRates, 3)} rad/s give zero tip velocity. ${motion}`;
}

// ---- plots: square equal-scale frames, ticks, marks ----

function niceAtLeast(value, mantissas) {
  value = Math.max(value, 1e-9);
  let magnitude = 10 ** Math.floor(Math.log10(value));
  for (;;) {
    for (const m of mantissas) if (m * magnitude >= value * (1 - 1e-12)) return m * magnitude;
    magnitude *= 10;
  }
}

function tickDecimals(step) {
  let d = 0;
  while (d < 4 && Math.abs(step * 10 ** d - Math.round(step * 10 ** d)) > 1e-9) d += 1;
  return d;
}

function frame(extent) {
  const half = niceAtLeast(Number.isFinite(extent) ? Math.max(extent * 1.1, 1) : 1, [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8]);
  const step = niceAtLeast((2 * half) / (MAX_TICKS - 1), [1, 2, 2.5, 5]);
  const scale = INNER / (2 * half);
  const at = (p) => [LEFT + INNER / 2 + p[0] * scale, TOP + INNER / 2 - p[1] * scale];
  const decimals = tickDecimals(step);
  return { half, step, scale, at, decimals, range: `${fixed(-half, decimals)} to ${fixed(half, decimals)}` };
}

/** Frame, grid, axes, 11 + 11 tick labels and the two axis labels, as [attrs, text, visible]. */
function axisMarks(f, xLabel, yLabel) {
  const low = f.at([-f.half, -f.half]), high = f.at([f.half, f.half]), origin = f.at([0, 0]);
  const count = Math.floor(f.half / f.step + 1e-9);
  const ticks = [];
  for (let i = -count; i <= count; i += 1) ticks.push(i * f.step);
  const grid = [];
  for (const tick of ticks) {
    const p = f.at([tick, tick]);
    grid.push(`M${px(p[0])} ${px(high[1])}`, `L${px(p[0])} ${px(low[1])}`, `M${px(low[0])} ${px(p[1])}`, `L${px(high[0])} ${px(p[1])}`);
  }
  const marks = [
    [[px(low[0]), px(high[1]), px(INNER), px(INNER)], '', true],
    [[grid.join(' ')], '', true],
    [[`M${px(low[0])} ${px(origin[1])} L${px(high[0])} ${px(origin[1])} M${px(origin[0])} ${px(high[1])} L${px(origin[0])} ${px(low[1])}`], '', true],
  ];
  const centre = Math.floor(ticks.length / 2), every = ticks.length > 7 ? 2 : 1;
  const labelled = (i) => (i < ticks.length && Math.abs(i - centre) % every === 0 ? ticks[i] : undefined);
  for (let i = 0; i < MAX_TICKS; i += 1) {
    const tick = labelled(i), p = f.at([tick ?? 0, tick ?? 0]);
    marks.push([[px(p[0]), px(low[1] + 16)], tick === undefined ? '' : fixed(tick, f.decimals), tick !== undefined]);
  }
  for (let i = 0; i < MAX_TICKS; i += 1) {
    const tick = labelled(i), p = f.at([tick ?? 0, tick ?? 0]);
    marks.push([[px(low[0] - 6), px(p[1] + 4)], tick === undefined ? '' : fixed(tick, f.decimals), tick !== undefined]);
  }
  marks.push([[px(high[0]), px(low[1] + 34)], xLabel, true], [[px(low[0] + 4), px(high[1] + 14)], yLabel, true]);
  return marks;
}

const AXIS_MARKS = [
  ['rect', 'plot-frame', 'frame', ['x', 'y', 'width', 'height']],
  ['path', 'plot-grid', 'grid', ['d']],
  ['path', 'plot-axis', 'axes', ['d']],
  ...Array.from({ length: MAX_TICKS }, (_, i) => ['text', 'tick-label tick-x', `x-tick-${i}`, ['x', 'y']]),
  ...Array.from({ length: MAX_TICKS }, (_, i) => ['text', 'tick-label tick-y', `y-tick-${i}`, ['x', 'y']]),
  ['text', 'axis-label axis-label-x', 'x-label', ['x', 'y']],
  ['text', 'axis-label axis-label-y', 'y-label', ['x', 'y']],
];
const LINE = ['x1', 'y1', 'x2', 'y2'], CIRCLE = ['cx', 'cy', 'r'], RECT = ['x', 'y', 'width', 'height'];
/** Every plot's marks: tag, class, key and attribute names, in drawing order. */
const MARKS = [
  [...AXIS_MARKS,
    ['circle', 'mark-reach', 'reach', CIRCLE], ['line', 'mark-link', 'upper-link', LINE],
    ['line', 'mark-link', 'fore-link', LINE], ['circle', 'mark-joint', 'shoulder-joint', CIRCLE],
    ['circle', 'mark-joint', 'elbow-joint', CIRCLE], ['circle', 'mark-tip', 'tip', CIRCLE],
    ['rect', 'mark-exact', 'exact', RECT], ['rect', 'mark-linear', 'linear', RECT]],
  [...AXIS_MARKS,
    ['line', 'mark-shoulder', 'shoulder-shaft', LINE], ['polygon', 'mark-shoulder', 'shoulder-head', ['points']],
    ['line', 'mark-elbow', 'elbow-shaft', LINE], ['polygon', 'mark-elbow', 'elbow-head', ['points']],
    ['line', 'mark-sum', 'sum-shaft', LINE], ['polygon', 'mark-sum', 'sum-head', ['points']],
    ['circle', 'mark-origin', 'origin', CIRCLE]],
];

function armPlot(s) {
  const extent = [s.elbow, s.tip, s.linear, s.exact].reduce((w, p) => Math.max(w, Math.abs(p[0]), Math.abs(p[1])), 2);
  const f = frame(extent);
  const [o, e, t, l, x] = [[0, 0], s.elbow, s.tip, s.linear, s.exact].map(f.at);
  const circle = (c, r) => [[px(c[0]), px(c[1]), px(r)], '', true];
  const line = (a, b) => [[px(a[0]), px(a[1]), px(b[0]), px(b[1])], '', true];
  const square = (c, h) => [[px(c[0] - h), px(c[1] - h), px(2 * h), px(2 * h)], '', true];
  const marks = axisMarks(f, 'x (m)', 'y (m)');
  marks.push(circle(o, 2 * f.scale), line(o, e), line(e, t), circle(o, 5), circle(e, 4), circle(t, 6), square(x, 3.5), square(l, 8));
  const description = `Arm and step positions in metres, axes from ${f.range} on both x and y. Shoulder at the origin, elbow at ${pair(s.elbow, 3)}, tip at ${pair(s.tip, 3)}. After ${fixed(s.values[4], 2)} s with the rates held, the linear prediction is at ${pair(s.linear, 3)} and the exact step at ${pair(s.exact, 3)}, ${fixed(s.error, 6)} m apart.`;
  return [description, marks];
}

const drawn = (v) => Math.abs(v[0]) >= 5e-4 || Math.abs(v[1]) >= 5e-4;

function arrow(f, v) {
  const from = f.at([0, 0]), to = f.at(v);
  const visible = drawn(v);
  let head = '', end = from;
  if (visible) {
    const shaft = [to[0] - from[0], to[1] - from[1]], length = len(shaft);
    if (length === 0) {
      end = to;
    } else {
      const along = [shaft[0] / length, shaft[1] / length];
      const scale = Math.min((length * 0.6) / 11, 1);
      const base = [to[0] - along[0] * 11 * scale, to[1] - along[1] * 11 * scale];
      const across = [-along[1] * 5 * scale, along[0] * 5 * scale];
      head = `${px(to[0])},${px(to[1])} ${px(base[0] + across[0])},${px(base[1] + across[1])} ${px(base[0] - across[0])},${px(base[1] - across[1])}`;
      end = base;
    }
  } else {
    const point = `${px(from[0])},${px(from[1])}`;
    head = `${point} ${point} ${point}`;
  }
  return [[[px(from[0]), px(from[1]), px(end[0]), px(end[1])], '', visible], [[head], '', visible]];
}

function velocityPlot(s) {
  const vectors = [s.shoulder, s.elbowRate, s.velocity];
  const f = frame(vectors.reduce((w, v) => Math.max(w, Math.abs(v[0]), Math.abs(v[1])), 0));
  const marks = axisMarks(f, 'vₓ (m/s)', 'vᵧ (m/s)');
  for (const v of vectors) marks.push(...arrow(f, v));
  const o = f.at([0, 0]);
  marks.push([[px(o[0]), px(o[1]), px(2.5)], '', true]);
  const describe = (v) => (drawn(v) ? `${pair(v, 3)} m/s` : `${pair(v, 3)} m/s (zero, no arrow)`);
  const description = `Velocity contributions in metres per second, axes from ${f.range} on both vₓ and vᵧ. Shoulder contribution ${describe(vectors[0])}, elbow contribution ${describe(vectors[1])}, their sum, the tip velocity, ${describe(vectors[2])}; speed ${fixed(len(s.velocity), 3)} m/s.`;
  return [description, marks];
}

// ---- the element ----

function el(doc, tag, className, text) {
  const node = doc.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function attrs(node, pairs) {
  for (const [name, value] of Object.entries(pairs)) node.setAttribute(name, value);
  return node;
}

class BaselineArm extends HTMLElement {
  connectedCallback() {
    if (this.shadowRoot) return;
    const root = this.attachShadow({ mode: 'open' });
    const doc = this.ownerDocument;
    for (const path of ['../css/marks.css', '../css/widget.css']) {
      root.append(attrs(doc.createElement('link'), { rel: 'stylesheet', href: new URL(path, import.meta.url).href }));
    }
    this.values = DEFAULTS.slice();
    this.texts = [];
    this.cache = [];
    this.announced = '';
    this.pending = '';
    this.timer = undefined;
    this.build(doc, root);
    this.syncInputs();
    this.render(false, false);
    this.notice.setAttribute('hidden', '');
  }

  build(doc, root) {
    const widget = attrs(el(doc, 'div', 'widget'), { part: 'widget' });
    root.append(widget);
    this.notice = attrs(el(doc, 'p', 'notice'), { role: 'status', hidden: '' });
    const layout = el(doc, 'div', 'layout');
    const panel = el(doc, 'div', 'panel');
    const fieldset = el(doc, 'fieldset', 'controls');
    fieldset.append(el(doc, 'legend', '', 'Joint angles, rates and step'));
    this.sliders = [];
    this.numbers = [];
    CONTROLS.forEach((c, index) => {
      const row = el(doc, 'div', 'control');
      row.append(attrs(el(doc, 'label', '', `${c.label} (${c.unit})`), { for: `slider-${c.key}` }));
      const inputs = el(doc, 'div', 'control-inputs');
      const slider = attrs(el(doc, 'input', 'slider'), {
        type: 'range', id: `slider-${c.key}`, min: fixed(c.min, c.decimals), max: fixed(c.max, c.decimals),
        step: fixed(c.step, c.decimals), 'data-control': c.key,
      });
      const number = attrs(el(doc, 'input', 'number'), {
        type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', size: '6',
        'data-control': c.key, 'aria-label': `${c.label}, exact value in ${c.spoken}`,
      });
      inputs.append(slider, number, attrs(el(doc, 'span', 'unit', c.unit), { 'aria-hidden': 'true' }));
      row.append(inputs);
      fieldset.append(row);
      slider.addEventListener('input', () => {
        this.set(index, slider.valueAsNumber);
        number.value = formatControl(c, this.values[index]);
        this.writeValueText(index);
        this.render(true);
      });
      number.addEventListener('change', () => {
        const value = Number.parseFloat(number.value.replace('−', '-').replace(',', '.'));
        if (Number.isFinite(value)) this.set(index, value);
        this.writeSlider(index);
        number.value = formatControl(c, this.values[index]);
        this.render(true);
      });
      this.sliders.push(slider);
      this.numbers.push(number);
    });
    const presets = attrs(el(doc, 'div', 'presets'), { role: 'group', 'aria-label': 'Presets' });
    this.presetButtons = PRESETS.map(([key, label, values]) => {
      const button = attrs(el(doc, 'button', 'preset', label), { type: 'button', 'data-preset': key, 'aria-pressed': 'false' });
      button.addEventListener('click', () => this.setAll(values, true));
      presets.append(button);
      return button;
    });
    const reset = attrs(el(doc, 'button', 'preset reset', 'Reset'), { type: 'button', 'data-preset': 'reset' });
    reset.addEventListener('click', () => this.setAll(DEFAULTS, true));
    presets.append(reset);
    panel.append(fieldset, presets);

    const figures = el(doc, 'div', 'plots');
    this.plots = PLOTS.map((plot, index) => {
      const figure = attrs(el(doc, 'figure', 'plot-figure'), { 'data-plot': plot.key });
      figure.append(attrs(el(doc, 'figcaption', 'plot-title', plot.title), { id: `caption-${plot.key}` }));
      const canvas = doc.createElementNS(SVG, 'svg');
      attrs(canvas, {
        class: `plot plot-${plot.key}`, viewBox: '0 0 320 320', role: 'img',
        'aria-labelledby': `caption-${plot.key}`, 'aria-describedby': `description-${plot.key}`,
      });
      const marks = MARKS[index].map(([tag, className, key, names]) => {
        const mark = attrs(doc.createElementNS(SVG, tag), { class: className, 'data-key': key });
        canvas.append(mark);
        return { mark, names };
      });
      figure.append(canvas);
      const legend = el(doc, 'ul', 'legend');
      for (const [className, label, swatch] of plot.legend) {
        const item = doc.createElement('li');
        const icon = attrs(doc.createElementNS(SVG, 'svg'), { class: 'swatch', viewBox: '0 0 24 12', 'aria-hidden': 'true' });
        const [tag, shape] = SWATCHES[swatch];
        icon.append(attrs(doc.createElementNS(SVG, tag), { class: className, ...shape }));
        item.append(icon, el(doc, 'span', '', label));
        legend.append(item);
      }
      const description = attrs(el(doc, 'p', 'visually-hidden', ''), { id: `description-${plot.key}` });
      figure.append(legend, description);
      figures.append(figure);
      return { marks, description };
    });
    layout.append(panel, figures);

    const readouts = el(doc, 'div', 'readouts');
    const table = el(doc, 'table', 'jacobian');
    table.append(el(doc, 'caption', '', 'Jacobian J (m/rad)'));
    const head = doc.createElement('thead');
    const headRow = doc.createElement('tr');
    headRow.append(el(doc, 'td', '', ''));
    for (const column of ['∂/∂q₁', '∂/∂q₂']) headRow.append(attrs(el(doc, 'th', '', column), { scope: 'col' }));
    head.append(headRow);
    const body = doc.createElement('tbody');
    this.cells = [];
    ['x', 'y'].forEach((name, r) => {
      const row = doc.createElement('tr');
      row.append(attrs(el(doc, 'th', '', name), { scope: 'row' }));
      for (let c = 0; c < 2; c += 1) {
        const cell = attrs(el(doc, 'td', '', ''), { 'data-cell': `${r}${c}` });
        row.append(cell);
        this.cells.push(cell);
      }
      body.append(row);
    });
    table.append(head, body);
    const list = el(doc, 'dl', 'values');
    this.readoutNodes = READOUTS.map(([key, label, unit]) => {
      const item = el(doc, 'div', 'value-item');
      const definition = doc.createElement('dd');
      const value = attrs(el(doc, 'span', 'value', ''), { 'data-readout': key });
      definition.append(value);
      if (unit) definition.append(el(doc, 'span', 'unit', unit));
      item.append(el(doc, 'dt', '', label), definition);
      list.append(item);
      return value;
    });
    readouts.append(table, list);
    this.status = el(doc, 'p', 'status', '');
    this.live = attrs(el(doc, 'div', 'visually-hidden', ''), { 'aria-live': 'polite', 'data-role': 'announcement' });
    widget.append(this.notice, layout, readouts, this.status, this.live);
  }

  set(index, value) {
    const c = CONTROLS[index];
    if (Number.isFinite(value)) this.values[index] = Math.min(Math.max(value, c.min), c.max);
  }

  setAll(values, fromReader) {
    values.forEach((value, index) => this.set(index, value));
    this.syncInputs();
    this.render(fromReader);
  }

  writeSlider(index) {
    this.sliders[index].value = fixed(this.values[index], 6);
    this.writeValueText(index);
  }

  writeValueText(index) {
    const c = CONTROLS[index];
    this.sliders[index].setAttribute('aria-valuetext', `${formatControl(c, this.values[index])} ${c.spoken}`);
  }

  syncInputs() {
    CONTROLS.forEach((c, index) => {
      this.writeSlider(index);
      this.numbers[index].value = formatControl(c, this.values[index]);
    });
  }

  /** `{q1, q2, rate1, rate2, dt}`, as `<jacobian-arm>`'s `state`. */
  get state() {
    return Object.fromEntries(CONTROLS.map((c, index) => [c.key, this.values[index]]));
  }

  set state(value) {
    CONTROLS.forEach((c, index) => {
      if (value[c.key] !== undefined) this.set(index, Number(value[c.key]));
    });
    this.syncInputs();
    this.render(false);
    this.notice.setAttribute('hidden', '');
  }

  text(index, node, text) {
    if (this.texts[index] !== text) {
      node.textContent = text;
      this.texts[index] = text;
    }
  }

  /** Computes the state and writes only what changed; then, like the widget, schedules the
   * live-region announcement and tells the page about a reader's change. */
  render(fromReader, announce = true) {
    const s = analyse(this.values);
    const texts = [
      fixed(s.col0[0], 3), fixed(s.col1[0], 3), fixed(s.col0[1], 3), fixed(s.col1[1], 3),
      ...readoutTexts(s), statusSentence(s),
    ];
    const nodes = [...this.cells, ...this.readoutNodes, this.status];
    texts.forEach((text, index) => this.text(index, nodes[index], text));
    [armPlot(s), velocityPlot(s)].forEach(([description, marks], p) => {
      this.text(nodes.length + p, this.plots[p].description, description);
      const cache = (this.cache[p] ??= []);
      marks.forEach(([values, text, visible], m) => {
        const { mark, names } = this.plots[p].marks[m];
        const last = (cache[m] ??= { values: [], text: '', visible: undefined });
        values.forEach((value, a) => {
          if (last.values[a] !== value) {
            mark.setAttribute(names[a], value);
            last.values[a] = value;
          }
        });
        if (last.text !== text) {
          mark.textContent = text;
          last.text = text;
        }
        if (last.visible !== visible) {
          if (visible) mark.removeAttribute('visibility');
          else mark.setAttribute('visibility', 'hidden');
          last.visible = visible;
        }
      });
    });
    const matching = PRESETS.find(([, , values]) => values.every((v, i) => v === this.values[i]));
    this.presetButtons.forEach((button, index) => {
      button.setAttribute('aria-pressed', matching === PRESETS[index] ? 'true' : 'false');
    });
    this.pending = `Tip velocity ${pair(s.velocity, 3)} metres per second, speed ${fixed(len(s.velocity), 3)}, rank ${s.rank1 ? '1 of 2' : '2 of 2'}.`;
    if (!announce) return;
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      if (this.pending !== this.announced) {
        this.live.textContent = this.pending;
        this.announced = this.pending;
      }
    }, 700);
    if (fromReader) {
      this.dispatchEvent(new CustomEvent('change', { bubbles: true, composed: true, detail: this.state }));
    }
  }
}

customElements.define('baseline-arm', BaselineArm);
