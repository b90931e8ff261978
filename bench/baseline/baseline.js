/**
 * @file The benchmark's baseline: the same experiment as `<jacobian-arm>` (in
 * its default configuration: every plot and overlay, no interactions),
 * written by hand in plain JavaScript with no WebAssembly and no view model.
 *
 * It takes the same markup as the widget's, rendered by the build's one renderer
 * (`markup.js`, written by the bench), so it builds nothing by hand: it puts that markup into
 * its shadow root, finds the elements that change and, on each
 * input event, computes the arm's kinematics with inline formulas and sets attributes and text
 * in place, skipping values that did not change, as the widget does. `bench/run.mjs` checks
 * after every drag and every run of updates that both shadow roots hold the same content, so
 * the comparison stays like for like; when the widget changes what it shows, this file has to
 * follow.
 *
 * Only `cargo xtask bench` serves it; it is not part of the shipped site.
 */

import markup from './markup.js';

// ---------------------------------------------------------------- constants

const CONTROLS = [
  { key: 'q1', spoken: 'degrees', min: -180, max: 180, value: 0, decimals: 0 },
  { key: 'q2', spoken: 'degrees', min: -180, max: 180, value: 90, decimals: 0 },
  { key: 'rate1', spoken: 'radians per second', min: -2, max: 2, value: 0.5, decimals: 2 },
  { key: 'rate2', spoken: 'radians per second', min: -2, max: 2, value: -0.5, decimals: 2 },
  { key: 'dt', spoken: 'seconds', min: 0, max: 1, value: 0.2, decimals: 2 },
];
const DEFAULTS = CONTROLS.map((c) => c.value);
const PRESETS = [
  ['worked-example', DEFAULTS],
  ['straight-arm', [0, 0, 0.5, -0.5, 0.2]],
  ['folded-arm', [0, 180, 0.5, -0.5, 0.2]],
  ['null-motion', [0, 0, 0.5, -1, 0.2]],
];
const PLOTS = ['arm', 'velocity', 'convergence', 'detail'];
const HALF_PI = Math.PI / 2;
const LEFT = 44, TOP = 12, INNER = 264, MAX_TICKS = 11;
const ELLIPSE_SECONDS = 0.5, PATH_POINTS = 17;
const FLOOR = 2 * 1e-12; // error floor: reach × 10⁻¹²
const SLOPE_RATIO = 1.05;
const TARGET = [1, 2]; // the default loss target, hidden while interactions are off
const TENTH_DECADE = 1.2589254117941672;

// ---------------------------------------------------------------- numbers as text

/** Fixed decimals, half away from zero, never "-0.000". */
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

function formatControl(c, value) {
  let d = c.decimals;
  while (d < c.decimals + 3) {
    const scaled = value * 10 ** d;
    if (Math.abs(scaled - Math.round(scaled)) < 1e-9) break;
    d += 1;
  }
  return fixed(value, d);
}

/** xⁿ by repeated squaring, as compiled code computes an integer power. */
function powi(x, n) {
  let r = 1, b = Math.abs(n);
  for (;;) {
    if (b & 1) r *= x;
    b = Math.trunc(b / 2);
    if (b === 0) break;
    x *= x;
  }
  return n < 0 ? 1 / r : r;
}

const SUPERSCRIPT = '⁰¹²³⁴⁵⁶⁷⁸⁹';
function powerOfTen(exponent) {
  if (exponent === 0) return '1';
  if (exponent === 1) return '10';
  return `10${exponent < 0 ? '⁻' : ''}${[...String(Math.abs(exponent))].map((d) => SUPERSCRIPT[d]).join('')}`;
}
function decimalPowerOfTen(exponent) {
  if (exponent >= 0) return `1${'0'.repeat(exponent)}`;
  const places = Math.min(-exponent, 9);
  return fixed(1 / 10 ** places, places);
}
const log10Or = (value, fallback) => (value > 0 && Number.isFinite(value) ? Math.log10(value) : fallback);
const decadeAtOrBelow = (value) => Math.floor(log10Or(value, 0) + 1e-9);
const decadeAtOrAbove = (value) => Math.ceil(log10Or(value, 0) - 1e-9);
function scientific(value, decimals) {
  if (!(value > 0 && Number.isFinite(value))) return fixed(value, decimals);
  let exponent = decadeAtOrBelow(value);
  let mantissa = value / powi(10, exponent);
  if (fixed(mantissa, decimals).startsWith('10')) { exponent += 1; mantissa /= 10; }
  if (exponent >= -3 && exponent < 3) return fixed(value, Math.max(decimals - exponent, 0));
  return `${fixed(mantissa, decimals)} × ${powerOfTen(exponent)}`;
}

// ---------------------------------------------------------------- vectors and kinematics

const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const mul = (a, s) => [a[0] * s, a[1] * s];
const perp = (v) => [-v[1], v[0]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1];
const len = (v) => Math.sqrt(dot(v, v));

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

/** The unit directions of the upper link and the forearm. */
function links(a1, a2) {
  const [s1, c1] = sinCos(a1);
  const [s2, c2] = sinCos(a2);
  return [[c1, s1], [c1 * c2 - s1 * s2, s1 * c2 + c1 * s2]];
}
const tipAt = (a1, a2) => { const [u, f] = links(a1, a2); return add(u, f); };

function positiveFirst(v) {
  const leading = Math.abs(v[0]) > 1e-12 ? v[0] : v[1];
  const snapped = v.map((x) => (Math.abs(x) < 1e-12 ? 0 : x));
  return leading < 0 ? [-snapped[0], -snapped[1]] : snapped;
}

function normalised(v) {
  const rcp = 1 / len(v);
  return Number.isFinite(rcp) && rcp > 0 ? mul(v, rcp) : [0, 0];
}

/** f(q), f(q) + JΔq and f(q + Δq) for a step of `duration` with the rates held. */
function finiteStep(s, duration) {
  const change = [s.rate1 * duration, s.rate2 * duration];
  const linear = add(s.tip, [s.col0[0] * change[0] + s.col1[0] * change[1], s.col0[1] * change[0] + s.col1[1] * change[1]]);
  const exact = tipAt(s.a1 + change[0], s.a2 + change[1]);
  return { change, linear, exact, error: len(sub(exact, linear)) };
}

/** Singular values and axes of J from its rotation and reflection parts. */
function ellipseOf(col0, col1) {
  const [a, c] = col0, [b, d] = col1;
  const e = (a + d) / 2, f = (a - d) / 2, g = (c + b) / 2, h = (c - b) / 2;
  const q = Math.hypot(e, h), r = Math.hypot(f, g);
  const axisAngle = (Math.atan2(g, f) + Math.atan2(h, e)) / 2;
  const major = [Math.cos(axisAngle), Math.sin(axisAngle)];
  const minor = q >= r ? perp(major) : mul(perp(major), -1);
  return { values: [q + r, Math.abs(q - r)], axes: [major, minor] };
}

function analyse(values, fraction) {
  const [q1, q2, rate1, rate2, dt] = values;
  const a1 = radians(q1), a2 = radians(q2);
  const [upper, fore] = links(a1, a2);
  const tip = add(upper, fore);
  const col0 = perp(tip), col1 = perp(fore);
  const shoulder = mul(col0, rate1), elbow = mul(col1, rate2);
  const s = { values, a1, a2, rate1, rate2, elbow: upper, tip, col0, col1, shoulder, elbowRate: elbow, velocity: add(shoulder, elbow) };
  const singular = a2 % Math.PI === 0 && Math.abs(a2) <= 4 * Math.PI;
  s.determinant = singular ? 0 : Math.sin(a2);
  if (singular) {
    const rows = [[col0[0], col1[0]], [col0[1], col1[1]]];
    const row = dot(rows[0], rows[0]) >= dot(rows[1], rows[1]) ? rows[0] : rows[1];
    const column = dot(col0, col0) >= dot(col1, col1) ? col0 : col1;
    const reachable = positiveFirst(normalised(column));
    s.rank1 = { nullRates: positiveFirst(normalised(perp(row))), reachable, lost: positiveFirst(perp(reachable)) };
    s.ellipse = { values: [Math.sqrt(dot(col0, col0) + dot(col1, col1)), 0], axes: [reachable, s.rank1.lost] };
  } else {
    s.rank1 = null;
    s.ellipse = ellipseOf(col0, col1);
  }
  s.step = finiteStep(s, dt);
  // The step error at 31 durations, 10 a decade from 1 ms to 1 s, and its slope at Δt.
  s.samples = [];
  for (let i = 0; i < 31; i += 1) {
    const duration = i < 30 ? [1e-3, 1e-2, 1e-1][Math.floor(i / 10)] * powi(TENTH_DECADE, i % 10) : 1;
    s.samples.push([duration, finiteStep(s, duration).error]);
  }
  if (rate1 === 0 && rate2 === 0) s.slope = 'none: rates are zero';
  else if (dt === 0) s.slope = 'none: Δt is zero';
  else {
    const longer = finiteStep(s, dt * SLOPE_RATIO).error, shorter = finiteStep(s, dt / SLOPE_RATIO).error;
    s.slopeValue = longer >= FLOOR && shorter >= FLOOR ? Math.log(longer / shorter) / (2 * Math.log(SLOPE_RATIO)) : null;
    s.slope = s.slopeValue === null ? 'none: no error' : fixed(s.slopeValue, 2);
  }
  // The motion over the step: the exact tip path, and the arm `fraction` of the way through.
  s.path = [];
  for (let i = 0; i < PATH_POINTS; i += 1) {
    const t = dt * (i / (PATH_POINTS - 1));
    s.path.push(tipAt(a1 + rate1 * t, a2 + rate2 * t));
  }
  s.time = dt * fraction;
  const [upperNow, foreNow] = links(a1 + rate1 * s.time, a2 + rate2 * s.time);
  s.elbowNow = upperNow;
  s.tipNow = add(upperNow, foreNow);
  s.linearNow = finiteStep(s, s.time).linear;
  return s;
}

// ---------------------------------------------------------------- readouts and sentences

function readoutTexts(s) {
  const st = s.step;
  return [
    pair(s.tip, 3), pair(s.shoulder, 3), pair(s.elbowRate, 3), pair(s.velocity, 3),
    fixed(len(s.velocity), 3), s.rank1 ? '1 of 2' : '2 of 2', fixed(s.determinant, 3),
    `${fixed(s.ellipse.values[0], 3)}, ${fixed(s.ellipse.values[1], 3)}`,
    formatControl(CONTROLS[4], s.values[4]), pair(st.change, 3), pair(st.linear, 3), pair(st.exact, 3), fixed(st.error, 6),
    s.slope,
  ];
}

function statusSentence(s) {
  const duration = formatControl(CONTROLS[4], s.values[4]);
  const noStep = s.values[4] === 0;
  const noRates = s.rate1 === 0 && s.rate2 === 0;
  if (!s.rank1) {
    const lead = 'Full rank: the columns of J point in different directions, so some pair of rates drives the tip any way you like.';
    const error = fixed(s.step.error, 6);
    let rest;
    if (noStep) rest = 'With Δt = 0 s there is no step, so the prediction and the exact position are both the starting point; lengthen Δt to compare them.';
    else if (noRates) rest = `With both rates at zero the joints stay put for the ${duration} s, so the prediction and the exact position are both the starting point; set a rate to compare them.`;
    else if (error === '0.000000') rest = `Over ${duration} s the straight-line prediction and the exact position agree to within a micrometre; lengthen Δt to see them part.`;
    else rest = `Over ${duration} s the straight-line prediction misses the exact position by ${error} m; shorten Δt to see how quickly the linear model becomes exact.`;
    return `${lead} ${rest}`;
  }
  const shape = s.values[1] === 0 ? 'straight (q₂ = 0°)' : 'folded (q₂ = ±180°)';
  const distance = len(sub(s.step.exact, s.tip));
  const drift = fixed(distance, 6);
  const atRest = Math.abs(s.velocity[0]) < 5e-4 && Math.abs(s.velocity[1]) < 5e-4;
  let motion;
  if (noRates) motion = 'Both rates are zero, so nothing moves.';
  else if (noStep) motion = 'With Δt = 0 s there is no step, so the tip stays where it is.';
  else if (atRest && distance < 1e-9) motion = `The current rates are such a pair, and the tip stays where it is for the whole ${duration} s: the arm turns about it.`;
  else if (drift === '0.000000') motion = `Over ${duration} s the current rates move the tip less than 0.000001 m.`;
  else if (atRest) motion = `The current rates are such a pair: the tip starts at rest, yet over ${duration} s it moves ${drift} m, because J changes as the arm turns.`;
  else motion = `Over ${duration} s the current rates move the tip ${drift} m.`;
  return `Rank 1: the arm is ${shape}, so both columns of J lie along ${pair(s.rank1.reachable, 3)} and no choice of rates moves the tip along ${pair(s.rank1.lost, 3)} at this instant. Rates along ${pair(s.rank1.nullRates, 3)} rad/s give zero tip velocity. ${motion}`;
}

// ---------------------------------------------------------------- plots

/** One SVG mark: its element, class and key, its attributes in order, text and visibility. */
// A hidden mark keeps its attribute names with its geometry at 0 (paths and point lists
// empty) and no text, as the widget's do.
const mark = (tag, cls, key, attrs, visible = true, text = '') => (visible
  ? { tag, cls, key, attrs, visible, text }
  : { tag, cls, key, attrs: attrs.map(([name]) => [name, name === 'd' || name === 'points' ? '' : '0']), visible, text: '' });
const line = (cls, key, a, b, visible) => mark('line', cls, key, [['x1', px(a[0])], ['y1', px(a[1])], ['x2', px(b[0])], ['y2', px(b[1])]], visible);
const circle = (cls, key, c, r, visible) => mark('circle', cls, key, [['cx', px(c[0])], ['cy', px(c[1])], ['r', px(r)]], visible);
const square = (cls, key, c, h) => mark('rect', cls, key, [['x', px(c[0] - h)], ['y', px(c[1] - h)], ['width', px(2 * h)], ['height', px(2 * h)]]);
const path = (points, close) => points.map((p, i) => `${i ? 'L' : 'M'}${px(p[0])} ${px(p[1])}`).join(' ') + (close ? ' Z' : '');
const pointRow = ([label, p]) => [label, fixed(p[0], 3), fixed(p[1], 3)];
const drawn = (v) => Math.abs(v[0]) >= 5e-4 || Math.abs(v[1]) >= 5e-4;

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

/** A square, equal-scale frame [−h, h]² with round limits that shows `extent`. */
function frame(extent) {
  const half = niceAtLeast(Number.isFinite(extent) ? Math.max(extent * 1.1, 1) : 1, [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8]);
  const step = niceAtLeast((2 * half) / (MAX_TICKS - 1), [1, 2, 2.5, 5]);
  const scale = INNER / (2 * half);
  const at = (p) => [LEFT + INNER / 2 + p[0] * scale, TOP + INNER / 2 - p[1] * scale];
  const decimals = tickDecimals(step);
  return { half, step, scale, at, decimals, range: `${fixed(-half, decimals)} to ${fixed(half, decimals)}` };
}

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
    mark('rect', 'plot-frame', 'frame', [['x', px(low[0])], ['y', px(high[1])], ['width', px(INNER)], ['height', px(INNER)]]),
    mark('path', 'plot-grid', 'grid', [['d', grid.join(' ')]]),
    mark('path', 'plot-axis', 'axes', [['d', path([[low[0], origin[1]], [high[0], origin[1]]]) + ' ' + path([[origin[0], high[1]], [origin[0], low[1]]])]]),
  ];
  const centre = Math.floor(ticks.length / 2), every = ticks.length > 7 ? 2 : 1;
  const labelled = (i) => (i < ticks.length && Math.abs(i - centre) % every === 0 ? ticks[i] : undefined);
  for (const axis of ['x', 'y']) {
    for (let i = 0; i < MAX_TICKS; i += 1) {
      const tick = labelled(i), p = f.at([tick ?? 0, tick ?? 0]);
      const at = axis === 'x' ? [['x', px(p[0])], ['y', px(low[1] + 16)]] : [['x', px(low[0] - 6)], ['y', px(p[1] + 4)]];
      marks.push(mark('text', `tick-label tick-${axis}`, `${axis}-tick-${i}`, at, tick !== undefined, tick === undefined ? '' : fixed(tick, f.decimals)));
    }
  }
  marks.push(
    mark('text', 'axis-label axis-label-x', 'x-label', [['x', px(high[0])], ['y', px(low[1] + 34)]], true, xLabel),
    mark('text', 'axis-label axis-label-y', 'y-label', [['x', px(low[0] + 4)], ['y', px(high[1] + 14)]], true, yLabel),
  );
  return marks;
}

/** An arrow from `from` to `to`: a shaft that stops at a head scaled down for short arrows. */
function arrow(cls, keys, from, to, visible) {
  let head, end = from;
  if (visible) {
    const shaft = sub(to, from), length = len(shaft);
    if (length === 0) {
      head = '';
      end = to;
    } else {
      const along = [shaft[0] / length, shaft[1] / length];
      const scale = Math.min((length * 0.6) / 11, 1);
      const base = [to[0] - along[0] * 11 * scale, to[1] - along[1] * 11 * scale];
      const across = [-along[1] * 5 * scale, along[0] * 5 * scale];
      head = [to, add(base, across), sub(base, across)].map((p) => `${px(p[0])},${px(p[1])}`).join(' ');
      end = base;
    }
  } else {
    const point = `${px(from[0])},${px(from[1])}`;
    head = `${point} ${point} ${point}`;
  }
  return [line(cls, keys[0], from, end, visible), mark('polygon', cls, keys[1], [['points', head]], visible)];
}

function armPlot(s, fraction) {
  const st = s.step, el = s.ellipse;
  const moved = fraction > 0;
  const semi = [mul(el.axes[0], el.values[0]), mul(el.axes[1], el.values[1])];
  const [major, minor] = semi.map((axis) => mul(axis, ELLIPSE_SECONDS));
  let extent = [s.elbow, s.tip, st.linear, st.exact].reduce((w, p) => Math.max(w, Math.abs(p[0]), Math.abs(p[1])), 2);
  const corner = add([Math.abs(s.tip[0]), Math.abs(s.tip[1])], [Math.hypot(major[0], minor[0]), Math.hypot(major[1], minor[1])]);
  extent = Math.max(extent, corner[0], corner[1], 0);
  const f = frame(extent);
  s.armScale = f.scale;
  const [shoulder, startElbow, startTip, elbow, tip, linear, exact, linearNow, target] =
    [[0, 0], s.elbow, s.tip, s.elbowNow, s.tipNow, st.linear, st.exact, s.linearNow, TARGET].map(f.at);
  const degenerate = el.values[1] === 0;
  let outline;
  if (degenerate) {
    outline = path([f.at(sub(s.tip, major)), f.at(add(s.tip, major))]);
  } else {
    // Two half arcs between the ends of the major axis, as the widget draws it.
    const majorPx = sub(f.at(add(s.tip, major)), startTip);
    const minorPx = sub(f.at(add(s.tip, minor)), startTip);
    const radii = `${fixed(Math.hypot(...majorPx), 2)} ${fixed(Math.hypot(...minorPx), 2)} ${fixed((Math.atan2(majorPx[1], majorPx[0]) * 180) / Math.PI, 2)} 0 1`;
    const [from, to] = [add(startTip, majorPx), sub(startTip, majorPx)];
    const at = (p) => `${fixed(p[0], 2)} ${fixed(p[1], 2)}`;
    outline = `M${at(from)} A${radii} ${at(to)} A${radii} ${at(from)} Z`;
  }
  const cross = `${path([sub(target, [8, 0]), add(target, [8, 0])])} ${path([sub(target, [0, 8]), add(target, [0, 8])])}`;
  const marks = axisMarks(f, 'x (m)', 'y (m)');
  marks.push(
    circle('mark-reach', 'reach', shoulder, 2 * f.scale),
    mark('path', 'mark-ellipse', 'ellipse', [['d', outline]]),
    line('mark-ellipse-axis', 'ellipse-major', startTip, f.at(add(s.tip, major))),
    line('mark-ellipse-axis', 'ellipse-minor', startTip, f.at(add(s.tip, minor)), !degenerate),
    line('mark-ghost', 'start-upper-link', shoulder, startElbow, moved),
    line('mark-ghost', 'start-fore-link', startElbow, startTip, moved),
    line('mark-path-linear', 'path-linear', startTip, linear),
    mark('path', 'mark-path-exact', 'path-exact', [['d', path(s.path.map(f.at))]]),
    line('mark-link', 'upper-link', shoulder, elbow),
    line('mark-link', 'fore-link', elbow, tip),
    circle('mark-joint', 'shoulder-joint', shoulder, 5),
    circle('mark-joint', 'elbow-joint', elbow, 4),
    circle('mark-start', 'start-tip', startTip, 3, moved),
    circle('mark-tip', 'tip', tip, 6),
    square('mark-exact', 'exact', exact, 3.5),
    square('mark-linear', 'linear', linear, 8),
    circle('mark-linear-now', 'linear-now', linearNow, 3.5, moved),
    // What the interactions add, all hidden while they are off.
    circle('mark-reach', 'reach-inner', shoulder, 0, false),
    circle('mark-target', 'target', target, 6, false),
    mark('path', 'mark-target', 'target-cross', [['d', cross]], false),
    ...arrow('mark-gradient', ['gradient-shaft', 'gradient-head'], f.at(s.tip), f.at(s.tip), false),
  );
  const table = [['Shoulder', [0, 0]], ['Elbow', s.elbow], ['Current tip', s.tip], ['Linear prediction', st.linear], ['Exact step', st.exact]];
  // Written once a change has settled, as the widget does.
  const description = () => {
    let text = `Arm and step positions in metres, axes from ${f.range} on both x and y. Shoulder at the origin, elbow at ${pair(s.elbow, 3)}, tip at ${pair(s.tip, 3)}. After ${fixed(s.values[4], 2)} s with the rates held, the linear prediction is at ${pair(st.linear, 3)} and the exact step at ${pair(st.exact, 3)}, ${fixed(st.error, 6)} m apart.`;
    text += degenerate
      ? ` The velocity ellipse at the tip has collapsed to a segment along ${pair(el.axes[0], 3)}: σ₁ = ${fixed(el.values[0], 3)} and σ₂ = 0 m/rad, so no rates move the tip across it.`
      : ` The velocity ellipse at the tip, J applied to every rate pair of length 1 rad/s and drawn over ${fixed(ELLIPSE_SECONDS, 1)} s, has semi-axes σ₁ = ${fixed(el.values[0], 3)} and σ₂ = ${fixed(el.values[1], 3)} m/rad, the longer along ${pair(el.axes[0], 3)}.`;
    text += ' The exact tip path runs from the tip to the exact step beside the straight dashed path of the linear prediction.';
    if (moved) {
      text += ` The arm is drawn ${fixed(s.time, 2)} s into the step, its tip at ${pair(s.tipNow, 3)} where the linear model says ${pair(s.linearNow, 3)}; the arm at the start is drawn faint.`;
    }
    return text;
  };
  return [description, marks, table.map(pointRow)];
}

function velocityPlot(s) {
  const vectors = [s.shoulder, s.elbowRate, s.velocity];
  const f = frame(vectors.reduce((w, v) => Math.max(w, Math.abs(v[0]), Math.abs(v[1])), 0));
  const marks = axisMarks(f, 'vₓ (m/s)', 'vᵧ (m/s)');
  const nullSpace = s.rank1;
  const reachable = nullSpace ? nullSpace.reachable : [0, 0];
  const widest = Math.max(Math.abs(reachable[0]), Math.abs(reachable[1]));
  const half = widest > 0 ? mul(reachable, f.half / widest) : [0, 0];
  const corner = f.at([f.half, f.half]), origin = f.at([0, 0]), delivered = f.at(s.velocity);
  marks.push(
    line('mark-reachable', 'reachable-line', f.at(mul(half, -1)), f.at(half), !!nullSpace),
    mark('text', 'plot-note plot-note-end', 'null-space-label', [['x', px(corner[0] - 6)], ['y', px(corner[1] + 16)]], !!nullSpace, nullSpace ? `Null space: q̇ ∝ ${pair(nullSpace.nullRates, 3)} rad/s` : ''),
    mark('text', 'plot-note plot-note-end', 'null-space-note', [['x', px(corner[0] - 6)], ['y', px(corner[1] + 30)]], !!nullSpace, nullSpace ? 'gives zero tip velocity' : ''),
    // A requested velocity and its shortfall: hidden while interactions are off.
    ...arrow('mark-request', ['request-shaft', 'request-head'], origin, delivered, false),
    line('mark-shortfall', 'shortfall', delivered, delivered, false),
    ...arrow('mark-shoulder', ['shoulder-shaft', 'shoulder-head'], origin, f.at(vectors[0]), drawn(vectors[0])),
    ...arrow('mark-elbow', ['elbow-shaft', 'elbow-head'], origin, f.at(vectors[1]), drawn(vectors[1])),
    ...arrow('mark-sum', ['sum-shaft', 'sum-head'], origin, f.at(vectors[2]), drawn(vectors[2])),
    circle('mark-origin', 'origin', origin, 2.5),
  );
  const describe = (v) => (drawn(v) ? `${pair(v, 3)} m/s` : `${pair(v, 3)} m/s (zero, no arrow)`);
  const table = [['Shoulder contribution', vectors[0]], ['Elbow contribution', vectors[1]], ['Sum: tip velocity', vectors[2]]];
  // Written once a change has settled, as the widget does.
  const description = () => {
    let text = `Velocity contributions in metres per second, axes from ${f.range} on both vₓ and vᵧ. Shoulder contribution ${describe(vectors[0])}, elbow contribution ${describe(vectors[1])}, their sum, the tip velocity, ${describe(vectors[2])}; speed ${fixed(len(s.velocity), 3)} m/s.`;
    if (nullSpace) {
      text += ` At this singular pose every tip velocity lies on the dashed line along ${pair(nullSpace.reachable, 3)}; the null-space rates ${pair(nullSpace.nullRates, 3)} rad/s, and any multiple of them, give zero velocity.`;
    }
    return text;
  };
  return [description, marks, table.map(pointRow)];
}

/** Log-log axes: Δt from 10⁻³ to 1 s, whole decades of error fitted to the data. */
function logFrame(values) {
  let low = Infinity, high = 0;
  for (const v of values) if (v >= FLOOR && Number.isFinite(v)) { low = Math.min(low, v); high = Math.max(high, v); }
  let [yLow, yHigh] = high > 0 ? [decadeAtOrBelow(low), decadeAtOrAbove(high)] : [-4, 0];
  yLow = Math.max(Math.min(yLow, yHigh - 4), yHigh - 12, decadeAtOrBelow(FLOOR));
  yHigh = Math.max(yHigh, yLow + 1);
  const at = (p) => [LEFT + ((p[0] + 3) / 3) * INNER, TOP + ((yHigh - p[1]) / (yHigh - yLow)) * INNER];
  const point = (x, y) => at([Math.log10(x), Math.max(log10Or(y, yLow), yLow)]);
  return { yLow, yHigh, at, point };
}

function logAxisMarks(f, xLabel, yLabel) {
  const topLeft = f.at([-3, f.yHigh]), bottomRight = f.at([0, f.yLow]);
  const grid = [];
  for (let d = -3; d <= 0; d += 1) grid.push(path([[f.at([d, 0])[0], topLeft[1]], [f.at([d, 0])[0], bottomRight[1]]]));
  for (let d = f.yLow; d <= f.yHigh; d += 1) grid.push(path([[topLeft[0], f.at([0, d])[1]], [bottomRight[0], f.at([0, d])[1]]]));
  const marks = [
    mark('rect', 'plot-frame', 'frame', [['x', px(topLeft[0])], ['y', px(topLeft[1])], ['width', px(INNER)], ['height', px(INNER)]]),
    mark('path', 'plot-grid', 'grid', [['d', grid.join(' ')]]),
  ];
  for (let i = 0; i < 4; i += 1) {
    const decade = -3 + i, shown = decade <= 0;
    marks.push(mark('text', 'tick-label tick-x', `x-tick-${i}`, [['x', px(f.at([Math.min(decade, 0), 0])[0])], ['y', px(bottomRight[1] + 16)]], shown, shown ? decimalPowerOfTen(decade) : ''));
  }
  const every = f.yHigh - f.yLow > 7 ? 2 : 1;
  for (let i = 0; i <= 12; i += 1) {
    const decade = f.yHigh - i, shown = decade >= f.yLow && i % every === 0;
    marks.push(mark('text', 'tick-label tick-y', `y-tick-${i}`, [['x', px(topLeft[0] - 6)], ['y', px(f.at([0, Math.max(decade, f.yLow)])[1] + 4)]], shown, shown ? powerOfTen(decade) : ''));
  }
  marks.push(
    mark('text', 'axis-label axis-label-x', 'x-label', [['x', px(bottomRight[0])], ['y', px(bottomRight[1] + 34)]], true, xLabel),
    mark('text', 'axis-label axis-label-y', 'y-label', [['x', px(topLeft[0] + 4)], ['y', px(topLeft[1] + 14)]], true, yLabel),
  );
  return [marks, topLeft, bottomRight];
}

function convergencePlot(s) {
  const dt = s.values[4], error = s.step.error;
  const f = logFrame([...s.samples.map((x) => x[1]), error]);
  const hasCurve = s.samples.some((x) => x[1] >= FLOOR);
  const currentShown = dt >= 1e-3 && dt <= 1 && error >= FLOOR;
  const anchor = currentShown ? [dt, error] : s.samples.find((x) => x[1] >= FLOOR);
  let reference = null;
  if (anchor) {
    const x0 = log10Or(anchor[0], -3), y0 = log10Or(anchor[1], f.yLow);
    const yAt = (x) => y0 + 2 * (x - x0), xAt = (y) => x0 + (y - y0) / 2;
    let start = -3, end = 0;
    if (yAt(start) < f.yLow) start = xAt(f.yLow);
    if (yAt(end) > f.yHigh) end = xAt(f.yHigh);
    if (start < end) reference = path([f.at([start, yAt(start)]), f.at([end, yAt(end)])]);
  }
  const current = f.point(Math.max(dt, 1e-3), Math.max(error, FLOOR));
  const [marks, topLeft, bottomRight] = logAxisMarks(f, 'Δt (s)', 'error (m)');
  const centre = [(topLeft[0] + bottomRight[0]) / 2, (topLeft[1] + bottomRight[1]) / 2];
  const note = hasCurve ? '' : s.slope === 'none: rates are zero' ? 'Zero rates: no error at any Δt' : 'The linear step is exact here';
  marks.push(
    mark('path', 'mark-reference', 'reference', [['d', reference ?? '']], reference !== null),
    mark('path', 'mark-curve', 'curve', [['d', path(s.samples.map(([x, y]) => f.point(x, y)))]], hasCurve),
    circle('mark-current', 'current', current, 5, currentShown),
    mark('text', 'plot-note plot-note-end', 'slope-note', [['x', px(bottomRight[0] - 6)], ['y', px(bottomRight[1] - 8)]], true, `slope at Δt = ${fixed(dt, 2)} s: ${s.slope}`),
    mark('text', 'plot-note plot-note-centre', 'note', [['x', px(centre[0])], ['y', px(centre[1])]], !hasCurve, note),
  );
  const errorText = (e) => (e >= 1e-4 ? fixed(e, 6) : scientific(e, 2));
  // The decades, then the current step, read off the same curve.
  const table = [0.001, 0.01, 0.1, 1].map((at) => {
    let nearest = s.samples[0];
    for (const sample of s.samples) if (Math.abs(sample[0] - at) < Math.abs(nearest[0] - at)) nearest = sample;
    return [fixed(at, 3), errorText(nearest[1])];
  });
  table.push([`${fixed(dt, 2)} (current)`, errorText(error)]);
  // Written once a change has settled, as the widget does.
  const description = () => {
    const axes = `Step error against step duration on log-log axes: Δt from 0.001 to 1 s, error from ${powerOfTen(f.yLow)} to ${powerOfTen(f.yHigh)} m.`;
    if (!hasCurve) {
      const why = s.slope === 'none: rates are zero'
        ? 'Both rates are zero, so the joints do not move and the error is zero at every Δt; there is no curve to draw.'
        : `The joints move, but the linear prediction stays within ${powerOfTen(-12)} m of the exact step at every Δt, so there is no curve to draw.`;
      return `${axes} ${why}`;
    }
    const span = `The error grows from ${errorText(s.samples[0][1])} m at 0.001 s to ${errorText(s.samples[30][1])} m at 1 s.`;
    let currentText;
    if (currentShown) {
      const slope = s.slopeValue !== undefined && s.slopeValue !== null
        ? `the local slope is ${s.slope}; at a slope of 2, halving Δt quarters the error`
        : `the local slope is ${s.slope}`;
      currentText = `At the current Δt = ${fixed(dt, 2)} s the error is ${errorText(error)} m and ${slope}. A wide band of slope 2 passes through the current point.`;
    } else {
      currentText = `The current Δt = ${fixed(dt, 2)} s is off the axis, so no point is marked; the band of slope 2 starts from the curve at 0.001 s.`;
    }
    return `${axes} ${span} ${currentText}`;
  };
  return [description, marks, table];
}

// The close-up of the step's end, as the widget's `view::plot::detail` draws it.
const AREA = [[LEFT, TOP], [LEFT + INNER, TOP + INNER]];
const MIDDLE = [LEFT + INNER / 2, TOP + INNER / 2];

function measuredText(metres) {
  if (metres < 1e-3) return `${fixed(metres * 1e6, 1)} µm`;
  if (metres < 1) return `${fixed(metres * 1e3, 3)} mm`;
  return `${fixed(metres, 3)} m`;
}

function roundLengthText(metres) {
  const up = metres * (1 + 1e-9);
  if (up < 1e-3) return `${fixed(metres * 1e6, 0)} µm`;
  if (up < 1) return `${fixed(metres * 1e3, 0)} mm`;
  return `${fixed(metres, 0)} m`;
}

function detailFrame(linear, exact, gap) {
  const usable = Number.isFinite(gap) && gap > 1e-6;
  const g = usable ? gap : 1e-6;
  const centre = usable ? [(linear[0] + exact[0]) / 2, (linear[1] + exact[1]) / 2] : linear;
  const width = niceAtLeast(g * 2.5, [1, 2, 5]);
  const mantissa = width / 10 ** Math.floor(Math.log10(width) + 1e-9);
  const scaleBar = Math.abs(mantissa - 2) < 1e-6 ? width / 4 : width / 5;
  const scale = INNER / width;
  const at = (p) => [MIDDLE[0] + (p[0] - centre[0]) * scale, MIDDLE[1] + (centre[1] - p[1]) * scale];
  return { centre, width, scaleBar, scale, at };
}

function clipSegment(from, to) {
  const delta = sub(to, from);
  let enter = 0, leave = 1;
  for (const [towards, room] of [
    [-delta[0], from[0] - AREA[0][0]], [delta[0], AREA[1][0] - from[0]],
    [-delta[1], from[1] - AREA[0][1]], [delta[1], AREA[1][1] - from[1]],
  ]) {
    if (towards === 0) {
      if (room < 0) return null;
    } else {
      const t = room / towards;
      if (towards < 0) enter = Math.max(enter, t);
      else leave = Math.min(leave, t);
    }
  }
  return enter <= leave ? [add(from, mul(delta, enter)), add(from, mul(delta, leave))] : null;
}

function clippedPolyline(points) {
  const parts = [];
  let pen = null;
  for (let i = 0; i + 1 < points.length; i += 1) {
    const clipped = clipSegment(points[i], points[i + 1]);
    if (clipped) {
      const [start, end] = clipped;
      if (!pen || pen[0] !== start[0] || pen[1] !== start[1]) parts.push(`M${px(start[0])} ${px(start[1])}`);
      parts.push(`L${px(end[0])} ${px(end[1])}`);
      pen = end;
    } else {
      pen = null;
    }
  }
  return parts.join(' ');
}

const normalisedOr = (v, fallback) => {
  const rcp = 1 / len(v);
  return Number.isFinite(rcp) && rcp > 0 ? mul(v, rcp) : fallback;
};
const inside = (p, margin) => Number.isFinite(p[0]) && Number.isFinite(p[1])
  && p[0] >= AREA[0][0] + margin && p[0] <= AREA[1][0] - margin && p[1] >= AREA[0][1] + margin && p[1] <= AREA[1][1] - margin;
const clampLabel = (p) => [Math.min(Math.max(p[0], AREA[0][0] + 44), AREA[1][0] - 44), Math.min(Math.max(p[1], AREA[0][1] + 14), AREA[1][1] - 6)];
const textMark = (cls, key, at, visible, text) => mark('text', cls, key, [['x', px(at[0])], ['y', px(at[1])]], visible, text);

function detailPlot(s) {
  const st = s.step, dt = s.values[4];
  const f = detailFrame(st.linear, st.exact, st.error);
  let nothing = null;
  if (dt === 0) nothing = 'step';
  else if (s.rate1 === 0 && s.rate2 === 0) nothing = 'rates';
  else if (!(Number.isFinite(st.error) && st.error > 1e-6)) nothing = 'tiny';
  const shown = nothing === null;
  const [tip, linear, exact] = [s.tip, st.linear, st.exact].map(f.at);
  const tipInside = inside(tip, 6);
  const moves = len(sub(s.tip, st.linear)) > 1e-12;
  const pointing = shown && !tipInside;
  const gapDirection = normalisedOr(sub(exact, linear), [1, 0]);
  let across = perp(gapDirection);
  if (dot(across, sub(tip, linear)) > 0) across = mul(across, -1);
  const gapLabelAt = clampLabel(add(add(mul(add(linear, exact), 0.5), mul(across, 16)), [0, 4]));
  const towardTip = normalisedOr(sub(tip, MIDDLE), [1, 0]);
  const half = INNER / 2;
  const along = (c) => (Math.abs(c) < 1e-12 ? Infinity : half / Math.abs(c));
  const edge = Math.min(along(towardTip[0]), along(towardTip[1]));
  let beside = perp(towardTip);
  if (dot(beside, sub(exact, linear)) > 0) beside = mul(beside, -1);
  const offset = Math.max(Math.max(dot(beside, sub(linear, MIDDLE)), dot(beside, sub(exact, MIDDLE))), 0) + 18;
  const keepInside = (p) => [Math.min(Math.max(p[0], AREA[0][0] + 6), AREA[1][0] - 6), Math.min(Math.max(p[1], AREA[0][1] + 6), AREA[1][1] - 6)];
  const pointerEnd = keepInside(add(add(MIDDLE, mul(towardTip, edge - 10)), mul(beside, offset)));
  const pointerStart = keepInside(add(add(MIDDLE, mul(towardTip, edge - 52)), mul(beside, offset)));
  const pointerLabelAt = clampLabel(add(sub(pointerStart, mul(towardTip, 12)), [0, 4]));
  const barPx = f.scaleBar * f.scale;
  const barLeft = [AREA[0][0] + 12, AREA[1][1] - 14];
  const barRight = add(barLeft, [barPx, 0]);
  const seg = (a, b) => `M${px(a[0])} ${px(a[1])} L${px(b[0])} ${px(b[1])}`;
  const bar = [seg(sub(barLeft, [0, 4]), add(barLeft, [0, 4])), seg(barLeft, barRight), seg(sub(barRight, [0, 4]), add(barRight, [0, 4]))].join(' ');
  const magnification = f.scale / s.armScale;
  const notes = {
    step: ['Δt = 0 s: the step has not begun,', 'so there is nothing to magnify'],
    rates: ['Both rates are zero: the tip stays put,', 'so there is nothing to magnify'],
    tiny: ['The step error is 1 µm or less:', 'linear and exact agree, nothing to magnify'],
  };
  const [note, noteDetail] = notes[nothing] ?? ['', ''];
  // The first line of each direction, then relative moves of one spacing each.
  const grid = [];
  const spacing = px(f.scaleBar * f.scale), inner = px(INNER);
  for (const axis of [0, 1]) {
    const first = Math.ceil((f.centre[axis] - f.width / 2) / f.scaleBar);
    const last = Math.floor((f.centre[axis] + f.width / 2) / f.scaleBar);
    const world = f.centre.slice();
    world[axis] = first * f.scaleBar;
    const at = f.at(world);
    for (let index = first; index <= Math.min(last, first + 12); index += 1) {
      if (axis === 0) grid.push(index === first ? `M${px(at[0])} ${px(AREA[0][1])}v${inner}` : `m${spacing} -${inner}v${inner}`);
      else grid.push(index === first ? `M${px(AREA[0][0])} ${px(at[1])}h${inner}` : `m-${inner} -${spacing}h${inner}`);
    }
  }
  const linearPath = clipSegment(tip, linear);
  const marks = [
    mark('rect', 'plot-frame', 'frame', [['x', px(AREA[0][0])], ['y', px(AREA[0][1])], ['width', px(INNER)], ['height', px(INNER)]]),
    mark('path', 'plot-grid', 'grid', [['d', grid.join(' ')]], shown),
    mark('path', 'mark-path-exact', 'path-exact', [['d', shown ? clippedPolyline(s.path.map(f.at)) : '']], shown),
    line('mark-path-linear', 'path-linear', ...(linearPath ?? [[0, 0], [0, 0]]), shown && moves && linearPath !== null),
    line('mark-gap', 'gap', linear, exact, shown),
    circle('mark-tip', 'tip', tip, 6, shown && tipInside),
    mark('rect', 'mark-exact', 'exact', [['x', px(exact[0] - 3.5)], ['y', px(exact[1] - 3.5)], ['width', px(7)], ['height', px(7)]], shown),
    mark('rect', 'mark-linear', 'linear', [['x', px(linear[0] - 8)], ['y', px(linear[1] - 8)], ['width', px(16)], ['height', px(16)]], shown),
    textMark('plot-note plot-note-centre', 'gap-label', gapLabelAt, shown, `error ${measuredText(st.error)}`),
    ...arrow('mark-pointer', ['pointer-shaft', 'pointer-head'], pointerStart, pointerEnd, pointing),
    textMark('plot-note plot-note-centre', 'pointer-label', pointerLabelAt, pointing, `tip ${measuredText(len(sub(s.tip, st.exact)))} away`),
    mark('path', 'mark-scale', 'scale-bar', [['d', bar]], shown),
    textMark('plot-note plot-note-centre', 'scale-label', [(barLeft[0] + barRight[0]) / 2, barLeft[1] - 8], shown, roundLengthText(f.scaleBar)),
    textMark('plot-note plot-note-end', 'magnification', [AREA[1][0] - 6, AREA[0][1] + 16], shown, `magnified ×${fixed(magnification, 0)}`),
    textMark('plot-note plot-note-centre', 'note', [MIDDLE[0], MIDDLE[1] - 4], !shown, note),
    textMark('plot-note plot-note-centre', 'note-detail', [MIDDLE[0], MIDDLE[1] + 12], !shown, noteDetail),
  ];
  const table = [['Current tip', s.tip], ['Linear prediction', st.linear], ['Exact step', st.exact], ['Centre of the close-up', f.centre]]
    .map(([label, p]) => [label, fixed(p[0], 6), fixed(p[1], 6)]);
  // Written once a change has settled, as the widget does.
  const description = () => {
    const opening = 'Close-up of the end of the step';
    let text;
    if (nothing === 'step') {
      text = `${opening}: with Δt = 0 s the step has not begun, so the linear prediction and the exact step both sit on the tip at ${pair(s.tip, 3)} and there is nothing to magnify.`;
    } else if (nothing === 'rates') {
      text = `${opening}: both rates are zero, so the tip stays at ${pair(s.tip, 3)} and the linear prediction is exact; there is nothing to magnify.`;
    } else if (nothing === 'tiny') {
      text = `${opening}: the step error is ${fixed(st.error * 1e6, 3)} µm, no more than 1 µm, so the linear prediction and the exact step at ${pair(st.exact, 3)} are one point at any useful magnification; there is nothing to magnify.`;
    } else {
      text = `${opening}, ${roundLengthText(f.width)} across and ${fixed(magnification, 0)} times the arm plot's scale, centred between the linear prediction at ${pair(st.linear, 3)} and the exact step at ${pair(st.exact, 3)}. The gap between them is the step error, ${measuredText(st.error)} (${fixed(st.error, 6)} m); the scale bar is ${roundLengthText(f.scaleBar)}. The exact tip path comes in as a solid curve${moves ? ' and the linear path as a dashed line' : ''}.`;
      const linearMove = len(sub(s.tip, st.linear));
      const toExact = len(sub(s.tip, st.exact));
      if (linearMove <= 1e-12) {
        text += ` The tip starts with zero velocity, so the linear prediction is the current tip itself; the exact step still moves it ${measuredText(toExact)}.`;
      } else if (linearMove < st.error / 4) {
        text += ` The tip starts almost at rest: the linear prediction is only ${measuredText(linearMove)} from it, less than a quarter of the error, while the exact step moves it ${measuredText(toExact)}.`;
      } else if (toExact < st.error / 4) {
        text += ` The exact step comes back almost to where the tip started, ${measuredText(toExact)} from it and less than a quarter of the error, while the linear prediction runs on.`;
      } else if (tipInside) {
        text += ` The current tip, where the step starts, is inside the close-up, ${measuredText(toExact)} from the exact step.`;
      } else {
        text += ` The current tip, where the step starts, is ${measuredText(toExact)} away, outside the close-up; an arrow at the edge points toward it.`;
      }
      const drift = len(s.tip) - len(st.exact);
      if (drift > 1e-6) text += ` The exact step ends ${measuredText(drift)} nearer the shoulder than the tip started.`;
    }
    return text;
  };
  return [description, marks, table];
}

const scenes = (s, fraction) => [armPlot(s, fraction), velocityPlot(s), convergencePlot(s), detailPlot(s)];

// ---------------------------------------------------------------- the element

class BaselineArm extends HTMLElement {
  connectedCallback() {
    if (this.shadowRoot) return;
    const root = this.attachShadow({ mode: 'open' });
    for (const path of ['../css/marks.css', '../css/widget.css']) {
      const link = this.ownerDocument.createElement('link');
      link.rel = 'stylesheet';
      link.href = new URL(path, import.meta.url).href;
      root.append(link);
    }
    const template = this.ownerDocument.createElement('template');
    template.innerHTML = markup;
    root.append(template.content);
    this.values = DEFAULTS.slice();
    this.fraction = 0;
    this.texts = [];
    this.cache = [];
    this.announced = '';
    this.pending = '';
    this.shownTime = '';
    this.find(root.querySelector('.widget'));
    this.listen();
    // The rendered markup shows the default state: what the first update would write is there.
    this.apply(analyse(this.values, 0), true);
  }

  find(widget) {
    const all = (selector) => [...widget.querySelectorAll(selector)];
    this.notice = widget.querySelector('.notice');
    this.sliders = all('input.slider');
    this.numbers = all('input.number');
    this.presetButtons = PRESETS.map(([key]) => widget.querySelector(`button[data-preset="${key}"]`));
    this.reset = widget.querySelector('button[data-preset="reset"]');
    this.nodes = [...all('table.jacobian td[data-cell]'), ...all('span[data-readout]'), widget.querySelector('.status'),
      ...PLOTS.map((plot) => widget.querySelector(`#description-${plot}`)),
      ...PLOTS.flatMap((plot) => all(`table.plot-data-${plot} tbody [data-plot-cell]`))];
    this.marks = PLOTS.map((plot) => all(`svg.plot-${plot} [data-key]`));
    this.live = widget.querySelector('[data-role="announcement"]');
    this.scrub = widget.querySelector('.motion-scrub');
    this.time = widget.querySelector('.motion-time');
    this.play = widget.querySelector('.motion-play');
  }

  listen() {
    CONTROLS.forEach((c, index) => {
      const slider = this.sliders[index], number = this.numbers[index];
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
    });
    PRESETS.forEach(([, values], index) => {
      this.presetButtons[index].addEventListener('click', () => this.setAll(values, true));
    });
    this.reset.addEventListener('click', () => this.setAll(DEFAULTS, true));
    this.scrub.addEventListener('input', () => {
      this.playing = false;
      this.fraction = Math.min(Math.max(this.scrub.valueAsNumber || 0, 0), 1);
      this.render(false);
    });
    this.play.addEventListener('click', () => {
      this.playing = !this.playing;
      this.play.textContent = this.playing ? 'Pause' : 'Play';
      const from = this.fraction >= 1 ? 0 : this.fraction;
      let started;
      const tick = (now) => {
        if (!this.playing) return;
        started ??= now;
        this.fraction = Math.min(from + (now - started) / 2000, 1);
        this.scrub.value = String(this.fraction);
        this.render(false);
        if (this.fraction < 1) requestAnimationFrame(tick);
        else { this.playing = false; this.play.textContent = 'Play'; }
      };
      if (this.playing) requestAnimationFrame(tick);
    });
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

  /** Computes the state and writes what changed; then, like the widget, schedules the
   * live-region announcement and tells the page about a reader's change. */
  render(fromReader) {
    this.apply(analyse(this.values, this.fraction));
    clearTimeout(this.timer);
    this.timer = setTimeout(() => {
      this.describe();
      if (this.pending !== this.announced) {
        this.live.textContent = this.pending;
        this.announced = this.pending;
      }
    }, 700);
    if (fromReader) {
      this.dispatchEvent(new CustomEvent('change', { bubbles: true, composed: true, detail: this.state }));
    }
  }

  /** Brings the plots' descriptions up to date with the last update. */
  describe() {
    const { at, of } = this.descriptions;
    of.forEach((description, p) => {
      const text = description();
      if (this.texts[at + p] !== text) {
        this.nodes[at + p].textContent = text;
        this.texts[at + p] = text;
      }
    });
  }

  /** Writes what changed since the last update; `primed` only records what is on the page. */
  apply(s, primed = false) {
    const plots = scenes(s, this.fraction);
    const readouts = readoutTexts(s);
    // The descriptions wait for the change to settle (see `describe`), except in markup.
    const texts = [
      fixed(s.col0[0], 3), fixed(s.col1[0], 3), fixed(s.col0[1], 3), fixed(s.col1[1], 3),
      ...readouts, statusSentence(s), ...plots.map(([description]) => (primed ? description() : undefined)),
      ...plots.flatMap(([, , table]) => table.flat()),
    ];
    this.descriptions = { at: 4 + readouts.length + 1, of: plots.map(([description]) => description) };
    texts.forEach((text, index) => {
      if (text !== undefined && this.texts[index] !== text) {
        if (!primed) this.nodes[index].textContent = text;
        this.texts[index] = text;
      }
    });
    plots.forEach(([, marks], p) => {
      const cache = (this.cache[p] ??= []);
      marks.forEach((m, index) => {
        const element = this.marks[p][index];
        const last = (cache[index] ??= { values: [], text: '', visible: undefined });
        // An attribute never written counts as empty, as in the widget.
        m.attrs.forEach(([name, value], a) => {
          if ((last.values[a] ?? '') !== value) {
            if (!primed) element.setAttribute(name, value);
            last.values[a] = value;
          }
        });
        if (last.text !== m.text) {
          if (!primed) element.textContent = m.text;
          last.text = m.text;
        }
        if (last.visible !== m.visible) {
          if (!primed) {
            if (m.visible) element.removeAttribute('visibility');
            else element.setAttribute('visibility', 'hidden');
          }
          last.visible = m.visible;
        }
      });
    });
    if (primed) {
      this.shownTime = `${fixed(0, 2)} s of ${fixed(s.values[4], 2)} s`;
      this.pending = this.announced;
      return;
    }
    const matching = PRESETS.find(([, values]) => values.every((v, i) => v === this.values[i]));
    this.presetButtons.forEach((button, index) => {
      button.setAttribute('aria-pressed', matching === PRESETS[index] ? 'true' : 'false');
    });
    this.pending = `Tip velocity ${pair(s.velocity, 3)} metres per second, speed ${fixed(len(s.velocity), 3)}, rank ${s.rank1 ? '1 of 2' : '2 of 2'}.`;
    const [now, duration] = [fixed(this.fraction * s.values[4], 2), fixed(s.values[4], 2)];
    const time = `${now} s of ${duration} s`;
    if (time !== this.shownTime) {
      this.time.textContent = time;
      this.scrub.setAttribute('aria-valuetext', `${now} seconds of ${duration} seconds`);
      this.shownTime = time;
    }
  }
}

customElements.define('baseline-arm', BaselineArm);
