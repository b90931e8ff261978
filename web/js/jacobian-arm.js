/**
 * @file Loads the experiment's WebAssembly module and defines the
 * `<jacobian-arm>` element. Everything it shows is computed and formatted in
 * Rust; this file only connects the element's life cycle to the module.
 *
 * The module comes in two builds, full and light (see `moduleFor`); each is
 * fetched and compiled at most once per page. Each element gets its own
 * instance, so a fault in one experiment cannot stop another.
 *
 * The block between the `standalone` markers is swapped by the build for
 * inlined module bytes and styles in jacobian-arm-standalone.html.
 */
// standalone: begin
// The site this script belongs to, where the share controls' links point.
const siteUrl = new URL('../', import.meta.url).href;

// The two builds of the module, by file stem in pkg/: the full one, and a
// lighter one without the interactions and the lesson page's wiring.
const MODULES = { full: 'jacobian_arm', light: 'jacobian_arm_light' };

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
 * The bindings for one more instance of a module: a fresh copy of its glue,
 * so each copy holds its own instance.
 * @param {'full' | 'light'} name
 * @param {number} index
 */
function loadGlue(name, index) {
  const url = glueUrl(name);
  return import(index === 0 ? url : `${url}?instance=${index}`);
}

/**
 * The module the page asks for by preloading its bindings, if any. The lesson
 * page preloads the full one, so that its widgets share one download.
 * @returns {'full' | 'light' | undefined}
 */
function preloadedModule() {
  const preloads = [...document.querySelectorAll('link[rel="modulepreload"]')].map((link) => link.href);
  return Object.keys(MODULES).find((name) => preloads.includes(glueUrl(name)));
}

/**
 * Adds the widget's stylesheets to its shadow root.
 * @param {ShadowRoot} root
 * @returns {HTMLLinkElement[]} elements to put in the root
 */
function styleShadowRoot(root) {
  return ['../css/marks.css', '../css/widget.css'].map((path) => {
    const link = root.ownerDocument.createElement('link');
    link.rel = 'stylesheet';
    link.href = new URL(path, import.meta.url).href;
    return link;
  });
}
// standalone: end

// The interactions' state (link lengths, damping, target, requested velocity)
// is read from attributes too, when its `interactions` are on.
const STATE_ATTRIBUTES = [
  'preset', 'q1', 'q2', 'rate1', 'rate2', 'dt', 'l1', 'l2', 'damping', 'tx', 'ty', 'vx', 'vy',
];

const pageModule = preloadedModule();
/** @type {{full?: Promise<WebAssembly.Module>, light?: Promise<WebAssembly.Module>}} */
const compiled = {};
const instances = { full: 0, light: 0 };

/**
 * Compiles a module once. The page's own module starts as soon as this script
 * runs, while the page is still being parsed.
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
 * The module an element needs: the light one has everything but the
 * interactions, which an element asks for with `interactions` (read once,
 * when it starts). A page that preloads one module gets it for every element.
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
  // Awaited together, so a module that fails to compile is reported at once
  // rather than as an unhandled rejection while the bindings still load.
  const [glue, module] = await Promise.all([loadGlue(name, instances[name]++), compiledModule(name)]);
  await glue.default({ module_or_path: module });
  return glue;
}

/**
 * The experiment as a custom element. Its light-DOM content (a static picture
 * of the default state) shows until the module has started, and stays if it
 * cannot start.
 */
class JacobianArm extends HTMLElement {
  static observedAttributes = STATE_ATTRIBUTES;

  /** @returns {void} */
  connectedCallback() {
    const root = this.shadowRoot ?? this.attachShadow({ mode: 'open' });
    if (this.widget || this.starting) return;
    this.starting = true;
    const showStaticPicture = () =>
      root.replaceChildren(...styleShadowRoot(root), document.createElement('slot'));
    showStaticPicture();
    /** @param {'full' | 'light'} name */
    const start = async (name) => {
      const glue = await instantiate(name);
      // `interactions` set after the element was added still counts, up to the moment
      // the widget is built: then it needs the other module.
      const wanted = moduleFor(this);
      if (wanted !== name) return start(wanted);
      this.starting = false;
      if (!this.isConnected || this.widget) return;
      root.querySelector('slot')?.remove();
      this.widget = new glue.Widget(this, root, siteUrl);
      if (this.pendingState) this.widget.setState(this.pendingState);
      this.pendingState = undefined;
      // Only the full module has the lesson page's wiring.
      if (glue.wireLessonPage) lessonPageWired ??= wireWhenParsed(glue);
    };
    // A microtask later, so that attributes set just after the element was added count.
    queueMicrotask(() => {
      start(moduleFor(this)).catch((error) => {
        this.starting = false;
        this.widget?.free();
        this.widget = undefined;
        // Whatever a widget that failed half-way left is replaced by the static picture.
        showStaticPicture();
        this.setAttribute('data-failed', '');
        console.error('jacobian-arm: the interactive experiment could not start.', error);
      });
    });
  }

  /** @returns {void} */
  disconnectedCallback() {
    this.widget?.free();
    this.widget = undefined;
  }

  /** @returns {{q1: number, q2: number, rate1: number, rate2: number, dt: number} | undefined} */
  get state() {
    return this.widget?.state();
  }

  /** @param {{q1?: number, q2?: number, rate1?: number, rate2?: number, dt?: number}} value */
  set state(value) {
    if (this.widget) this.widget.setState(value);
    else this.pendingState = value;
  }

  /** @returns {void} */
  attributeChangedCallback() {
    this.widget?.attributesChanged();
  }
}

/** Set once the lesson page's buttons and answer boxes are wired, or about to be. */
let lessonPageWired;

/**
 * Wires the lesson page once the whole document is parsed: an `async` script
 * can start the first widget before the lesson's later buttons exist.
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

customElements.define('jacobian-arm', JacobianArm);
