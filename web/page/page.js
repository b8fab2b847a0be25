// The page: starts the lab program (texmap-web.js) in the canvas, and keeps
// the student's files: edited here or in their own editor (a folder opened
// with the File System Access API), stored in this browser, downloaded to
// hand in. The program reloads a file the page writes as it reloads a file
// saved natively.
"use strict";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const root = "/texmap/";
const storeKey = (path) => "texmap-edit:" + path;  // an edited file, by its path under /texmap
const page = { lab: null, files: [], current: null, originals: {}, folder: null, seen: {} };
const editor = new Editor($("source"), $("highlight"));
const test = params.get("test");  // the web test's modes (web/tests/web_test.cpp)

function status(text, bad) {
  $("status").textContent = text;
  $("status").classList.toggle("bad", !!bad);
}

function readFile(path) {
  try { return Module.FS.readFile(root + path, { encoding: "utf8" }); } catch (e) { return null; }
}

// The lab's copy of every file under /texmap, kept once, then the student's
// stored edits written over it.
function restoreEdits() {
  for (let k = 0; k < localStorage.length; k++) {
    const key = localStorage.key(k);
    if (!key.startsWith("texmap-edit:")) continue;
    const path = key.slice("texmap-edit:".length);
    if (!(path in page.originals)) page.originals[path] = readFile(path);
    if (page.originals[path] !== null) Module.FS.writeFile(root + path, localStorage.getItem(key));
  }
}

function save(path, text) {
  if (!(path in page.originals)) page.originals[path] = readFile(path);
  if (readFile(path) === text) return;
  Module.FS.writeFile(root + path, text);
  Module._texmap_reload();  // at its next frame: the file system's times are whole seconds
  if (text === page.originals[path]) localStorage.removeItem(storeKey(path));
  else localStorage.setItem(storeKey(path), text);
  status("Compiling " + path.split("/").pop() + "…");
  showTabs();
}

function saveCurrent() {
  if (page.current) save(page.current, editor.text);
}

function open(path) {
  if (page.current && page.current !== path) saveCurrent();
  page.current = path;
  editor.text = readFile(path) ?? "";
  editor.markErrors(page.errors?.filter((e) => e.path === path).map((e) => e.line) ?? []);
  showTabs();
}

function showTabs() {
  const nav = $("files");
  nav.replaceChildren(...page.files.map((path) => {
    const b = document.createElement("button");
    b.textContent = path.replace(/^labs\//, "");
    b.setAttribute("role", "tab");
    b.setAttribute("aria-selected", String(path === page.current));
    b.classList.toggle("edited", localStorage.getItem(storeKey(path)) !== null);
    b.onclick = () => open(path);
    return b;
  }));
}

// "…/labs/01-filters/filters.glsl:12: error: …" lines, as the program maps
// the compiler's log to the student's files.
function showCompile(error) {
  // The first frame the student sees follows the first compile: load to first frame, for the benchmark.
  if (!window.texmapFirstFrame) requestAnimationFrame(() => { window.texmapFirstFrame ??= performance.now(); });
  const problems = $("problems");
  page.errors = [];
  if (!error) {
    problems.innerHTML = '<div class="ok">Compiled.</div>';
    status(page.lab ? `${page.lab.id}: ${page.lab.title}` : "");
  } else {
    const lines = error.split("\n").filter((l) => l.trim());
    problems.replaceChildren(...lines.map((line) => {
      const m = /(?:\/texmap\/)?((?:labs|solutions)\/[\w.\/-]+):(\d+)(?::\d+)?:?\s*(.*)/.exec(line);
      const div = document.createElement("div");
      div.className = "problem";
      if (m) {
        const path = m[1].replace(/^solutions\//, "labs/"), lineNo = Number(m[2]);
        page.errors.push({ path, line: lineNo, text: m[3] });
        div.textContent = `${path.replace(/^labs\//, "")}:${lineNo}: ${m[3]}`;
        div.tabIndex = 0;
        div.onclick = div.onkeydown = (e) => {
          if (e.type === "keydown" && e.key !== "Enter") return;
          if (page.current !== path && page.files.includes(path)) open(path);
          editor.goToLine(lineNo);
        };
      } else {
        div.textContent = line;
      }
      return div;
    }));
    status("Your shader does not compile: the picture is the last that did", true);
  }
  editor.markErrors(page.errors.filter((e) => e.path === page.current).map((e) => e.line));
  if (test === "compile-error") testCompiled(error);
  if (test === "functions") testFunctions();
  if (test === "no-float") testNoFloat();
}

function download(name, blob) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

// This lab's files and every other file edited in this browser, as they
// sit in the labs/ folder a submission holds.
function downloadFiles() {
  saveCurrent();
  const paths = new Set(page.files);
  for (let k = 0; k < localStorage.length; k++) {
    const key = localStorage.key(k);
    if (key.startsWith("texmap-edit:")) paths.add(key.slice("texmap-edit:".length));
  }
  const files = [...paths].map((name) => ({ name, text: readFile(name) })).filter((f) => f.text !== null);
  download("texmap-labs.zip", makeZip(files));
}

// Chromium's File System Access API: the student's own labs/ folder, read
// again whenever a file's modification time changes.
async function openFolder() {
  try {
    page.folder = await window.showDirectoryPicker({ id: "texmap-labs", mode: "read" });
  } catch (e) {
    return;  // the student closed the picker
  }
  status(`Watching ${page.folder.name}/: save in your editor and the page reloads`);
  const poll = async () => {
    for (const path of page.files) {
      try {
        const parts = path.replace(/^labs\//, "").split("/");
        let dir = page.folder;
        for (const p of parts.slice(0, -1)) dir = await dir.getDirectoryHandle(p);
        const file = await (await dir.getFileHandle(parts.at(-1))).getFile();
        if (page.seen[path] === file.lastModified) continue;
        page.seen[path] = file.lastModified;
        const text = await file.text();
        save(path, text);
        if (path === page.current) editor.text = text;
      } catch (e) {
        // a file this lab lists that the folder lacks: the page's copy stays
      }
    }
    if (page.folder) setTimeout(poll, 500);
  };
  poll();
}

function resizeCanvas() {
  const c = $("canvas");
  if (Module._texmap_resize && c.clientWidth > 0) Module._texmap_resize(c.clientWidth, c.clientHeight);
}

// Keys typed in the page's own controls stay there: the program's GLFW
// listens on the whole window, before anything else, and would take C or S.
// Tab is the browser's everywhere but in the editor (Esc, then Tab, leaves
// it): GLFW would hand it to the panel's widgets and trap the focus there.
const forProgram = (e) => (e.target === $("canvas") || e.target === document.body) && e.key !== "Tab";
window.addEventListener("keydown", (e) => {
  const inEditor = e.target === $("source");
  if ((e.ctrlKey || e.metaKey) && e.key === "s") {
    e.preventDefault();
    saveCurrent();
  }
  if (inEditor && editor.handleKey(e)) return e.stopImmediatePropagation();
  if (!forProgram(e)) e.stopImmediatePropagation();
}, true);
for (const type of ["keyup", "keypress"])
  window.addEventListener(type, (e) => {
    if (!forProgram(e)) e.stopImmediatePropagation();
  }, true);
$("source").addEventListener("blur", saveCurrent);
$("canvas").addEventListener("contextmenu", (e) => e.preventDefault());  // right click inspects
$("canvas").addEventListener("mousedown", () => $("canvas").focus());
$("download").onclick = downloadFiles;

// The lab's visible function tests on the files as they are now. The
// program runs them between two frames, on the page's own context, which
// holds the page for the seconds they take: the status says so first.
function runTests(lab, done) {
  saveCurrent();
  status("Running " + lab + "'s function tests…");
  $("run-tests").disabled = true;
  setTimeout(() => {
    // The results as JSON too, for the web test only (testing.js reads them).
    const text = Module.ccall("texmap_test", "string", ["string", "string"], [lab, test ? "/tests.json" : ""]);
    $("run-tests").disabled = false;
    status(`${page.lab.id}: ${page.lab.title}`);
    $("tests-text").textContent = text;
    if (!$("tests").open) $("tests").showModal();
    if (done) done(text);
  }, 20);
}
$("run-tests").onclick = () => runTests(page.lab.id);
// Closed by its button or by Esc, the results give the focus back to Run tests.
$("tests-close").onclick = () => $("tests").close();
$("tests").addEventListener("close", () => $("run-tests").focus());
$("revert").onclick = () => {
  if (!page.current || page.originals[page.current] == null) return;
  editor.text = page.originals[page.current];
  saveCurrent();
};
$("toggle-code").onclick = () => {
  const code = $("code");
  code.hidden = !code.hidden;
  $("toggle-code").setAttribute("aria-pressed", String(!code.hidden));
  resizeCanvas();
};
if (window.showDirectoryPicker) {
  $("open-folder").hidden = false;
  $("open-folder").onclick = openFolder;
}
$("lab").onchange = () => {
  saveCurrent();
  location.search = "?lab=" + encodeURIComponent($("lab").value);
};
new ResizeObserver(resizeCanvas).observe($("canvas"));

function programArguments() {
  if (test === "render") return ["render-steps", "/out", "--solution"];
  if (test === "bench") return ["bench-frames", "/frames.json", "--frames", params.get("frames") || "30"];
  const args = ["run", params.get("lab") || "01-filters"];
  if (params.get("step")) args.push("--step", params.get("step"));
  if (params.get("scene")) args.push("--scene", params.get("scene"));
  return args;
}

var Module = {
  canvas: $("canvas"),
  arguments: [],
  print: (text) => console.log(text),
  printErr: (text) => console.warn(text),
  onLab(info) {
    page.lab = info;
    page.files = info.files;
    const select = $("lab");
    select.replaceChildren(...info.labs.map((l) => new Option(`${l.id}: ${l.title}`, l.id, false, l.id === info.id)));
    document.title = `Texmap Labs: ${info.id}`;
    status(`${info.id}: ${info.title}`);
    open(page.files[0]);
  },
  onCompiled: showCompile,
  onSaved(path) {
    download(path.split("/").pop(), new Blob([Module.FS.readFile(path)], { type: "image/png" }));
  },
  onFailed(message) {
    status(message, true);
    if (test) testReport("done", { ok: false, error: message });
  },
  async onRuntimeInitialized() {
    if (test) await testSetUp();
    restoreEdits();
    const started = performance.now();
    const code = Module.callMain(programArguments());
    if (test === "render") testRendered(code);
    if (test === "bench") testBenched(code);
    window.texmapStarted = performance.now() - started;
    requestAnimationFrame(() => { resizeCanvas(); $("canvas").focus(); });
  },
};
