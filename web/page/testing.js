// What the web test (web/tests/web_test.cpp) asks of the page, with
// ?test=render, ?test=compile-error, ?test=functions, ?test=no-float (a
// browser without float render targets), or ?test=bench (the benchmark,
// web/tests/bench.py); inert otherwise. The test's server
// (web/site.py serve --test) answers /test/: it hands over the solutions,
// which a page never has of its own, and takes the results.
"use strict";

async function testReport(name, body) {
  await fetch("/test/result?name=" + encodeURIComponent(name), { method: "POST", body });
}

let testSubmissions = null;

// A browser whose WebGL 2 lacks EXT_color_buffer_float: the extension is
// never handed out, so it is never turned on.
if (test === "no-float") {
  const get = WebGL2RenderingContext.prototype.getExtension;
  WebGL2RenderingContext.prototype.getExtension = function (name) {
    return name === "EXT_color_buffer_float" ? null : get.call(this, name);
  };
}

// Run tests there: what the page says in place of the results.
let testAsked = false;
function testNoFloat() {
  if (testAsked) return;
  testAsked = true;
  runTests(page.lab.id, (text) => testReport("done", JSON.stringify({ ok: true, text })));
}

// The solutions, into the page's file system, before the program starts;
// or the submissions the function tests are to run on, fetched.
async function testSetUp() {
  if (test === "functions") {
    testSubmissions = await (await fetch("/test/submissions.json")).json();
    for (const sub of testSubmissions)
      for (const f of sub.files) f.text = await (await fetch("/test/submissions/" + sub.name + "/" + f.path)).text();
    return;
  }
  if (test !== "render" && test !== "bench") return;
  const list = await (await fetch("/test/solutions.json")).json();
  for (const path of list) {
    const text = await (await fetch("/test/" + path)).text();
    Module.FS.mkdirTree(root + path.split("/").slice(0, -1).join("/"));
    Module.FS.writeFile(root + path, text);
  }
}

// Every image render-steps wrote, then its list, then "done".
async function testRendered(code) {
  const list = JSON.parse(Module.FS.readFile("/out/steps.json", { encoding: "utf8" }));
  for (const s of list)
    if (s.image) await testReport(s.image, Module.FS.readFile("/out/" + s.image));
  await testReport("steps.json", JSON.stringify(list));
  await testReport("done", JSON.stringify({ ok: code === 0, started_ms: window.texmapStarted }));
}

// Once the lab runs: each submission's files written over labs/, and its
// labs' tests run as the Run tests button runs them; each result is reported.
let testRunning = false;
async function testFunctions() {
  if (testRunning) return;
  testRunning = true;
  for (const sub of testSubmissions) {
    for (const f of sub.files) Module.FS.writeFile(root + f.path, f.text);
    open(page.current);  // the editor shows the files written, as a student's would
    for (const lab of sub.labs) {
      const text = await new Promise((resolve) => runTests(lab, resolve));
      await testReport(sub.name + "/" + lab + ".json", Module.FS.readFile("/tests.json", { encoding: "utf8" }));
      await testReport(sub.name + "/" + lab + ".txt", text);
    }
  }
  await testReport("done", JSON.stringify({ ok: true }));
}

// The frame times bench-frames wrote, then "done".
async function testBenched(code) {
  if (code === 0) await testReport("frames.json", Module.FS.readFile("/frames.json", { encoding: "utf8" }));
  await testReport("done", JSON.stringify({ ok: code === 0 }));
}

// First the lab's own files compile; then a line that is not GLSL goes into
// the first file at line 7, and what the page shows for it is reported.
let testBroken = false;
function testCompiled(error) {
  if (!testBroken) {
    testBroken = true;
    const path = page.files[0], lines = readFile(path).split("\n");
    lines.splice(6, 0, "this line is not GLSL;");
    editor.text = lines.join("\n");
    saveCurrent();
    return;
  }
  const marked = [...document.querySelectorAll("#highlight .err-line .ln")].map((n) => Number(n.textContent));
  const shown = [...document.querySelectorAll("#problems .problem")].map((n) => n.textContent);
  testReport("done", JSON.stringify({ ok: true, file: page.files[0], error, marked, shown }));
}
