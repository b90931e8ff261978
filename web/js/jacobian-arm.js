/**
 * @file Loads the experiment's WebAssembly module and defines the `<jacobian-arm>` element.
 * Everything it shows is computed, worded and formatted in Rust; this file connects the
 * element's life cycle and events to the module, and applies the edits it returns.
 *
 * The widget's markup arrives already rendered: in a declarative shadow root on the site's own
 * pages, or from the build's template for elements a page adds itself. The module takes it over
 * in place, finding each element that changes by its `data-slot` number.
 *
 * The module comes in two builds, full and light (see `moduleFor`); each is fetched and
 * compiled at most once per page. Each element gets its own instance, so a fault in one
 * experiment cannot stop another.
 *
 * The block between the `standalone` markers is swapped by the build for inlined module bytes
 * and styles in jacobian-arm-standalone.html.
 */
// standalone: begin
// The site this script belongs to, where the share controls' links point.
const siteUrl = new URL('../', import.meta.url).href;

// The two builds of the module, by file stem in pkg/: the full one, and a lighter one without
// the interactions and the lesson page's wiring. The build adds a hash of each module's files to
// its stem, so this script always loads the glue and the module it was built with.
const MODULES = /* module-files */ { full: 'jacobian_arm', light: 'jacobian_arm_light' };

/** @param {'full' | 'light'} name @returns {string} the address of that module's bindings */
const glueUrl = (name) => new URL(`../pkg/${MODULES[name]}.js`, import.meta.url).href;

/**
 * @param {'full' | 'light'} name
 * @returns {Promise<WebAssembly.Module>} that module, compiled once for the page
 */
async function compileModule(name) {
  const wasmUrl = new URL(`../pkg/${MODULES[name]}_bg.wasm`, import.meta.url);
  try {
    return await WebAssembly.compileStreaming(fetch(wasmUrl));
  } catch {
    // Servers that do not send application/wasm still get a working widget.
    const response = await fetch(wasmUrl);
    return WebAssembly.compile(await response.arrayBuffer());
  }
}

/**
 * The bindings for one more instance of a module: a fresh copy of its glue, so each copy holds
 * its own instance.
 * @param {'full' | 'light'} name
 * @param {number} index
 */
function loadGlue(name, index) {
  const url = glueUrl(name);
  return import(index === 0 ? url : `${url}?instance=${index}`);
}

/**
 * The module the page asks for by preloading its bindings, if any. The lesson page preloads the
 * full one, so that its widgets share one download.
 * @returns {'full' | 'light' | undefined}
 */
function preloadedModule() {
  const preloads = [...document.querySelectorAll('link[rel="modulepreload"]')].map((link) => link.href);
  return Object.keys(MODULES).find((name) => preloads.includes(glueUrl(name)));
}

/** @type {Promise<string> | undefined} */
let template;

/** @returns {Promise<string>} the build's markup for an element without a rendered root */
function templateMarkup() {
  template ??= fetch(new URL('widget-template.html', import.meta.url)).then((response) => {
    if (!response.ok) throw new Error(`the widget's template answered ${response.status}`);
    return response.text();
  });
  return template;
}

/**
 * Links the widget's stylesheets into a shadow root about to be filled from the template, after
 * what the root shows now, and waits for them.
 * @param {ShadowRoot} root
 * @returns {Promise<Node[]>} the links, once each has loaded or failed
 */
async function shadowRootStyles(root) {
  const links = ['../css/marks.css', '../css/widget.css'].map((path) => {
    const link = root.ownerDocument.createElement('link');
    link.rel = 'stylesheet';
    link.href = new URL(path, import.meta.url).href;
    return link;
  });
  // A link loads only in a connected tree: for an element removed meanwhile, once it is back.
  const settled = links.map(
    (link) =>
      new Promise((resolve) => {
        link.addEventListener('load', resolve, { once: true });
        link.addEventListener('error', resolve, { once: true });
      }),
  );
  root.append(...links);
  await Promise.all(settled);
  return links;
}
// standalone: end

// Both lists are written by the build from the view model's key registry.
const OBSERVED_ATTRIBUTES = /* observed-attributes */ [];
const STATE_KEYS = /* state-keys */ [];

// What the module asks for after an event or an update (experiment::Effects).
const RENDER = 1;
const PREVENT_DEFAULT = 2;
const CAPTURE = 4;
const ANNOUNCE_LATER = 8;
const CHANGE = 16;
const COPY = 32;
const SELECT = 64;
const WARN = 128;

const pageModule = preloadedModule();
/** @type {{full?: Promise<WebAssembly.Module>, light?: Promise<WebAssembly.Module>}} */
const compiled = {};
const instances = { full: 0, light: 0 };

/**
 * Compiles a module once. The page's own module starts as soon as this script runs, while the
 * page is still being parsed.
 * @param {'full' | 'light'} name
 */
function compiledModule(name) {
  if (!compiled[name]) {
    compiled[name] = compileModule(name);
    // Reported by the element that awaits it; not an unhandled rejection meanwhile.
    compiled[name].catch(() => {});
  }
  return compiled[name];
}
if (pageModule) compiledModule(pageModule);

/**
 * The module an element needs: the light one has everything but the interactions, which an
 * element asks for with `interactions`. A page that preloads one module gets it for every
 * element.
 * @param {HTMLElement} element
 * @returns {'full' | 'light'}
 */
function moduleFor(element) {
  if (pageModule === 'full') return 'full';
  const interactions = (element.getAttribute('interactions') ?? '').trim();
  return interactions === '' || interactions === 'none' ? 'light' : 'full';
}

/**
 * @param {'full' | 'light'} name
 * @returns {Promise<object>} initialised bindings of a new instance of that module
 */
async function instantiate(name) {
  // Awaited together, so a module that fails to compile is reported at once rather than as an
  // unhandled rejection while the bindings still load.
  const [glue, module] = await Promise.all([loadGlue(name, instances[name]++), compiledModule(name)]);
  await glue.default({ module_or_path: module });
  return glue;
}

/**
 * True when the element's state will differ from what its markup shows: state attributes on a
 * template, or a state in the page's URL.
 * @param {HTMLElement} element
 * @param {boolean} fromTemplate
 */
function stateDiffers(element, fromTemplate) {
  if (fromTemplate && STATE_KEYS.some((key) => element.hasAttribute(key))) return true;
  if (!element.hasAttribute('url-state')) return false;
  const keys = new URLSearchParams(location.search);
  return STATE_KEYS.some((key) => keys.has(key));
}

/**
 * Applies one update's packed edits: records joined by U+0001, each the slot, the operation and
 * the value joined by U+0002 (see experiment::view::writer).
 * @param {Element[]} nodes the elements by slot
 * @param {string} packed
 */
function applyEdits(nodes, packed) {
  for (const record of packed.split('\x01')) {
    const first = record.indexOf('\x02');
    const second = record.indexOf('\x02', first + 1);
    const node = nodes[+record.slice(0, first)];
    if (!node) continue;
    const operation = record.slice(first + 1, second);
    const value = record.slice(second + 1);
    const name = operation.slice(1);
    switch (operation[0]) {
      case 't':
        node.textContent = value;
        break;
      case 'v':
        node.value = value;
        break;
      case 'a':
        node.setAttribute(name, value);
        break;
      case 'r':
        node.removeAttribute(name);
        break;
      case 's':
        node.style.setProperty(name, value);
        break;
    }
  }
}

/**
 * Resolves once the parser has finished with `element` and everything in it: when the document
 * is parsed, or as soon as something follows the element.
 * @param {HTMLElement} element
 * @returns {Promise<void>}
 */
function whenParsed(element) {
  if (document.readyState !== 'loading' || element.nextSibling) return Promise.resolve();
  return new Promise((resolve) => {
    const done = () => {
      observer.disconnect();
      document.removeEventListener('DOMContentLoaded', done);
      resolve();
    };
    const observer = new MutationObserver(() => {
      if (element.nextSibling) done();
    });
    observer.observe(element.parentNode ?? document, { childList: true });
    document.addEventListener('DOMContentLoaded', done);
  });
}

/**
 * @param {Element | null} element
 * @returns {number} the slot of the element or of the nearest ancestor that has one, or -1;
 *   kept on the element, since a slider fires its input events by the hundred
 */
function slotOf(element) {
  if (!element) return -1;
  element.jacobianArmSlot ??= +(element.closest('[data-slot]')?.getAttribute('data-slot') ?? -1);
  return element.jacobianArmSlot;
}

/**
 * The experiment as a custom element. Its markup shows as soon as the page does; the module
 * makes it live.
 */
class JacobianArm extends HTMLElement {
  static observedAttributes = OBSERVED_ATTRIBUTES;

  constructor() {
    super();
    /** Resolves when the widget answers input; rejects if it cannot start. */
    this.ready = new Promise((resolve, reject) => {
      this.resolveReady = resolve;
      this.rejectReady = reject;
    });
    this.ready.catch(() => {});
  }

  /** @returns {void} */
  connectedCallback() {
    if (this.widget || this.starting) return;
    this.starting = true;
    // The parser may still be streaming this element's rendered shadow root into it.
    whenParsed(this).then(() => {
      const existing = this.shadowRoot;
      const fromTemplate = !existing || !existing.querySelector('[data-slot]');
      const root = existing ?? this.attachShadow({ mode: 'open' });
      if (stateDiffers(this, fromTemplate)) this.setAttribute('data-pending', '');
      const filled = fromTemplate ? this.fill(root) : Promise.resolve();
      // A microtask later, so that attributes set just after the element was added count.
      queueMicrotask(() => {
        this.start(root, filled, moduleFor(this)).catch((error) => this.fail(root, error));
      });
    });
  }

  /**
   * Fills an empty shadow root from the build's template.
   * @param {ShadowRoot} root
   */
  async fill(root) {
    const markup = await templateMarkup();
    const holder = document.createElement('template');
    holder.innerHTML = markup;
    // widget.css holds the rule that hides a widget whose state is pending, so the markup goes
    // in only once the stylesheets apply; until then the root keeps what it shows (nothing, or
    // the widget being upgraded), so the page does not jump either.
    const styles = await shadowRootStyles(root);
    for (const node of [...root.childNodes]) if (!styles.includes(node)) node.remove();
    root.append(holder.content);
  }

  /**
   * @param {ShadowRoot} root
   * @param {Promise<void>} filled
   * @param {'full' | 'light'} name
   */
  async start(root, filled, name) {
    // Both settle before a failure is handled: the markup must be in place to be marked inert.
    const [loaded, markup] = await Promise.allSettled([instantiate(name), filled]);
    if (markup.status === 'rejected') throw markup.reason;
    if (loaded.status === 'rejected') throw loaded.reason;
    const glue = loaded.value;
    // `interactions` set after the element was added still counts, up to the moment the widget
    // is built: then it needs the other module.
    const wanted = moduleFor(this);
    if (wanted !== name) return this.start(root, filled, wanted);
    this.starting = false;
    if (!this.isConnected || this.widget) return;
    this.moduleName = name;
    /** @type {Element[]} */
    const nodes = [];
    for (const node of root.querySelectorAll('[data-slot]')) nodes[+node.getAttribute('data-slot')] = node;
    this.nodes = nodes;
    const container = root.querySelector('.widget');
    // Markup this element already changed (it was connected before) is no longer as rendered.
    const rendered = this.hydrated ? undefined : (container?.getAttribute('data-rendered') ?? undefined);
    const attributes = [...this.attributes].map((attribute) => `${attribute.name}\x02${attribute.value}`).join('\x01');
    const bridge = { apply: (packed) => applyEdits(nodes, packed), fault: () => this.stop() };
    this.widget = new glue.Widget(bridge, attributes, location.search, siteUrl, rendered);
    this.hydrated = true;
    this.listen(root);
    const fields = nodes
      .map((node, slot) => (node instanceof HTMLInputElement || node instanceof HTMLTextAreaElement ? `${slot}\x02${node.value}` : ''))
      .filter(Boolean)
      .join('\x01');
    this.act(this.widget.adoptFields(fields));
    const motion = matchMedia('(prefers-reduced-motion: reduce)');
    this.act(this.widget.setReducedMotion(motion.matches));
    motion.addEventListener('change', () => this.call(() => this.widget.setReducedMotion(motion.matches)), {
      signal: this.listening.signal,
    });
    if (this.pendingState) {
      try {
        this.act(this.widget.setState(this.pendingState));
      } catch (error) {
        console.error('jacobian-arm: the state set before the element started was refused.', error);
      }
    }
    this.pendingState = undefined;
    this.renderNow();
    container?.removeAttribute('inert');
    this.removeAttribute('data-pending');
    this.setAttribute('data-live', '');
    this.postHeight();
    // Only the full module has the lesson page's wiring.
    if (glue.wireLessonPage) lessonPageWired ??= wireWhenParsed(glue);
    this.resolveReady();
    this.dispatchEvent(new Event('ready'));
  }

  /**
   * The widget could not start: the rendered markup stays, as a still picture with its controls
   * inert, and the page is told why.
   * @param {ShadowRoot} root
   * @param {unknown} error
   */
  fail(root, error) {
    this.starting = false;
    this.listening?.abort();
    this.widget?.free();
    this.widget = undefined;
    root.querySelector('.widget')?.setAttribute('inert', '');
    this.removeAttribute('data-pending');
    this.setAttribute('data-failed', '');
    console.error('jacobian-arm: the interactive experiment could not start.', error);
    this.rejectReady(error);
  }

  /**
   * Listens for the reader's input on the whole shadow root, naming each element by its slot.
   * @param {ShadowRoot} root
   */
  listen(root) {
    this.listening = new AbortController();
    const options = { signal: this.listening.signal };
    root.addEventListener('input', (event) => {
      const slot = slotOf(event.target);
      if (slot >= 0) this.call(() => this.widget.input(slot, event.target.value), event);
    }, options);
    // A commit or a click is one discrete change: drawn at once, not at the next frame.
    root.addEventListener('change', (event) => {
      const slot = slotOf(event.target);
      if (slot >= 0) this.call(() => this.widget.commit(slot, event.target.value), event, undefined, true);
    }, options);
    root.addEventListener('click', (event) => {
      const button = event.target.closest?.('button[data-slot]');
      if (button) this.call(() => this.widget.click(slotOf(button)), event, undefined, true);
    }, options);
    // Only the full module has the handles' calls: the light one has no handles to drag.
    if (typeof this.widget.pointer !== 'function') return;
    const phases = { pointerdown: 0, pointermove: 1, pointerup: 2, pointercancel: 2, lostpointercapture: 2 };
    for (const [type, phase] of Object.entries(phases)) {
      root.addEventListener(type, (event) => {
        const handle = event.target.closest?.('.handle');
        if (!handle || (phase === 0 && event.button !== 0)) return;
        const m = handle.parentElement.querySelector('svg').getScreenCTM();
        if (!m) return;
        const slot = slotOf(handle);
        this.call(
          () => this.widget.pointer(slot, phase, event.pointerId, event.clientX, event.clientY, m.a, m.b, m.c, m.d, m.e, m.f),
          event,
          handle,
        );
      }, options);
    }
    root.addEventListener('keydown', (event) => {
      const handle = event.target.closest?.('.handle');
      if (handle) this.call(() => this.widget.key(slotOf(handle), event.key, event.shiftKey), event);
    }, options);
  }

  /**
   * Calls the module; a fault stops this widget only, and says so in it.
   * @param {() => number} run
   * @param {Event} [event]
   * @param {Element} [target]
   * @param {boolean} [now] draw what the call changed at once instead of at the next frame
   */
  call(run, event, target, now = false) {
    if (!this.widget || this.stopped) return;
    try {
      const effects = run();
      this.act(now ? effects & ~RENDER : effects, event, target);
      // Even when a frame is already on its way: a click is answered before the next one.
      if (now) this.renderNow();
    } catch (error) {
      this.stop();
      console.error('jacobian-arm: the experiment stopped after an internal error.', error);
    }
  }

  /** The module has stopped: the fault note says so, and the controls stop answering. */
  stop() {
    this.stopped = true;
    this.setAttribute('data-stopped', '');
    const fault = this.shadowRoot?.querySelector('.fault');
    fault?.setAttribute('role', 'alert');
    fault?.removeAttribute('hidden');
  }

  /**
   * Does what the module asked for.
   * @param {number} effects
   * @param {Event} [event]
   * @param {Element} [target]
   */
  act(effects, event, target) {
    if (effects & PREVENT_DEFAULT) event?.preventDefault();
    if (effects & CAPTURE && target && event instanceof PointerEvent) {
      target.setPointerCapture(event.pointerId);
      target.focus();
    }
    if (effects & WARN) console.warn(this.widget.warning());
    if (effects & ANNOUNCE_LATER) {
      clearTimeout(this.announceTimer);
      this.announceTimer = setTimeout(() => this.call(() => (this.widget.announce(), 0)), this.widget.announceDelay());
    }
    if (effects & CHANGE) {
      this.dispatchEvent(new CustomEvent('change', { detail: this.widget.state(), bubbles: true, composed: true }));
    }
    if (effects & COPY) this.copy();
    if (effects & SELECT) this.selectPending = true;
    if (effects & RENDER && !this.frameRequest) {
      this.frameRequest = requestAnimationFrame((time) => {
        this.frameRequest = 0;
        this.draw(time);
      });
    }
  }

  /**
   * Draws the pending change, then selects a share field the module asked for, which must hold
   * its text first.
   * @param {number} time the animation frame's time, or NaN outside one
   */
  draw(time) {
    this.call(() => this.widget.frame(time));
    if (this.selectPending && this.widget && !this.stopped) {
      this.selectPending = false;
      const field = this.nodes[this.widget.selectedField()];
      field?.focus();
      field?.select();
    }
  }

  /** Copies the module's text to the clipboard, or has it selected where the page forbids it. */
  async copy() {
    let copied = false;
    try {
      await navigator.clipboard.writeText(this.widget.copyText());
      copied = true;
    } catch {
      // No clipboard (an insecure page) or a refusal (a frame without clipboard-write).
    }
    this.call(() => this.widget.copied(copied));
  }

  /** Renders pending input now instead of on the next frame, for tests and hosts that must read the result at once. */
  renderNow() {
    cancelAnimationFrame(this.frameRequest);
    this.frameRequest = 0;
    // Outside an animation frame: no frame time, so a Play sweep keeps to the frames' clock.
    this.draw(Number.NaN);
  }

  /** Posts the page's height to a parent frame, when asked with `post-height`. */
  postHeight() {
    if (!this.hasAttribute('post-height') || window.parent === window) return;
    const root = document.documentElement;
    const observer = new ResizeObserver(() => {
      // The root element's own height, not its scroll height: that never drops below the frame's
      // current height, so a frame once made tall could never shrink again.
      const height = root.offsetHeight;
      window.parent.postMessage({ type: 'jacobian-arm:height', height }, '*');
      window.parent.postMessage({ subject: 'lti.frameResize', height }, '*');
    });
    observer.observe(root);
    this.listening.signal.addEventListener('abort', () => observer.disconnect());
  }

  /** @returns {void} */
  disconnectedCallback() {
    this.listening?.abort();
    cancelAnimationFrame(this.frameRequest);
    this.frameRequest = 0;
    clearTimeout(this.announceTimer);
    this.widget?.free();
    this.widget = undefined;
  }

  /**
   * The state, `{ q1, q2, rate1, rate2, dt }` and the interactions' keys while they are on;
   * `undefined` until the element is ready.
   * @returns {Record<string, number> | undefined}
   */
  get state() {
    return this.widget?.state();
  }

  /**
   * Sets the keys an object names, all or nothing. A wrong key or type throws a `TypeError`, NaN
   * or a value out of range a `RangeError`, naming the key. Set before the element is ready, the
   * object is checked when it starts, and a refusal is logged there.
   * @param {Record<string, number>} value
   */
  set state(value) {
    if (!this.widget) {
      this.pendingState = value;
      return;
    }
    /** @type {unknown} */
    let refusal;
    this.call(() => {
      try {
        return this.widget.setState(value);
      } catch (error) {
        // A refused object is the host page's mistake, thrown before anything changed: it goes
        // back to the caller and the widget carries on. Anything else is a fault.
        if (!(error instanceof TypeError || error instanceof RangeError)) throw error;
        refusal = error;
        return 0;
      }
    });
    if (refusal) throw refusal;
  }

  /**
   * Every number the widget shows, unrounded: the Jacobian's rows, the tip, elbow and shoulder,
   * the velocity and its contributions, speed, rank, determinant, singular values, the linear
   * and exact step ends, the step error and its slope (`null` where there is none). A fresh
   * object on every read; `undefined` until the element is ready.
   * @returns {object | undefined}
   */
  get figures() {
    return this.widget?.figures() ?? undefined;
  }

  /**
   * @param {string} name
   * @param {string | null} _old
   * @param {string | null} value
   */
  attributeChangedCallback(name, _old, value) {
    if (!this.widget) return;
    // The light module has no interactions: switching them on after start moves the element to
    // the full module.
    if (name === 'interactions' && this.moduleName === 'light' && moduleFor(this) === 'full') {
      this.upgrade();
      return;
    }
    this.call(() => this.widget.setAttribute(name, value ?? undefined));
  }

  /** Restarts the element on the full module with the template's markup, keeping its state. */
  upgrade() {
    if (this.stopped) return;
    const state = this.widget.state();
    this.disconnectedCallback();
    this.removeAttribute('data-live');
    this.pendingState = state;
    const root = this.shadowRoot;
    this.starting = true;
    this.start(root, this.fill(root), 'full').catch((error) => this.fail(root, error));
  }
}

/** Set once the lesson page's buttons and answer boxes are wired, or about to be. */
let lessonPageWired;

/**
 * Wires the lesson page once the whole document is parsed: an `async` script can start the
 * first widget before the lesson's later buttons exist.
 * @param {object} glue
 * @returns {true}
 */
function wireWhenParsed(glue) {
  const wire = () => {
    try {
      glue.wireLessonPage();
    } catch (error) {
      console.error("jacobian-arm: the lesson page's buttons could not be wired.", error);
    }
  };
  if (document.readyState === 'loading') {
    document.addEventListener('DOMContentLoaded', wire, { once: true });
  } else {
    wire();
  }
  return true;
}

// Two copies of this script on one page share the first one's element.
if (!customElements.get('jacobian-arm')) customElements.define('jacobian-arm', JacobianArm);
