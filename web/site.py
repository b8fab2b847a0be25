#!/usr/bin/env python3
"""The browser build's site: packs it, and serves it.

  site.py pack REPO PROGRAM_DIR OUT   the page, the program and the lab files into OUT
  site.py serve DIR [--port N]        serves DIR on 127.0.0.1 and prints the address
        [--test RESULTS --solutions REPO]   and /test/ for the web test (instructor side)
        [--submissions DIR]                 and the submissions its function tests run on

The files packed are what a student copy ships and the page reads: each
lab's folder (its GLSL, scenes and assets), the visible golden images, the
public plans and the visible function-test cases. REPO is a student copy:
the driver packs the instructor's repository from the copy it exports, so
that no solution, hidden test or hidden golden can reach the site.
"""
import argparse
import http.server
import json
import os
import shutil
import subprocess
import sys
import tempfile
import urllib.parse

PACKAGER = "/usr/share/emscripten/tools/file_packager.py"
LAB_FILES = (".glsl", ".vert", ".frag", ".toml", ".png", ".jpg", ".jpeg", ".hdr", ".txt", ".md")


def lab_folders(repo):
    labs = os.path.join(repo, "labs")
    return sorted(d for d in os.listdir(labs) if len(d) > 3 and d[:2].isdigit() and d[2] == "-"
                  and os.path.isdir(os.path.join(labs, d)))


def copy_into(repo, rel, into):
    os.makedirs(os.path.dirname(os.path.join(into, rel)), exist_ok=True)
    shutil.copyfile(os.path.join(repo, rel), os.path.join(into, rel))


def stage(repo, into):
    # What the page's tests read, as a student copy has it: the course's
    # settings, the public plans and the recorded visible cases.
    grader = os.path.join(repo, "autograder")
    for rel in ["autograder/course.toml"] + [
            os.path.join("autograder", folder, name) for folder in ("plans", "cases")
            if os.path.isdir(os.path.join(grader, folder))
            for name in sorted(os.listdir(os.path.join(grader, folder))) if name.endswith((".toml", ".json"))]:
        copy_into(repo, rel, into)
    for lab in lab_folders(repo):
        src = os.path.join(repo, "labs", lab)
        for folder, _, files in os.walk(src):
            for name in files:
                if name.endswith(LAB_FILES):
                    copy_into(repo, os.path.relpath(os.path.join(folder, name), repo), into)
        golden = os.path.join(repo, "autograder", "golden", lab)
        manifest_path = os.path.join(golden, "manifest.json")
        if not os.path.isfile(manifest_path):
            continue
        with open(manifest_path) as f:
            manifest = json.load(f)
        visible = {k: v for k, v in manifest.get("images", {}).items() if v.get("visibility") == "visible"}
        out = os.path.join(into, "autograder", "golden", lab)
        os.makedirs(out, exist_ok=True)
        for name in visible:
            shutil.copyfile(os.path.join(golden, name), os.path.join(out, name))
        with open(os.path.join(out, "manifest.json"), "w") as f:
            json.dump({"images": visible}, f, indent=1, sort_keys=True)


def pack(repo, program_dir, out):
    parent = os.path.dirname(os.path.abspath(out))
    os.makedirs(parent, exist_ok=True)
    # Made beside OUT and renamed over it: a failed pack leaves the old site.
    work = tempfile.mkdtemp(prefix=".web-", dir=parent)
    try:
        files = os.path.join(work, "files")
        site = os.path.join(work, "site")
        os.makedirs(site)
        stage(repo, files)
        packed = subprocess.run([sys.executable, PACKAGER, os.path.join(site, "texmap.data"), "--preload",
                                 files + "@/texmap", "--js-output=" + os.path.join(site, "texmap-data.js")],
                                capture_output=True, text=True)
        if packed.returncode != 0:
            sys.exit("web: Emscripten's file packager failed:\n" + packed.stderr)
        for name in ("texmap-web.js", "texmap-web.wasm"):
            shutil.copyfile(os.path.join(program_dir, name), os.path.join(site, name))
        page = os.path.join(repo, "web", "page")
        for name in sorted(os.listdir(page)):
            shutil.copyfile(os.path.join(page, name), os.path.join(site, name))
        if os.path.isdir(out):
            shutil.rmtree(out)
        os.rename(site, out)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    total = sum(os.path.getsize(os.path.join(out, n)) for n in os.listdir(out))
    print(f"web: the site is in {os.path.relpath(out)} ({total / 1e6:.1f} MB)")


def serve(directory, port, results=None, solutions=None, submissions=None):
    class Handler(http.server.SimpleHTTPRequestHandler):
        extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map, ".wasm": "application/wasm",
                          ".js": "text/javascript", ".data": "application/octet-stream"}

        def __init__(self, *args, **kwargs):
            super().__init__(*args, directory=directory, **kwargs)

        def log_message(self, *args):
            pass

        def end_headers(self):
            self.send_header("Cache-Control", "no-store")
            super().end_headers()

        def send_text(self, code, body, kind="application/json"):
            data = body.encode()
            self.send_response(code)
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(data)))
            self.end_headers()
            self.wfile.write(data)

        def do_GET(self):
            path = urllib.parse.urlparse(self.path).path
            if results and path == "/test/solutions.json":
                listed = []
                for folder, _, files in os.walk(os.path.join(solutions, "solutions")):
                    listed += [os.path.relpath(os.path.join(folder, n), solutions) for n in files]
                return self.send_text(200, json.dumps(sorted(listed)))
            if results and submissions and (path == "/test/submissions.json" or path.startswith("/test/submissions/")):
                rel = ("submissions.json" if path == "/test/submissions.json"
                       else os.path.normpath(path[len("/test/submissions/"):]))
                target = os.path.join(submissions, rel)
                if not rel.startswith("..") and os.path.isfile(target):
                    with open(target) as f:
                        return self.send_text(200, f.read(), "text/plain")
                return self.send_text(404, "{}")
            if results and path.startswith("/test/solutions/"):
                rel = os.path.normpath(path[len("/test/"):])
                if rel.startswith("solutions/") and os.path.isfile(os.path.join(solutions, rel)):
                    with open(os.path.join(solutions, rel)) as f:
                        return self.send_text(200, f.read(), "text/plain")
                return self.send_text(404, "{}")
            return super().do_GET()

        def do_POST(self):
            url = urllib.parse.urlparse(self.path)
            name = urllib.parse.parse_qs(url.query).get("name", [""])[0]
            rel = os.path.normpath(name)
            if not results or url.path != "/test/result" or not name or rel.startswith("..") or os.path.isabs(rel):
                return self.send_text(404, "{}")
            body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
            target = os.path.join(results, rel)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with open(target + ".part", "wb") as f:
                f.write(body)
            os.replace(target + ".part", target)  # the test waits for "done", written last
            return self.send_text(200, "{}")

    server = http.server.ThreadingHTTPServer(("127.0.0.1", port), Handler)
    print(f"http://127.0.0.1:{server.server_address[1]}/", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    verbs = parser.add_subparsers(dest="verb", required=True)
    p = verbs.add_parser("pack")
    p.add_argument("repo")
    p.add_argument("program_dir")
    p.add_argument("out")
    s = verbs.add_parser("serve")
    s.add_argument("dir")
    s.add_argument("--port", type=int, default=8080)
    s.add_argument("--test")
    s.add_argument("--solutions")
    s.add_argument("--submissions", help="a folder with submissions.json and the files it lists")
    a = parser.parse_args()
    if a.verb == "pack":
        pack(os.path.abspath(a.repo), a.program_dir, os.path.abspath(a.out))
    else:
        if not os.path.isfile(os.path.join(a.dir, "index.html")):
            sys.exit(f"web: {a.dir}/index.html not found: build the site first (./texmap web)")
        serve(a.dir, a.port, a.test, a.solutions and os.path.abspath(a.solutions),
              a.submissions and os.path.abspath(a.submissions))


if __name__ == "__main__":
    main()
