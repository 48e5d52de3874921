// The model interface the front-end modules talk to (get / set / on / off / save_changes /
// send), served in the browser instead of by a kernel (pure, no DOM).
//
// It behaves as an anywidget model does: `set` changes a trait and fires "change:<name>" at
// once; `save_changes` hands the traits set since the last call to the back end (here the
// engine, there the kernel); `update` is a message from the back end: every trait first, then
// one "change:<name>" per trait and one "change" (as Backbone fires them for one message).

export class LocalModel {
  /**
   * @param {Object<string, any>} traits  initial values
   * @param {(changed: string[], model: LocalModel) => void} [onSave]  the back end
   */
  constructor(traits = {}, onSave = null) {
    this.traits = { ...traits };
    this.handlers = new Map();
    this.dirty = new Set();
    this.onSave = onSave;
    this.sent = [];
  }

  get(name) {
    return this.traits[name];
  }

  set(name, value) {
    this.traits[name] = value;
    this.dirty.add(name);
    this.fire(`change:${name}`);
  }

  on(event, cb) {
    if (!this.handlers.has(event)) this.handlers.set(event, []);
    this.handlers.get(event).push(cb);
  }

  off(event, cb) {
    const list = this.handlers.get(event);
    if (!list) return;
    const i = list.indexOf(cb);
    if (i >= 0) list.splice(i, 1);
  }

  fire(event) {
    for (const cb of [...(this.handlers.get(event) || [])]) cb(this);
  }

  save_changes() {
    const changed = [...this.dirty];
    this.dirty.clear();
    if (this.onSave && changed.length) this.onSave(changed, this);
  }

  send(msg) {
    this.sent.push(msg);
  }

  /** A message from the back end: set every trait, then fire the change events. */
  update(values) {
    const names = Object.keys(values);
    for (const n of names) this.traits[n] = values[n];
    for (const n of names) this.fire(`change:${n}`);
    if (names.length) this.fire("change");
  }
}

/** The widget host anywidget passes to render(): models by reference ("IPY_MODEL_<id>"). */
export function makeHost(models) {
  return {
    async getModel(ref) {
      const id = String(ref).replace(/^IPY_MODEL_/, "");
      if (!(id in models)) throw new Error(`no model ${id}`);
      return models[id];
    },
  };
}
