import assert from "node:assert/strict";
import { test } from "node:test";
import { LocalModel, makeHost } from "../static/model.js";

test("a local model behaves as a kernel's: set fires at once, update fires per trait then change", () => {
  const events = [];
  const saved = [];
  const m = new LocalModel({ a: 1, b: 2 }, (changed) => saved.push(changed));
  m.on("change:a", () => events.push(`a=${m.get("a")}`));
  m.on("change:b", () => events.push(`b=${m.get("b")}`));
  m.on("change", () => events.push("change"));
  m.set("a", 5);
  assert.deepEqual(events, ["a=5"]);
  m.save_changes();
  m.save_changes(); // nothing new: nothing sent
  assert.deepEqual(saved, [["a"]]);
  events.length = 0;
  m.update({ a: 7, b: 8 });
  // every trait is set before the first event: a listener of a sees the new b
  assert.deepEqual(events, ["a=7", "b=8", "change"]);
  const cb = () => events.push("x");
  m.on("change:a", cb);
  m.off("change:a", cb);
  events.length = 0;
  m.update({ a: 1 });
  assert.deepEqual(events, ["a=1", "change"]);
});

test("the host hands out models by reference, as anywidget's getModel", async () => {
  const v = new LocalModel({});
  const host = makeHost({ view: v });
  assert.equal(await host.getModel("IPY_MODEL_view"), v);
  await assert.rejects(host.getModel("IPY_MODEL_nope"));
});
