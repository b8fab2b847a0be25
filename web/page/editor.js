// The GLSL editor: a textarea over a highlighted copy of its text, with line
// numbers and the compiler's error lines marked. Plain DOM, no library.
"use strict";

const GLSL = {
  keywords: new Set("if else for while do return break continue discard switch case default const in out inout uniform layout flat smooth struct precision highp mediump lowp true false".split(" ")),
  types: new Set("void bool int uint float vec2 vec3 vec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 mat2x3 mat3x2 mat2x4 mat4x2 mat3x4 mat4x3 sampler2D samplerCube sampler3D isampler2D usampler2D sampler2DArray".split(" ")),
};

function escapeHtml(s) {
  return s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

// One line's tokens as HTML; `inComment` carries a /* */ comment across lines.
function highlightLine(line, state) {
  let out = "", i = 0;
  const span = (cls, text) => `<span class="${cls}">${escapeHtml(text)}</span>`;
  while (i < line.length) {
    if (state.inComment) {
      const end = line.indexOf("*/", i);
      const stop = end < 0 ? line.length : end + 2;
      out += span("tok-com", line.slice(i, stop));
      state.inComment = end < 0;
      i = stop;
      continue;
    }
    const rest = line.slice(i);
    let m;
    if (rest.startsWith("//")) { out += span("tok-com", rest); break; }
    if (rest.startsWith("/*")) { state.inComment = true; continue; }
    if (/^\s*#/.test(line) && i === 0) { out += span("tok-pre", line); break; }
    if ((m = /^[A-Za-z_]\w*/.exec(rest))) {
      const w = m[0], next = rest.slice(w.length);
      const cls = GLSL.keywords.has(w) ? "tok-kw" : GLSL.types.has(w) ? "tok-type" : /^\s*\(/.test(next) ? "tok-fn" : "";
      out += cls ? span(cls, w) : escapeHtml(w);
      i += w.length;
      continue;
    }
    if ((m = /^\d+\.?\d*(e[+-]?\d+)?[uf]?/i.exec(rest)) || (m = /^\.\d+(e[+-]?\d+)?f?/i.exec(rest))) {
      out += span("tok-num", m[0]);
      i += m[0].length;
      continue;
    }
    out += escapeHtml(line[i]);
    i++;
  }
  return out;
}

class Editor {
  constructor(textarea, pre) {
    this.textarea = textarea;
    this.pre = pre;
    this.errorLines = new Set();
    textarea.addEventListener("input", () => this.render());
    textarea.addEventListener("scroll", () => { pre.scrollTop = textarea.scrollTop; pre.scrollLeft = textarea.scrollLeft; });
  }
  get text() { return this.textarea.value; }
  set text(value) { this.textarea.value = value; this.textarea.scrollTop = 0; this.render(); }
  markErrors(lines) { this.errorLines = new Set(lines); this.render(); }
  render() {
    const state = { inComment: false };
    const lines = this.textarea.value.split("\n");
    this.pre.innerHTML = lines.map((line, k) => {
      const body = highlightLine(line, state) || " ";
      const cls = this.errorLines.has(k + 1) ? ' class="err-line"' : "";
      return `<span${cls}><span class="ln">${k + 1}</span>${body}</span>`;
    }).join("\n") + "\n";
    this.pre.scrollTop = this.textarea.scrollTop;
  }
  // Puts the caret at the start of `line` (1-based) and scrolls to it.
  goToLine(line) {
    const lines = this.textarea.value.split("\n");
    let at = 0;
    for (let k = 0; k < line - 1 && k < lines.length; k++) at += lines[k].length + 1;
    this.textarea.focus();
    this.textarea.setSelectionRange(at, at);
    const lineHeight = parseFloat(getComputedStyle(this.textarea).lineHeight) || 19;
    this.textarea.scrollTop = Math.max(0, (line - 5) * lineHeight);
  }
  // Tab inserts four spaces (the labs' indent) instead of leaving the editor;
  // Escape leaves it, so the keyboard is never trapped.
  handleKey(event) {
    if (event.key === "Tab" && !event.shiftKey && !this.escaped) {
      event.preventDefault();
      const t = this.textarea, s = t.selectionStart;
      t.setRangeText("    ", s, t.selectionEnd, "end");
      this.render();
      return true;
    }
    if (event.key === "Escape") { this.escaped = true; return true; }
    this.escaped = false;
    return false;
  }
}
