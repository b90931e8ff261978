/**
 * @file Loads the experiment's WebAssembly module once per page and defines
 * the `<jacobian-arm>` element. Everything it shows is computed and formatted
 * in Rust; this file only connects the element's life cycle to the module.
 *
 * The block between the `standalone` markers is swapped by the build for
 * inlined module bytes and styles in jacobian-arm-standalone.html.
 */
// standalone: begin
import init, { Widget, wireLessonPage } from '../pkg/jacobian_arm.js';

const wasmSource = new URL('../pkg/jacobian_arm_bg.wasm', import.meta.url);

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

const STATE_ATTRIBUTES = ['preset', 'q1', 'q2', 'rate1', 'rate2', 'dt'];

/** The one shared module: every element on the page waits for the same load. */
const ready = init({ module_or_path: wasmSource });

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
    root.replaceChildren(...styleShadowRoot(root), document.createElement('slot'));
    ready.then(
      () => {
        this.starting = false;
        if (!this.isConnected || this.widget) return;
        root.querySelector('slot')?.remove();
        this.widget = new Widget(this, root);
        if (this.pendingState) this.widget.setState(this.pendingState);
        this.pendingState = undefined;
      },
      (error) => {
        this.starting = false;
        this.setAttribute('data-failed', '');
        console.error('jacobian-arm: the interactive experiment could not start.', error);
      },
    );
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

customElements.define('jacobian-arm', JacobianArm);
ready.then(() => wireLessonPage(), () => {});
