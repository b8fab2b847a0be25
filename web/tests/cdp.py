#!/usr/bin/env python3
"""Drives the page in headless chromium over the DevTools protocol, as a
student at the keyboard would: real key events (Tab moves the focus, Enter
presses a button), not events a script makes up. For the web test.

  cdp.py keyboard URL OUT   the keyboard walk; OUT/keyboard.json and screenshots
  cdp.py shots URL OUT      a screenshot of each lab's page, and of its tests

Only the standard library: the protocol is JSON over one WebSocket, whose
client side (RFC 6455: a masked text frame out, plain frames in) is here.
"""
import base64
import json
import os
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.request


class Page:
    def __init__(self, size=(1280, 720)):
        self.profile = tempfile.mkdtemp(prefix="texmap-cdp-")
        self.chromium = subprocess.Popen(
            ["chromium", "--headless=new", "--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", f"--user-data-dir={self.profile}", f"--window-size={size[0]},{size[1]}",
             "--remote-debugging-port=0", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        for _ in range(200):
            if os.path.exists(port_file) and open(port_file).read().count("\n") >= 1:
                break
            time.sleep(0.05)
        port = int(open(port_file).read().split("\n")[0])
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json"))
        page = next(t for t in targets if t["type"] == "page")
        self.sock = socket.create_connection(("127.0.0.1", port))
        path = page["webSocketDebuggerUrl"].split(str(port), 1)[1]
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n").encode())
        reply = b""
        while b"\r\n\r\n" not in reply:
            reply += self.sock.recv(1)
        if b" 101 " not in reply.split(b"\r\n")[0]:
            raise RuntimeError("DevTools refused the WebSocket: " + reply.decode(errors="replace"))
        self.next_id = 0
        self.console = []
        self.call("Runtime.enable")
        self.call("Page.enable")
        # The page's own size (a headless window's includes what chromium would draw around it).
        self.call("Emulation.setDeviceMetricsOverride", width=size[0], height=size[1], deviceScaleFactor=1,
                  mobile=False)

    def close(self):
        self.chromium.kill()
        self.chromium.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _send(self, text):
        data = text.encode()
        head = bytes([0x81])
        n = len(data)
        head += bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack(">H", n) if n < 65536 \
            else bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def _exact(self, n):
        out = b""
        while len(out) < n:
            chunk = self.sock.recv(n - len(out))
            if not chunk:
                raise RuntimeError("DevTools closed the connection")
            out += chunk
        return out

    def _receive(self):
        message = b""
        while True:
            b0, b1 = self._exact(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._exact(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._exact(8))[0]
            message += self._exact(n)
            if b0 & 0x80:
                return json.loads(message)

    def call(self, method, **params):
        self.next_id += 1
        self._send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            m = self._receive()
            if m.get("method") == "Runtime.consoleAPICalled":
                self.console.append(" ".join(str(a.get("value", "")) for a in m["params"]["args"]))
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})

    def js(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        return r.get("result", {}).get("value")

    def wait(self, expression, seconds=60):
        end = time.time() + seconds
        while time.time() < end:
            if self.js(expression):
                return True
            time.sleep(0.1)
        return False

    def key(self, key, code=None, text=None, modifiers=0):
        codes = {"Tab": 9, "Enter": 13, "Escape": 27, "ArrowRight": 39, "ArrowLeft": 37}
        code = code or (key if len(key) > 1 else "Key" + key.upper())
        vk = codes.get(key, ord(key.upper()) if len(key) == 1 else 0)
        down = {"type": "keyDown", "key": key, "code": code, "windowsVirtualKeyCode": vk, "modifiers": modifiers}
        if text:
            down["text"] = text
        self.call("Input.dispatchKeyEvent", **down)
        self.call("Input.dispatchKeyEvent", type="keyUp", key=key, code=code, windowsVirtualKeyCode=vk,
                  modifiers=modifiers)

    def type(self, text):
        for ch in text:
            self.call("Input.dispatchKeyEvent", type="char", text=ch)

    def screenshot(self, path):
        with open(path, "wb") as f:
            f.write(base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"]))

    def focused(self):
        return self.js("(() => { const e = document.activeElement; return e ? (e.id || e.tagName.toLowerCase() + "
                       "(e.textContent ? ':' + e.textContent.trim().slice(0, 20) : '')) : ''; })()")


def loaded(page, url):
    page.call("Page.navigate", url=url)
    return page.wait("typeof page !== 'undefined' && page.lab !== null && "
                     "document.querySelector('#problems .ok, #problems .problem') !== null")


def keyboard(url, out):
    """Tab order, keys on the canvas, Ctrl+S in the editor, Enter on Run tests, Escape."""
    page = Page()
    report = {"loaded": loaded(page, url + "index.html?lab=01-filters")}
    try:
        # From the lab menu, Tab through the page to the editor; Esc then Tab leaves it.
        page.js("document.getElementById('lab').focus()")
        order = [page.focused()]
        for _ in range(12):
            page.key("Tab")
            order.append(page.focused())
            if order[-1] == "source":
                break
        page.key("Escape")
        page.key("Tab")
        order.append(page.focused())
        report["tab_order"] = order
        # The canvas, by the keyboard: Right steps on; the program compiles the new step's program.
        page.js("document.getElementById('canvas').focus()")
        page.screenshot(os.path.join(out, "keyboard-before.png"))
        before = len([c for c in page.console if "compiled step" in c])
        page.key("ArrowRight", code="ArrowRight")
        time.sleep(1.5)
        page.call("Runtime.evaluate", expression="1")  # collects the console lines sent meanwhile
        report["step_keys"] = [c for c in page.console if "compiled step" in c][before:]
        page.screenshot(os.path.join(out, "keyboard-after-right.png"))
        # The editor: typing goes to the file, not to the canvas's keys; Ctrl+S compiles.
        page.js("document.getElementById('source').focus(); document.getElementById('source').setSelectionRange(0, 0)")
        page.type("// typed at the keyboard\n")
        page.key("s", modifiers=2)  # Ctrl
        report["saved"] = page.wait("readFile(page.current).startsWith('// typed at the keyboard')", 10)
        report["compiled"] = page.wait("document.querySelector('#problems .ok') !== null", 30)
        # Run tests: Enter on the button opens the results; Escape closes them.
        page.js("document.getElementById('run-tests').focus()")
        page.key("Enter", text="\r")
        report["tests_open"] = page.wait("document.getElementById('tests').open", 60)
        report["tests_text"] = page.js("document.getElementById('tests-text').textContent.slice(0, 400)")
        report["focus_in_dialog"] = page.focused()
        page.screenshot(os.path.join(out, "keyboard-tests.png"))
        page.key("Escape")
        report["tests_closed"] = page.wait("!document.getElementById('tests').open", 5)
        page.wait("document.activeElement.id === 'run-tests'", 2)  # the dialog's close event comes as a task
        report["focus_after_close"] = page.focused()
        page.js("localStorage.clear()")
    finally:
        page.close()
    with open(os.path.join(out, "keyboard.json"), "w") as f:
        json.dump(report, f, indent=1)


def shots(url, out):
    """Each lab's page at 1280x720, and lab 1's tests."""
    page = Page()
    try:
        for lab in ("01-filters", "02-faces", "03-mirror", "04-diamond"):
            if not loaded(page, url + "index.html?lab=" + lab):
                sys.exit(f"cdp: {lab}'s page did not load")
            time.sleep(1)
            page.screenshot(os.path.join(out, f"page-{lab}.png"))
            if lab == "01-filters":
                page.js("runTests(page.lab.id)")
                page.wait("document.getElementById('tests').open", 60)
                page.screenshot(os.path.join(out, "page-01-filters-tests.png"))
    finally:
        page.close()


def main():
    verb, url, out = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    if verb == "keyboard":
        keyboard(url, out)
    elif verb == "shots":
        shots(url, out)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
