#!/usr/bin/env python3
"""The browser build's benchmark (instructor side: the page renders the
solutions, which the test server hands it). Prints medians; tests nothing.

  python3 web/tests/bench.py [--frames N] [--loads N]

  - the site's size: each file as built, and gzip -9 of each (what a server
    that compresses sends)
  - load to first frame over localhost: a fresh profile each time (nothing
    cached), from navigation to the first frame after the first compile
  - Run tests for each lab, from the click to the results (on the stubs)
  - frame time per lecture step at 1280x720 in the page (bench-frames in the
    program, glFinish in each frame), beside the native `texmap bench-frames`
    on the same scenes; each column says its renderer
Run ./texmap web and ./texmap build first.
"""
import argparse
import gzip
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(__file__))
import cdp  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SITE = os.path.join(ROOT, "build", "web")


def site_size():
    raw = packed = 0
    for name in sorted(os.listdir(SITE)):
        data = open(os.path.join(SITE, name), "rb").read()
        raw += len(data)
        packed += len(gzip.compress(data, 9))
    return raw, packed


class Server:
    def __init__(self):
        self.results = tempfile.mkdtemp(prefix="texmap-bench-")
        self.process = subprocess.Popen(
            [sys.executable, os.path.join(ROOT, "web", "site.py"), "serve", SITE, "--port", "0", "--test",
             self.results, "--solutions", ROOT], stdout=subprocess.PIPE, text=True)
        self.url = self.process.stdout.readline().strip()

    def close(self):
        self.process.kill()


def first_frames(url, loads):
    times = []
    for _ in range(loads):
        page = cdp.Page()
        try:
            start = time.time()
            ok = cdp.loaded(page, url + "index.html?lab=01-filters")
            page.wait("window.texmapFirstFrame !== undefined", 30)
            if ok:
                times.append(page.js("window.texmapFirstFrame"))
            else:
                print(f"a load did not finish in {time.time() - start:.0f} s", file=sys.stderr)
        finally:
            page.close()
    return times


def run_tests(url, runs):
    """Run tests for each lab, on the stubs (what a student first sees): ms, from the click to the results."""
    page = cdp.Page()
    times = {}
    try:
        cdp.loaded(page, url + "index.html?lab=01-filters")
        for lab in ("01-filters", "02-faces", "03-mirror", "04-diamond"):
            times[lab] = [page.js("(async () => { const t0 = performance.now(); "
                                  f"await new Promise((done) => runTests('{lab}', done)); "
                                  "return performance.now() - t0; })()") for _ in range(runs)]
    finally:
        page.close()
    return times


def page_frames(server, frames):
    page = cdp.Page()
    try:
        page.call("Page.navigate", url=server.url + f"index.html?test=bench&frames={frames}")
        done = os.path.join(server.results, "done")
        end = time.time() + 1800
        while not os.path.exists(done) and time.time() < end:
            time.sleep(1)
        # A frame that stalls the page stalls the protocol too: read the result from the server's side.
        if not json.load(open(done)).get("ok"):
            sys.exit("bench: the page's bench-frames failed; see chromium's console")
        return json.load(open(os.path.join(server.results, "frames.json")))
    finally:
        page.close()


def native_frames(frames):
    program = os.path.join(ROOT, "build", "release", "texmap")
    env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true")
    out = subprocess.run([program, "bench-frames", "--frames", str(frames), "--warmup", "5"], env=env,
                         capture_output=True, text=True, check=True).stdout
    renderer = re.search(r"\), (.*)$", out.splitlines()[0]).group(1)
    rows = {}
    for line in out.splitlines()[2:]:
        f = line.split()
        if len(f) >= 4 and re.match(r"\d\d-", f[0]):
            rows[(f[0], int(f[1]))] = float(f[3])
    return renderer, rows


def main():
    a = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    a.add_argument("--frames", type=int, default=30)
    a.add_argument("--loads", type=int, default=5)
    args = a.parse_args()
    if not os.path.isfile(os.path.join(SITE, "index.html")):
        sys.exit("bench: build/web not found: run ./texmap web first")
    raw, packed = site_size()
    print(f"site: {raw / 1e6:.2f} MB as built, {packed / 1e6:.2f} MB with gzip -9 ({SITE})")
    server = Server()
    try:
        loads = first_frames(server.url, args.loads)
        if loads:
            print(f"load to first frame, localhost, nothing cached: median {statistics.median(loads):.0f} ms "
                  f"of {len(loads)} ({', '.join(f'{t:.0f}' for t in loads)})")
        for lab, ms in run_tests(server.url, 3).items():
            print(f"Run tests, {lab} (stubs): median {statistics.median(ms):.0f} ms of {len(ms)}")
        web = page_frames(server, args.frames)
    finally:
        server.close()
    renderer, native = native_frames(args.frames)
    print(f"\nframe time per step at 1280x720, median of {args.frames} frames after 5, glFinish in each")
    print(f"  page:   {web['renderer']} (headless chromium)")
    print(f"  native: {renderer} (texmap bench-frames, MESA_SHADER_CACHE_DISABLE=true)")
    print(f"{'lab':<11} {'step':>4}  {'scene':<20} {'page ms':>9} {'native ms':>10} {'page/native':>12}")
    for s in web["steps"]:
        n = native.get((s["lab"], s["step"]))
        ratio = f"{s['ms'] / n:.2f}" if n else "-"
        print(f"{s['lab']:<11} {s['step']:>4}  {s['scene']:<20} {s['ms']:>9.2f} {n if n else float('nan'):>10.2f} "
              f"{ratio:>12}")


if __name__ == "__main__":
    main()
